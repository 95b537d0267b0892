// The 2D lecture presets (two-link arm, lamp), the Panda-like arm and the name-based factory.
// The humanoid lives in preset_humanoid.cpp.

#include "articulate/presets/presets.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "articulate/error.h"
#include "model/validation.h"
#include "presets/preset_helpers.h"

namespace articulate {

namespace {

using detail::effectorAt;
using detail::kInf;

JointSpec planarRevolute(const std::string& name, const std::string& parent, const Offset& offset,
                         const DofSpec& dof) {
  JointSpec joint;
  joint.name = name;
  joint.parent = parent;
  joint.type = JointType::PlanarRevolute;
  joint.offset = offset;
  joint.dofs = {dof};
  return joint;
}

// Where a named option of makePreset() is stored: `count` doubles at `values`.
struct OptionSlot {
  const char* name;
  std::size_t count;
  double* values;
};

// The slots as an initializer_list: the braced lists of makePreset() stay in static data, not a vector.
void applyPresetOptions(const std::vector<PresetOption>& given, std::initializer_list<OptionSlot> slots) {
  for (const PresetOption& option : given) {
    const OptionSlot* slot = nullptr;
    for (const OptionSlot& candidate : slots)
      if (option.name == candidate.name) slot = &candidate;
    if (slot == nullptr) {
      std::string known;
      for (const OptionSlot& candidate : slots)
        known += (known.empty() ? "" : ", ") + std::string(candidate.name);
      detail::throwError(
          "options." + option.name,
          "unknown option (expected " + (known.empty() ? std::string("none") : "one of: " + known) + ")");
    }
    if (option.values.size() != slot->count)
      detail::throwError(option.name, "expected " + std::to_string(slot->count) +
                                          (slot->count == 1 ? " number" : " numbers") + " (got " +
                                          std::to_string(option.values.size()) + ")");
    std::copy(option.values.begin(), option.values.end(), slot->values);
  }
}

// One planar revolute joint of the lamp's arm, as data (its offset comes from LampOptions).
struct PlanarJoint {
  const char* name;
  const char* parent;
  const char* dof;
  double rest, lower, upper;
};
// The arm joints stop short of folding back onto the previous link (pi), which would make the
// drawing self-intersect; the base translation and rotation stay free like the lecture's.
constexpr double kFold = 2.6;
constexpr PlanarJoint kLampArm[] = {{"base_rot", "base", "theta0", 0.0, -kInf, kInf},
                                    {"j1", "base_rot", "theta1", 0.9, -kFold, kFold},
                                    {"j2", "j1", "theta2", 1.4, -kFold, kFold},
                                    {"j3", "j2", "theta3", -2.3, -kFold, kFold}};
// The lamp's effectors (name, joint): the head at p0, the others at their joints' origins.
constexpr std::pair<const char*, const char*> kLampEffectors[] = {
    {"head", "j3"}, {"foot", "base"}, {"base_top", "j1"}, {"elbow", "j2"}, {"neck", "j3"}};

// The lamp's masses (mass units): a heavy base (2, at the middle of the post) that keeps it standing,
// arms as rods of 0.5 per length unit (centres at their midpoints) and a head of 0.6 at the head
// point p0.
void assignLampMasses(std::vector<JointSpec>& joints, const LampOptions& options) {
  joints[1].mass = 2.0;
  joints[1].centerOfMass = Eigen::Vector3d(0.0, 0.5 * options.l0, 0.0);
  joints[2].mass = 0.5 * options.l1;
  joints[2].centerOfMass = Eigen::Vector3d(0.5 * options.l1, 0.0, 0.0);
  joints[3].mass = 0.5 * options.l2;
  joints[3].centerOfMass = Eigen::Vector3d(0.5 * options.l2, 0.0, 0.0);
  joints[4].mass = 0.6;
  joints[4].centerOfMass = Eigen::Vector3d(options.p0.x(), options.p0.y(), 0.0);
}

// Franka Emika Panda link masses (kg) and centres of mass (m, link frame = the modified-DH frame
// of the joint moving the link) of links 1-7: Gaz, Cognetti, Oliva, Robuffo Giordano and De Luca,
// "Dynamic Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters
// Using Penalty-Based Optimization", IEEE RA-L 4(4), 2019, as used by franka_ros and MuJoCo
// Menagerie's franka_emika_panda model.
constexpr double kPandaMass[7] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522};
constexpr double kPandaCom[7][3] = {
    {3.875e-03, 2.081e-03, -4.762e-02},     {-3.141e-03, -2.872e-02, 3.495e-03},
    {2.7518e-02, 3.9252e-02, -6.6502e-02},  {-5.317e-02, 1.04419e-01, 2.7454e-02},
    {-1.1953e-02, 4.1065e-02, -3.8437e-02}, {6.0149e-02, -1.4117e-02, -1.0517e-02},
    {1.0517e-02, -4.252e-03, 6.1597e-02}};

}  // namespace

Skeleton twoLinkArm(const TwoLinkArmOptions& options) {
  detail::requirePositive(options.l1, "l1");
  detail::requirePositive(options.l2, "l2");
  std::vector<JointSpec> joints = {
      planarRevolute("shoulder", "", Offset(), DofSpec{"theta1", 0.0, -kInf, kInf}),
      planarRevolute("elbow", "shoulder", Offset::planar(options.l1, 0.0),
                     DofSpec{"theta2", 0.0, -kInf, kInf}),
  };
  // Uniform rods of 1 mass unit per length unit, centres of mass at their midpoints.
  joints[0].mass = options.l1;
  joints[0].centerOfMass = Eigen::Vector3d(0.5 * options.l1, 0.0, 0.0);
  joints[1].mass = options.l2;
  joints[1].centerOfMass = Eigen::Vector3d(0.5 * options.l2, 0.0, 0.0);
  std::vector<EffectorSpec> effectors = {effectorAt("tip", "elbow", Eigen::Vector3d(options.l2, 0.0, 0.0))};
  return Skeleton(std::move(joints), std::move(effectors), "two-link");
}

