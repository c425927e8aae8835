// How the in-process engine couples the contact forces to the plant (the FMU engine: sampled only).
#pragma once

namespace dualcap::direct {

// How the contact forces reach the plant.
enum class ContactCoupling {
  sampled,     // evaluated at each communication point and held over the step: the co-simulation
  continuous,  // evaluated inside every right-hand side call: the monolithic reference; the
               // controller is still sampled at the communication step
};

}  // namespace dualcap::direct
