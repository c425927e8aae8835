#include "dualcap/master/input/input_table.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dualcap/master/fmi/instance.hpp"
#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {
namespace {

using model::VariableType;


bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

bool split_csv_line(std::string_view line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted_cell = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted_cell) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted_cell = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted_cell = true;
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (quoted_cell) return false;
  cells.push_back(std::move(cell));
  return true;
}

InputTable InputTable::parse(std::string_view csv, const model::ModelDescription& model, std::string_view source) {
  auto fail = [&](int line, const std::string& reason) {
    return std::invalid_argument(std::string(source) + ":" + std::to_string(line) + ": " + reason);
  };
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  if (csv.starts_with("\xEF\xBB\xBF")) csv.remove_prefix(3);
  InputTable table;
  std::vector<VariableType> types;
  std::vector<std::string> cells;
  std::vector<std::string> names;
  int line_number = 0;
  bool have_header = false;
  for (std::size_t begin = 0; begin < csv.size();) {
    auto end = csv.find('\n', begin);
    if (end == std::string_view::npos) end = csv.size();
    std::string_view line = csv.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (model::trim(line).empty()) continue;
    if (!split_csv_line(line, cells)) throw fail(line_number, "unterminated quote");

    if (!have_header) {
      have_header = true;
      if (!equals_ignoring_case(model::trim(cells.front()), "time")) {
        throw fail(line_number, "the first column must be \"time\" (got " + model::in_quotes(cells.front()) + ")");
      }
      for (std::size_t c = 1; c < cells.size(); ++c) {
        const std::string name(model::trim(cells[c]));
        const auto index = model.index_of(name);
        if (!index) throw fail(line_number, "column " + model::in_quotes(name) + ": no such variable in model " + model::in_quotes(model.model_name));
        const auto& v = model.variables[*index];
        if (v.causality != model::Causality::Input) {
          throw fail(line_number, "column " + model::in_quotes(name) + " is not an input (causality=" +
                                      model::in_quotes(model::to_string(v.causality)) + ")");
        }
        if (v.type == VariableType::String) {
          throw fail(line_number, "column " + model::in_quotes(name) + " is a String input; a CSV drives numbers only (use --set)");
        }
        if (std::find(names.begin(), names.end(), name) != names.end()) {
          throw fail(line_number, "column " + model::in_quotes(name) + " appears twice");
        }
        names.push_back(name);
        table.columns_.push_back({*index, {}});
        types.push_back(v.type);
      }
      continue;
    }

    if (cells.size() != table.columns_.size() + 1) {
      throw fail(line_number, std::to_string(cells.size()) + " cells, expected " +
                                  std::to_string(table.columns_.size() + 1) + " as in the header");
    }
    const auto time = model::parse_real(cells[0]);
    if (!time || !std::isfinite(*time)) throw fail(line_number, "time " + model::in_quotes(cells[0]) + " is not a finite number");
    if (!table.times_.empty() && *time < table.times_.back()) {
      throw fail(line_number, "time " + model::to_text(*time) + " is before the previous row's " +
                                  model::to_text(table.times_.back()) + " (time must not decrease)");
    }
    table.times_.push_back(*time);
    for (std::size_t c = 0; c < table.columns_.size(); ++c) {
      const std::string& text = cells[c + 1];
      const std::string column = "column " + model::in_quotes(names[c]);
      std::optional<double> value;
      if (types[c] == VariableType::Boolean) {
        if (const auto b = model::parse_boolean(text)) value = *b ? 1.0 : 0.0;
        if (!value) throw fail(line_number, column + ": " + model::in_quotes(text) + " is not a Boolean (0, 1, true, false)");
      } else {
        value = model::parse_real(text);
        if (!value || !std::isfinite(*value)) throw fail(line_number, column + ": " + model::in_quotes(text) + " is not a finite number");
        if ((types[c] == VariableType::Integer || types[c] == VariableType::Enumeration) &&
            (*value != std::trunc(*value) || std::abs(*value) > 2147483647.0)) {
          throw fail(line_number, column + ": " + model::in_quotes(text) + " is not a 32-bit integer");
        }
      }
      table.columns_[c].values.push_back(*value);
    }
  }
  if (!have_header) throw fail(line_number, "empty file: expected a header \"time\",...");
  if (table.times_.empty()) throw fail(line_number, "no data rows after the header");
  return table;
}

InputTable InputTable::read(const std::filesystem::path& file, const model::ModelDescription& model) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SettingError(Setting::input_table, file.string(), "cannot read the file");
  std::ostringstream content;
  content << in.rdbuf();
  return parse(content.str(), model, file.string());
}

std::ptrdiff_t InputTable::row_at(double time) const noexcept {
  const double nudged = time + 4.0 * DBL_EPSILON * std::max(1.0, std::abs(time));
  const auto after = std::upper_bound(times_.begin(), times_.end(), nudged);
  return (after - times_.begin()) - 1;
}

double InputTable::value_at(std::size_t column, double time, bool interpolate) const noexcept {
  const auto& values = columns_[column].values;
  const auto row = row_at(time);
  if (row < 0) return values.front();
  const auto r = static_cast<std::size_t>(row);
  if (!interpolate || r + 1 >= times_.size()) return values[r];
  const double t0 = times_[r];
  const double t1 = times_[r + 1];  // > t0: equal times were skipped by upper_bound
  const double w = std::clamp((time - t0) / (t1 - t0), 0.0, 1.0);
  return values[r] + w * (values[r + 1] - values[r]);
}

InputPlayer::InputPlayer(const InputTable& table, const model::ModelDescription& model) : table_(&table) {
  for (std::size_t c = 0; c < table.columns().size(); ++c) {
    const auto& v = model.variables[table.columns()[c].variable];
    switch (v.type) {
      case VariableType::Real:
        real_columns_.push_back(c);
        real_vr_.push_back(v.value_reference);
        break;
      case VariableType::Integer:
      case VariableType::Enumeration:
        integer_columns_.push_back(c);
        integer_vr_.push_back(v.value_reference);
        break;
      case VariableType::Boolean:
        boolean_columns_.push_back(c);
        boolean_vr_.push_back(v.value_reference);
        break;
      case VariableType::String:
        break;  // refused by InputTable::parse
    }
  }
  reals_.resize(real_vr_.size());
  integers_.resize(integer_vr_.size());
  booleans_.resize(boolean_vr_.size());
}

void InputPlayer::apply(Instance& instance, double time) {
  for (std::size_t i = 0; i < real_columns_.size(); ++i) reals_[i] = table_->value_at(real_columns_[i], time, true);
  for (std::size_t i = 0; i < integer_columns_.size(); ++i) {
    integers_[i] = static_cast<fmi2::fmi2Integer>(table_->value_at(integer_columns_[i], time, false));
  }
  for (std::size_t i = 0; i < boolean_columns_.size(); ++i) {
    booleans_[i] = table_->value_at(boolean_columns_[i], time, false) != 0.0 ? fmi2::fmi2True : fmi2::fmi2False;
  }
  if (!reals_.empty()) instance.set_real(real_vr_, reals_);
  if (!integers_.empty()) instance.set_integer(integer_vr_, integers_);
  if (!booleans_.empty()) instance.set_boolean(boolean_vr_, booleans_);
}

}  // namespace dualcap::master
