// DOF vectors <-> `articulate-pose` JSON documents.

#include <utility>

#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "formats/io_json.h"
#include "model/validation.h"

namespace articulate {

using detail::JsonValue;
using detail::ObjectReader;

namespace {

const char* const kPoseFormat = "articulate-pose";

Eigen::VectorXd readDofs(const JsonValue& dofs, const std::string& path, const Skeleton& skeleton) {
  if (dofs.isArray()) {
    if (static_cast<int>(dofs.size()) != skeleton.dofCount())
      throw Error(path, "expected " + std::to_string(skeleton.dofCount()) +
                            " values (one per DOF of skeleton '" + skeleton.name() + "'), got " +
                            std::to_string(dofs.size()));
    return detail::readNumbers(dofs, path, skeleton.dofCount());
  }
  if (!dofs.isObject())
    throw Error(path, "expected an object mapping DOF names to values or an array of every DOF's value");
  Eigen::VectorXd pose = skeleton.restPose();
  // In key order, as the readers have always visited an object's members.
  for (const JsonValue::Member* member : detail::sortedMembers(dofs)) {
    const std::string field = detail::memberPath(path, member->first);
    int index = -1;
    for (int i = 0; i < skeleton.dofCount(); ++i)
      if (skeleton.dofNames()[static_cast<size_t>(i)] == member->first) index = i;
    if (index < 0)
      throw Error(field, "unknown DOF (skeleton '" + skeleton.name() + "' has no DOF of that name)");
    pose[index] = detail::readNumber(member->second, field);
  }
  return pose;
}

}  // namespace

Eigen::VectorXd poseFromJson(const std::string& text, const Skeleton& skeleton) {
  const JsonValue root = detail::parseJson(text, "dofs");
  if (root.isArray()) return readDofs(root, "dofs", skeleton);
  const ObjectReader object(root, "", {"format", "version", "dofs"});
  detail::checkHeader(object, kPoseFormat);
  return readDofs(object.required("dofs"), "dofs", skeleton);
}

std::string poseToJson(const Skeleton& skeleton, const Eigen::VectorXd& pose) {
  skeleton.checkDofs(pose, "pose");
  JsonValue root;
  root["format"] = kPoseFormat;
  root["version"] = detail::kFormatVersion;
  JsonValue dofs = JsonValue::object();
  for (int i = 0; i < skeleton.dofCount(); ++i) dofs[skeleton.dofNames()[static_cast<size_t>(i)]] = pose[i];
  root["dofs"] = std::move(dofs);
  return detail::writeJson(root);
}

}  // namespace articulate
