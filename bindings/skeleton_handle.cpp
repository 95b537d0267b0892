#include "skeleton_handle.h"

#include <cmath>
#include <vector>

#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "articulate/kinematics/center_of_mass.h"
#include "articulate/presets/presets.h"
#include "history_wire.h"
#include "json_writer.h"
#include "kinematics/jacobian_columns.h"  // core/src: detail::forwardKinematicsWithoutZBases
#include "options.h"
#include "wire.h"

namespace articulate::wasm {
namespace {

// Converts a wire integer the JavaScript side validated, re-checking so a wrapper bug cannot
// turn into undefined behaviour.
int wireInt(double value, int lowest, int highest, const char* field) {
  if (!(value >= lowest && value <= highest) || value != std::floor(value))
    throw Error(field, "invalid value " + std::to_string(value));
  return static_cast<int>(value);
}

// Input: the preset name's byte length, the option count, then per option its name's byte length,
// its value count and the values. Text: the preset name, then every option name. Names and
// values are checked by the core (makePreset()).
Skeleton presetFromInput(std::uint32_t textLength) {
  const std::string text = takeText(textLength);
  const double* in = input();
  const std::size_t capacity = inputCapacity();
  const auto presetLength =
      static_cast<std::size_t>(wireInt(in[0], 0, static_cast<int>(textLength), "preset"));
  std::size_t p = 2, offset = presetLength;
  const int count = wireInt(in[1], 0, 1 << 20, "options");
  std::vector<PresetOption> options(static_cast<std::size_t>(count));
  for (PresetOption& option : options) {
    if (p + 2 > capacity) throw Error("options", "request larger than the input buffer");
    const auto nameLength = static_cast<std::size_t>(wireInt(in[p], 0, 1 << 20, "options"));
    const auto valueCount = static_cast<std::size_t>(wireInt(in[p + 1], 0, 1 << 20, "options"));
    if (offset + nameLength > text.size() || p + 2 + valueCount > capacity)
      throw Error("options", "request larger than its buffers");
    option.name = text.substr(offset, nameLength);
    option.values.assign(in + p + 2, in + p + 2 + valueCount);
    offset += nameLength;
    p += 2 + valueCount;
  }
  return makePreset(text.substr(0, presetLength), options);
}

void readTarget(const double* t, IkTarget& target) {
  using namespace wire::target;
  // Names were resolved by the wrapper; the core range-checks the index.
  target.effector = wireInt(t[effector], -1, 1 << 30, "targets.effector");
  target.constrainPosition = t[constrainPosition] != 0.0;
  target.position = Eigen::Vector3d(t[positionX], t[positionY], t[positionZ]);
  target.weight = t[weight];
  target.constrainOrientation = t[constrainOrientation] != 0.0;
  target.orientation = Eigen::Quaterniond(t[orientationW], t[orientationX], t[orientationY], t[orientationZ]);
  target.orientationWeight = t[orientationWeight];
  target.centerOfMass = t[centerOfMass] != 0.0;
  target.up = Eigen::Vector3d(t[upX], t[upY], t[upZ]);
  target.constrainLookAt = t[constrainLookAt] != 0.0;
  target.lookAtPoint = Eigen::Vector3d(t[lookAtX], t[lookAtY], t[lookAtZ]);
  target.lookAtAxis = Eigen::Vector3d(t[lookAtAxisX], t[lookAtAxisY], t[lookAtAxisZ]);
  target.lookAtWeight = t[lookAtWeight];
}

void readConstraint(const double* r, IkConstraint& constraint) {
  using namespace wire::constraint;
  // Names were resolved by the wrapper; the core range-checks the kind and the index.
  constraint.kind = static_cast<IkConstraint::Kind>(wireInt(r[kind], 0, 1 << 20, "constraints.kind"));
  constraint.effector = constraint.joint = wireInt(r[index], -1, 1 << 30, "constraints.index");
  constraint.normal = Eigen::Vector3d(r[normalX], r[normalY], r[normalZ]);
  constraint.up = constraint.normal;
  constraint.offset = r[offset];
  constraint.margin = r[margin];
  constraint.support.resize(
      static_cast<std::size_t>(wireInt(r[supportCount], 0, 1 << 20, "constraints.support")));
}

// `"swingTwist": {axis, swing, center, twist, swingAxes: [u, v]}` of a limited ball joint, for
// pages that draw the cone (model/swing_twist.h defines the swing axes).
void writeSwingTwist(JsonWriter& out, const SwingTwistLimit& limit) {
  Eigen::Vector3d u, v;
  swingAxes(limit.axis, u, v);
  const auto list = [](const auto& vector) {
    return std::vector<double>(vector.data(), vector.data() + vector.size());
  };
  out.key("swingTwist").beginObject();
  out.field("axis", list(limit.axis)).field("swing", list(limit.swing)).field("center", list(limit.center));
  out.field("twist", list(limit.twist));
  out.key("swingAxes").beginArray().value(list(u)).value(list(v)).endArray();
  out.endObject();
}

}  // namespace

SkeletonHandle::SkeletonHandle(Skeleton skeleton)
    : solver_(std::move(skeleton)), forwardLayout_(solver_.skeleton()) {}

SkeletonHandle* SkeletonHandle::fromPreset(std::uint32_t textLength) {
  return new SkeletonHandle(presetFromInput(textLength));
}

SkeletonHandle* SkeletonHandle::fromJson(std::uint32_t length) {
  return new SkeletonHandle(skeletonFromJson(takeText(length)));
}

std::string SkeletonHandle::metadata() const {
  const Skeleton& sk = skeleton();
  JsonWriter out;
  out.beginObject()
      .field("name", sk.name())
      .field("dimension", sk.dimension())
      .field("dofNames", sk.dofNames())
      .field("totalMass", sk.totalMass());
  out.key("joints").beginArray();
  for (int j = 0; j < sk.jointCount(); ++j) {
    const JointSpec& joint = sk.joint(j);
    out.beginObject()
        .field("name", joint.name)
        .field("parent", joint.parent)
        .field("type", ToString(joint.type))
        .field("firstDof", sk.firstDof(j))
        .field("dofCount", sk.ownDofCount(j))
        .field("mass", joint.mass);
    out.key("centerOfMass").beginArray();
    for (int c = 0; c < 3; ++c) out.value(joint.centerOfMass[c]);
    out.endArray();
    if (joint.swingTwist.enabled) writeSwingTwist(out, joint.swingTwist);
    out.endObject();
  }
  out.endArray().key("effectors").beginArray();
  for (const EffectorSpec& effector : sk.effectors())
    out.beginObject().field("name", effector.name).field("joint", effector.joint).endObject();
  out.endArray().endObject();
  return out.text();
}

Address SkeletonHandle::limits() {
  const Skeleton& sk = skeleton();
  const auto n = static_cast<Eigen::Index>(sk.dofCount());
  double* out = output(static_cast<std::size_t>(3 * n));
  Eigen::Map<Eigen::VectorXd>(out, n) = sk.lowerLimits();
  Eigen::Map<Eigen::VectorXd>(out + n, n) = sk.upperLimits();
  Eigen::Map<Eigen::VectorXd>(out + 2 * n, n) = sk.restPose();
  return outputAddress();
}

std::string SkeletonHandle::toJson() const { return skeletonToJson(skeleton()); }

void SkeletonHandle::readDofs(Eigen::VectorXd& target, std::size_t offset) const {
  const auto n = static_cast<Eigen::Index>(skeleton().dofCount());
  target = Eigen::Map<const Eigen::VectorXd>(input() + offset, n);
}

void SkeletonHandle::checkForwardBuffer(std::uint32_t size) const {
  if (size != forwardLayout_.size)
    throw Error("out", "a forward buffer of " + std::to_string(size) + " values, not " +
                           std::to_string(forwardLayout_.size) + " (made by another skeleton?)");
}

void SkeletonHandle::forwardInto(const double* dofs, double* buffer, std::uint32_t size) {
  checkForwardBuffer(size);
  const auto n = static_cast<Eigen::Index>(forwardLayout_.dofCount);
  dofs_ = Eigen::Map<const Eigen::VectorXd>(dofs, n);
  skeleton().checkDofs(dofs_);
  // The buffer holds joint and effector frames only: the base frames of revolute-z joints, which
  // only Jacobians read, are skipped (the same bits in every other frame; -21 ns of ~210 on the
  // arm in wasm). jacobian() and centerOfMass() recompute the whole state before they read it.
  detail::forwardKinematicsWithoutZBases(skeleton(), dofs_, state_, nullptr, nullptr);
  if (dofs != buffer + forwardLayout_.dofs)
    Eigen::Map<Eigen::VectorXd>(buffer + forwardLayout_.dofs, n) = dofs_;
  writeForward(state_, forwardLayout_, buffer);
}

Address SkeletonHandle::centerOfMass() {
  readDofs(dofs_);
  forwardKinematics(skeleton(), dofs_, state_);
  const Eigen::Vector3d com = articulate::centerOfMass(skeleton(), state_);
  double* out = output(3);
  for (int c = 0; c < 3; ++c) out[c] = com[c];
  return outputAddress();
}

Address SkeletonHandle::jacobian(int effector) {
  const Skeleton& sk = skeleton();
  if (effector < 0 || effector >= sk.effectorCount())
    throw Error("effector", "index " + std::to_string(effector) + " is out of range");
  readDofs(dofs_);
  forwardKinematics(sk, dofs_, state_);
  effectorJacobian(sk, dofs_, state_, effector, jacobian_);
  const auto n = static_cast<Eigen::Index>(sk.dofCount());
  double* out = output(static_cast<std::size_t>(6 * n));
  Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(out, 6, n) = jacobian_;
  return outputAddress();
}

Address SkeletonHandle::clampToLimits() {
  readDofs(dofs_);
  skeleton().checkDofs(dofs_);
  const Eigen::VectorXd clamped = skeleton().clampToLimits(dofs_);
  double* out = output(static_cast<std::size_t>(clamped.size()));
  Eigen::Map<Eigen::VectorXd>(out, clamped.size()) = clamped;
  return outputAddress();
}

const PosePrior& SkeletonHandle::examplesPrior() {
  if (!examplesPrior_) {
    try {
      examplesPrior_ = std::make_unique<PosePrior>(humanoidExamplePrior(skeleton()));
    } catch (const Error& e) {
      // The core names its argument; the caller knows the value as this option.
      throw Error("options.naturalness.prior",
                  std::string("'examples' needs a humanoid skeleton (") + e.what() + ")");
    }
  }
  return *examplesPrior_;
}

const PosePrior* SkeletonHandle::prior(double kind) {
  switch (static_cast<wire::PriorKind>(wireInt(kind, 0, 2, "options.naturalness.prior"))) {
    case wire::PriorKind::Examples:
      return &examplesPrior();
    case wire::PriorKind::Uploaded:
      if (!uploadedPrior_) throw Error("options.naturalness.prior", "no prior was uploaded");
      return uploadedPrior_.get();
    default:
      return nullptr;
  }
}

void SkeletonHandle::readSolveRequest() {
  namespace request = wire::solve_request;
  const auto n = static_cast<std::size_t>(skeleton().dofCount());
  const double* in = input();
  const int targetCount = wireInt(in[request::targetCount], 0, 1 << 20, "targets");
  const int constraintCount = wireInt(in[request::constraintRecordCount], 0, 1 << 20, "constraints");
  const bool hasInitial = in[request::hasInitial] != 0.0, hasReference = in[request::hasReference] != 0.0;
  const std::size_t optionsSize = 2 * ikOptionFields().size();
  const std::size_t size = request::size + optionsSize +
                           static_cast<std::size_t>(targetCount) * wire::target::size + (hasInitial ? n : 0) +
                           (hasReference ? n : 0) +
                           static_cast<std::size_t>(constraintCount) * wire::constraint::size;
  if (size > inputCapacity()) throw Error("targets", "request larger than the input buffer");

  optionCache_.apply(in + request::size, options_);
  options_.naturalness.prior = prior(in[request::priorKind]);
  targets_.resize(static_cast<std::size_t>(targetCount));
  const double* t = in + request::size + optionsSize;
  for (IkTarget& target : targets_) {
    readTarget(t, target);
    t += wire::target::size;
  }
  std::size_t offset = static_cast<std::size_t>(t - in);
  if (hasInitial) {
    readDofs(initial_, offset);
    offset += n;
  } else {
    initial_.resize(0);
  }
  if (hasReference) {
    readDofs(options_.reference, offset);
    offset += n;
  } else {
    options_.reference.resize(0);
  }
  constraints_.resize(static_cast<std::size_t>(constraintCount));
  for (IkConstraint& constraint : constraints_) {
    readConstraint(in + offset, constraint);
    offset += wire::constraint::size;
  }
  for (IkConstraint& constraint : constraints_) {
    if (offset + constraint.support.size() > inputCapacity())
      throw Error("constraints", "request larger than the input buffer");
    for (int& effector : constraint.support)
      effector = wireInt(in[offset++], -1, 1 << 30, "constraints.support");
  }
}

Address SkeletonHandle::writeSolveResult() const {
  const auto n = static_cast<std::size_t>(skeleton().dofCount());
  const SolverSummary& s = result_.summary;
  double* out = output(wire::solve_result::size + n + wire::target_result::size * targets_.size() +
                       wire::constraint_result::size * result_.constraints.size() +
                       s.history.size() * (wire::history::size + n));
  writeSummary(s, out);
  {
    using namespace wire::solve_result;
    out[reached] = result_.reached;
    out[redundant] = result_.redundant;
    out[attempts] = result_.attempts;
    out[totalIterations] = result_.totalIterations;
    out[constraintCount] = result_.constraintCount;
    out[freeDofCount] = result_.freeDofCount;
    out[feasible] = result_.feasible;
  }
  double* p = out + wire::solve_result::size;
  for (std::size_t i = 0; i < n; ++i) *p++ = result_.dofs[static_cast<Eigen::Index>(i)];
  for (const TargetReport& report : result_.targets) {
    using namespace wire::target_result;
    p[positionError] = report.positionError;
    p[orientationError] = report.orientationError;
    p[reached] = report.reached;
    p[lookAtError] = report.lookAtError;
    p += size;
  }
  for (const ConstraintReport& report : result_.constraints) {
    using namespace wire::constraint_result;
    p[active] = report.active;
    p[violation] = report.violation;
    p += size;
  }
  writeHistory(s.history, p);
  return outputAddress();
}

Address SkeletonHandle::solve() {
  readSolveRequest();
  solver_.solve(targets_, constraints_, initial_, options_, result_);
  return writeSolveResult();
}

Address SkeletonHandle::fitPrior(int poseCount, double varianceFloor) {
  const auto n = static_cast<std::size_t>(skeleton().dofCount());
  if (poseCount < 1) throw Error("poses", "need at least one pose");
  if (static_cast<std::size_t>(poseCount) * n > inputCapacity())
    throw Error("poses", "larger than the input buffer");
  std::vector<Eigen::VectorXd> poses(static_cast<std::size_t>(poseCount));
  for (std::size_t k = 0; k < poses.size(); ++k) readDofs(poses[k], k * n);
  const PosePrior prior = PosePrior::fit(poses, varianceFloor);
  const auto size = static_cast<Eigen::Index>(n);
  double* out = output(n + n * n);
  Eigen::Map<Eigen::VectorXd>(out, size) = prior.mean;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out + n, size, size) =
      prior.whitening;
  return outputAddress();
}

void SkeletonHandle::setPrior() {
  const auto n = static_cast<Eigen::Index>(skeleton().dofCount());
  auto prior = std::make_unique<PosePrior>();
  prior->mean = Eigen::Map<const Eigen::VectorXd>(input(), n);
  prior->whitening = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      input() + n, n, n);
  uploadedPrior_ = std::move(prior);
}

std::string SkeletonHandle::poseToJson() const {
  const auto n = static_cast<Eigen::Index>(skeleton().dofCount());
  return articulate::poseToJson(skeleton(), Eigen::Map<const Eigen::VectorXd>(input(), n));
}

Address SkeletonHandle::poseFromJson(std::uint32_t length) {
  const Eigen::VectorXd pose = articulate::poseFromJson(takeText(length), skeleton());
  double* out = output(static_cast<std::size_t>(pose.size()));
  Eigen::Map<Eigen::VectorXd>(out, pose.size()) = pose;
  return outputAddress();
}

}  // namespace articulate::wasm
