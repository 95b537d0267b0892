// Registers the skeleton and clip handles and the name tables with embind. Every method runs
// through guard(), so C++ exceptions reach JavaScript as Errors.

#include <emscripten/bind.h>
#include <malloc.h>

#include <string>

#include "articulate/animation.h"
#include "articulate/least_squares.h"
#include "articulate/limits.h"
#include "articulate/presets.h"
#include "clip_handle.h"
#include "js_error.h"
#include "skeleton_handle.h"

namespace articulate::wasm {
namespace {

SkeletonHandle* skeletonFromPreset(std::uint32_t nameLength) {
  return guard([&] { return SkeletonHandle::fromPreset(nameLength); });
}
SkeletonHandle* skeletonFromJson(std::uint32_t length) {
  return guard([&] { return SkeletonHandle::fromJson(length); });
}
ClipHandle* clipFromPreset(std::uint32_t nameLength, const SkeletonHandle* skeleton) {
  return guard([&] { return ClipHandle::fromPreset(nameLength, skeleton); });
}
ClipHandle* clipFromJson(std::uint32_t length, const SkeletonHandle* skeleton) {
  return guard([&] { return ClipHandle::fromJson(length, skeleton); });
}

// Each method of a handle, wrapped in guard(). A template over the member pointer keeps the
// registration below one line per method.
template <auto Member, class Handle, class... Args>
auto guarded(Handle& handle, Args... args) {
  return guard([&] { return (handle.*Member)(args...); });
}

// Stable names of enum values, for the wrapper's string tables (index = enum value).
std::string terminationReasonName(int reason) { return ToString(static_cast<TerminationReason>(reason)); }
std::string namesJoined(int table) {
  const std::vector<std::string> names = table == 0 ? presetNames() : clipNames();
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ",") + name;
  return joined;
}

// Bytes malloc currently hands out: lets tests prove repeated calls do not leak.
double heapInUse() { return static_cast<double>(mallinfo().uordblks); }

}  // namespace
}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_module) {
  using namespace articulate::wasm;
  using emscripten::allow_raw_pointers;
  emscripten::class_<SkeletonHandle>("SkeletonHandle")
      .class_function("fromPreset", &skeletonFromPreset, allow_raw_pointers())
      .class_function("fromJson", &skeletonFromJson, allow_raw_pointers())
      .function("metadata", &guarded<&SkeletonHandle::metadata, const SkeletonHandle>)
      .function("limits", &guarded<&SkeletonHandle::limits, SkeletonHandle>)
      .function("toJson", &guarded<&SkeletonHandle::toJson, const SkeletonHandle>)
      .function("forward", &guarded<&SkeletonHandle::forward, SkeletonHandle>)
      .function("jacobian", &guarded<&SkeletonHandle::jacobian, SkeletonHandle, int>)
      .function("solve", &guarded<&SkeletonHandle::solve, SkeletonHandle>)
      .function("fitPrior", &guarded<&SkeletonHandle::fitPrior, SkeletonHandle, int, double>)
      .function("setPrior", &guarded<&SkeletonHandle::setPrior, SkeletonHandle>)
      .function("poseToJson", &guarded<&SkeletonHandle::poseToJson, const SkeletonHandle>)
      .function("poseFromJson", &guarded<&SkeletonHandle::poseFromJson, SkeletonHandle, std::uint32_t>);
  emscripten::class_<ClipHandle>("ClipHandle")
      .class_function("fromPreset", &clipFromPreset, allow_raw_pointers())
      .class_function("fromJson", &clipFromJson, allow_raw_pointers())
      .function("metadata", &guarded<&ClipHandle::metadata, const ClipHandle>)
      .function("sample", &guarded<&ClipHandle::sample, ClipHandle, double>)
      .function("keys", &guarded<&ClipHandle::keys, const ClipHandle>)
      .function("toJson", &guarded<&ClipHandle::toJson, const ClipHandle>);
  emscripten::function("terminationReasonName", &terminationReasonName);
  emscripten::function("namesJoined", &namesJoined);
  emscripten::function("heapInUse", &heapInUse);
  // limits.h, for the wrapper's early checks (before large inputs are copied into wasm memory) and
  // for callers (ik.limits).
  namespace limits = articulate::limits;
  emscripten::constant("maxJsonBytes", static_cast<double>(limits::kMaxJsonBytes));
  emscripten::constant("maxJsonValues", static_cast<double>(limits::kMaxJsonValues));
  emscripten::constant("maxJsonDepth", limits::kMaxJsonDepth);
  emscripten::constant("maxJoints", limits::kMaxJoints);
  emscripten::constant("maxDofs", limits::kMaxDofs);
  emscripten::constant("maxEffectors", limits::kMaxEffectors);
  emscripten::constant("maxTargets", limits::kMaxTargets);
  emscripten::constant("maxIterations", limits::kMaxIterations);
  emscripten::constant("maxRestarts", limits::kMaxRestarts);
  emscripten::constant("maxHistoryLength", limits::kMaxHistoryLength);
  emscripten::constant("maxHistoryValues", static_cast<double>(limits::kMaxHistoryValues));
  emscripten::constant("maxParameters", limits::kMaxParameters);
  emscripten::constant("maxResiduals", limits::kMaxResiduals);
  emscripten::constant("maxJacobianEntries", static_cast<double>(limits::kMaxJacobianEntries));
}
