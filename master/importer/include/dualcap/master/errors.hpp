// The refusal every area of the importer shares: an FMU, a model description, a system
// description or a parameter set that cannot be used. Here rather than in fmi/, because model/,
// ssp/ and system/ throw it too. Bad user-supplied values (a --set, an input CSV, a step size)
// are std::invalid_argument, as everywhere in dualcap; the errors of fmi2 calls are in
// fmi/errors.hpp.
#pragma once

#include <stdexcept>

namespace dualcap::master {

// Unsafe or corrupt archive, invalid modelDescription.xml or SystemStructure.ssd, missing
// binary or symbols, refused instantiation; the text names the file (and line, for XML).
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dualcap::master
