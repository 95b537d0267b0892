#include "articulate/model/skeleton.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "articulate/math/rotation.h"
#include "kinematics/jacobian_columns.h"
#include "model/validation.h"

namespace articulate {

using detail::FieldRef;
using detail::formatNumber;
using detail::indexed;

namespace {

std::vector<std::string> defaultDofSuffixes(JointType type) {
  switch (type) {
    case JointType::PlanarTranslation:
      return {".x", ".y"};
    case JointType::Ball:
      return {".rx", ".ry", ".rz"};
    case JointType::Free:
      return {".x", ".y", ".z", ".rx", ".ry", ".rz"};
    default:
      return {""};
  }
}

bool isPlanarRotation(const Eigen::Quaterniond& q) {
  return std::abs(q.x()) < 1e-12 && std::abs(q.y()) < 1e-12;
}

bool isPlanarJoint(const JointSpec& joint) {
  const bool offsetInPlane =
      std::abs(joint.offset.translation.z()) < 1e-12 && isPlanarRotation(joint.offset.rotation);
  if (!offsetInPlane) return false;
  switch (joint.type) {
    case JointType::Fixed:
    case JointType::PlanarRevolute:
    case JointType::PlanarTranslation:
      return true;
    case JointType::Revolute:
      return std::abs(std::abs(joint.axis.z()) - 1.0) < 1e-12;
    case JointType::Prismatic:
      return std::abs(joint.axis.z()) < 1e-12;
    default:
      return false;
  }
}

void validateDof(const DofSpec& dof, const std::string& field) {
  if (std::isnan(dof.lower) || dof.lower == std::numeric_limits<double>::infinity())
    detail::throwValueError(FieldRef{field, ".lower"}, "must be finite or -infinity (got ", dof.lower);
  if (std::isnan(dof.upper) || dof.upper == -std::numeric_limits<double>::infinity())
    detail::throwValueError(FieldRef{field, ".upper"}, "must be finite or +infinity (got ", dof.upper);
  if (dof.lower > dof.upper)
    detail::throwError(FieldRef{field, ".lower"},
                       "(" + formatNumber(dof.lower) + ") is above upper (" + formatNumber(dof.upper) + ")");
  detail::requireFinite(dof.rest, FieldRef{field, ".rest"});
  if (dof.rest < dof.lower || dof.rest > dof.upper)
    detail::throwError(FieldRef{field, ".rest"}, "(" + formatNumber(dof.rest) + ") lies outside [" +
                                                     formatNumber(dof.lower) + ", " +
                                                     formatNumber(dof.upper) + "]");
}

void validateMimic(const JointSpec& joint, const std::string& field) {
  if (joint.mimic.joint.empty()) return;
  if (dofCount(joint.type) != 1)
    detail::throwError(FieldRef{field, ".mimic"},
                       std::string("only 1-DOF joints can be mimic joints, not ") + ToString(joint.type));
  if (!joint.dofs.empty())
    detail::throwError(FieldRef{field, ".dofs"},
                       "a mimic joint has no DOFs of its own (it follows '" + joint.mimic.joint + "')");
  if (joint.mimic.joint == joint.name)
    detail::throwError(FieldRef{field, ".mimic.joint"}, "a joint cannot mimic itself");
  detail::requireFinite(joint.mimic.multiplier, FieldRef{field, ".mimic.multiplier"});
  detail::requireFinite(joint.mimic.offset, FieldRef{field, ".mimic.offset"});
}

// The swing-twist limit of a ball joint: ranges, axis, and the rest pose inside it.
void validateSwingTwist(const JointSpec& joint, const std::string& field) {
  const SwingTwistLimit& limit = joint.swingTwist;
  if (!limit.enabled) return;
  const std::string base = field + ".swingTwist";
  if (joint.type != JointType::Ball)
    detail::throwError(
        base, std::string("only ball joints can have a swing-twist limit, not ") + ToString(joint.type));
  detail::requireUnitVector(limit.axis, FieldRef{base, ".axis"});
  for (int k = 0; k < 2; ++k) {
    const std::string swingField = indexed(base + ".swing", static_cast<size_t>(k));
    detail::requireFinite(limit.swing[k], swingField);
    if (!(limit.swing[k] > 0.0 && limit.swing[k] <= kPi))
      detail::throwValueError(swingField, "must be within (0, pi] (got ", limit.swing[k]);
  }
  detail::requireFinite(limit.center, FieldRef{base, ".center"});
  if (limit.center.norm() + limit.swing.maxCoeff() > kPi + 1e-12)
    detail::throwError(FieldRef{base, ".center"},
                       "puts the cone beyond a half turn (|center| + max(swing) = " +
                           formatNumber(limit.center.norm() + limit.swing.maxCoeff()) + ", at most pi)");
  for (int k = 0; k < 2; ++k) {
    const std::string twistField = indexed(base + ".twist", static_cast<size_t>(k));
    detail::requireFinite(limit.twist[k], twistField);
    if (limit.twist[k] < -kPi || limit.twist[k] > kPi)
      detail::throwValueError(twistField, "must be within [-pi, pi] (got ", limit.twist[k]);
  }
  if (limit.twist[0] > limit.twist[1])
    detail::throwError(
        FieldRef{base, ".twist"},
        "lower (" + formatNumber(limit.twist[0]) + ") is above upper (" + formatNumber(limit.twist[1]) + ")");
  const Eigen::Vector3d rest(joint.dofs[0].rest, joint.dofs[1].rest, joint.dofs[2].rest);
  if (!insideSwingTwist(decomposeSwingTwist(rest, limit.axis), limit, 1e-9))
    detail::throwError(FieldRef{field, ".dofs"}, "the rest rotation lies outside the swing-twist limit");
}

// Fills in defaulted DOFs and checks everything that concerns one joint alone.
JointSpec completeJoint(JointSpec joint, const std::string& field) {
  if (joint.name.empty()) detail::throwError(FieldRef{field, ".name"}, "must not be empty");
  detail::requireFinite(joint.offset.translation, FieldRef{field, ".offset.translation"});
  detail::requireUnitQuaternion(joint.offset.rotation, FieldRef{field, ".offset.rotation"});
  if (joint.type == JointType::Revolute || joint.type == JointType::Prismatic)
    detail::requireUnitVector(joint.axis, FieldRef{field, ".axis"});
  if (joint.type == JointType::PlanarRevolute) joint.axis = Eigen::Vector3d::UnitZ();
  validateMimic(joint, field);
  detail::requireNonNegative(joint.mass, FieldRef{field, ".mass"});
  detail::requireFinite(joint.centerOfMass, FieldRef{field, ".centerOfMass"});
  if (!joint.mimic.joint.empty()) {
    validateSwingTwist(joint, field);  // a mimic joint is never a ball joint: this rejects a limit
    return joint;
  }
  const size_t count = static_cast<size_t>(dofCount(joint.type));
  if (joint.dofs.empty()) joint.dofs.resize(count);
  if (joint.dofs.size() != count)
    detail::throwError(FieldRef{field, ".dofs"}, std::string("a ") + ToString(joint.type) + " joint has " +
                                                     std::to_string(count) + " DOF(s) but " +
                                                     std::to_string(joint.dofs.size()) + " were given");
  const std::vector<std::string> suffixes = defaultDofSuffixes(joint.type);
  for (size_t k = 0; k < count; ++k) {
    DofSpec& dof = joint.dofs[k];
    if (dof.name.empty()) dof.name = joint.name + suffixes[k];
    validateDof(dof, indexed(field + ".dofs", k));
  }
  validateSwingTwist(joint, field);
  return joint;
}

using NameIndex = std::unordered_map<std::string, size_t>;

// Completes every joint in place, checks the DOF total and returns the joints by name.
NameIndex completeJoints(std::vector<JointSpec>& joints) {
  NameIndex byName;
  size_t totalDofs = 0;
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string field = indexed("joints", i);
    joints[i] = completeJoint(std::move(joints[i]), field);
    totalDofs += joints[i].dofs.size();
    if (totalDofs > static_cast<size_t>(limits::kMaxDofs))
      detail::throwError(FieldRef{field, ".dofs"},
                         "brings the skeleton to " + std::to_string(totalDofs) + " DOFs, more than the " +
                             std::to_string(limits::kMaxDofs) + " allowed (articulate::limits::kMaxDofs)");
    if (!byName.emplace(joints[i].name, i).second)
      detail::throwError(FieldRef{field, ".name"}, "duplicate joint name '" + joints[i].name + "'");
  }
  return byName;
}

// Input index of every joint's parent, -1 for roots.
std::vector<int> resolveParents(const std::vector<JointSpec>& joints, const NameIndex& byName) {
  std::vector<int> inputParent(joints.size(), -1);
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].parent.empty()) continue;
    const auto found = byName.find(joints[i].parent);
    if (found == byName.end())
      detail::throwError(indexed("joints", i) + ".parent", "unknown parent joint '" + joints[i].parent + "'");
    inputParent[i] = static_cast<int>(found->second);
  }
  return inputParent;
}

