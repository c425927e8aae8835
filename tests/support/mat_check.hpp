// Reads .mat files back through /usr/bin/python3 and scipy.io.loadmat (what a user's tools
// read): the tests that use it skip, never fail, where python3 or scipy is missing.
#pragma once

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace dualcap::testing {

inline bool python_has_scipy() {
  return access("/usr/bin/python3", X_OK) == 0 &&
         std::system("/usr/bin/python3 -c 'import scipy.io' >/dev/null 2>&1") == 0;
}

// The standard output of /usr/bin/python3 -c `script` `arguments...` (quoted with '...').
inline std::string run_python(const std::string& script, const std::vector<std::filesystem::path>& arguments) {
  const auto quoted = [](const std::string& text) {
    std::string out = "'";
    for (char c : text) {
      if (c == '\'') {
        out += "'\\''";
      } else {
        out += c;
      }
    }
    out += '\'';
    return out;
  };
  // Appended piece by piece (GCC 12 warns falsely on "..." + std::string at -O2: PR 105329).
  std::string command = "/usr/bin/python3 -c ";
  command += quoted(script);
  for (const auto& a : arguments) {
    command += ' ';
    command += quoted(a.string());
  }
  command += " 2>&1";
  std::string output;
  if (std::FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 4096> buffer{};
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) output.append(buffer.data(), n);
    pclose(pipe);
  }
  return output;
}

// Prints "same R x C" when every column of the CSV (argv[2]) has the bits of the .mat's
// (argv[1]) column of that name (the layout of master::MatFile; an empty CSV field is NaN, a
// text column compares as text), else the first difference.
inline constexpr const char* kCompareMatWithCsv = R"(
import csv, struct, sys, math
import scipy.io
m = scipy.io.loadmat(sys.argv[1])
def text(x):
    return str(x[0]) if x.size else ''
names = [text(x) for x in m['names'].ravel()]
fields = [text(x) for x in m['fields'].ravel()]
units = [text(x) for x in m['units'].ravel()]
rows = list(csv.reader(open(sys.argv[2], newline='')))
header, body = rows[0], rows[1:]
if names != header:
    sys.exit('names differ: %r against %r' % (names[:5], header[:5]))
signals = m['signals'][0, 0]
for c, (name, field) in enumerate(zip(names, fields)):
    column = signals[field]
    if column.shape != (len(body), 1):
        sys.exit('%s: shape %r, %d rows in the CSV' % (name, column.shape, len(body)))
    for r, row in enumerate(body):
        value = column[r, 0]
        if column.dtype == object:
            if text(value) != row[c]:
                sys.exit('%s row %d: %r against %r' % (name, r, text(value), row[c]))
            continue
        expected = float(row[c]) if row[c] != '' else float('nan')
        if struct.pack('<d', float(value)) != struct.pack('<d', expected):
            sys.exit('%s row %d: %r against %r' % (name, r, float(value), row[c]))
print('same %d x %d' % (len(body), len(names)))
)";

}  // namespace dualcap::testing
