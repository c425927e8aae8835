// MATLAB results: a MAT 5 file (what MATLAB, Octave and scipy.io.loadmat all read; MAT 7.3 is
// HDF5, which scipy does not) written through libmatio. Every results file of dualcap has the
// same layout, one column of the CSV per entry, in the CSV's order:
//   signals       struct 1x1 with one field per column: an N x 1 double column, or an N x 1 cell
//                 of char rows for a text column (a sweep's outcome, reason, status, error)
//   names         C x 1 cell of char: each column's name as in the CSV header ("plant.base.x")
//   fields        C x 1 cell of char: the field of `signals` that holds it ("plant_base_x")
//   units         C x 1 cell of char ("" where the column has none)
//   descriptions  C x 1 cell of char
// A field name is the column's name with every character that MATLAB does not accept in a name
// turned into '_', "x" in front when it does not start with a letter, cut to 63 characters,
// and "_2", "_3", ... appended when two names would meet.
//
// The file appears whole or not at all (master::AtomicFile): libmatio writes to a path, the
// AtomicFile's temporary, which commit() renames over the target; a failed run leaves an
// earlier file as it was and keeps its rows in failed_run_name(target) with commit_failed_run().
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dualcap/master/io/atomic_file.hpp"

namespace dualcap::master {

struct MatColumn {
  std::string name;
  std::string unit;
  std::string description;
  bool is_text = false;
  std::vector<double> numbers;     // a numeric column
  std::vector<std::string> texts;  // a text column (is_text)
};

// A named scalar of a struct of scalars (a run's summary): a number or a text.
struct MatScalar {
  std::string name;  // a MATLAB name already
  std::variant<double, std::string> value;
};

// The field names of `names` (the rules above).
[[nodiscard]] std::vector<std::string> matlab_names(std::span<const std::string> names);

class MatFile {
 public:
  // Creates the temporary beside `target`; std::runtime_error naming the target when it cannot.
  explicit MatFile(const std::filesystem::path& target);
  ~MatFile();  // removes the temporary unless committed
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  // signals, names, fields, units, descriptions of `columns` (the layout above); every column
  // as long as the first. std::runtime_error naming the target when a write fails.
  void write_columns(std::span<const MatColumn> columns);
  // A 1x1 struct `name` with one scalar field (double, or char row) per entry.
  void write_scalars(std::string_view name, std::span<const MatScalar> scalars);
  // Finishes and syncs the file without putting it in place (see AtomicFile::close). Idempotent.
  void close();
  void commit();
  std::filesystem::path commit_failed_run();
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return file_.target(); }

 private:
  struct Handle;
  AtomicFile file_;
  std::unique_ptr<Handle> handle_;
};

}  // namespace dualcap::master