// Reports the parent cycle that some joint not in `placed` hangs on (or sits on).
[[noreturn]] void throwParentCycle(const std::vector<JointSpec>& joints, const std::vector<int>& inputParent,
                                   const std::vector<char>& placed) {
  // An unplaced joint may hang below a cycle rather than sit on it; walking up jointCount steps
  // from it always lands on the cycle.
  size_t first = 0;
  while (placed[first]) ++first;
  for (size_t steps = 0; steps < joints.size(); ++steps) first = static_cast<size_t>(inputParent[first]);
  // Report the cycle from its lowest-index joint, so the message does not depend on where the
  // walk entered it.
  for (size_t walk = static_cast<size_t>(inputParent[first]), start = first; walk != start;
       walk = static_cast<size_t>(inputParent[walk]))
    first = std::min(first, walk);
  std::string path = "'" + joints[first].name + "'";
  for (size_t walk = static_cast<size_t>(inputParent[first]); walk != first;
       walk = static_cast<size_t>(inputParent[walk]))
    path += " -> '" + joints[walk].name + "'";
  detail::throwError(indexed("joints", first) + ".parent",
                     "the parent chain forms a cycle: " + path + " -> '" + joints[first].name + "'");
}

// Breadth-first order from the roots (roots in input order, then their children level by level);
// a joint never reached sits on or below a cycle, which is reported.
std::vector<size_t> breadthFirstOrder(const std::vector<JointSpec>& joints,
                                      const std::vector<int>& inputParent) {
  std::vector<std::vector<size_t>> children(joints.size());
  std::vector<size_t> order;
  order.reserve(joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    if (inputParent[i] >= 0)
      children[static_cast<size_t>(inputParent[i])].push_back(i);
    else
      order.push_back(i);
  }
  for (size_t head = 0; head < order.size(); ++head)
    for (size_t child : children[order[head]]) order.push_back(child);
  if (order.size() != joints.size()) {
    std::vector<char> placed(joints.size(), 0);
    for (size_t i : order) placed[i] = 1;
    throwParentCycle(joints, inputParent, placed);
  }
  return order;
}

