// dualcap: the master's command line. Finds the subcommand in the table and turns every error
// into one message on stderr: exit 2 for usage errors and bad values, 1 for failed runs.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "command_table.hpp"
#include "dualcap/sweep/sweep_runner.hpp"
#include "setting_flags.hpp"

namespace {

std::string general_usage() {
  std::string text = "usage: dualcap COMMAND [options]\n\ncommands:\n";
  std::size_t width = 0;  // the longest listed name, so that every summary starts in one column
  for (const auto& command : dualcap::cli::subcommands()) {
    if (command.listed) width = std::max(width, command.name.size());
  }
  for (const auto& command : dualcap::cli::subcommands()) {
    if (!command.listed) continue;
    std::string name(command.name);
    text += "  " + name + std::string(width + 2 - name.size(), ' ') + std::string(command.summary) + "\n";
  }
  text += "\nrun 'dualcap COMMAND --help' for the options of a command\n";
  return text;
}

void print_error(std::string_view command, const char* message) {
  std::string prefix = "dualcap";
  if (!command.empty()) prefix.append(" ").append(command);
  std::fprintf(stderr, "%s: error: %s\n", prefix.c_str(), message);
}

// std::filesystem's own text ("filesystem error: cannot create directories: Permission denied
// [out/x]") turned into the form of every other message: what could not be done to which path,
// and why ("cannot create directories out/x: Permission denied").
std::string describe(const std::filesystem::filesystem_error& e) {
  std::string text = e.what();
  const std::string reason = e.code().message();
  constexpr std::string_view kPrefix = "filesystem error: ";
  if (text.starts_with(kPrefix)) text.erase(0, kPrefix.size());
  const auto at = text.find(": " + reason);
  std::string paths = e.path1().string();
  if (!e.path2().empty()) paths += " and " + e.path2().string();
  if (at == std::string::npos || paths.empty()) return paths.empty() ? text : paths + ": " + reason;
  return text.substr(0, at) + " " + paths + ": " + reason;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::fputs(general_usage().c_str(), stderr);
    return 2;
  }
  if (words.front() == "--help" || words.front() == "-h" || words.front() == "help") {
    std::fputs(general_usage().c_str(), stdout);
    return 0;
  }
  if (words.front() == "--version") {
    std::puts("dualcap " DUALCAP_VERSION);
    return 0;
  }
  for (const auto& command : dualcap::cli::subcommands()) {
    if (command.name != words.front()) continue;
    try {
      const int status = command.run(std::span(words).subspan(1));
      // A closed or full standard output (SIGPIPE ignored, EPIPE/ENOSPC) is a failure, not a
      // silently short result.
      if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
        throw std::runtime_error("cannot write standard output: " + std::generic_category().message(errno));
      }
      return status;
    } catch (const dualcap::cli::UsageError& e) {
      print_error(command.name, e.what());
      std::fprintf(stderr, "run 'dualcap %.*s --help' for usage\n", static_cast<int>(command.name.size()),
                   command.name.data());
      return 2;
    } catch (const dualcap::master::SettingError& e) {
      print_error(command.name, dualcap::cli::with_flag(e).c_str());
      return 2;
    } catch (const dualcap::sweep::SweepDirectoryError& e) {
      print_error(command.name, dualcap::sweep::describe(e, {"--resume", "--out", "--set"}).c_str());
      return 2;
    } catch (const std::filesystem::filesystem_error& e) {
      print_error(command.name, describe(e).c_str());
      return 1;
    } catch (const std::invalid_argument& e) {
      print_error(command.name, e.what());
      return 2;
    } catch (const std::exception& e) {
      print_error(command.name, e.what());
      return 1;
    }
  }
  const std::string message = "unknown command \"" + std::string(words.front()) + "\" (run 'dualcap --help')";
  print_error({}, message.c_str());
  return 2;
}
