#include "arguments.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "dualcap/master/model/value_text.hpp"

namespace dualcap::cli {
namespace {

const Flag* find_flag(const CommandSyntax& syntax, std::string_view name) {
  const auto it = std::find_if(syntax.flags.begin(), syntax.flags.end(),
                               [&](const Flag& flag) { return flag.name == name; });
  return it == syntax.flags.end() ? nullptr : &*it;
}

bool is_flag(std::string_view word) { return word.size() > 1 && word.starts_with("--"); }

}  // namespace

std::optional<std::string> Arguments::value(std::string_view flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::span<const std::string> Arguments::values(std::string_view flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return {};
  return it->second;
}

std::optional<double> Arguments::number(std::string_view flag) const {
  const auto text = value(flag);
  if (!text) return std::nullopt;
  const auto parsed = master::model::parse_real(*text);
  if (const auto range = master::model::real_range_problem(*text)) {
    throw UsageError(std::string(flag) + ": \"" + *text + "\" " + *range);
  }
  if (!parsed || !std::isfinite(*parsed)) {
    throw UsageError(std::string(flag) + ": \"" + *text + "\" is not a finite number");
  }
  return parsed;
}

std::optional<std::uint64_t> Arguments::whole_number(std::string_view flag, std::uint64_t minimum,
                                                     std::uint64_t maximum) const {
  const auto text = value(flag);
  if (!text) return std::nullopt;
  std::uint64_t parsed = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), parsed);
  if (text->empty() || error != std::errc() || end != text->data() + text->size() || parsed < minimum || parsed > maximum) {
    const std::string bounds = maximum == std::numeric_limits<std::uint64_t>::max()
                                   ? ">= " + std::to_string(minimum)
                                   : "in " + std::to_string(minimum) + " .. " + std::to_string(maximum);
    throw UsageError(std::string(flag) + ": \"" + *text + "\" is not a whole number " + bounds);
  }
  return parsed;
}

Arguments parse_arguments(const CommandSyntax& syntax, std::span<const std::string_view> words) {
  Arguments arguments;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string_view word = words[i];
    if (word == "--help" || word == "-h") {
      arguments.help_ = true;
      continue;
    }
    if (word == "--") {  // everything after is an operand
      for (++i; i < words.size(); ++i) arguments.operands_.emplace_back(words[i]);
      break;
    }
    if (!is_flag(word)) {
      if (word.size() > 1 && word.front() == '-' && !master::model::parse_real(word)) {
        throw UsageError("unknown option \"" + std::string(word) + "\"");
      }
      arguments.operands_.emplace_back(word);
      continue;
    }
    const auto equals = word.find('=');
    const std::string_view name = word.substr(0, equals);
    const Flag* flag = find_flag(syntax, name);
    if (flag == nullptr) throw UsageError("unknown option \"" + std::string(name) + "\"");
    auto& values = arguments.values_[std::string(name)];
    if (flag->arity == Arity::Switch) {
      if (equals != std::string_view::npos) throw UsageError(std::string(name) + " takes no value");
      values.emplace_back();
      continue;
    }
    if (flag->arity == Arity::One && !values.empty()) {
      throw UsageError(std::string(name) + " given more than once");
    }
    if (equals != std::string_view::npos) {
      values.emplace_back(word.substr(equals + 1));
    } else if (flag->arity == Arity::List) {
      const std::size_t before = values.size();
      while (i + 1 < words.size() && !is_flag(words[i + 1])) values.emplace_back(words[++i]);
      if (values.size() == before) throw UsageError(std::string(name) + " needs at least one " + std::string(flag->value));
    } else {
      if (i + 1 >= words.size()) throw UsageError(std::string(name) + " needs a value (" + std::string(flag->value) + ")");
      values.emplace_back(words[++i]);
    }
  }
  if (!arguments.help_) {
    const auto n = arguments.operands_.size();
    if (n < syntax.min_operands) throw UsageError("missing " + std::string(syntax.operands));
    if (n > syntax.max_operands) {
      throw UsageError("unexpected operand \"" + arguments.operands_[syntax.max_operands] + "\"");
    }
  }
  return arguments;
}

std::string help_text(const CommandSyntax& syntax) {
  std::string text = "usage: dualcap ";
  text.append(syntax.name);
  if (!syntax.operands.empty()) text.append(" ").append(syntax.operands);
  if (!syntax.flags.empty()) text += " [options]";
  text.append("\n\n").append(syntax.description).append("\n");
  if (syntax.flags.empty()) return text;
  text += "\noptions:\n";
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& flag : syntax.flags) {
    std::string head = "  ";
    head.append(flag.name);
    if (!flag.value.empty()) head.append(" ").append(flag.value);
    if (flag.arity == Arity::List) head += "...";
    std::string help(flag.help);
    if (flag.arity == Arity::Repeated) help += " (repeatable)";
    rows.emplace_back(std::move(head), std::move(help));
  }
  rows.emplace_back("  --help", "show this help");
  std::size_t width = 0;
  for (const auto& row : rows) width = std::max(width, row.first.size());
  for (const auto& [head, help] : rows) text += head + std::string(width - head.size() + 2, ' ') + help + "\n";
  return text;
}

}  // namespace dualcap::cli
