#include "dualcap/master/io/mat_file.hpp"

#include <fcntl.h>
#include <matio.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <unordered_set>

namespace dualcap::master {
namespace {

constexpr std::size_t kMaxName = 63;  // namelengthmax of MATLAB

struct VarFree {
  void operator()(matvar_t* var) const noexcept { Mat_VarFree(var); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

Var checked(matvar_t* var, std::string_view what) {
  if (var == nullptr) throw std::runtime_error("libmatio cannot make the variable " + std::string(what));
  return Var(var);
}

// A column of doubles. libmatio keeps the pointer (no copy); the caller's vector outlives the
// variable, which is written and freed before the call that made it returns.
Var number_column(const char* name, std::span<const double> values) {
  size_t dims[2] = {values.size(), 1};
  // libmatio takes a non-const pointer for both reading and writing; it only reads it here.
  void* data = const_cast<double*>(values.data());
  return checked(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data, MAT_F_DONT_COPY_DATA),
                 name ? name : "");
}

Var char_row(const char* name, std::string_view text) {
  size_t dims[2] = {1, text.size()};
  // Copied (opt 0): a row owns its characters, so cells can be built from temporaries.
  void* data = const_cast<char*>(text.data());
  return checked(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, text.empty() ? nullptr : data, 0), text);
}

Var text_cells(const char* name, std::span<const std::string> texts) {
  size_t dims[2] = {texts.size(), 1};
  Var cell = checked(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), name ? name : "");
  for (std::size_t i = 0; i < texts.size(); ++i) {
    Var row = char_row(nullptr, texts[i]);
    Mat_VarSetCell(cell.get(), static_cast<int>(i), row.release());  // the cell owns it now
  }
  return cell;
}

// A 1x1 struct of the given fields, each variable named as its field.
Var struct_of(const char* name, std::span<const std::string> fields, std::vector<Var> values) {
  std::vector<const char*> field_names;
  for (const auto& f : fields) field_names.push_back(f.c_str());
  field_names.push_back(nullptr);
  const size_t dims[2] = {1, 1};
  Var s = checked(Mat_VarCreateStruct2(name, 2, dims, field_names.data()), name);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    Mat_VarSetStructFieldByIndex(s.get(), i, 0, values[i].release());  // the struct owns it now
  }
  return s;
}

}  // namespace

std::vector<std::string> matlab_names(std::span<const std::string> names) {
  std::vector<std::string> result;
  std::unordered_set<std::string> taken;
  for (const std::string& original : names) {
    std::string name;
    for (const char c : original) name += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
    if (name.empty() || std::isalpha(static_cast<unsigned char>(name.front())) == 0) name.insert(0, "x");
    if (name.size() > kMaxName) name.resize(kMaxName);
    std::string unique = name;
    for (int n = 2; taken.contains(unique); ++n) {
      // Appended piece by piece (GCC 12 warns falsely on "_" + std::string at -O2: PR 105329).
      std::string suffix = "_";
      suffix += std::to_string(n);
      unique = name.substr(0, kMaxName - suffix.size());
      unique += suffix;
    }
    taken.insert(unique);
    result.push_back(std::move(unique));
  }
  return result;
}

struct MatFile::Handle {
  struct Closer {
    void operator()(mat_t* mat) const noexcept { Mat_Close(mat); }
  };
  std::unique_ptr<mat_t, Closer> mat;
  std::filesystem::path path;  // where libmatio writes: the temporary, or a device itself
};

MatFile::MatFile(const std::filesystem::path& target) : file_(target), handle_(std::make_unique<Handle>()) {
  // The temporary exists (and is registered for removal at a signal); libmatio reopens it by
  // name and writes it from the start.
  file_.close();
  handle_->path = file_.direct() ? file_.target() : file_.temporary();
  handle_->mat.reset(Mat_CreateVer(handle_->path.c_str(), "MATLAB 5.0 MAT-file, written by dualcap", MAT_FT_MAT5));
  if (!handle_->mat) {
    throw std::runtime_error("cannot write " + target.string() + ": " + std::generic_category().message(errno));
  }
}

MatFile::~MatFile() = default;

namespace {

void write(mat_t* mat, const Var& var, const std::filesystem::path& target) {
  if (Mat_VarWrite(mat, var.get(), MAT_COMPRESSION_NONE) != 0) {
    throw std::runtime_error("cannot write " + target.string() + ": libmatio failed on the variable " + var->name);
  }
}

}  // namespace

void MatFile::write_columns(std::span<const MatColumn> columns) {
  if (!handle_->mat) throw std::logic_error("MatFile::write_columns after close");
  std::vector<std::string> names, units, descriptions;
  for (const auto& c : columns) {
    names.push_back(c.name);
    units.push_back(c.unit);
    descriptions.push_back(c.description);
  }
  const std::vector<std::string> fields = matlab_names(names);
  std::vector<Var> values;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const MatColumn& c = columns[i];
    values.push_back(c.is_text ? text_cells(fields[i].c_str(), c.texts) : number_column(fields[i].c_str(), c.numbers));
  }
  mat_t* mat = handle_->mat.get();
  write(mat, struct_of("signals", fields, std::move(values)), target());
  write(mat, text_cells("names", names), target());
  write(mat, text_cells("fields", fields), target());
  write(mat, text_cells("units", units), target());
  write(mat, text_cells("descriptions", descriptions), target());
}

void MatFile::write_scalars(std::string_view name, std::span<const MatScalar> scalars) {
  if (!handle_->mat) throw std::logic_error("MatFile::write_scalars after close");
  std::vector<std::string> fields;
  std::vector<Var> values;
  for (const MatScalar& s : scalars) {
    fields.push_back(s.name);
    if (const auto* number = std::get_if<double>(&s.value)) {
      values.push_back(number_column(s.name.c_str(), std::span<const double>(number, 1)));
    } else {
      values.push_back(char_row(s.name.c_str(), std::get<std::string>(s.value)));
    }
  }
  write(handle_->mat.get(), struct_of(std::string(name).c_str(), fields, std::move(values)), target());
}

void MatFile::close() {
  if (!handle_->mat) return;
  const bool closed = Mat_Close(handle_->mat.release()) == 0;
  bool synced = true;
  if (closed && !file_.direct()) {
    // libmatio closes without fsync: the rename must not put an unwritten file in place.
    const int fd = open(handle_->path.c_str(), O_RDONLY | O_CLOEXEC);
    synced = fd >= 0 && fsync(fd) == 0;
    if (fd >= 0) ::close(fd);
  }
  if (!closed || !synced) {
    throw std::runtime_error("cannot write " + target().string() + ": " + std::generic_category().message(errno));
  }
}

void MatFile::commit() {
  close();
  file_.commit();
}

std::filesystem::path MatFile::commit_failed_run() {
  close();
  return file_.commit_failed_run();
}

}  // namespace dualcap::master