// A mimic joint resolved through any chain of mimics to the joint whose DOF it reads:
// value = multiplier * leader + offset.
struct ResolvedMimic {
  int leader = -1;  // input index, -1 when not a mimic
  double multiplier = 1.0;
  double offset = 0.0;
};

ResolvedMimic resolveMimic(const std::vector<JointSpec>& joints, const NameIndex& byName, size_t i) {
  const std::string field = indexed("joints", i) + ".mimic.joint";
  ResolvedMimic resolved{-1, joints[i].mimic.multiplier, joints[i].mimic.offset};
  std::string chain = "'" + joints[i].name + "'";
  size_t current = i;
  for (size_t steps = 0; !joints[current].mimic.joint.empty(); ++steps) {
    const auto found = byName.find(joints[current].mimic.joint);
    if (found == byName.end())
      detail::throwError(field, "mimics unknown joint '" + joints[current].mimic.joint + "'");
    if (dofCount(joints[found->second].type) != 1)
      detail::throwError(field, "mimics '" + joints[found->second].name + "', a " +
                                    ToString(joints[found->second].type) +
                                    " joint; only 1-DOF joints can be followed");
    chain += " -> '" + joints[found->second].name + "'";
    if (found->second == i || steps > joints.size())
      detail::throwError(field, "the mimic chain forms a cycle: " + chain);
    if (current != i) {
      resolved.offset += resolved.multiplier * joints[current].mimic.offset;
      resolved.multiplier *= joints[current].mimic.multiplier;
    }
    current = found->second;
  }
  resolved.leader = static_cast<int>(current);
  return resolved;
}

