// Quaternions (w, x, y, z) and axis-angle vectors in the world frame, header-only. The controller
// needs world-frame orientation errors, which MuJoCo 2.2.2's mju_subQuat does not give (it
// returns the error in the second quaternion's local frame).
#pragma once

#include <array>
#include <cmath>

namespace ohprl::math {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;

inline constexpr Quat kIdentity = {1.0, 0.0, 0.0, 0.0};

[[nodiscard]] inline double norm(const Vec3& v) noexcept {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

[[nodiscard]] inline Quat multiply(const Quat& a, const Quat& b) noexcept {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

[[nodiscard]] inline Quat conjugate(const Quat& q) noexcept {
  return {q[0], -q[1], -q[2], -q[3]};
}

[[nodiscard]] inline Quat normalized(const Quat& q) noexcept {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n == 0.0) return kIdentity;
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

/// The rotation by |v| radians about v / |v|.
[[nodiscard]] inline Quat from_axis_angle(const Vec3& v) noexcept {
  const double angle = norm(v);
  if (angle < 1e-12) return normalized({1.0, 0.5 * v[0], 0.5 * v[1], 0.5 * v[2]});
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), v[0] * s, v[1] * s, v[2] * s};
}

/// The axis-angle vector of q, with the angle in [0, pi] (the shorter way round).
[[nodiscard]] inline Vec3 to_axis_angle(const Quat& q_in) noexcept {
  Quat q = normalized(q_in);
  if (q[0] < 0) q = {-q[0], -q[1], -q[2], -q[3]};
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s < 1e-12) return {2.0 * q[1], 2.0 * q[2], 2.0 * q[3]};
  const double angle = 2.0 * std::atan2(s, q[0]);
  return {q[1] / s * angle, q[2] / s * angle, q[3] / s * angle};
}

/// The world-frame rotation from `desired` to `current` (current * conj(desired)) as an axis-angle
/// vector: turning `current` by minus this vector (in the world frame) gives `desired`.
[[nodiscard]] inline Vec3 orientation_error(const Quat& current, const Quat& desired) noexcept {
  return to_axis_angle(multiply(current, conjugate(desired)));
}

/// The angle between two orientations, rad.
[[nodiscard]] inline double angle_between(const Quat& a, const Quat& b) noexcept {
  return norm(orientation_error(a, b));
}

/// v scaled down to length at most `limit`.
[[nodiscard]] inline Vec3 clamp_norm(const Vec3& v, double limit) noexcept {
  const double n = norm(v);
  if (n <= limit || n == 0.0) return v;
  const double s = limit / n;
  return {v[0] * s, v[1] * s, v[2] * s};
}

}  // namespace ohprl::math
