// dualcap simulate FILE.ssd|FILE.ssp: the system half of the simulate subcommand.
#pragma once

#include <string>

#include "arguments.hpp"
#include "dualcap/master/fmi/fmu.hpp"

namespace dualcap::cli {

// Flags that only make sense for a system; simulate refuses them for a single FMU.
inline constexpr std::string_view kSystemOnlyFlags[] = {"--algorithm", "--refine-while", "--refine-step",
                                                        "--parameters", "--error-tolerance"};

int simulate_system(const Arguments& args, const std::string& file, master::LoadOptions options);

}  // namespace dualcap::cli
