#include "skeleton_handle.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "articulate/error.h"
#include "articulate/io.h"
#include "articulate/presets.h"
#include "history_wire.h"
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

void writeFrame(const Frame& frame, double*& out) {
  for (int i = 0; i < 3; ++i) *out++ = frame.translation[i];
  const Eigen::Quaterniond q(frame.rotation);
  *out++ = q.w();
  *out++ = q.x();
  *out++ = q.y();
  *out++ = q.z();
}

Skeleton presetFromInput(const std::string& name) {
  // Input: one (given, value) pair per option, in this order (p0 is given, x, y), so an option
  // the caller left out keeps the core's default. two-link: l1, l2. lamp: l0, l1, l2, p0.
  // humanoid: height. arm7: none. Option names and types are checked by the JavaScript wrapper,
  // values by the core.
  const double* in = input();
  auto given = [](const double* pair, double& value) {
    if (pair[0] != 0.0) value = pair[1];
  };
  if (name == "two-link") {
    TwoLinkArmOptions options;
    given(in, options.l1);
    given(in + 2, options.l2);
    return twoLinkArm(options);
  }
  if (name == "lamp") {
    LampOptions options;
    given(in, options.l0);
    given(in + 2, options.l1);
    given(in + 4, options.l2);
    if (in[6] != 0.0) options.p0 = Eigen::Vector2d(in[7], in[8]);
    return lamp(options);
  }
  if (name == "humanoid") {
    HumanoidOptions options;
    given(in, options.height);
    return humanoid(options);
  }
  return makePreset(name);  // arm7, or an Error naming `preset` for an unknown name
}

}  // namespace

SkeletonHandle::SkeletonHandle(Skeleton skeleton) : solver_(std::move(skeleton)) {}

SkeletonHandle* SkeletonHandle::fromPreset(std::uint32_t nameLength) {
  return new SkeletonHandle(presetFromInput(takeText(nameLength)));
}

SkeletonHandle* SkeletonHandle::fromJson(std::uint32_t length) {
  return new SkeletonHandle(skeletonFromJson(takeText(length)));
}