std::vector<ResolvedMimic> resolveMimics(const std::vector<JointSpec>& joints, const NameIndex& byName) {
  std::vector<ResolvedMimic> resolved(joints.size());
  for (size_t i = 0; i < joints.size(); ++i)
    if (!joints[i].mimic.joint.empty()) resolved[i] = resolveMimic(joints, byName, i);
  return resolved;
}

// The resolved mimics in topological order, leaders as topological indices.
struct OrderedMimics {
  std::vector<int> leader;
  std::vector<double> multiplier, offset;
};

OrderedMimics orderMimics(const std::vector<ResolvedMimic>& mimics, const std::vector<size_t>& order) {
  std::vector<int> newIndex(order.size());
  for (size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = static_cast<int>(k);
  OrderedMimics out{std::vector<int>(order.size(), -1), std::vector<double>(order.size(), 1.0),
                    std::vector<double>(order.size(), 0.0)};
  for (size_t k = 0; k < order.size(); ++k) {
    const ResolvedMimic& mimic = mimics[order[k]];
    if (mimic.leader < 0) continue;
    out.leader[k] = newIndex[static_cast<size_t>(mimic.leader)];
    out.multiplier[k] = mimic.multiplier;
    out.offset[k] = mimic.offset;
  }
  return out;
}

}  // namespace

Skeleton::Skeleton(std::vector<JointSpec> joints, std::vector<EffectorSpec> effectors, std::string name)
    : name_(std::move(name)) {
  if (joints.empty()) detail::throwError("joints", "a skeleton needs at least one joint");
  detail::checkCount(joints.size(), limits::kMaxJoints, "joints", "joints", "kMaxJoints");
  detail::checkCount(effectors.size(), limits::kMaxEffectors, "effectors", "effectors", "kMaxEffectors");
  const NameIndex byName = completeJoints(joints);
  const std::vector<int> inputParent = resolveParents(joints, byName);
  const std::vector<size_t> order = breadthFirstOrder(joints, inputParent);
  const OrderedMimics mimics = orderMimics(resolveMimics(joints, byName), order);
  storeJoints(joints, order, inputParent);
  compileJoints(mimics.leader, mimics.multiplier, mimics.offset);
  buildAncestorLists();
  storeEffectors(std::move(effectors));
  buildZPass();
  compileEffectors();
}

// Moves the joints into topological order and numbers their DOFs; also decides the dimension.
void Skeleton::storeJoints(std::vector<JointSpec>& joints, const std::vector<size_t>& order,
                           const std::vector<int>& inputParent) {
  std::vector<int> newIndex(joints.size());
  for (size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = static_cast<int>(k);
  std::unordered_set<std::string> dofNameSet;
  std::vector<double> rest, lower, upper;
  dimension_ = 2;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t input = order[k];
    JointSpec& joint = joints[input];
    parent_.push_back(inputParent[input] >= 0 ? newIndex[static_cast<size_t>(inputParent[input])] : -1);
    firstDof_.push_back(static_cast<int>(dofNames_.size()));
    if (!isPlanarJoint(joint)) dimension_ = 3;
    for (size_t d = 0; d < joint.dofs.size(); ++d) {
      const DofSpec& dof = joint.dofs[d];
      if (!dofNameSet.insert(dof.name).second)
        detail::throwError(indexed(indexed("joints", input) + ".dofs", d) + ".name",
                           "duplicate DOF name '" + dof.name + "'");
      dofNames_.push_back(dof.name);
      dofJoint_.push_back(static_cast<int>(k));
      wrapping_.push_back(joint.type == JointType::Revolute || joint.type == JointType::PlanarRevolute);
      rest.push_back(dof.rest);
      lower.push_back(dof.lower);
      upper.push_back(dof.upper);
    }
    joints_.push_back(std::move(joint));
    addMass(joints_.back().mass, input);
  }
  rest_ = Eigen::Map<Eigen::VectorXd>(rest.data(), static_cast<Eigen::Index>(rest.size()));
  lower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
}

