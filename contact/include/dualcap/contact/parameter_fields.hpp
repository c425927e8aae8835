// The contact's parameter tables (dualcap/parameter_field.hpp): the tip-target law (Eqs. 2-9)
// and the base rectangle of the target-base check. tip.radius, target.radius, base.width and
// base.depth carry the names the plant gives the same geometry: in a system, one value each.
#pragma once

#include "dualcap/contact/base_proximity.hpp"
#include "dualcap/contact/tip_contact.hpp"
#include "dualcap/parameter_field.hpp"

namespace dualcap::contact {

[[nodiscard]] const ParameterFields<ContactParameters>& contact_parameter_fields();
[[nodiscard]] const ParameterFields<BaseGeometry>& base_geometry_fields();

}  // namespace dualcap::contact
