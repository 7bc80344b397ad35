// VortexSegment: a straight vortex filament with a circulation, the source the wake and the
// body's doublet rings are reduced to for velocities. Made by Wake::Segments and by Simulation
// (the body's mesh edges); summed by an InfluenceEvaluator.
#pragma once

#include "solver/geometry/vec.h"

namespace upanel {

struct VortexSegment {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // end points [m], any one frame
  double gamma = 0.0;  // circulation, right-handed about a -> b [m^2/s]
  // Its own Vatistas n = 2 core radius [m] (a wake filament's grows with its age, VortexCore);
  // the batch it is summed in may raise it (VortexSegmentBatch::core_radius).
  double core = 0.0;
};

// The core a segment is evaluated with in a batch whose common core is `batch_core`.
inline double EffectiveCore(const VortexSegment& s, double batch_core) {
  return s.core > batch_core ? s.core : batch_core;
}

}  // namespace upanel