namespace {

// Makes a rotation that is a signed permutation up to rounding (the quaternion of a quarter turn
// gives entries such as 6e-17 for 0) exact, and says so: forward kinematics then composes joint
// offsets by moving columns. Effector rotations are made exact by the same rule, so a skeleton
// whose fixed offsets end up in effectors (or the other way round, as a URDF round trip does)
// computes bit-identical frames.
bool snapSignedPermutation(Eigen::Matrix3d& r, int column[3], double sign[3]) {
  constexpr double kRounding = 4e-16;
  for (int j = 0; j < 3; ++j) {
    int nonZero = 0;
    for (int i = 0; i < 3; ++i) {
      const double v = r(i, j);
      if (std::abs(std::abs(v) - 1.0) <= kRounding) {
        ++nonZero;
        column[j] = i;
        sign[j] = v > 0.0 ? 1.0 : -1.0;
      } else if (std::abs(v) > kRounding) {
        return false;
      }
    }
    if (nonZero != 1) return false;
  }
  r.setZero();
  for (int j = 0; j < 3; ++j) r(column[j], j) = sign[j];
  return true;
}

void detectSignedPermutation(detail::CompiledJoint& c) {
  c.offsetPermutes = c.offsetRotates && snapSignedPermutation(c.offsetRotation, c.offsetColumn, c.offsetSign);
}

}  // namespace

// Adds the mass of the joint just stored (input index `input`, for the error) to the total.
void Skeleton::addMass(double mass, size_t input) {
  if (!(mass > 0.0)) return;
  totalMass_ += mass;
  if (!std::isfinite(totalMass_))
    detail::throwError(indexed("joints", input) + ".mass",
                       "brings the total mass to infinity (" + formatNumber(mass) + " is too large)");
  massiveJoints_.push_back(static_cast<int>(joints_.size()) - 1);
}

