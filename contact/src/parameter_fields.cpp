#include "dualcap/contact/parameter_fields.hpp"

namespace dualcap::contact {
namespace {

ParameterFields<ContactParameters> make_contact_fields() {
  FieldTableBuilder<ContactParameters> b;
  using R = FieldRule;
  b.real("contact.stiffness", "N/m", R::non_negative, "ContactParameters.stiffness", "k_p of the normal spring (Eq. 3)",
         [](auto& p) -> auto& { return p.stiffness; });
  b.real("contact.damping", "N.s/m", R::non_negative, "ContactParameters.damping", "c_p of the normal damper (Eq. 3)",
         [](auto& p) -> auto& { return p.damping; });
  b.real("contact.friction", "", R::non_negative, "ContactParameters.friction", "Dynamic Coulomb coefficient mu (Eqs. 5-6)",
         [](auto& p) -> auto& { return p.friction; });
  b.real("tip.radius", "m", R::positive, "ContactParameters.tip_radius", "Radius r_s of the hand-tip spheres",
         [](auto& p) -> auto& { return p.tip_radius; });
  b.real("target.radius", "m", R::positive, "ContactParameters.target_radius", "Radius r_t of the target",
         [](auto& p) -> auto& { return p.target_radius; });
  b.integer("contact.normal_law", "ContactParameters.normal_law",
            "0: F_n = max(0, k delta + c delta_dot) (clamped, docs/MODEL.md §3); 1: Eq. (3) as printed",
            [](auto& p) -> auto& { return p.normal_law; }, 0, 1);
  b.real("contact.friction_regularisation", "m/s", R::non_negative, "ContactParameters.friction_regularisation",
         "> 0 replaces sgn(v) by tanh(v / this) in the friction law; 0 follows the paper",
         [](auto& p) -> auto& { return p.friction_regularisation; });
  return b.take();
}

ParameterFields<BaseGeometry> make_base_fields() {
  FieldTableBuilder<BaseGeometry> b;
  b.real("base.width", "m", FieldRule::positive, "BaseGeometry.width", "Base width along base x, for the target-base distance",
         [](auto& g) -> auto& { return g.width; });
  b.real("base.depth", "m", FieldRule::positive, "BaseGeometry.depth", "Base depth along base y, for the target-base distance",
         [](auto& g) -> auto& { return g.depth; });
  return b.take();
}

}  // namespace

const ParameterFields<ContactParameters>& contact_parameter_fields() {
  static const ParameterFields<ContactParameters> fields = make_contact_fields();
  return fields;
}

const ParameterFields<BaseGeometry>& base_geometry_fields() {
  static const ParameterFields<BaseGeometry> fields = make_base_fields();
  return fields;
}

}  // namespace dualcap::contact
