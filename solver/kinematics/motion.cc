#include "solver/kinematics/motion.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace upanel {

Mat3 EulerToMatrix(const Vec3& e) {
  return (Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(e.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 EulerRatesToBodyOmega(const Vec3& e, const Vec3& r) {
  const double sphi = std::sin(e.x()), cphi = std::cos(e.x());
  const double sth = std::sin(e.y()), cth = std::cos(e.y());
  return {r.x() - r.z() * sth, r.y() * cphi + r.z() * sphi * cth,
          -r.y() * sphi + r.z() * cphi * cth};
}

MotionTable MotionTable::FromCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open motion table");
  return FromCsv(in, path);
}

MotionTable MotionTable::FromCsv(std::istream& in, const std::string& path) {
  MotionTable t;
  t.source = path;
  const std::string expected_header = "time_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg";
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      std::string compact;
      for (char c : line)
        if (c != ' ') compact += c;
      if (compact != expected_header) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected header '" +
                                 expected_header + "', got '" + line + "'");
      }
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    double v[7];
    std::string cell;
    for (int k = 0; k < 7; ++k) {
      if (!std::getline(ss, cell, ',')) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected 7 columns, got " +
                                 std::to_string(k));
      }
      try {
        size_t used = 0;
        v[k] = std::stod(cell, &used);
        if (cell.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column " +
                                 std::to_string(k + 1) + ": expected a number, got '" + cell + "'");
      }
    }
    if (std::getline(ss, cell, ',')) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected 7 columns, got more");
    }
    if (!t.time.empty() && v[0] <= t.time.back()) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": time must increase from row to row");
    }
    constexpr double deg = kPi / 180.0;
    t.time.push_back(v[0]);
    t.path.emplace_back(v[1], v[2], v[3]);
    t.euler.emplace_back(v[4] * deg, v[5] * deg, v[6] * deg);
  }
  if (!header_seen) throw std::runtime_error(path + ": empty motion table, expected header '" +
                                             expected_header + "'");
  if (t.time.size() < 4) {
    throw std::runtime_error(path + ": expected at least 4 rows for cubic interpolation, got " +
                             std::to_string(t.time.size()));
  }
  return t;
}

bool MotionOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(speed >= 0.0)) return fail("motion.speed must be >= 0");
  if (heave_amplitude != 0.0 && !(heave_omega > 0.0))
    return fail("motion.heave.omega must be > 0 when a heave amplitude is given");
  if (pitch_amplitude != 0.0 && !(pitch_omega > 0.0))
    return fail("motion.pitch.omega must be > 0 when a pitch amplitude is given");
  if (!table.time.empty() && table.time.size() < 4)
    return fail("motion.table needs at least 4 rows");
  return true;
}

Motion::Motion(MotionOptions options) : options_(std::move(options)) {
  std::string err;
  if (!options_.IsValid(&err)) throw std::invalid_argument(err);
  const MotionTable& tab = options_.table;
  if (!tab.time.empty()) {
    const int n = static_cast<int>(tab.time.size());
    table_t0_ = tab.time.front();
    table_span_ = tab.time.back() - tab.time.front();
    Eigen::Matrix<double, 6, Eigen::Dynamic> pts(6, n);
    Eigen::RowVectorXd knots(n);
    for (int i = 0; i < n; ++i) {
      pts.col(i) << tab.path[i], tab.euler[i];
      knots(i) = (tab.time[i] - table_t0_) / table_span_;
    }
    table_spline_ = Eigen::SplineFitting<Eigen::Spline<double, 6, 3>>::Interpolate(pts, 3, knots);
  }
}

