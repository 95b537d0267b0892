#include "problems/constraint_set.h"

#include <algorithm>
#include <string>

#include "articulate/error.h"
#include "articulate/kinematics/center_of_mass.h"
#include "articulate/limits.h"
#include "kinematics/center_of_mass_detail.h"
#include "kinematics/jacobian_columns.h"
#include "model/validation.h"

namespace articulate {

IkConstraint IkConstraint::halfSpace(int effector, const Eigen::Vector3d& normal, double offset,
                                     double margin) {
  IkConstraint c;
  c.kind = Kind::HalfSpace;
  c.effector = effector;
  c.normal = normal;
  c.offset = offset;
  c.margin = margin;
  return c;
}

IkConstraint IkConstraint::linkHalfSpace(int joint, const Eigen::Vector3d& normal, double offset,
                                         double margin) {
  IkConstraint c = halfSpace(0, normal, offset, margin);
  c.kind = Kind::LinkHalfSpace;
  c.joint = joint;
  return c;
}

IkConstraint IkConstraint::balance(std::vector<int> support, const Eigen::Vector3d& up, double margin) {
  IkConstraint c;
  c.kind = Kind::Balance;
  c.support = std::move(support);
  c.up = up;
  c.margin = margin;
  return c;
}

const char* ToString(IkConstraint::Kind kind) {
  switch (kind) {
    case IkConstraint::Kind::HalfSpace:
      return "half-space";
    case IkConstraint::Kind::LinkHalfSpace:
      return "link-half-space";
    case IkConstraint::Kind::Balance:
      return "balance";
  }
  return "unknown";
}

namespace detail {

namespace {
// A row that can never bind: the unused rows of a support polygon with fewer edges than points.
constexpr double kSlack = 1e30;

void validateBalance(const Skeleton& skeleton, const IkConstraint& c, size_t i) {
  auto field = [i](const char* member) { return indexed("constraints", i) + member; };
  if (!(skeleton.totalMass() > 0.0))
    throw Error(field(".kind"), "balance needs a skeleton with mass (its totalMass is 0)");
  const size_t least = skeleton.dimension() == 2 ? 2 : 3;
  if (c.support.size() < least)
    throw Error(field(".support"), "must list at least " + std::to_string(least) +
                                       " support effectors (got " + std::to_string(c.support.size()) + ")");
  checkCount(c.support.size(), limits::kMaxEffectors, field(".support").c_str(), "effectors",
             "kMaxEffectors");
  for (size_t k = 0; k < c.support.size(); ++k) {
    const int e = c.support[k];
    if (e < 0 || e >= skeleton.effectorCount())
      throw Error(indexed(field(".support"), k), "index " + std::to_string(e) + " is out of range (" +
                                                     std::to_string(skeleton.effectorCount()) +
                                                     " effectors)");
    for (size_t l = 0; l < k; ++l)
      if (c.support[l] == e) throw Error(indexed(field(".support"), k), "repeats an effector");
  }
  const double norm = c.up.stableNorm();
  if (!c.up.allFinite() || !(norm > 0.0) || !std::isfinite(norm))
    throw Error(field(".up"), "must be non-zero and finite");
  if (skeleton.dimension() == 2 && c.up.z() != 0.0)
    throw Error(field(".up"), "must lie in the plane (z = 0) for a 2D skeleton");
  requireNonNegative(c.margin, field(".margin"));
}

void validateConstraint(const Skeleton& skeleton, const IkConstraint& c, size_t i) {
  auto field = [i](const char* member) { return indexed("constraints", i) + member; };
  if (c.kind == IkConstraint::Kind::Balance) return validateBalance(skeleton, c, i);
  if (c.kind == IkConstraint::Kind::HalfSpace && (c.effector < 0 || c.effector >= skeleton.effectorCount()))
    throw Error(field(".effector"), "index " + std::to_string(c.effector) + " is out of range (" +
                                        std::to_string(skeleton.effectorCount()) + " effectors)");
  if (c.kind == IkConstraint::Kind::LinkHalfSpace && (c.joint < 0 || c.joint >= skeleton.jointCount()))
    throw Error(field(".joint"), "index " + std::to_string(c.joint) + " is out of range (" +
                                     std::to_string(skeleton.jointCount()) + " joints)");
  if (c.kind != IkConstraint::Kind::HalfSpace && c.kind != IkConstraint::Kind::LinkHalfSpace)
    throw Error(field(".kind"), "is not a known constraint kind");
  const double norm = c.normal.stableNorm();
  if (!c.normal.allFinite() || !(norm > 0.0) || !std::isfinite(norm))
    throw Error(field(".normal"), "must be non-zero and finite");
  if (skeleton.dimension() == 2 && c.normal.z() != 0.0)
    throw Error(field(".normal"), "must lie in the plane (z = 0) for a 2D skeleton");
  requireFinite(c.offset, field(".offset"));
  requireNonNegative(c.margin, field(".margin"));
  if (!std::isfinite(c.offset + c.margin)) throw Error(field(".margin"), "offset + margin must be finite");
}
}  // namespace

void validateConstraints(const Skeleton& skeleton, const std::vector<IkConstraint>& constraints) {
  checkCount(constraints.size(), limits::kMaxConstraints, "constraints", "constraints", "kMaxConstraints");
  for (size_t i = 0; i < constraints.size(); ++i) validateConstraint(skeleton, constraints[i], i);
}

ConstraintSet::ConstraintSet(const Skeleton& skeleton) : skeleton_(skeleton) {}

void ConstraintSet::configure(const std::vector<IkConstraint>& constraints) {
  rows_.clear();
  balanceCount_ = 0;
  constraintCount_ = static_cast<int>(constraints.size());
  for (size_t i = 0; i < constraints.size(); ++i) {
    const IkConstraint& c = constraints[i];
    Row row;
    row.constraint = static_cast<int>(i);
    row.normal = c.normal / c.normal.stableNorm();
    row.bound = c.offset + c.margin;
    if (c.kind == IkConstraint::Kind::Balance) {
      addBalance(static_cast<int>(i), c);
    } else if (c.kind == IkConstraint::Kind::HalfSpace) {
      row.effector = c.effector;
      row.body = skeleton_.effectorJoint(c.effector);
      rows_.push_back(row);
    } else {
      addLinkRows(c.joint, row);
    }
  }
}

// The link of `joint`: its origin and the far end of each segment, the base of every child joint
// or, for a joint without children, every effector it carries. Convexity of the half-space makes
// the end points enough (see IkConstraint::Kind::LinkHalfSpace).
void ConstraintSet::addLinkRows(int joint, const Row& templ) {
  Row row = templ;
  row.body = joint;
  rows_.push_back(row);  // the origin
  bool hasChild = false;
  for (int k = joint + 1; k < skeleton_.jointCount(); ++k)
    if (skeleton_.parentIndex(k) == joint) {
      hasChild = true;
      row.base = k;
      rows_.push_back(row);
    }
  if (hasChild) return;
  row.base = -1;
  for (int e = 0; e < skeleton_.effectorCount(); ++e)
    if (skeleton_.effectorJoint(e) == joint) {
      row.effector = e;
      rows_.push_back(row);
    }
}

// One row per support point (a convex polygon has at most that many edges; in 2D the support
// "polygon" is an interval along the ground and takes two rows).
void ConstraintSet::addBalance(int constraint, const IkConstraint& c) {
  if (balances_.size() <= balanceCount_) balances_.resize(balanceCount_ + 1);
  Balance& balance = balances_[balanceCount_++];
  balance.constraint = constraint;
  balance.support.assign(c.support.begin(), c.support.end());
  balance.up = c.up / c.up.stableNorm();
  balance.margin = c.margin;
  // Ground axes: e1 normal to up, e2 = up x e1, so (e1, e2, up) is right-handed and a polygon
  // counter-clockwise in (e1, e2) turns counter-clockwise about up.
  Eigen::Index axis = 0;
  balance.up.cwiseAbs().minCoeff(&axis);
  balance.e1 = balance.up.cross(Eigen::Vector3d::Unit(axis)).normalized();
  if (skeleton_.dimension() == 2) balance.e1 = Eigen::Vector3d(balance.up.y(), -balance.up.x(), 0.0);
  balance.e2 = balance.up.cross(balance.e1);
  balance.firstRow = rowCount();
  balance.rowCount = skeleton_.dimension() == 2 ? 2 : static_cast<int>(c.support.size());
  Row row;
  row.constraint = constraint;
  row.balance = true;
  for (int k = 0; k < balance.rowCount; ++k) rows_.push_back(row);
}

Eigen::Vector3d ConstraintSet::point(const Row& row) const {
  if (row.effector >= 0) return state_.effectors[static_cast<size_t>(row.effector)].translation;
  if (row.base >= 0) return state_.jointBases[static_cast<size_t>(row.base)].translation;
  return state_.joints[static_cast<size_t>(row.body)].translation;
}

void ConstraintSet::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian) {
  forwardKinematicsUnchecked(skeleton_, x, state_);
  if (jacobian != nullptr) {
    jacobian->setZero();
    computeDofMotion(skeleton_, x, state_, state_.motion);
    normalTermsValid_ = false;  // writeLinkRow()'s per-DOF terms belong to this motion
  }
  if (balanceCount_ > 0) {
    com_ = centerOfMassUnchecked(skeleton_, state_);
    if (jacobian != nullptr) {
      comJacobian_.resize(3, x.size());
      // The motion computed above serves the centre of mass too.
      centerOfMassJacobianBySubtrees(skeleton_, state_.motion, state_, comJacobian_, subtreeMoments_,
                                     subtreeMasses_);
    }
    for (size_t b = 0; b < balanceCount_; ++b) evaluateBalance(balances_[b], values, jacobian);
  }
  for (size_t i = 0; i < rows_.size(); ++i) {
    const Row& row = rows_[i];
    if (row.balance) continue;
    const Eigen::Vector3d p = point(row);
    values[static_cast<Eigen::Index>(i)] = row.normal.dot(p) - row.bound;
    if (jacobian != nullptr) writeLinkRow(row, p, static_cast<Eigen::Index>(i), *jacobian);
  }
}

/// Row `i` of the Jacobian, n . d(p)/d(dof) for the DOFs that move point p. For a rotation about
/// axis a through o that is n . (a x (p - o)) = u . p - u . o with u = n x a, so u and u . o are
/// computed once per DOF for all the rows that share a normal (a floor's), and each entry is one
/// dot product. Paths with a mimic joint take forEachPointColumn().
void ConstraintSet::writeLinkRow(const Row& row, const Eigen::Vector3d& p, Eigen::Index i,
                                 Eigen::MatrixXd& jacobian) {
  const DofMotion& motion = state_.motion;
  if (skeleton_.pathHasMimic(row.body)) {
    forEachPointColumn(skeleton_, motion, p, row.body,
                       [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d&) {
                         jacobian(i, column) = row.normal.dot(linear);
                       });
    return;
  }
  const size_t n = motion.axis.size();
  if (!normalTermsValid_ || normalTermsNormal_ != row.normal || normalCross_.size() != n) {
    normalCross_.resize(n);
    normalOffset_.resize(n);
    for (size_t d = 0; d < n; ++d) {
      normalCross_[d] = row.normal.cross(motion.axis[d]);
      normalOffset_[d] =
          motion.rotational[d] ? normalCross_[d].dot(motion.origin[d]) : row.normal.dot(motion.axis[d]);
    }
    normalTermsNormal_ = row.normal;
    normalTermsValid_ = true;
  }
  for (int k : skeleton_.movingAncestors(row.body)) {
    const int first = skeleton_.compiled(k).firstDof;
    for (int d = first; d < first + skeleton_.ownDofCount(k); ++d) {
      const size_t slot = static_cast<size_t>(d);
      jacobian(i, d) =
          motion.rotational[slot] ? normalCross_[slot].dot(p) - normalOffset_[slot] : normalOffset_[slot];
    }
  }
}

void ConstraintSet::effectorPointJacobian(int effector, Eigen::Matrix<double, 3, Eigen::Dynamic>& out) const {
  out.setZero(3, skeleton_.dofCount());
  const Eigen::Vector3d p = state_.effectors[static_cast<size_t>(effector)].translation;
  forEachPointColumn(
      skeleton_, state_.motion, p, skeleton_.effectorJoint(effector),
      [&](int column, const Eigen::Vector3d& linear, const Eigen::Vector3d&) { out.col(column) = linear; });
}

// The convex hull of the support points projected on the ground, counter-clockwise in (e1, e2)
// (Andrew's monotone chain; collinear points dropped), as indices into balance.support in hull_.
void ConstraintSet::convexHull(const Balance& balance) {
  const int k = static_cast<int>(balance.support.size());
  auto ground = [&](int i) {
    const Eigen::Vector3d& p =
        state_.effectors[static_cast<size_t>(balance.support[static_cast<size_t>(i)])].translation;
    return Eigen::Vector2d(balance.e1.dot(p), balance.e2.dot(p));
  };
  order_.resize(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) order_[static_cast<size_t>(i)] = i;
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    const Eigen::Vector2d pa = ground(a), pb = ground(b);
    return pa.x() < pb.x() || (pa.x() == pb.x() && (pa.y() < pb.y() || (pa.y() == pb.y() && a < b)));
  });
  auto cross = [&](int o, int a, int b) {
    const Eigen::Vector2d po = ground(o), u = ground(a) - po, v = ground(b) - po;
    return u.x() * v.y() - u.y() * v.x();
  };
  hull_.clear();
  for (int pass = 0; pass < 2; ++pass) {
    const size_t floor = hull_.size();
    for (int j = 0; j < k; ++j) {
      const int i = order_[static_cast<size_t>(pass == 0 ? j : k - 1 - j)];
      while (hull_.size() >= floor + 2 && cross(hull_[hull_.size() - 2], hull_.back(), i) <= 0.0)
        hull_.pop_back();
      hull_.push_back(i);
    }
    hull_.pop_back();  // the last point of each chain starts the other
  }
}

