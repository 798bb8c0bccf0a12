// locosim — adding a force at a point to a body's spatial force in a Simbody force element.
// Owns: the one rule both locomotive force elements use: a force F acting at offset r from the
// body origin adds F and the moment r × F about the origin. Ground frame for both.
#pragma once

#include <Simbody.h>

namespace locosim {

/// Adds force F (ground frame) acting at offset r from the body origin (ground frame).
inline void addForceAt(SimTK::Vector_<SimTK::SpatialVec>& forces, SimTK::MobilizedBodyIndex index, const SimTK::Vec3& r,
                       const SimTK::Vec3& F) {
  SimTK::SpatialVec& f = forces[index];
  f[0] += r % F;
  f[1] += F;
}

}  // namespace locosim
