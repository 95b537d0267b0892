#pragma once
// The C++ object behind one JavaScript Skeleton: the skeleton, its IkSolver and every buffer a
// solve needs, so per-frame solves reuse storage instead of allocating.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "articulate/kinematics/kinematics.h"
#include "articulate/model/skeleton.h"
#include "articulate/problems/ik.h"
#include "articulate/problems/pose_prior.h"
#include "exchange.h"
#include "forward_buffer.h"
#include "options.h"

namespace articulate::wasm {

/// One skeleton as JavaScript sees it. Methods read their numeric input from the exchange input
/// buffer (laid out as documented per method) and return the address of their output.
class SkeletonHandle {
 public:
  /// Takes ownership of `skeleton`.
  explicit SkeletonHandle(Skeleton skeleton);

  /// Builds a preset; the text buffer's first `textLength` bytes hold its name and option names,
  /// the input its option values (see presetFromInput()). Names travel through the text buffer,
  /// not as embind strings, because embind leaks a string argument's copy when the call throws.
  static SkeletonHandle* fromPreset(std::uint32_t textLength);
  /// Parses an articulate-skeleton document of `length` bytes from the text buffer.
  static SkeletonHandle* fromJson(std::uint32_t length);

  /// The skeleton.
  const Skeleton& skeleton() const { return solver_.skeleton(); }

  /// JSON description for the JavaScript wrapper: name, dimension, DOF names, total mass, joints
  /// (name, parent, type, first DOF, DOF count, mass, centre of mass) and effectors (name, joint).
  std::string metadata() const;
  /// Output: lower limits, upper limits and rest pose, n values each (infinities kept).
  Address limits();
  /// The articulate-skeleton document.
  std::string toJson() const;

  /// Address of this handle, for the plain wasm exports of module_bindings.cpp.
  Address address() const { return addressOf(this); }
  /// The layout of this skeleton's forward buffers (ForwardLayout::json()).
  std::string forwardLayout() const { return forwardLayout_.json(); }
  /// Forward kinematics of the n values at `dofs` into `buffer`, a forward buffer of `size`
  /// doubles: writes the DOFs and every joint's and effector's position and rotation into it, or
  /// throws Error (a non-finite DOF, a wrong size) and leaves it unchanged. `dofs` may be the
  /// buffer's own dofs section.
  void forwardInto(const double* dofs, double* buffer, std::uint32_t size);
  /// Input: n DOFs. Output: the centre of mass (x, y, z); an Error when the skeleton has no mass.
  Address centerOfMass();
  /// Input: n DOFs. Output: the 6 x n geometric Jacobian of effector `effector`, row-major.
  Address jacobian(int effector);
  /// Input: n DOF values. Output: them clamped into every limit, box and swing-twist
  /// (Skeleton::clampToLimits()).
  Address clampToLimits();
  /// Input: a wire solve request (wire.h solve_request, option pairs, targets). Output: a wire
  /// solve result (summary, solve_result, DOFs, target results, history).
  Address solve();

  /// Input: `poseCount` poses of n values. Output: mean (n) then whitening (n x n, row-major).
  Address fitPrior(int poseCount, double varianceFloor);
  /// Input: mean (n) then whitening (n x n, row-major); kept for solves with PriorKind uploaded.
  void setPrior();

  /// Input: n DOFs. The articulate-pose document.
  std::string poseToJson() const;
  /// Parses an articulate-pose document of `length` bytes from the text buffer. Output: n DOFs.
  Address poseFromJson(std::uint32_t length);

 private:
  const PosePrior& examplesPrior();
  // The prior of a solve request's priorKind.
  const PosePrior* prior(double kind);
  // Reads the solve request into targets_, initial_ and options_.
  void readSolveRequest();
  Address writeSolveResult() const;
  // Copies n input values into `target` (allocating only on the first call).
  void readDofs(Eigen::VectorXd& target, std::size_t offset = 0) const;

  // Throws unless `size` is this skeleton's forward buffer size.
  void checkForwardBuffer(std::uint32_t size) const;

  IkSolver solver_;
  ForwardLayout forwardLayout_;
  KinematicState state_;
  Eigen::MatrixXd jacobian_;
  Eigen::VectorXd dofs_, initial_;
  std::vector<IkTarget> targets_;
  std::vector<IkConstraint> constraints_;
  IkOptions options_;
  OptionCache<IkOptions> optionCache_{ikOptionFields()};
  IkResult result_;
  std::unique_ptr<PosePrior> examplesPrior_, uploadedPrior_;
};

}  // namespace articulate::wasm
