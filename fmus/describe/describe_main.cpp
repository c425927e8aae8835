// Build-time generator: writes modelDescription.xml and documentation/index.html of the unit
// it is linked with (create_unit_model), from the unit's declarations.
//   <Unit>_describe --identifier <modelIdentifier> --equations <fragment.html>
//                   --xml <out.xml> --doc <out.html>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "dualcap/fmu/model.hpp"
#include "model_description_writer.hpp"

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string identifier, equations, xml, doc;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string key = argv[i];
      const std::string value = argv[i + 1];
      if (key == "--identifier") identifier = value;
      else if (key == "--equations") equations = value;
      else if (key == "--xml") xml = value;
      else if (key == "--doc") doc = value;
      else throw std::runtime_error("unknown option " + key);
    }
    if (identifier.empty() || xml.empty()) {
      throw std::runtime_error("usage: --identifier ID --xml OUT [--equations HTML --doc OUT]");
    }
    const auto model = dualcap::fmu::create_unit_model();
    if (model->info().model_identifier != identifier) {
      throw std::runtime_error("the unit declares modelIdentifier '" +
                               model->info().model_identifier + "', the build expects '" +
                               identifier + "'");
    }
    write_file(xml, dualcap::fmu::model_description_xml(*model));
    if (!doc.empty()) {
      const std::string fragment = equations.empty() ? std::string() : read_file(equations);
      write_file(doc, dualcap::fmu::documentation_html(*model, fragment));
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "describe: " << e.what() << '\n';
    return 1;
  }
}
