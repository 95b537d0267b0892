// Registers the skeleton and clip handles with embind (the names, layouts and limits JavaScript
// needs come from contract.cpp). Every method runs
// through guard(), so C++ exceptions reach JavaScript as Errors.

#include <emscripten/bind.h>
#include <emscripten/emscripten.h>
#include <malloc.h>

#include <string>

#include "articulate/animation/animation.h"
#include "clip_handle.h"
#include "forward_buffer.h"
#include "js_error.h"
#include "skeleton_handle.h"

namespace articulate::wasm {
namespace {

SkeletonHandle* skeletonFromPreset(std::uint32_t textLength) {
  return guard([&] { return SkeletonHandle::fromPreset(textLength); });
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

// Bytes malloc currently hands out: lets tests prove repeated calls do not leak.
double heapInUse() { return static_cast<double>(mallinfo().uordblks); }

}  // namespace
}  // namespace articulate::wasm

// Plain wasm exports for the calls a page makes every frame: JavaScript calls them as
// Module._name(...) with addresses, skipping embind's argument conversion and dispatch.
extern "C" {

/// SkeletonHandle::forwardInto() of the handle at `skeleton`; nullptr, or the Error's message.
EMSCRIPTEN_KEEPALIVE const char* articulate_forward(articulate::wasm::SkeletonHandle* skeleton,
                                                    const double* dofs, double* buffer, std::uint32_t size) {
  return articulate::wasm::errorOf([&] { skeleton->forwardInto(dofs, buffer, size); });
}

/// writeQuaternions(): the quaternions of `count` rotations (a forward buffer's rotation sections).
EMSCRIPTEN_KEEPALIVE void articulate_quaternions(const double* rotations, std::uint32_t count,
                                                 double* quaternions) {
  articulate::wasm::writeQuaternions(rotations, count, quaternions);
}

}  // extern "C"

EMSCRIPTEN_BINDINGS(articulate_module) {
  using namespace articulate::wasm;
  using emscripten::allow_raw_pointers;
  emscripten::class_<SkeletonHandle>("SkeletonHandle")
      .class_function("fromPreset", &skeletonFromPreset, allow_raw_pointers())
      .class_function("fromJson", &skeletonFromJson, allow_raw_pointers())
      .function("metadata", &guarded<&SkeletonHandle::metadata, const SkeletonHandle>)
      .function("limits", &guarded<&SkeletonHandle::limits, SkeletonHandle>)
      .function("toJson", &guarded<&SkeletonHandle::toJson, const SkeletonHandle>)
      .function("address", &SkeletonHandle::address)
      .function("forwardLayout", &SkeletonHandle::forwardLayout)
      .function("jacobian", &guarded<&SkeletonHandle::jacobian, SkeletonHandle, int>)
      .function("centerOfMass", &guarded<&SkeletonHandle::centerOfMass, SkeletonHandle>)
      .function("clampToLimits", &guarded<&SkeletonHandle::clampToLimits, SkeletonHandle>)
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
  emscripten::class_<DoubleBuffer>("DoubleBuffer")
      .constructor<std::uint32_t>()
      .function("address", &DoubleBuffer::address)
      .function("size", &DoubleBuffer::size);
  emscripten::function("heapInUse", &heapInUse);
}
