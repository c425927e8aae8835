// modelDescription.xml and documentation/index.html, generated from a unit's declarations.
#pragma once

#include <string>
#include <string_view>

namespace dualcap::fmu {

class Model;

std::string model_description_xml(const Model& model);  // tinyxml2
// equations_html: the unit's hand-written fragment (its equations), placed before the tables.
std::string documentation_html(const Model& model, std::string_view equations_html);

}  // namespace dualcap::fmu