std::string SkeletonHandle::metadata() const {
  const Skeleton& sk = skeleton();
  nlohmann::json joints = nlohmann::json::array(), effectors = nlohmann::json::array();
  for (int j = 0; j < sk.jointCount(); ++j) {
    const JointSpec& joint = sk.joint(j);
    joints.push_back({{"name", joint.name},
                      {"parent", joint.parent},
                      {"type", ToString(joint.type)},
                      {"firstDof", sk.firstDof(j)},
                      {"dofCount", sk.ownDofCount(j)}});
  }
  for (const EffectorSpec& effector : sk.effectors())
    effectors.push_back({{"name", effector.name}, {"joint", effector.joint}});
  const nlohmann::json meta = {{"name", sk.name()},
                               {"dimension", sk.dimension()},
                               {"dofNames", sk.dofNames()},
                               {"joints", joints},
                               {"effectors", effectors}};
  return meta.dump();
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

Address SkeletonHandle::forward() {
  const Skeleton& sk = skeleton();
  readDofs(dofs_);
  forwardKinematics(sk, dofs_, state_);
  double* out = output(static_cast<std::size_t>(7 * (sk.jointCount() + sk.effectorCount())));
  for (const Frame& frame : state_.joints) writeFrame(frame, out);
  for (const Frame& frame : state_.effectors) writeFrame(frame, out);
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

const PosePrior& SkeletonHandle::examplesPrior() {
  if (!examplesPrior_) {
    std::vector<Eigen::VectorXd> poses;
    try {
      poses = humanoidExamplePoses(skeleton());
    } catch (const Error& e) {
      throw Error("options.naturalness.prior",
                  std::string("'examples' needs a humanoid skeleton (") + e.what() + ")");
    }
    examplesPrior_ = std::make_unique<PosePrior>(PosePrior::fit(poses));
  }
  return *examplesPrior_;
}

Address SkeletonHandle::solve() {
  using namespace wire;
  const Skeleton& sk = skeleton();
  const auto n = static_cast<std::size_t>(sk.dofCount());
  const double* in = input();
  const int targetCount = wireInt(in[kTargetCount], 0, 1 << 20, "targets");
  const bool hasInitial = in[kHasInitial] != 0.0, hasReference = in[kHasReference] != 0.0;
  const std::size_t size = kSolveRequestSize + static_cast<std::size_t>(targetCount) * kTargetSize +
                           (hasInitial ? n : 0) + (hasReference ? n : 0);
  if (size > inputCapacity()) throw Error("targets", "request larger than the input buffer");

  IkOptions& o = options_;
  o.method = static_cast<Method>(wireInt(in[kMethod], 0, 2, "options.method"));
  o.stopRule = static_cast<StopRule>(wireInt(in[kStopRule], 0, 2, "options.stop"));
  o.jacobian = static_cast<JacobianMode>(wireInt(in[kJacobian], 0, 3, "options.jacobian"));
  o.maxIterations = wireInt(in[kMaxIterations], -(1 << 30), 1 << 30, "options.maxIterations");
  o.stepSize = in[kStepSize];
  o.tolerance = in[kTolerance];
  o.stepTolerance = in[kStepTolerance];
  o.regularization = in[kRegularization];
  o.naturalness.limitWeight = in[kLimitWeight];
  o.naturalness.limitMargin = in[kLimitMargin];
  o.naturalness.priorWeight = in[kPriorWeight];
  const int priorKind = wireInt(in[kPriorKind], 0, 2, "options.naturalness.prior");
  o.hardLimits = in[kHardLimits] != 0.0;
  o.restarts = wireInt(in[kRestarts], -(1 << 30), 1 << 30, "options.restarts");
  o.seed = static_cast<std::uint64_t>(in[kSeed]);
  o.recordHistory = in[kHistory] != 0.0;
  o.lineSearch = in[kLineSearch] != 0.0;
  o.maxSeconds = in[kMaxSeconds];

  targets_.resize(static_cast<std::size_t>(targetCount));
  const double* t = in + kSolveRequestSize;
  for (IkTarget& target : targets_) {
    // Names were resolved by the wrapper; the core range-checks the index.
    target.effector = wireInt(t[kEffector], -1, 1 << 30, "targets.effector");
    target.constrainPosition = t[kConstrainPosition] != 0.0;
    target.position = Eigen::Vector3d(t[kPositionX], t[kPositionY], t[kPositionZ]);
    target.weight = t[kWeight];
    target.constrainOrientation = t[kConstrainOrientation] != 0.0;
    target.orientation =
        Eigen::Quaterniond(t[kOrientationW], t[kOrientationX], t[kOrientationY], t[kOrientationZ]);
    target.orientationWeight = t[kOrientationWeight];
    t += kTargetSize;
  }
  std::size_t offset = static_cast<std::size_t>(t - in);
  if (hasInitial) {
    readDofs(initial_, offset);
    offset += n;
  } else {
    initial_.resize(0);
  }
  if (hasReference)
    readDofs(o.reference, offset);
  else
    o.reference.resize(0);
  if (priorKind == kExamplesPrior) {
    o.naturalness.prior = &examplesPrior();
  } else if (priorKind == kUploadedPrior) {
    if (!uploadedPrior_) throw Error("options.naturalness.prior", "no prior was uploaded");
    o.naturalness.prior = uploadedPrior_.get();
  } else {
    o.naturalness.prior = nullptr;
  }

  solver_.solve(targets_, initial_, o, result_);

  const SolverSummary& s = result_.summary;
  const std::size_t historyCount = s.history.size();
  double* out = output(kSolveResultSize + n + kTargetResultSize * targets_.size() +
                       historyCount * (kHistoryRecordSize + n));
  writeSummary(s, out);
  out[kReached] = result_.reached;
  out[kRedundant] = result_.redundant;
  out[kAttempts] = result_.attempts;
  out[kTotalIterations] = result_.totalIterations;
  out[kConstraintCount] = result_.constraintCount;
  out[kFreeDofCount] = result_.freeDofCount;
  double* p = out + kSolveResultSize;
  for (std::size_t i = 0; i < n; ++i) *p++ = result_.dofs[static_cast<Eigen::Index>(i)];
  for (const TargetReport& report : result_.targets) {
    p[kPositionError] = report.positionError;
    p[kOrientationError] = report.orientationError;
    p[kTargetReached] = report.reached;
    p += kTargetResultSize;
  }
  p = writeHistory(s.history, p);
  return outputAddress();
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
