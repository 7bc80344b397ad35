// VortexCore: the core radius of a wake filament as it ages, the regularisation the Vatistas
// n = 2 kernel (panel_kernels.h) is evaluated with. Made by Simulation from WakeOptions and
// handed to Wake::Segments, which gives every segment the core of its age.
//
// A real tip vortex's core grows by diffusion: Squire's (1965) model of the Lamb-Oseen vortex,
// in the form rotor free-wake codes use (Bhagwat & Leishman 2002),
//   rc(age)^2 = rc0^2 + 4 alpha nu_t age,   alpha = 1.25643 (the Lamb-Oseen radius of peak swirl),
// nu_t = delta nu the apparent (turbulent) viscosity: delta ~ 1 + 6.5e-5 Gamma / nu, of order 10
// for a model rotor's tip vortex and 100-1000 at full scale. For a panel method's wake it is also
// what keeps a sheet that has been stretched and folded by rollup from inducing velocities its
// spacing cannot resolve: an old filament passing a blade is felt with a core that has grown.
#pragma once

#include <cmath>

namespace upanel {

struct VortexCore {
  static constexpr double kOseenAlpha = 1.25643;
  double radius = 0.0;            // rc0, at shedding [m]
  double growth_viscosity = 0.0;  // nu_t [m^2/s]; 0: the core keeps its radius

  // The radius at `age` [s] (negative ages count as 0).
  double At(double age) const {
    if (growth_viscosity <= 0.0 || age <= 0.0) return radius;
    return std::sqrt(radius * radius + 4.0 * kOseenAlpha * growth_viscosity * age);
  }
};

}  // namespace upanel
