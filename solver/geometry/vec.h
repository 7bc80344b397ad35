// Basic vector types shared by the whole solver. Everything is SI and radians; the frame a vector
// lives in is named by its variable (x_body, v_inertial), not by its type.
#pragma once

#include <Eigen/Dense>

namespace upanel {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;

}  // namespace upanel
