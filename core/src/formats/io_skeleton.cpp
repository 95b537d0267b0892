// Skeleton <-> `articulate-skeleton` JSON documents.

#include <cmath>
#include <limits>
#include <utility>

#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "formats/io_json.h"
#include "model/validation.h"

namespace articulate {

using detail::indexed;
using detail::JsonValue;
using detail::ObjectReader;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
const char* const kSkeletonFormat = "articulate-skeleton";

// A rotation given either as a quaternion `rotation` [w, x, y, z] or, in 2D, as `angle` radians
// about z. `fallback` when neither is present.
Eigen::Quaterniond readRotation(const ObjectReader& object) {
  const JsonValue* rotation = object.optional("rotation");
  const JsonValue* angle = object.optional("angle");
  if (rotation != nullptr && angle != nullptr)
    throw Error(object.path("angle"), "give either rotation or angle, not both");
  if (rotation != nullptr) return detail::readQuaternion(*rotation, object.path("rotation"));
  if (angle != nullptr)
    return Eigen::Quaterniond(
        Eigen::AngleAxisd(detail::readNumber(*angle, object.path("angle")), Eigen::Vector3d::UnitZ()));
  return Eigen::Quaterniond::Identity();
}

DofSpec readDof(const JsonValue& value, const std::string& path) {
  const ObjectReader object(value, path, {"name", "rest", "lower", "upper"});
  DofSpec dof;
  if (const JsonValue* name = object.optional("name"))
    dof.name = detail::readString(*name, object.path("name"));
  if (const JsonValue* rest = object.optional("rest"))
    dof.rest = detail::readNumber(*rest, object.path("rest"));
  if (const JsonValue* lower = object.optional("lower"))
    dof.lower = detail::readNumberOrNull(*lower, object.path("lower"), -kInfinity);
  if (const JsonValue* upper = object.optional("upper"))
    dof.upper = detail::readNumberOrNull(*upper, object.path("upper"), kInfinity);
  return dof;
}

MimicSpec readMimic(const JsonValue& value, const std::string& path) {
  const ObjectReader object(value, path, {"joint", "multiplier", "offset"});
  MimicSpec mimic;
  mimic.joint = detail::readString(object.required("joint"), object.path("joint"));
  if (mimic.joint.empty()) throw Error(object.path("joint"), "must not be empty");
  if (const JsonValue* multiplier = object.optional("multiplier"))
    mimic.multiplier = detail::readNumber(*multiplier, object.path("multiplier"));
  if (const JsonValue* offset = object.optional("offset"))
    mimic.offset = detail::readNumber(*offset, object.path("offset"));
  return mimic;
}

// Optional `mass` (kg) and `centerOfMass` (point in the joint frame) of the joint's body; the
// Skeleton checks their values.
void readMass(const ObjectReader& object, JointSpec& joint) {
  if (const JsonValue* mass = object.optional("mass"))
    joint.mass = detail::readNumber(*mass, object.path("mass"));
  if (const JsonValue* center = object.optional("centerOfMass"))
    joint.centerOfMass = detail::readPoint(*center, object.path("centerOfMass"));
}

// `"swingTwist": {"axis": [x, y, z], "swing": [a, b], "center": [cu, cv], "twist": [lower, upper]}`;
// center is optional. The Skeleton constructor checks the ranges (field names are these paths).
SwingTwistLimit readSwingTwist(const JsonValue& value, const std::string& path) {
  const ObjectReader object(value, path, {"axis", "swing", "center", "twist"});
  SwingTwistLimit limit;
  limit.enabled = true;
  limit.axis = detail::readPoint(object.required("axis"), object.path("axis"));
  limit.swing = detail::readNumbers(object.required("swing"), object.path("swing"), 2);
  if (const JsonValue* center = object.optional("center"))
    limit.center = detail::readNumbers(*center, object.path("center"), 2);
  limit.twist = detail::readNumbers(object.required("twist"), object.path("twist"), 2);
  return limit;
}

JointSpec readJoint(const JsonValue& value, const std::string& path) {
  const ObjectReader object(
      value, path,
      {"name", "parent", "type", "offset", "axis", "dofs", "mimic", "mass", "centerOfMass", "swingTwist"});
  JointSpec joint;
  joint.name = detail::readString(object.required("name"), object.path("name"));
  if (const JsonValue* parent = object.optional("parent"); parent != nullptr && !parent->isNull())
    joint.parent = detail::readString(*parent, object.path("parent"));
  joint.type = jointTypeFromString(detail::readString(object.required("type"), object.path("type")),
                                   object.path("type"));
  if (const JsonValue* offset = object.optional("offset")) {
    const ObjectReader offsetObject(*offset, object.path("offset"), {"translation", "rotation", "angle"});
    if (const JsonValue* translation = offsetObject.optional("translation"))
      joint.offset.translation = detail::readPoint(*translation, offsetObject.path("translation"));
    joint.offset.rotation = readRotation(offsetObject);
  }
  if (const JsonValue* axis = object.optional("axis"))
    joint.axis = detail::readPoint(*axis, object.path("axis"));
  if (const JsonValue* dofs = object.optional("dofs")) {
    const std::string dofsPath = object.path("dofs");
    detail::readArray(*dofs, dofsPath);
    for (size_t k = 0; k < dofs->size(); ++k) joint.dofs.push_back(readDof((*dofs)[k], indexed(dofsPath, k)));
  }
  if (const JsonValue* mimic = object.optional("mimic"))
    joint.mimic = readMimic(*mimic, object.path("mimic"));
  readMass(object, joint);
  if (const JsonValue* limit = object.optional("swingTwist"))
    joint.swingTwist = readSwingTwist(*limit, object.path("swingTwist"));
  return joint;
}

EffectorSpec readEffector(const JsonValue& value, const std::string& path) {
  const ObjectReader object(value, path, {"name", "joint", "point", "rotation", "angle"});
  EffectorSpec effector;
  effector.name = detail::readString(object.required("name"), object.path("name"));
  effector.joint = detail::readString(object.required("joint"), object.path("joint"));
  if (const JsonValue* point = object.optional("point"))
    effector.point = detail::readPoint(*point, object.path("point"));
  effector.rotation = readRotation(object);
  return effector;
}

JsonValue writeVector3(const Eigen::Vector3d& v) { return detail::writeNumbers(v.data(), 3); }

JsonValue writeQuaternion(const Eigen::Quaterniond& q) {
  const double wxyz[] = {q.w(), q.x(), q.y(), q.z()};
  return detail::writeNumbers(wxyz, 4);
}

// Bitwise comparisons: a default may be left out only when reading it back gives the same bits,
// so -0.0 (which compares equal to 0.0) must still be written.
bool sameBits(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

bool isIdentity(const Eigen::Quaterniond& q) {
  return sameBits(q.w(), 1.0) && sameBits(q.x(), 0.0) && sameBits(q.y(), 0.0) && sameBits(q.z(), 0.0);
}

bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()) && sameBits(a.z(), b.z());
}

}  // namespace