void Motion::PathAndAttitude(double t, Vec3* path, Vec3* path_rate, Vec3* euler,
                             Vec3* euler_rate) const {
  const MotionOptions& o = options_;
  if (!o.table.time.empty()) {
    const double u = std::clamp((t - table_t0_) / table_span_, 0.0, 1.0);
    const auto d = table_spline_.derivatives(u, 1);
    *path = d.col(0).head<3>();
    *euler = d.col(0).tail<3>();
    *path_rate = d.col(1).head<3>() / table_span_;
    *euler_rate = d.col(1).tail<3>() / table_span_;
    return;
  }
  const Vec3 dir(std::cos(o.alpha) * std::cos(o.beta), std::sin(o.beta),
                 std::sin(o.alpha) * std::cos(o.beta));
  *path = -o.speed * t * dir;
  *path_rate = -o.speed * dir;
  if (o.heave_amplitude != 0.0) {
    const double ph = o.heave_omega * t + o.heave_phase;
    path->z() += o.heave_amplitude * std::sin(ph);
    path_rate->z() += o.heave_amplitude * o.heave_omega * std::cos(ph);
  }
  *euler = o.initial_euler + o.rotation_rates * t;
  *euler_rate = o.rotation_rates;
  if (o.pitch_amplitude != 0.0 || o.pitch_mean != 0.0) {
    const double ph = o.pitch_omega * t + o.pitch_phase;
    euler->y() += o.pitch_mean + o.pitch_amplitude * std::sin(ph);
    euler_rate->y() += o.pitch_amplitude * o.pitch_omega * std::cos(ph);
  }
  if (o.coning_rate != 0.0 && o.coning_axis == MotionOptions::ConingAxis::kBodyX) {
    euler->x() += o.coning_rate * t;
    euler_rate->x() += o.coning_rate;
  }
  if (o.coning_rate != 0.0 && o.coning_axis == MotionOptions::ConingAxis::kWind) {
    // The attitude is the turn about the flight direction d (the body at rest sees the wind
    // along +d) after the other laws' attitude A: R = Rot(d, rate t) A. Its 3-2-1 angles, and
    // their rates from the body rate A^T R^T (rate d) (the other laws' rates added in body axes).
    const Mat3 a = EulerToMatrix(*euler);
    const Vec3 omega_a = EulerRatesToBodyOmega(*euler, *euler_rate);
    const Mat3 r = Eigen::AngleAxisd(o.coning_rate * t, dir).toRotationMatrix() * a;
    const Vec3 omega = omega_a + r.transpose() * (o.coning_rate * dir);
    const double theta = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
    const double phi = std::atan2(r(2, 1), r(2, 2)), psi = std::atan2(r(1, 0), r(0, 0));
    *euler = Vec3(phi, theta, psi);
    const double sp = std::sin(phi), cp = std::cos(phi), ct = std::cos(theta), tt = std::tan(theta);
    const double p = omega.x(), q = omega.y(), rr = omega.z();
    *euler_rate = Vec3(p + (q * sp + rr * cp) * tt, q * cp - rr * sp, (q * sp + rr * cp) / ct);
  }
}

MotionState Motion::At(double t) const {
  MotionState s;
  s.time = t;
  Vec3 path, path_rate;
  PathAndAttitude(t, &path, &path_rate, &s.euler, &s.euler_rates);
  s.body_to_inertial = EulerToMatrix(s.euler);
  s.omega_body = EulerRatesToBodyOmega(s.euler, s.euler_rates);
  const Vec3& p = options_.pivot_body;
  s.origin_inertial = p + path - s.body_to_inertial * p;
  // d/dt origin = path' - R (omega x p); in body axes:
  s.v0_body = s.body_to_inertial.transpose() * path_rate - s.omega_body.cross(p);
  s.freestream_body = s.body_to_inertial.transpose() * options_.freestream_inertial;
  return s;
}

double Motion::CharacteristicSpeed() const {
  const MotionOptions& o = options_;
  if (o.speed > 0.0) return o.speed;
  if (o.freestream_inertial.norm() > 0.0) return o.freestream_inertial.norm();
  const double w = o.rotation_rates.norm() + std::abs(o.coning_rate);
  if (w > 0.0) return w;  // speed of a point 1 m from the axis
  return o.heave_amplitude * o.heave_omega +
         o.pitch_amplitude * o.pitch_omega;  // pure oscillation in still air
}

}  // namespace upanel
