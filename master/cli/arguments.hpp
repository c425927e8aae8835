// Command-line flags declared as data: each subcommand has one table of Flag rows, from which
// both the parser and the --help text are derived, so the two cannot disagree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dualcap::cli {

// Wrong use of the command line: exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Arity {
  Switch,    // --flag
  One,       // --flag VALUE (or --flag=VALUE), at most once
  Repeated,  // --flag VALUE, any number of times
  List,      // --flag VALUE... : every following word up to the next --flag
};

struct Flag {
  std::string_view name;   // "--stop"
  std::string_view value;  // placeholder in the help, e.g. "T"; empty for a switch
  Arity arity = Arity::One;
  std::string_view help;
};

struct CommandSyntax {
  std::string_view name;      // "simulate"
  std::string_view operands;  // "FILE.fmu"
  std::size_t min_operands = 0;
  std::size_t max_operands = 0;
  std::string_view description;
  std::span<const Flag> flags;
};

class Arguments {
 public:
  [[nodiscard]] bool help() const noexcept { return help_; }
  [[nodiscard]] const std::vector<std::string>& operands() const noexcept { return operands_; }
  [[nodiscard]] bool has(std::string_view flag) const { return values_.find(flag) != values_.end(); }
  [[nodiscard]] std::optional<std::string> value(std::string_view flag) const;
  [[nodiscard]] std::span<const std::string> values(std::string_view flag) const;
  // The flag's value as a finite number; throws UsageError naming the flag and the text.
  [[nodiscard]] std::optional<double> number(std::string_view flag) const;
  // The flag's value as a whole number in minimum .. maximum; throws UsageError stating the bounds.
  [[nodiscard]] std::optional<std::uint64_t> whole_number(std::string_view flag, std::uint64_t minimum = 0,
                                                          std::uint64_t maximum = std::numeric_limits<std::uint64_t>::max()) const;

 private:
  friend Arguments parse_arguments(const CommandSyntax&, std::span<const std::string_view>);
  bool help_ = false;
  std::vector<std::string> operands_;
  std::map<std::string, std::vector<std::string>, std::less<>> values_;
};

// Throws UsageError for an unknown flag, a missing value, a repeated single flag, or the wrong
// number of operands. "--help"/"-h" anywhere sets help() and skips the operand count check.
[[nodiscard]] Arguments parse_arguments(const CommandSyntax& syntax, std::span<const std::string_view> words);

[[nodiscard]] std::string help_text(const CommandSyntax& syntax);

}  // namespace dualcap::cli
