#pragma once
// Forward-kinematics buffers: caller-owned runs of doubles in linear memory that JavaScript views
// in place (a ForwardBuffer), laid out in the sections of wire.h ARTICULATE_WIRE_FORWARD_SECTIONS.
// Forward kinematics writes positions and rotation matrices straight into them; quaternions are
// computed from the rotations only when JavaScript asks for them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/model/skeleton.h"
#include "exchange.h"
#include "wire.h"

namespace articulate::wasm {

/// Offsets (in doubles) of every section of one skeleton's forward buffer, and its size.
struct ForwardLayout {
#define ARTICULATE_FORWARD_OFFSET(name, count, width) std::size_t name = 0;
  ARTICULATE_WIRE_FORWARD_SECTIONS(ARTICULATE_FORWARD_OFFSET)
#undef ARTICULATE_FORWARD_OFFSET
  /// Doubles in the whole buffer.
  std::size_t size = 0;
  /// The skeleton's DOF, joint and effector counts.
  std::size_t dofCount = 0, jointCount = 0, effectorCount = 0;

  ForwardLayout() = default;
  /// The layout for `skeleton`'s DOF, joint and effector counts.
  explicit ForwardLayout(const Skeleton& skeleton);
  /// `{"size": s, "<section>": [offset, length], ...}` for JavaScript.
  std::string json() const;
};

/// Writes the positions and rotations of `state` into `buffer` (laid out as `layout`).
void writeForward(const KinematicState& state, const ForwardLayout& layout, double* buffer);
/// Writes the quaternion (w, x, y, z) of each of `count` column-major rotations.
void writeQuaternions(const double* rotations, std::size_t count, double* quaternions);

/// One caller-owned buffer of doubles (a JavaScript ForwardBuffer's storage).
class DoubleBuffer {
 public:
  /// `size` zeros.
  explicit DoubleBuffer(std::uint32_t size) : values_(size) {}
  /// Address of the first value.
  Address address() const { return addressOf(values_.data()); }
  /// Number of values.
  std::uint32_t size() const { return static_cast<std::uint32_t>(values_.size()); }

 private:
  std::vector<double> values_;
};

}  // namespace articulate::wasm