// Precomputes the per-joint data the kinematics loops read (see CompiledJoint).
void Skeleton::compileJoints(const std::vector<int>& mimicLeader, const std::vector<double>& multiplier,
                             const std::vector<double>& offset) {
  motionSlotCount_ = static_cast<int>(dofNames_.size());
  for (size_t k = 0; k < joints_.size(); ++k) {
    const JointSpec& joint = joints_[k];
    CompiledJoint c;
    c.type = joint.type;
    c.parent = parent_[k];
    c.mimic = mimicLeader[k] >= 0;
    c.firstDof = c.mimic ? firstDof_[static_cast<size_t>(mimicLeader[k])] : firstDof_[k];
    c.mimicMultiplier = multiplier[k];
    c.mimicOffset = offset[k];
    c.motionSlot = c.mimic ? motionSlotCount_++ : firstDof_[k];
    c.offsetRotation = joint.offset.rotation.toRotationMatrix();
    c.offsetTranslation = joint.offset.translation;
    c.offsetRotates = !joint.offset.rotation.isApprox(Eigen::Quaterniond::Identity(), 0.0) &&
                      (c.offsetRotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 0.0;
    detectSignedPermutation(c);
    c.axis = joint.axis;
    c.axisIsZ = joint.type == JointType::PlanarRevolute || joint.axis == Eigen::Vector3d::UnitZ();
    compiled_.push_back(c);
    if (joint.swingTwist.enabled) swingTwist_.push_back({firstDof_[k], joint.swingTwist});
  }
}

// One moving-ancestor list per moving joint (a joint that does not move shares its nearest moving
// ancestor's), and for lists that contain a mimic joint the Jacobian terms grouped by DOF.
void Skeleton::buildAncestorLists() {
  movingAncestorLists_.assign(1, {});
  columnTermLists_.assign(1, {});
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int inherited = parent_[k] >= 0 ? movingAncestorList_[static_cast<size_t>(parent_[k])] : 0;
    if (joints_[k].dofs.empty() && !compiled_[k].mimic) {
      movingAncestorList_.push_back(inherited);
      continue;
    }
    std::vector<int> ancestors = movingAncestorLists_[static_cast<size_t>(inherited)];
    ancestors.push_back(static_cast<int>(k));
    std::vector<ColumnTerm> terms;
    bool hasMimic = false;
    for (int a : ancestors) {
      const CompiledJoint& c = compiled_[static_cast<size_t>(a)];
      hasMimic = hasMimic || c.mimic;
      if (c.mimic) terms.push_back({c.firstDof, c.motionSlot, c.mimicMultiplier});
      for (int d = 0; d < ownDofCount(a); ++d) terms.push_back({c.firstDof + d, c.firstDof + d, 1.0});
    }
    std::stable_sort(terms.begin(), terms.end(),
                     [](const ColumnTerm& x, const ColumnTerm& y) { return x.dof < y.dof; });
    if (!hasMimic) terms.clear();
    movingAncestorList_.push_back(static_cast<int>(movingAncestorLists_.size()));
    movingAncestorLists_.push_back(std::move(ancestors));
    columnTermLists_.push_back(std::move(terms));
  }
}

// The revolute-z pass (detail::ZPass) when every joint qualifies; otherwise it stays empty and
// forward kinematics takes the general path.
void Skeleton::buildZPass() {
  std::vector<detail::ZPassJoint> pass;
  for (const CompiledJoint& c : compiled_) {
    const bool moves = detail::turnsAboutZ(c) && !c.mimic;
    if (!(moves || c.type == JointType::Fixed) || (c.offsetRotates && !c.offsetPermutes)) return;
    detail::ZPassJoint z;
    z.offset = c.offsetTranslation;
    for (int j = 0; j < 3; ++j) {
      z.sign[j].setConstant(c.offsetPermutes ? c.offsetSign[j] : 1.0);
      z.column[j] = 3 * (c.offsetPermutes ? c.offsetColumn[j] : j);
    }
    z.parent = c.parent;
    z.dof = moves ? c.firstDof : -1;
    pass.push_back(z);
  }
  zPass_.joints = std::move(pass);
}

// Per effector, whether its Jacobian columns come straight from the joint frames
// (detail::revoluteZChain(), once here instead of on every effectorJacobian() call) and whether
// its rotation is the identity (stored snapped to exact 0 and 1 when it is within rounding).
void Skeleton::compileEffectors() {
  for (int e = 0; e < effectorCount(); ++e) {
    const int joint = effectorJoint(e);
    const bool zChain = detail::revoluteZChain(*this, joint);
    const bool coversDofs = zChain && static_cast<int>(movingAncestors(joint).size()) == dofCount();
    const Eigen::Matrix3d identityMatrix = Eigen::Matrix3d::Identity();  // bits: +0 only, not -0
    const bool identity =
        std::memcmp(effectorRotation(e).data(), identityMatrix.data(), sizeof identityMatrix) == 0;
    detail::CompiledEffector compiled{effector(e).point, joint, zChain, coversDofs, identity};
    compiledEffectors_.push_back(compiled);
  }
}