Skeleton skeletonFromJson(const std::string& text) {
  const JsonValue root = detail::parseJson(text);
  const ObjectReader object(root, "", {"format", "version", "name", "joints", "effectors"});
  detail::checkHeader(object, kSkeletonFormat);
  std::string name;
  if (const JsonValue* value = object.optional("name")) name = detail::readString(*value, "name");
  const JsonValue& joints = detail::readArray(object.required("joints"), "joints");
  std::vector<JointSpec> jointSpecs;
  for (size_t i = 0; i < joints.size(); ++i) jointSpecs.push_back(readJoint(joints[i], indexed("joints", i)));
  std::vector<EffectorSpec> effectorSpecs;
  if (const JsonValue* effectors = object.optional("effectors")) {
    detail::readArray(*effectors, "effectors");
    for (size_t e = 0; e < effectors->size(); ++e)
      effectorSpecs.push_back(readEffector((*effectors)[e], indexed("effectors", e)));
  }
  // The constructor's field names (`joints[3].parent`) are the JSON paths, since the specs are
  // passed in document order.
  return Skeleton(std::move(jointSpecs), std::move(effectorSpecs), std::move(name));
}

namespace {

JsonValue writeDofs(const std::vector<DofSpec>& specs) {
  JsonValue dofs = JsonValue::array();
  for (const DofSpec& dof : specs) {
    JsonValue d;
    d["name"] = dof.name;
    d["rest"] = dof.rest;
    if (std::isfinite(dof.lower)) d["lower"] = dof.lower;
    if (std::isfinite(dof.upper)) d["upper"] = dof.upper;
    dofs.push_back(std::move(d));
  }
  return dofs;
}

JsonValue writeSwingTwist(const SwingTwistLimit& limit) {
  JsonValue cone;
  cone["axis"] = writeVector3(limit.axis);
  cone["swing"] = detail::writeNumbers(limit.swing.data(), 2);
  if (!sameBits(limit.center.x(), 0.0) || !sameBits(limit.center.y(), 0.0))
    cone["center"] = detail::writeNumbers(limit.center.data(), 2);
  cone["twist"] = detail::writeNumbers(limit.twist.data(), 2);
  return cone;
}

// One joint, with every field that differs from its default (reading it back gives the spec).
JsonValue writeJoint(const JointSpec& joint) {
  JsonValue out;
  out["name"] = joint.name;
  if (!joint.parent.empty()) out["parent"] = joint.parent;
  out["type"] = ToString(joint.type);
  const bool moved = !sameBits(joint.offset.translation, Eigen::Vector3d::Zero());
  const bool rotated = !isIdentity(joint.offset.rotation);
  if (moved || rotated) {
    JsonValue offset;
    offset["translation"] = writeVector3(joint.offset.translation);
    if (rotated) offset["rotation"] = writeQuaternion(joint.offset.rotation);
    out["offset"] = std::move(offset);
  }
  // The axis matters only for revolute and prismatic joints; elsewhere it is kept only when
  // not the default, so that reading back reproduces the spec exactly.
  const bool axisUsed = joint.type == JointType::Revolute || joint.type == JointType::Prismatic;
  if (axisUsed || !sameBits(joint.axis, Eigen::Vector3d::UnitZ())) out["axis"] = writeVector3(joint.axis);
  if (!joint.dofs.empty()) out["dofs"] = writeDofs(joint.dofs);
  if (!joint.mimic.joint.empty()) {
    JsonValue& mimic = out["mimic"];
    mimic["joint"] = joint.mimic.joint;
    mimic["multiplier"] = joint.mimic.multiplier;
    mimic["offset"] = joint.mimic.offset;
  }
  if (!sameBits(joint.mass, 0.0)) out["mass"] = joint.mass;
  if (!sameBits(joint.centerOfMass, Eigen::Vector3d::Zero()))
    out["centerOfMass"] = writeVector3(joint.centerOfMass);
  if (joint.swingTwist.enabled) out["swingTwist"] = writeSwingTwist(joint.swingTwist);
  return out;
}

}  // namespace

std::string skeletonToJson(const Skeleton& skeleton) {
  JsonValue root;
  root["format"] = kSkeletonFormat;
  root["version"] = detail::kFormatVersion;
  root["name"] = skeleton.name();
  JsonValue joints = JsonValue::array();
  for (const JointSpec& joint : skeleton.joints()) joints.push_back(writeJoint(joint));
  root["joints"] = std::move(joints);
  JsonValue effectors = JsonValue::array();
  for (const EffectorSpec& effector : skeleton.effectors()) {
    JsonValue out;
    out["name"] = effector.name;
    out["joint"] = effector.joint;
    out["point"] = writeVector3(effector.point);
    if (!isIdentity(effector.rotation)) out["rotation"] = writeQuaternion(effector.rotation);
    effectors.push_back(std::move(out));
  }
  root["effectors"] = std::move(effectors);
  return detail::writeJson(root);
}

}  // namespace articulate
