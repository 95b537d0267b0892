#include "forward_buffer.h"

#include <Eigen/Geometry>

#include "json_writer.h"

namespace articulate::wasm {
namespace {

// Position and rotation of each frame, at their sections' offsets.
void writeFrames(const std::vector<Frame>& frames, double* positions, double* rotations) {
  for (const Frame& frame : frames) {
    Eigen::Map<Eigen::Vector3d>{positions} = frame.translation;
    Eigen::Map<Eigen::Matrix3d>{rotations} = frame.rotation;
    positions += 3;
    rotations += 9;
  }
}

}  // namespace

ForwardLayout::ForwardLayout(const Skeleton& skeleton)
    : dofCount(static_cast<std::size_t>(skeleton.dofCount())),
      jointCount(static_cast<std::size_t>(skeleton.jointCount())),
      effectorCount(static_cast<std::size_t>(skeleton.effectorCount())) {
#define ARTICULATE_FORWARD_PLACE(name, count, width) \
  this->name = size;                                 \
  size += (count) * (width);
  ARTICULATE_WIRE_FORWARD_SECTIONS(ARTICULATE_FORWARD_PLACE)
#undef ARTICULATE_FORWARD_PLACE
}

std::string ForwardLayout::json() const {
  const auto number = [](std::size_t value) { return static_cast<double>(value); };
  JsonWriter out;
  out.beginObject().field("size", number(size));
#define ARTICULATE_FORWARD_FIELD(name, count, width) \
  out.key(#name).beginArray().value(number(this->name)).value(number((count) * (width))).endArray();
  ARTICULATE_WIRE_FORWARD_SECTIONS(ARTICULATE_FORWARD_FIELD)
#undef ARTICULATE_FORWARD_FIELD
  out.endObject();
  return out.text();
}

void writeForward(const KinematicState& state, const ForwardLayout& layout, double* buffer) {
  writeFrames(state.joints, buffer + layout.joints, buffer + layout.jointRotations);
  writeFrames(state.effectors, buffer + layout.effectors, buffer + layout.effectorRotations);
}

void writeQuaternions(const double* rotations, std::size_t count, double* quaternions) {
  for (std::size_t i = 0; i < count; ++i, rotations += 9, quaternions += 4) {
    const Eigen::Quaterniond q{Eigen::Map<const Eigen::Matrix3d>(rotations)};
    quaternions[0] = q.w();
    quaternions[1] = q.x();
    quaternions[2] = q.y();
    quaternions[3] = q.z();
  }
}

}  // namespace articulate::wasm