void Skeleton::storeEffectors(std::vector<EffectorSpec> effectors) {
  std::unordered_set<std::string> effectorNameSet;
  for (size_t e = 0; e < effectors.size(); ++e) {
    const std::string field = indexed("effectors", e);
    EffectorSpec& effector = effectors[e];
    if (effector.name.empty()) detail::throwError(FieldRef{field, ".name"}, "must not be empty");
    if (!effectorNameSet.insert(effector.name).second)
      detail::throwError(FieldRef{field, ".name"}, "duplicate effector name '" + effector.name + "'");
    const int joint = findJoint(effector.joint);
    if (joint < 0) detail::throwError(FieldRef{field, ".joint"}, "unknown joint '" + effector.joint + "'");
    detail::requireFinite(effector.point, FieldRef{field, ".point"});
    detail::requireUnitQuaternion(effector.rotation, FieldRef{field, ".rotation"});
    if (std::abs(effector.point.z()) > 1e-12 || !isPlanarRotation(effector.rotation)) dimension_ = 3;
    effectorJoint_.push_back(joint);
    Eigen::Matrix3d rotation = effector.rotation.toRotationMatrix();
    int column[3];
    double sign[3];
    snapSignedPermutation(rotation, column, sign);
    effectorRotation_.push_back(rotation);
  }
  effectors_ = std::move(effectors);
}

int Skeleton::findJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::jointIndex(const std::string& name, const std::string& field) const {
  const int index = findJoint(name);
  if (index < 0) detail::throwError(field, "unknown joint '" + name + "'");
  return index;
}

