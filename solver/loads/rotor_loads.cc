#include "solver/loads/rotor_loads.h"

#include <cmath>

namespace upanel {

RotorCoefficients RotorLoads(const std::vector<Coefficients>& blades, const ReferenceValues& ref,
                             const RotorGeometry& rotor) {
  // Force and moment per unit dynamic pressure q_ref [m^2, m^3]; the moment moved to the hub.
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  for (const Coefficients& b : blades) {
    f += b.force_body * ref.area;
    m += b.moment_body * ref.area;
  }
  const Vec3 m_hub = m + (ref.point_body - rotor.hub_body).cross(f);
  const double tip_speed = std::abs(rotor.omega) * rotor.radius;
  const double disk = kPi * rotor.radius * rotor.radius;
  // q_ref / (rho (Omega R)^2) = V_ref^2 / (2 (Omega R)^2).
  const double scale = ref.speed * ref.speed / (2.0 * tip_speed * tip_speed) / disk;
  RotorCoefficients c;
  c.CT = f.dot(rotor.axis_body) * scale;
  // The air's moment on the blades about the axis opposes the rotation; the shaft supplies -it.
  const double turning = rotor.omega > 0.0 ? 1.0 : -1.0;
  c.CQ = -turning * m_hub.dot(rotor.axis_body) * scale / rotor.radius;
  c.CP = c.CQ;
  if (c.CT > 0.0 && c.CP > 0.0) c.FM = std::pow(c.CT, 1.5) / (std::sqrt(2.0) * c.CP);
  return c;
}

}  // namespace upanel
