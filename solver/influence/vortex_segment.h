// VortexSegment: a straight vortex filament with a circulation, the source the wake and the
// body's doublet rings are reduced to for velocities. Made by Wake::Segments and by Simulation
// (the body's mesh edges); summed by an InfluenceEvaluator.
#pragma once

#include "solver/geometry/vec.h"

namespace upanel {

struct VortexSegment {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // end points [m], any one frame
  double gamma = 0.0;  // circulation, right-handed about a -> b [m^2/s]
};

}  // namespace upanel
