// URDF and DH entry points for the JavaScript wrapper (web/src/urdf.mjs). Registered in their own
// EMSCRIPTEN_BINDINGS block so the rest of the embind layer is untouched.

#include <emscripten/bind.h>

#include <initializer_list>
#include <string>

#include "articulate/error.h"
#include "articulate/formats/dh.h"
#include "articulate/formats/urdf.h"
#include "articulate/limits.h"
#include "exchange.h"
#include "formats/io_json.h"
#include "js_error.h"
#include "skeleton_handle.h"

namespace articulate::wasm {
namespace {

// The visual shapes of the last robot urdfSkeleton() read, as JSON, until urdfTakeVisuals().
std::string lastVisuals;

detail::JsonValue numbers(std::initializer_list<double> values) {
  detail::JsonValue out = detail::JsonValue::array();
  for (double value : values) out.push_back(value);
  return out;
}

// One object per shape, keys in alphabetical order as nlohmann::json (a std::map) wrote them.
std::string visualsJson(const std::vector<UrdfVisual>& visuals) {
  detail::JsonValue out = detail::JsonValue::array();
  for (const UrdfVisual& v : visuals) {
    const Offset& o = v.origin;
    detail::JsonValue visual;
    visual["link"] = v.link;
    visual["mesh"] = v.mesh;
    detail::JsonValue& origin = visual["origin"];
    origin["rotation"] = numbers({o.rotation.w(), o.rotation.x(), o.rotation.y(), o.rotation.z()});
    origin["translation"] = numbers({o.translation.x(), o.translation.y(), o.translation.z()});
    visual["shape"] = ToString(v.shape);
    visual["size"] = numbers({v.size.x(), v.size.y(), v.size.z()});
    out.push_back(std::move(visual));
  }
  return detail::writeTightJson(out);
}

// Parses a URDF document of `length` bytes from the text buffer.
SkeletonHandle* urdfSkeleton(std::uint32_t length, bool useSafetyLimits) {
  return guard([&] {
    UrdfOptions options;
    options.useSafetyLimits = useSafetyLimits;
    UrdfRobot robot = robotFromUrdf(takeText(length), options);
    std::string visuals = visualsJson(robot.visuals);
    auto* handle = new SkeletonHandle(std::move(robot.skeleton));
    lastVisuals = std::move(visuals);
    return handle;
  });
}

std::string urdfTakeVisuals() { return std::move(lastVisuals); }

std::string urdfFromSkeleton(const SkeletonHandle& handle) {
  return guard([&] { return skeletonToUrdf(handle.skeleton()); });
}

// Input: tool offset (translation x y z, quaternion w x y z), then 7 values per row: a, alpha, d,
// theta, prismatic (0/1), lower, upper. Text buffer: `namesLength` bytes of row names joined by
// newlines (empty for default names).
SkeletonHandle* dhSkeleton(std::uint32_t rowCount, int convention, std::uint32_t namesLength) {
  return guard([&] {
    const std::string names = takeText(namesLength);
    if (inputCapacity() < 7 + 7 * static_cast<std::size_t>(rowCount))
      throw Error("rows", "input buffer too small");
    const double* in = input();
    const Offset tool{Eigen::Vector3d(in[0], in[1], in[2]), Eigen::Quaterniond(in[3], in[4], in[5], in[6])};
    std::vector<DhRow> rows(rowCount);
    std::size_t start = 0;
    for (std::uint32_t i = 0; i < rowCount; ++i) {
      const double* r = in + 7 + 7 * i;
      rows[i] = DhRow{r[0], r[1], r[2], r[3], r[4] != 0.0, r[5], r[6], ""};
      const std::size_t end = std::min(names.find('\n', start), names.size());
      if (namesLength > 0) rows[i].name = names.substr(start, end - start);
      start = end + 1;
    }
    return new SkeletonHandle(
        skeletonFromDh(rows, convention == 1 ? DhConvention::Modified : DhConvention::Standard, tool));
  });
}

}  // namespace
}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_urdf) {
  using namespace articulate::wasm;
  emscripten::function("urdfSkeleton", &urdfSkeleton, emscripten::allow_raw_pointers());
  emscripten::function("urdfTakeVisuals", &urdfTakeVisuals);
  emscripten::function("urdfFromSkeleton", &urdfFromSkeleton);
  emscripten::function("dhSkeleton", &dhSkeleton, emscripten::allow_raw_pointers());
}