// Row `row`: the centre of mass at least `margin` left of the ground edge from support point a to
// b (inward for a counter-clockwise polygon). slack = n . (c - a) - margin with n = up x t,
// t = e / |e|, e the edge projected on the ground; its differential is
// n . (dc - da) + w . (db - da) with w = (I - t t^T) ((c - a) x up) / |e|.
void ConstraintSet::writeEdgeRow(const Balance& balance, int row, int a, int b, Eigen::VectorXd& values,
                                 Eigen::MatrixXd* jacobian) {
  const int ea = balance.support[static_cast<size_t>(a)], eb = balance.support[static_cast<size_t>(b)];
  const Eigen::Vector3d pa = state_.effectors[static_cast<size_t>(ea)].translation;
  const Eigen::Vector3d pb = state_.effectors[static_cast<size_t>(eb)].translation;
  Eigen::Vector3d edge = pb - pa;
  edge -= balance.up.dot(edge) * balance.up;
  const double length = edge.norm();
  if (!(length > 0.0)) return;  // coincident support points: no edge (the row stays unbound)
  const Eigen::Vector3d t = edge / length, n = balance.up.cross(t);
  values[row] = n.dot(com_ - pa) - balance.margin;
  if (jacobian == nullptr) return;
  const Eigen::Vector3d v = (com_ - pa).cross(balance.up);
  const Eigen::Vector3d w = (v - t * t.dot(v)) / length;
  effectorPointJacobian(ea, pointA_);
  effectorPointJacobian(eb, pointB_);
  jacobian->row(row) = n.transpose() * (comJacobian_ - pointA_) + w.transpose() * (pointB_ - pointA_);
}