Skeleton lamp(const LampOptions& options) {
  detail::requirePositive(options.l0, "l0");
  detail::requirePositive(options.l1, "l1");
  detail::requirePositive(options.l2, "l2");
  detail::requireFinite(options.p0, "p0");
  JointSpec base;
  base.name = "base";
  base.type = JointType::PlanarTranslation;
  base.dofs = {DofSpec{"x", 0.0, -kInf, kInf}, DofSpec{"y", 0.0, -kInf, kInf}};
  std::vector<JointSpec> joints = {base};
  const Offset offsets[] = {Offset(), Offset::planar(0.0, options.l0), Offset::planar(options.l1, 0.0),
                            Offset::planar(options.l2, 0.0)};
  for (size_t i = 0; i < 4; ++i) {
    const PlanarJoint& row = kLampArm[i];
    joints.push_back(
        planarRevolute(row.name, row.parent, offsets[i], DofSpec{row.dof, row.rest, row.lower, row.upper}));
  }
  assignLampMasses(joints, options);
  std::vector<EffectorSpec> effectors;
  for (const auto& [name, joint] : kLampEffectors)
    effectors.push_back(effectorAt(name, joint, Eigen::Vector3d::Zero()));
  effectors[0].point = Eigen::Vector3d(options.p0.x(), options.p0.y(), 0.0);
  return Skeleton(std::move(joints), std::move(effectors), "lamp");
}

Skeleton pandaArm() {
  // Modified DH (Craig): entry i holds a_{i-1}, alpha_{i-1} and d_i of joint i + 1.
  constexpr double kA[7] = {0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};
  constexpr double kD[7] = {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
  constexpr double kAlpha[7] = {0.0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  constexpr double kLower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  constexpr double kUpper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  constexpr double kFlange = 0.107;
  std::vector<JointSpec> joints;
  for (int i = 0; i < 7; ++i) {
    JointSpec joint;
    joint.name = "panda_joint" + std::to_string(i + 1);
    joint.parent = i == 0 ? "" : "panda_joint" + std::to_string(i);
    joint.type = JointType::Revolute;
    joint.axis = Eigen::Vector3d::UnitZ();
    // RotX(alpha) TransX(a) TransZ(d) as one rigid transform: the translation is expressed in the
    // parent frame, so it is rotated by RotX(alpha).
    const Eigen::AngleAxisd rotX(kAlpha[i], Eigen::Vector3d::UnitX());
    joint.offset.rotation = Eigen::Quaterniond(rotX);
    joint.offset.translation = rotX * Eigen::Vector3d(kA[i], 0.0, kD[i]);
    const double mid = 0.5 * (kLower[i] + kUpper[i]);
    joint.dofs = {DofSpec{"q" + std::to_string(i + 1), mid, kLower[i], kUpper[i]}};
    joint.mass = kPandaMass[i];
    joint.centerOfMass = Eigen::Vector3d(kPandaCom[i][0], kPandaCom[i][1], kPandaCom[i][2]);
    joints.push_back(std::move(joint));
  }
  std::vector<EffectorSpec> effectors = {
      effectorAt("flange", "panda_joint7", Eigen::Vector3d(0.0, 0.0, kFlange))};
  return Skeleton(std::move(joints), std::move(effectors), "arm7");
}

Eigen::VectorXd pandaReadyPose() {
  Eigen::VectorXd q(7);
  q << 0.0, -kPi / 4, 0.0, -3.0 * kPi / 4, 0.0, kPi / 2, kPi / 4;
  return q;
}

std::vector<std::string> presetNames() { return {"two-link", "lamp", "arm7", "humanoid"}; }

Skeleton makePreset(const std::string& name) {
  if (name == "two-link") return twoLinkArm();
  if (name == "lamp") return lamp();
  if (name == "arm7") return pandaArm();
  if (name == "humanoid") return humanoid();
  std::string valid;
  for (const std::string& known : presetNames()) valid += (valid.empty() ? "" : ", ") + known;
  detail::throwError("preset", "unknown preset '" + name + "' (expected one of: " + valid + ")");
}

Skeleton presetForClip(const std::string& clipName) {
  if (clipName == "lamp-hop") return lamp();
  if (clipName == "arm-motion") return twoLinkArm();
  detail::throwError("clip", "unknown clip '" + clipName + "' (expected lamp-hop or arm-motion)");
}

Skeleton makePreset(const std::string& name, const std::vector<PresetOption>& options) {
  if (name == "two-link") {
    TwoLinkArmOptions o;
    applyPresetOptions(options, {{"l1", 1, &o.l1}, {"l2", 1, &o.l2}});
    return twoLinkArm(o);
  }
  if (name == "lamp") {
    LampOptions o;
    applyPresetOptions(options,
                       {{"l0", 1, &o.l0}, {"l1", 1, &o.l1}, {"l2", 1, &o.l2}, {"p0", 2, o.p0.data()}});
    return lamp(o);
  }
  if (name == "humanoid") {
    HumanoidOptions o;
    applyPresetOptions(options, {{"height", 1, &o.height}, {"mass", 1, &o.mass}});
    return humanoid(o);
  }
  Skeleton skeleton = makePreset(name);  // arm7, or the Error for an unknown name
  applyPresetOptions(options, {});
  return skeleton;
}

}  // namespace articulate
