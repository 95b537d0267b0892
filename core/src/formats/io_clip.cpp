// Clips <-> `articulate-clip` JSON documents.

#include <unordered_map>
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

const char* const kClipFormat = "articulate-clip";

}  // namespace

Clip clipFromJson(const std::string& text, const Skeleton& skeleton) {
  const JsonValue root = detail::parseJson(text);
  const ObjectReader object(root, "", {"format", "version", "name", "interpolation", "loop", "dofs", "keys"});
  detail::checkHeader(object, kClipFormat);
  std::string name;
  if (const JsonValue* value = object.optional("name")) name = detail::readString(*value, "name");
  Interpolation interpolation = Interpolation::Cubic;
  if (const JsonValue* value = object.optional("interpolation"))
    interpolation = interpolationFromString(detail::readString(*value, "interpolation"), "interpolation");
  bool loop = false;
  if (const JsonValue* value = object.optional("loop")) loop = detail::readBool(*value, "loop");

  // Where each listed DOF goes in the skeleton's DOF vector.
  std::vector<int> target;
  if (const JsonValue* dofs = object.optional("dofs")) {
    detail::readArray(*dofs, "dofs");
    std::unordered_map<std::string, size_t> listed;
    for (size_t i = 0; i < dofs->size(); ++i) {
      const std::string field = indexed("dofs", i);
      const std::string dof = detail::readString((*dofs)[i], field);
      if (!listed.emplace(dof, i).second) throw Error(field, "DOF '" + dof + "' is listed twice");
      int index = -1;
      for (int k = 0; k < skeleton.dofCount(); ++k)
        if (skeleton.dofNames()[static_cast<size_t>(k)] == dof) index = k;
      if (index < 0)
        throw Error(field, "unknown DOF '" + dof + "' (not in skeleton '" + skeleton.name() + "')");
      target.push_back(index);
    }
  } else {
    for (int k = 0; k < skeleton.dofCount(); ++k) target.push_back(k);
  }

  const JsonValue& keys = detail::readArray(object.required("keys"), "keys");
  std::vector<Keyframe> frames;
  for (size_t k = 0; k < keys.size(); ++k) {
    const std::string path = indexed("keys", k);
    const ObjectReader key(keys[k], path, {"time", "values"});
    Keyframe frame{detail::readNumber(key.required("time"), key.path("time")), skeleton.restPose()};
    const Eigen::VectorXd values = detail::readNumbers(key.required("values"), key.path("values"),
                                                       static_cast<Eigen::Index>(target.size()));
    for (size_t i = 0; i < target.size(); ++i) frame.values[target[i]] = values[static_cast<Eigen::Index>(i)];
    frames.push_back(std::move(frame));
  }
  // The constructor names `keys[k].time` for bad times: the JSON path, keys being in order.
  return Clip::forSkeleton(skeleton, std::move(name), std::move(frames), interpolation, loop);
}

std::string clipToJson(const Clip& clip) {
  JsonValue root;
  root["format"] = kClipFormat;
  root["version"] = detail::kFormatVersion;
  root["name"] = clip.name();
  root["interpolation"] = ToString(clip.interpolation());
  root["loop"] = clip.loops();
  root["dofs"] = clip.dofNames();
  JsonValue keys = JsonValue::array();
  for (const Keyframe& key : clip.keys()) {
    JsonValue out;
    out["time"] = key.time;
    out["values"] = detail::writeNumbers(key.values.data(), key.values.size());
    keys.push_back(std::move(out));
  }
  root["keys"] = std::move(keys);
  return detail::writeJson(root);
}

}  // namespace articulate
