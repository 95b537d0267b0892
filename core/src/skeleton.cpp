#include "articulate/skeleton.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "validation.h"

namespace articulate {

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
    throw Error(field + ".lower", "must be finite or -infinity (got " + formatNumber(dof.lower) + ")");
  if (std::isnan(dof.upper) || dof.upper == -std::numeric_limits<double>::infinity())
    throw Error(field + ".upper", "must be finite or +infinity (got " + formatNumber(dof.upper) + ")");
  if (dof.lower > dof.upper)
    throw Error(field + ".lower",
                "(" + formatNumber(dof.lower) + ") is above upper (" + formatNumber(dof.upper) + ")");
  detail::requireFinite(dof.rest, field + ".rest");
  if (dof.rest < dof.lower || dof.rest > dof.upper)
    throw Error(field + ".rest", "(" + formatNumber(dof.rest) + ") lies outside [" + formatNumber(dof.lower) +
                                     ", " + formatNumber(dof.upper) + "]");
}

// Fills in defaulted DOFs and checks everything that concerns one joint alone.
JointSpec completeJoint(JointSpec joint, const std::string& field) {
  if (joint.name.empty()) throw Error(field + ".name", "must not be empty");
  detail::requireFinite(joint.offset.translation, field + ".offset.translation");
  detail::requireUnitQuaternion(joint.offset.rotation, field + ".offset.rotation");
  if (joint.type == JointType::Revolute || joint.type == JointType::Prismatic)
    detail::requireUnitVector(joint.axis, field + ".axis");
  if (joint.type == JointType::PlanarRevolute) joint.axis = Eigen::Vector3d::UnitZ();
  const size_t count = static_cast<size_t>(dofCount(joint.type));
  if (joint.dofs.empty()) joint.dofs.resize(count);
  if (joint.dofs.size() != count)
    throw Error(field + ".dofs", std::string("a ") + ToString(joint.type) + " joint has " +
                                     std::to_string(count) + " DOF(s) but " +
                                     std::to_string(joint.dofs.size()) + " were given");
  const std::vector<std::string> suffixes = defaultDofSuffixes(joint.type);
  for (size_t k = 0; k < count; ++k) {
    DofSpec& dof = joint.dofs[k];
    if (dof.name.empty()) dof.name = joint.name + suffixes[k];
    validateDof(dof, indexed(field + ".dofs", k));
  }
  return joint;
}

}  // namespace