// 2D: the ground is a line and the support an interval [min, max] along e1: two rows.
void ConstraintSet::writeIntervalRows(const Balance& balance, Eigen::VectorXd& values,
                                      Eigen::MatrixXd* jacobian) {
  int low = 0, high = 0;
  auto along = [&](int i) {
    return balance.e1.dot(
        state_.effectors[static_cast<size_t>(balance.support[static_cast<size_t>(i)])].translation);
  };
  for (int i = 1; i < static_cast<int>(balance.support.size()); ++i) {
    if (along(i) < along(low)) low = i;
    if (along(i) > along(high)) high = i;
  }
  const double c = balance.e1.dot(com_);
  values[balance.firstRow] = c - along(low) - balance.margin;
  values[balance.firstRow + 1] = along(high) - c - balance.margin;
  if (jacobian == nullptr) return;
  effectorPointJacobian(balance.support[static_cast<size_t>(low)], pointA_);
  effectorPointJacobian(balance.support[static_cast<size_t>(high)], pointB_);
  jacobian->row(balance.firstRow) = balance.e1.transpose() * (comJacobian_ - pointA_);
  jacobian->row(balance.firstRow + 1) = balance.e1.transpose() * (pointB_ - comJacobian_);
}

void ConstraintSet::evaluateBalance(const Balance& balance, Eigen::VectorXd& values,
                                    Eigen::MatrixXd* jacobian) {
  for (int r = balance.firstRow; r < balance.firstRow + balance.rowCount; ++r) {
    values[r] = kSlack;
    if (jacobian != nullptr) jacobian->row(r).setZero();
  }
  if (skeleton_.dimension() == 2) return writeIntervalRows(balance, values, jacobian);
  convexHull(balance);
  const int edges = hull_.size() >= 2 ? static_cast<int>(hull_.size()) : 0;
  for (int i = 0; i < edges; ++i)
    writeEdgeRow(balance, balance.firstRow + i, hull_[static_cast<size_t>(i)],
                 hull_[static_cast<size_t>((i + 1) % edges)], values, jacobian);
}

bool ConstraintSet::report(const Eigen::VectorXd& x, std::vector<ConstraintReport>& reports) {
  reports.resize(static_cast<size_t>(constraintCount_));
  if (rows_.empty()) return true;
  values_.resize(rowCount());
  evaluate(x, values_, nullptr);
  for (ConstraintReport& r : reports) r = ConstraintReport{};
  bool feasible = true;
  for (size_t i = 0; i < rows_.size(); ++i) {
    const size_t c = static_cast<size_t>(rows_[i].constraint);
    const double slack = values_[static_cast<Eigen::Index>(i)];
    reports[c].violation = std::max(reports[c].violation, -slack);
    reports[c].active = reports[c].active || slack <= IkConstraint::kActiveTolerance;
    feasible = feasible && slack >= -IkConstraint::kFeasibilityTolerance;
  }
  return feasible;
}

}  // namespace detail
}  // namespace articulate
