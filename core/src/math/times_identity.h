#pragma once
// Internal: a rotation times the identity, bit for bit the full matrix product (which forward
// kinematics composes with every effector's fixed rotation, usually the identity) in half its
// instructions.
//
// Entry (i, j) of r * I sums three products r(i, k) * I(k, j): r(i, j) * 1 and two products by
// an exact +0 (Skeleton snaps quarter-turn rotations to exact 0 and 1). The products by zero add
// nothing to a non-zero entry, in whatever order they are added; when r(i, j) is itself zero
// they decide the sign of the result, which is -0 only when all three products are -0, again in
// any order. So column j is column j of r plus the other two columns times zero (finite entries
// only: a NaN or infinite entry may give other NaN bits than the full product).

#include <Eigen/Core>

namespace articulate::detail {

/// out = r * Identity, bit for bit. `out` may not be `r`.
inline void timesIdentity(const Eigen::Matrix3d& r, Eigen::Matrix3d& out) {
  const Eigen::Vector3d zero0 = r.col(0) * 0.0, zero1 = r.col(1) * 0.0, zero2 = r.col(2) * 0.0;
  out.col(0) = r.col(0) + (zero1 + zero2);
  out.col(1) = r.col(1) + (zero0 + zero2);
  out.col(2) = r.col(2) + (zero0 + zero1);
}

}  // namespace articulate::detail