Skeleton::Skeleton(std::vector<JointSpec> joints, std::vector<EffectorSpec> effectors, std::string name)
    : name_(std::move(name)) {
  if (joints.empty()) throw Error("joints", "a skeleton needs at least one joint");
  detail::checkCount(joints.size(), limits::kMaxJoints, "joints", "joints", "kMaxJoints");
  detail::checkCount(effectors.size(), limits::kMaxEffectors, "effectors", "effectors", "kMaxEffectors");

  std::unordered_map<std::string, size_t> byName;
  size_t totalDofs = 0;
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string field = indexed("joints", i);
    joints[i] = completeJoint(std::move(joints[i]), field);
    totalDofs += joints[i].dofs.size();
    if (totalDofs > static_cast<size_t>(limits::kMaxDofs))
      throw Error(field + ".dofs", "brings the skeleton to " + std::to_string(totalDofs) +
                                       " DOFs, more than the " + std::to_string(limits::kMaxDofs) +
                                       " allowed (articulate::limits::kMaxDofs)");
    if (!byName.emplace(joints[i].name, i).second)
      throw Error(field + ".name", "duplicate joint name '" + joints[i].name + "'");
  }
  std::vector<int> inputParent(joints.size(), -1);
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].parent.empty()) continue;
    const auto found = byName.find(joints[i].parent);
    if (found == byName.end())
      throw Error(indexed("joints", i) + ".parent", "unknown parent joint '" + joints[i].parent + "'");
    inputParent[i] = static_cast<int>(found->second);
  }

  // Depth-first order from the roots; a joint never reached sits on a cycle.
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
    throw Error(indexed("joints", first) + ".parent",
                "the parent chain forms a cycle: " + path + " -> '" + joints[first].name + "'");
  }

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
        throw Error(indexed(indexed("joints", input) + ".dofs", d) + ".name",
                    "duplicate DOF name '" + dof.name + "'");
      dofNames_.push_back(dof.name);
      dofJoint_.push_back(static_cast<int>(k));
      wrapping_.push_back(joint.type == JointType::Revolute || joint.type == JointType::PlanarRevolute);
      rest.push_back(dof.rest);
      lower.push_back(dof.lower);
      upper.push_back(dof.upper);
    }
    joints_.push_back(std::move(joint));
  }
  movingAncestorLists_.assign(1, {});
  for (size_t k = 0; k < joints_.size(); ++k) {
    const int inherited = parent_[k] >= 0 ? movingAncestorList_[static_cast<size_t>(parent_[k])] : 0;
    if (joints_[k].dofs.empty()) {
      movingAncestorList_.push_back(inherited);
    } else {
      std::vector<int> ancestors = movingAncestorLists_[static_cast<size_t>(inherited)];
      ancestors.push_back(static_cast<int>(k));
      movingAncestorList_.push_back(static_cast<int>(movingAncestorLists_.size()));
      movingAncestorLists_.push_back(std::move(ancestors));
    }
    const JointSpec& joint = joints_[k];
    CompiledJoint c;
    c.type = joint.type;
    c.parent = parent_[k];
    c.firstDof = firstDof_[k];
    c.offsetRotation = joint.offset.rotation.toRotationMatrix();
    c.offsetTranslation = joint.offset.translation;
    c.offsetRotates = !joint.offset.rotation.isApprox(Eigen::Quaterniond::Identity(), 0.0) &&
                      (c.offsetRotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 0.0;
    c.axis = joint.axis;
    c.axisIsZ = joint.type == JointType::PlanarRevolute || joint.axis == Eigen::Vector3d::UnitZ();
    compiled_.push_back(c);
  }
  rest_ = Eigen::Map<Eigen::VectorXd>(rest.data(), static_cast<Eigen::Index>(rest.size()));
  lower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));

  std::unordered_set<std::string> effectorNameSet;
  for (size_t e = 0; e < effectors.size(); ++e) {
    const std::string field = indexed("effectors", e);
    EffectorSpec& effector = effectors[e];
    if (effector.name.empty()) throw Error(field + ".name", "must not be empty");
    if (!effectorNameSet.insert(effector.name).second)
      throw Error(field + ".name", "duplicate effector name '" + effector.name + "'");
    const int joint = findJoint(effector.joint);
    if (joint < 0) throw Error(field + ".joint", "unknown joint '" + effector.joint + "'");
    detail::requireFinite(effector.point, field + ".point");
    detail::requireUnitQuaternion(effector.rotation, field + ".rotation");
    if (std::abs(effector.point.z()) > 1e-12 || !isPlanarRotation(effector.rotation)) dimension_ = 3;
    effectorJoint_.push_back(joint);
    effectorRotation_.push_back(effector.rotation.toRotationMatrix());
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
  if (index < 0) throw Error(field, "unknown joint '" + name + "'");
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
    throw Error(field, "unknown effector '" + name +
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
  throw Error(field, "unknown DOF '" + name + "'");
}

bool Skeleton::fullyBounded() const { return lower_.allFinite() && upper_.allFinite(); }

void Skeleton::checkDofs(const Eigen::VectorXd& dofs, const char* field) const {
  if (dofs.size() != dofCount())
    throw Error(field,
                "expected " + std::to_string(dofCount()) + " values, got " + std::to_string(dofs.size()));
  detail::requireFinite(dofs, field);
}

Eigen::VectorXd Skeleton::clampToLimits(const Eigen::VectorXd& dofs) const {
  checkDofs(dofs);
  return dofs.cwiseMax(lower_).cwiseMin(upper_);
}

bool Skeleton::withinLimits(const Eigen::VectorXd& dofs) const {
  checkDofs(dofs);
  return (dofs.array() >= lower_.array()).all() && (dofs.array() <= upper_.array()).all();
}

}  // namespace articulate
