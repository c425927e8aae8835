// --input inputs.csv: a table that drives an FMU's inputs over time, the way FMU component tests
// are written (first column time, one column per input; names as in the model description,
// optionally quoted). Reals are interpolated linearly, Integer/Boolean/Enumeration hold their
// previous value; before the first and after the last row the end values hold. Two rows with
// the same time make a jump: at that time the later row applies.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/fmi/fmi2_abi.hpp"
#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master {

class Instance;

class InputTable {
 public:
  struct Column {
    std::size_t variable = 0;  // index into ModelDescription::variables
    std::vector<double> values;
  };

  // Throws std::invalid_argument "<source>:<line>: <reason>" for an unknown column, a column
  // that is not an input (or is a String), a non-numeric or non-finite cell, a non-integer in an
  // Integer column, a Boolean other than 0/1/true/false, a wrong number of cells, a decreasing
  // time, a missing "time" column or no data.
  [[nodiscard]] static InputTable parse(std::string_view csv, const model::ModelDescription& model,
                                        std::string_view source);
  [[nodiscard]] static InputTable read(const std::filesystem::path& file, const model::ModelDescription& model);

  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }
  [[nodiscard]] const std::vector<Column>& columns() const noexcept { return columns_; }

  // Row r such that times[r] <= t < times[r+1] (the last of equal times), -1 before the first
  // row. A time within a few ulps of a row counts as that row's time: t0 + n*h may land a hair
  // below the decimal time written in the file.
  [[nodiscard]] std::ptrdiff_t row_at(double time) const noexcept;
  // Column c at `time`, linear or held by `interpolate`.
  [[nodiscard]] double value_at(std::size_t column, double time, bool interpolate) const noexcept;

 private:
  std::vector<double> times_;
  std::vector<Column> columns_;
};

// Binds a table to an instance: value references and buffers are prepared once, so apply()
// allocates nothing.
class InputPlayer {
 public:
  InputPlayer(const InputTable& table, const model::ModelDescription& model);
  void apply(Instance& instance, double time);

 private:
  const InputTable* table_;
  std::vector<std::size_t> real_columns_, integer_columns_, boolean_columns_;
  std::vector<fmi2::fmi2ValueReference> real_vr_, integer_vr_, boolean_vr_;
  std::vector<fmi2::fmi2Real> reals_;
  std::vector<fmi2::fmi2Integer> integers_;
  std::vector<fmi2::fmi2Boolean> booleans_;
};

// Splits one CSV line into cells (RFC 4180 quoting: "a,b" and "" for a quote). Returns false
// for an unterminated quote.
bool split_csv_line(std::string_view line, std::vector<std::string>& cells);

}  // namespace dualcap::master