int Skeleton::findEffector(const std::string& name) const {
  for (size_t i = 0; i < effectors_.size(); ++i)
    if (effectors_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Skeleton::effectorIndex(const std::string& name, const std::string& field) const {
  const int index = findEffector(name);
  if (index < 0) {
    std::string known;
    for (const EffectorSpec& effector : effectors_) known += (known.empty() ? "" : ", ") + effector.name;
    detail::throwError(field, "unknown effector '" + name +
                                  "' (this skeleton has: " + (known.empty() ? "none" : known) + ")");
  }
  return index;
}

std::vector<std::string> Skeleton::effectorNames() const {
  std::vector<std::string> names;
  for (const EffectorSpec& effector : effectors_) names.push_back(effector.name);
  return names;
}

int Skeleton::dofIndex(const std::string& name, const std::string& field) const {
  for (size_t i = 0; i < dofNames_.size(); ++i)
    if (dofNames_[i] == name) return static_cast<int>(i);
  detail::throwError(field, "unknown DOF '" + name + "'");
}

bool Skeleton::fullyBounded() const { return lower_.allFinite() && upper_.allFinite(); }

namespace {

// Whether every entry of `values` is finite, in one loop without branches (unlike the test per
// entry that names the first bad one): x * 0 is a zero for every finite x and NaN for NaN and
// infinities, so a sum of them is zero exactly when all are finite. Two sums, which compilers
// pack into one SIMD pair.
bool allFinite(const Eigen::VectorXd& values) {
  const double* x = values.data();
  const Eigen::Index n = values.size();
  double sum0 = 0.0, sum1 = 0.0;
  Eigen::Index i = 0;
  for (; i + 1 < n; i += 2) {
    sum0 += x[i] * 0.0;
    sum1 += x[i + 1] * 0.0;
  }
  if (i < n) sum0 += x[i] * 0.0;
  return sum0 + sum1 == 0.0;
}

}  // namespace

void Skeleton::checkDofs(const Eigen::VectorXd& dofs, const char* field) const {
  if (dofs.size() != dofCount())
    detail::throwError(
        field, "expected " + std::to_string(dofCount()) + " values, got " + std::to_string(dofs.size()));
  if (!allFinite(dofs)) detail::requireFinite(dofs, field);  // throws, naming the first bad entry
}

Eigen::VectorXd Skeleton::clampToLimits(const Eigen::VectorXd& dofs) const {
  checkDofs(dofs);
  Eigen::VectorXd clamped = dofs.cwiseMax(lower_).cwiseMin(upper_);
  projectToLimitsUnchecked(clamped);
  return clamped;
}

bool Skeleton::withinLimits(const Eigen::VectorXd& dofs) const {
  checkDofs(dofs);
  return (dofs.array() >= lower_.array()).all() && (dofs.array() <= upper_.array()).all() &&
         withinSwingTwistLimits(dofs);
}

bool Skeleton::withinSwingTwistLimits(const Eigen::VectorXd& dofs, double slack) const {
  for (const SwingTwistEntry& entry : swingTwist_) {
    const Eigen::Vector3d r = dofs.segment<3>(entry.firstDof);
    if (!insideSwingTwist(decomposeSwingTwist(r, entry.limit.axis), entry.limit, slack)) return false;
  }
  return true;
}

bool Skeleton::projectSwingTwistUnchecked(Eigen::VectorXd& dofs) const {
  bool changed = false;
  for (const SwingTwistEntry& entry : swingTwist_) {
    Eigen::Vector3d r = dofs.segment<3>(entry.firstDof);
    if (!projectSwingTwist(r, entry.limit)) continue;
    dofs.segment<3>(entry.firstDof) = r;
    changed = true;
  }
  return changed;
}

namespace {
// The cone level ((su - cu) / a)^2 + ((sv - cv) / b)^2 and the twist of rotation vector r.
Eigen::Vector2d coneLevelAndTwist(const Eigen::Vector3d& r, const SwingTwistLimit& limit) {
  const SwingTwist parts = decomposeSwingTwist(r, limit.axis);
  return {(parts.swing - limit.center).cwiseQuotient(limit.swing).squaredNorm(), parts.twist};
}
}  // namespace

int Skeleton::swingTwistNormals(const Eigen::VectorXd& dofs, Eigen::MatrixXd& normals) const {
  constexpr double kActive = 1e-9, kStep = 1e-6;
  int count = 0;
  for (const SwingTwistEntry& entry : swingTwist_) {
    const Eigen::Vector3d r = dofs.segment<3>(entry.firstDof);
    const Eigen::Vector2d at = coneLevelAndTwist(r, entry.limit);
    const bool cone = at[0] >= 1.0 - kActive;
    const double twistSign = at[1] >= entry.limit.twist[1] - kActive   ? 1.0
                             : at[1] <= entry.limit.twist[0] + kActive ? -1.0
                                                                       : 0.0;
    if (!cone && twistSign == 0.0) continue;
    Eigen::Matrix<double, 2, 3> derivative;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d h = kStep * Eigen::Vector3d::Unit(k);
      derivative.col(k) =
          (coneLevelAndTwist(r + h, entry.limit) - coneLevelAndTwist(r - h, entry.limit)) / (2 * kStep);
    }
    // Near a half turn of twist the difference wraps: no usable twist normal there.
    const bool twistUsable = twistSign != 0.0 && std::abs(at[1]) < kPi - 1e-3;
    for (int row = 0; row < 2; ++row) {
      if (row == 0 ? !cone : !twistUsable) continue;
      const Eigen::Vector3d normal = (row == 0 ? 1.0 : twistSign) * derivative.row(row).transpose();
      if (!(normal.norm() > 0.0) || !normal.allFinite()) continue;
      normals.col(count).setZero();
      normals.col(count).segment<3>(entry.firstDof) = normal.normalized();
      ++count;
    }
  }
  return count;
}

void Skeleton::projectToLimitsUnchecked(Eigen::VectorXd& dofs) const {
  // Alternating projections; the cones come last so they always hold. The box holds as well
  // whenever a cone's projection lands inside its joint's box (always when the box contains
  // [-pi, pi] per component, as the presets' do), and otherwise once the alternation settles.
  for (int round = 0; round < kProjectionRounds; ++round) {
    if (!projectSwingTwistUnchecked(dofs) || round + 1 == kProjectionRounds) return;
    bool clamped = false;
    for (Eigen::Index i = 0; i < dofs.size(); ++i) {
      const double inside = std::min(std::max(dofs[i], lower_[i]), upper_[i]);
      clamped = clamped || inside != dofs[i];
      dofs[i] = inside;
    }
    if (!clamped) return;
  }
}

}  // namespace articulate
