#include "validation.h"

#include <cstdio>

namespace articulate::detail {

std::string formatNumber(double value) {
  // snprintf rather than a stringstream: the same digits without pulling iostreams into the WASM build.
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void requireUnitQuaternion(const Eigen::Quaterniond& q, const std::string& field) {
  requireFinite(q.coeffs(), field);
  if (std::abs(q.squaredNorm() - 1.0) > 1e-9)
    throw Error(field, "must be a unit quaternion (norm " + formatNumber(q.norm()) + ")");
}

void requireUnitVector(const Eigen::Vector3d& v, const std::string& field) {
  requireFinite(v, field);
  if (std::abs(v.squaredNorm() - 1.0) > 1e-9)
    throw Error(field, "must be a unit vector (norm " + formatNumber(v.norm()) + ")");
}

}  // namespace articulate::detail
