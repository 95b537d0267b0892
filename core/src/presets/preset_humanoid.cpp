// The humanoid preset and its example poses.
//
// Every joint offset is a pure translation, so at zero angles every joint frame is aligned with
// the world (x = character's left, y = up, z = forward) and each DOF has a plain anatomical
// meaning. The right side is the mirror image (x -> -x) of the left: offsets flip x; revolute axes
// and Ball rotation vectors are pseudovectors, which mirror as (ax, ay, az) -> (ax, -ay, -az), so
// a revolute DOF keeps its value under mirroring while Ball `.ry`/`.rz` components flip sign.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "articulate/error.h"
#include "articulate/kinematics/kinematics.h"
#include "articulate/presets/presets.h"
#include "model/validation.h"
#include "presets/preset_helpers.h"

namespace articulate {

namespace {

using detail::effectorAt;
using detail::kInf;

// Range of one DOF as seen on the left side of the body (radians).
struct Range {
  double lower;
  double upper;
  double rest = 0.0;
};

// The range of the same DOF on the side with `sign` (+1 left, -1 right) when the DOF is a
// component that flips under mirroring.
Range mirroredRange(const Range& range, double sign) {
  if (sign > 0) return range;
  return Range{-range.upper, -range.lower, -range.rest};
}

DofSpec dofSpec(const std::string& name, const Range& range) {
  return DofSpec{name, range.rest, range.lower, range.upper};
}

// A Ball joint whose rotation-vector components get box limits; `sign` mirrors ry and rz.
JointSpec ball(const std::string& name, const std::string& parent, const Eigen::Vector3d& offset,
               const Range& rx, const Range& ry, const Range& rz, double sign = 1.0) {
  JointSpec joint;
  joint.name = name;
  joint.parent = parent;
  joint.type = JointType::Ball;
  joint.offset = Offset::translate(sign * offset.x(), offset.y(), offset.z());
  joint.dofs = {dofSpec(name + ".rx", rx), dofSpec(name + ".ry", mirroredRange(ry, sign)),
                dofSpec(name + ".rz", mirroredRange(rz, sign))};
  return joint;
}

// Swing-twist range of a ball joint as seen on the left side (radians; model/swing_twist.h): the
// cone's centre and half angles in swing coordinates (for a bone along -y: su = rotation about +x,
// sv = about +z, the rx and rz of a pure swing), and the twist about the bone.
struct Cone {
  Eigen::Vector3d axis;
  Eigen::Vector2d center, halfAngles, twist;
};

// A Ball joint limited by a swing cone and twist range instead of per-component boxes (each
// component keeps only [-pi, pi], which holds any rotation). Mirroring flips sv and the twist.
JointSpec coneBall(const std::string& name, const std::string& parent, const Eigen::Vector3d& offset,
                   const Cone& cone, double restZ, double sign = 1.0) {
  JointSpec joint = ball(name, parent, offset, {-kPi, kPi}, {-kPi, kPi}, {-kPi, kPi, restZ}, sign);
  SwingTwistLimit& limit = joint.swingTwist;
  limit.enabled = true;
  limit.axis = cone.axis;
  limit.swing = cone.halfAngles;
  limit.center = Eigen::Vector2d(cone.center.x(), sign * cone.center.y());
  limit.twist = sign > 0 ? cone.twist : Eigen::Vector2d(-cone.twist.y(), -cone.twist.x());
  return joint;
}

// A hinge; `axis` is given for the left side and mirrored as a pseudovector for the right, so
// `range` applies unchanged on both sides.
JointSpec hinge(const std::string& name, const std::string& parent, const Eigen::Vector3d& offset,
                const Eigen::Vector3d& axis, const std::string& dof, const Range& range, double sign) {
  JointSpec joint;
  joint.name = name;
  joint.parent = parent;
  joint.type = JointType::Revolute;
  joint.offset = Offset::translate(sign * offset.x(), offset.y(), offset.z());
  joint.axis = Eigen::Vector3d(axis.x(), sign * axis.y(), sign * axis.z());
  joint.dofs = {dofSpec(dof, range)};
  return joint;
}

// Fractions of the standing height (Drillis & Contini via Winter). Vertical positions at zero
// angles: pelvis 0.57, hip joints 0.53, knees 0.285, ankles 0.039, sternoclavicular joints 0.81,
// shoulders 0.818, neck base 0.84, skull joint 0.90, top of head 1.0.
constexpr double kPelvisHeight = 0.57;
constexpr double kHipDrop = 0.04, kHipHalfWidth = 0.05;
constexpr double kThigh = 0.245, kShank = 0.246, kAnkleHeight = 0.039, kToeReach = 0.11;
constexpr double kLowerSpine = 0.02, kMidSpine = 0.07, kChest = 0.07;
constexpr double kNeck = 0.11, kSkull = 0.06, kHeadTop = 0.10;
constexpr double kClavicleRise = 0.08, kClavicleSide = 0.015, kClavicleFront = 0.015;
constexpr double kClavicleLength = 0.095, kShoulderRise = 0.008, kShoulderBack = -0.02;
constexpr double kUpperArm = 0.186, kForearm = 0.146, kPalm = 0.045;

// The body as data: one row per joint or effector, built by addBodyPart(). A limb's rows are
// written for the left side; the right side is their mirror image (see the top of the file).
struct Vec3 {
  double x, y, z;
};
enum class BodyJointKind { Ball, Cone, Hinge };
struct BodyJoint {
  BodyJointKind kind;
  const char* name;  // limbs: after the "<side>_" prefix
  const char* parent;
  bool sameSideParent;  // a limb's parent is in the limb ("<side>_" prefixed), not the trunk
  Vec3 offset;          // fraction of the height
  Range ranges[3];      // Ball: rx, ry, rz; Hinge: its DOF
  // Cone: the swing cone (Cone) and the rest rz; Hinge: the axis and the DOF's name.
  Vec3 axis;
  double center[2], halfAngles[2], twist[2];
  double restZ;
  const char* dof;
};
struct BodyEffector {
  const char* name;  // limbs: after the "<side>_" prefix
  const char* joint;
  Vec3 point;  // fraction of the height
};

constexpr BodyJoint ballRow(const char* name, const char* parent, bool sameSideParent, Vec3 offset, Range rx,
                            Range ry, Range rz) {
  return {BodyJointKind::Ball, name, parent, sameSideParent, offset, {rx, ry, rz}, {}, {}, {}, {}, 0.0, ""};
}
constexpr BodyJoint coneRow(const char* name, const char* parent, bool sameSideParent, Vec3 offset, Vec3 axis,
                            double cu, double cv, double halfU, double halfV, double twistLower,
                            double twistUpper, double restZ) {
  return {BodyJointKind::Cone,      name,  parent, sameSideParent, offset, {}, axis, {cu, cv}, {halfU, halfV},
          {twistLower, twistUpper}, restZ, ""};
}
constexpr BodyJoint hingeRow(const char* name, const char* parent, Vec3 offset, Vec3 axis, const char* dof,
                             Range range) {
  return {BodyJointKind::Hinge, name, parent, true, offset, {range}, axis, {}, {}, {}, 0.0, dof};
}

// Axes as Eigen writes them: -UnitX() is (-1, -0, -0), and a mirrored -0 becomes +0.
constexpr Vec3 kPlusX{1.0, 0.0, 0.0}, kMinusX{-1.0, -0.0, -0.0}, kPlusY{0.0, 1.0, 0.0},
    kMinusZ{-0.0, -0.0, -1.0}, kBoneDown{0.0, -1.0, 0.0};

// Spine ranges split the lumbar and thoracic totals (flexion about 1.2 rad, extension 0.8,
// lateral bending 0.85 a side, axial twist 1.0 a side) over three joints; neck and skull after
// standard cervical ranges. +rx bends forward, ry twists, rz bends sideways.
// Neck: a swing cone about the cervical spine (+y; su = rx, sv = -rz) of flexion 0.8, extension
// 0.9, lateral bending 0.6 a side, and axial rotation 1.0 a side as the twist: the cervical
// ranges of the AAOS tables (Greene & Heckman, "The Clinical Measurement of Joint Motion", 1994:
// flexion 45-50 deg, extension 45-75, lateral bending 45, rotation 60-80), kept a little inside them as
// the head joint adds its own.
constexpr BodyJoint kTrunkJoints[] = {
    ballRow("spine_lower", "root", false, {0, kLowerSpine, 0}, {-0.3, 0.6}, {-0.25, 0.25}, {-0.3, 0.3}),
    ballRow("spine_mid", "spine_lower", false, {0, kMidSpine, 0}, {-0.3, 0.5}, {-0.35, 0.35}, {-0.3, 0.3}),
    ballRow("chest", "spine_mid", false, {0, kChest, 0}, {-0.2, 0.4}, {-0.4, 0.4}, {-0.25, 0.25}),
    coneRow("neck", "chest", false, {0, kNeck, 0}, kPlusY, -0.05, 0.0, 0.85, 0.6, -1.0, 1.0, 0.0),
    ballRow("head", "neck", false, {0, kSkull, 0}, {-0.4, 0.4}, {-0.35, 0.35}, {-0.3, 0.3}),
};
constexpr BodyEffector kTrunkEffectors[] = {
    {"pelvis", "root", {0, 0, 0}},
    {"head", "head", {0, kHeadTop, 0}},
    {"chest_top", "chest", {0, kClavicleRise, kClavicleFront}},
};

// Left-side conventions, limbs hanging along -y: -rx swings forward, +rz swings outward,
// +ry rotates outward. Clavicle: +rz elevates, -ry protracts.
// Shoulder: flexion to 2.8, extension 0.9, internal rotation 1.2, external 1.4, abduction
// 2.7 (the clavicle adds the rest of an overhead reach), adduction across the body 0.6.
// Rest abduction 0.8 gives the A-pose.
// As a swing cone about the humerus (-y): centre (-0.6, 1.0), half angles 1.95 (flexion -
// extension) and 1.75 (abduction - adduction), which spans flexion 2.55 and extension 1.35 at
// the cone's mid abduction, abduction 2.75 and adduction 0.75 at its mid flexion, and rules out
// the extreme combinations a box allows; twist (the axial rotation, -ry) internal 1.2, external
// 1.4. Ranges after AAOS (Greene & Heckman 1994: flexion 180 deg, extension 60, abduction
// 180, internal 70, external 90, all with the shoulder girdle) and Soucie et al. 2011
// (Haemophilia 17(3):500-507, healthy adults: flexion 163-171, extension 55-66).
// Elbow flexion brings the forearm forward: a rotation about -x.
// Forearm twist about its long axis: + turns the palm forward (supination), - pronation.
// Wrist flexion toward the palm (which faces the thigh at zero, -x on the left): 1.4 flexion,
// 1.2 extension. Deviation about -x: + radial (toward the thumb, 0.35), - ulnar (0.6).
// Hip: flexion 2.1, extension 0.5, internal/external rotation 0.7, abduction 0.8, adduction 0.5.
// As a swing cone about the femur (-y): centre (-0.8, 0.15), half angles 1.3 and 0.65 span
// exactly those flexion/extension and abduction/adduction ranges through the centre; twist
// +-0.7. AAOS (Greene & Heckman 1994): flexion 120 deg, extension 30, abduction 45, adduction 30,
// internal 45, external 45; Soucie et al. 2011: flexion 123-137, extension 15-22.
// Knee flexion moves the shank backward: a rotation about +x, one way only.
// Ankle: + dorsiflexion (toes up, 0.6), - plantarflexion (0.9); inversion 0.6, eversion 0.35.
constexpr BodyJoint kLimbJoints[] = {
    ballRow("clavicle", "chest", false, {kClavicleSide, kClavicleRise, kClavicleFront}, {-0.15, 0.15},
            {-0.4, 0.3}, {-0.2, 0.5}),
    coneRow("shoulder", "clavicle", true, {kClavicleLength, kShoulderRise, kShoulderBack}, kBoneDown, -0.6,
            1.0, 1.95, 1.75, -1.4, 1.2, 0.8),
    hingeRow("elbow", "shoulder", {0, -kUpperArm, 0}, kMinusX, "elbow.flexion", {0.0, 2.6, 0.1}),
    hingeRow("forearm", "elbow", {0, -0.5 * kForearm, 0}, kPlusY, "forearm.twist", {-1.5, 1.5}),
    hingeRow("wrist", "forearm", {0, -0.5 * kForearm, 0}, kMinusZ, "wrist.flexion", {-1.2, 1.4}),
    hingeRow("wrist_deviation", "wrist", {0, 0, 0}, kMinusX, "wrist.deviation", {-0.6, 0.35}),
    coneRow("hip", "root", false, {kHipHalfWidth, -kHipDrop, 0}, kBoneDown, -0.8, 0.15, 1.3, 0.65, -0.7, 0.7,
            0.0),
    hingeRow("knee", "hip", {0, -kThigh, 0}, kPlusX, "knee.flexion", {0.0, 2.4}),
    hingeRow("ankle", "knee", {0, -kShank, 0}, kMinusX, "ankle.flexion", {-0.9, 0.6}),
    hingeRow("ankle_inversion", "ankle", {0, 0, 0}, kMinusZ, "ankle.inversion", {-0.35, 0.6}),
};
constexpr BodyEffector kLimbEffectors[] = {
    {"hand", "wrist_deviation", {0, -kPalm, 0}},
    {"foot", "ankle_inversion", {0, -kAnkleHeight, 0}},
    {"toes", "ankle_inversion", {0, -kAnkleHeight, kToeReach}},
};

Eigen::Vector3d scaled(const Vec3& v, double h) { return Eigen::Vector3d(v.x * h, v.y * h, v.z * h); }
Eigen::Vector3d asVector(const Vec3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

JointSpec bodyJoint(const BodyJoint& row, const std::string& prefix, double sign, double h) {
  const std::string name = prefix + row.name;
  const std::string parent = row.sameSideParent ? prefix + row.parent : std::string(row.parent);
  const Eigen::Vector3d offset = scaled(row.offset, h);
  switch (row.kind) {
    case BodyJointKind::Ball:
      return ball(name, parent, offset, row.ranges[0], row.ranges[1], row.ranges[2], sign);
    case BodyJointKind::Cone: {
      const Cone cone{asVector(row.axis), Eigen::Vector2d(row.center[0], row.center[1]),
                      Eigen::Vector2d(row.halfAngles[0], row.halfAngles[1]),
                      Eigen::Vector2d(row.twist[0], row.twist[1])};
      return coneBall(name, parent, offset, cone, row.restZ, sign);
    }
    case BodyJointKind::Hinge:
      break;
  }
  return hinge(name, parent, offset, asVector(row.axis), prefix + row.dof, row.ranges[0], sign);
}

/// Appends the joints and effectors of one body part (the trunk, or a limb on the side `prefix`
/// with `sign` +1 left, -1 right) for a standing height of h.
template <size_t J, size_t E>
void addBodyPart(std::vector<JointSpec>& joints, std::vector<EffectorSpec>& effectors,
                 const BodyJoint (&jointRows)[J], const BodyEffector (&effectorRows)[E],
                 const std::string& prefix, double sign, double h) {
  for (const BodyJoint& row : jointRows) joints.push_back(bodyJoint(row, prefix, sign, h));
  for (const BodyEffector& row : effectorRows)
    effectors.push_back(effectorAt(prefix + row.name, prefix + row.joint, scaled(row.point, h)));
}

// Segment masses and centres of mass: de Leva, "Adjustments to Zatsiorsky-Seluyanov's segment
// inertia parameters", J. Biomechanics 29(9):1223-1230, 1996, Table 4 (males). Masses are fractions
// of body mass; a centre of mass lies at a fraction of the segment from its proximal end (the
// first endpoint), applied to this preset's segment lengths. The trunk's three parts are split at
// de Leva's landmarks scaled to the stature (his male lengths over 1741 mm: lower trunk 145.7 mm
// above the hip centres, middle trunk 215.5 mm, upper trunk 242.1 mm), which puts omphalion at
// 0.614 H, xiphion at 0.737 H and cervicale at 0.876 H above the floor. Fractions sum to 1.
struct Segment {
  const char* joint;  // body it rides on (`<side>_` prefixed for limbs)
  double massFraction;
  double height;   // centre of mass above the joint (negative below), fraction of H
  double forward;  // toward +z, fraction of H
};
constexpr double kOmphalion = 0.614, kXiphion = 0.737, kCervicale = 0.876;
constexpr double kHandLength = 86.2 / 1741.0, kFootLength = 0.152, kHeelBack = kFootLength - kToeReach;
// Centre of mass of the lower trunk (61.15 % from omphalion toward the hip centres), middle trunk
// (45.02 % from xiphion toward omphalion), upper trunk (50.66 % from cervicale toward xiphion) and
// head with neck (59.76 % from the vertex toward cervicale, here the neck joint at 0.84 H).
constexpr double kLowerTrunkCom = kOmphalion - 0.6115 * (kOmphalion - (kPelvisHeight - kHipDrop));
constexpr double kMiddleTrunkCom = kXiphion - 0.4502 * (kXiphion - kOmphalion);
constexpr double kUpperTrunkCom = kCervicale - 0.5066 * (kCervicale - kXiphion);
constexpr double kHeadCom = 1.0 - 0.5976 * (1.0 - (kPelvisHeight + kLowerSpine + kMidSpine + kChest + kNeck));
constexpr double kSpineMidHeight = kPelvisHeight + kLowerSpine + kMidSpine;
constexpr double kSkullHeight = kPelvisHeight + kLowerSpine + kMidSpine + kChest + kNeck + kSkull;
constexpr Segment kTrunk[] = {
    {"root", 0.1117, kLowerTrunkCom - kPelvisHeight, 0.0},
    {"spine_mid", 0.1633, kMiddleTrunkCom - kSpineMidHeight, 0.0},
    {"chest", 0.1596, kUpperTrunkCom - (kSpineMidHeight + kChest), 0.0},
    {"head", 0.0694, kHeadCom - kSkullHeight, 0.0},
};
// Per side: upper arm 57.72 % from the shoulder, forearm 45.74 % from the elbow, hand 79.00 % of
// wrist-to-third-metacarpale, thigh 40.95 % from the hip, shank 44.59 % from the knee, foot
// 44.15 % from the heel toward the toe tip (its height, which de Leva does not give, taken halfway
// between the ankle and the sole; the heel 0.152 H - the toe reach behind the ankle).
constexpr Segment kLimb[] = {
    {"shoulder", 0.0271, -0.5772 * kUpperArm, 0.0},
    {"elbow", 0.0162, -0.4574 * kForearm, 0.0},
    {"wrist_deviation", 0.0061, -0.79 * kHandLength, 0.0},
    {"hip", 0.1416, -0.4095 * kThigh, 0.0},
    {"knee", 0.0433, -0.4459 * kShank, 0.0},
    {"ankle_inversion", 0.0137, -0.5 * kAnkleHeight, -kHeelBack + 0.4415 * kFootLength},
};

void setSegment(std::vector<JointSpec>& joints, const std::string& name, const Segment& segment, double h,
                double mass) {
  for (JointSpec& joint : joints) {
    if (joint.name != name) continue;
    joint.mass = segment.massFraction * mass;
    joint.centerOfMass = Eigen::Vector3d(0.0, segment.height * h, segment.forward * h);
  }
}

void assignSegmentMasses(std::vector<JointSpec>& joints, double h, double mass) {
  for (const Segment& segment : kTrunk) setSegment(joints, segment.joint, segment, h, mass);
  for (const char* side : {"left_", "right_"})
    for (const Segment& segment : kLimb)
      setSegment(joints, side + std::string(segment.joint), segment, h, mass);
}

bool flipsWhenMirrored(const std::string& dof) {
  const auto endsWith = [&](const char* suffix) {
    const std::string s(suffix);
    return dof.size() >= s.size() && dof.compare(dof.size() - s.size(), s.size(), s) == 0;
  };
  return dof == "root.x" || endsWith(".ry") || endsWith(".rz");
}

std::string otherSide(const std::string& dof) {
  if (dof.rfind("left_", 0) == 0) return "right_" + dof.substr(5);
  if (dof.rfind("right_", 0) == 0) return "left_" + dof.substr(6);
  return dof;
}

// Builds one example pose from the rest pose, with limb values written in the left-side
// convention so a pose reads anatomically.
class PoseEditor {
 public:
  explicit PoseEditor(const Skeleton& skeleton) : skeleton_(skeleton), pose_(skeleton.restPose()) {}

  // Sets the DOF with this full name. Names are taken as `const char*`: the example poses below make
  // some 80 of these calls, and a std::string argument would be built at each of them.
  PoseEditor& set(const char* dof, double value) { return setNamed(dof, value); }
  // Sets `<side>_<dof>`; `value` uses the left-side sign, converted for the right.
  PoseEditor& limb(const char* side, const char* dof, double value) {
    const std::string name = std::string(side) + "_" + dof;
    return setNamed(name, std::strcmp(side, "right") == 0 && flipsWhenMirrored(name) ? -value : value);
  }
  // Sets the same anatomical value on both sides.
  PoseEditor& both(const char* dof, double value) {
    return limb("left", dof, value).limb("right", dof, value);
  }

  const Eigen::VectorXd& pose() const { return pose_; }

 private:
  PoseEditor& setNamed(const std::string& dof, double value) {
    pose_[skeleton_.dofIndex(dof, "skeleton")] = value;
    return *this;
  }

  const Skeleton& skeleton_;
  Eigen::VectorXd pose_;
};

// The pose reflected through the body's sagittal plane (left and right swapped).
Eigen::VectorXd mirrorPose(const Skeleton& skeleton, const Eigen::VectorXd& pose) {
  Eigen::VectorXd mirrored(pose.size());
  for (int i = 0; i < skeleton.dofCount(); ++i) {
    const std::string& name = skeleton.dofNames()[static_cast<size_t>(i)];
    const double value = pose[skeleton.dofIndex(otherSide(name), "skeleton")];
    mirrored[i] = flipsWhenMirrored(name) ? -value : value;
  }
  return mirrored;
}

// Shifts the root vertically so the lowest sole or toe point is on the floor (y = 0). The root
// translation is expressed in the world frame, so this moves every point by the same amount.
Eigen::VectorXd grounded(const Skeleton& skeleton, Eigen::VectorXd pose) {
  const KinematicState state = forwardKinematics(skeleton, pose);
  double lowest = kInf;
  for (const char* name : {"left_foot", "right_foot", "left_toes", "right_toes"}) {
    const int e = skeleton.effectorIndex(name, "skeleton");
    lowest = std::min(lowest, state.effectors[static_cast<size_t>(e)].translation.y());
  }
  pose[skeleton.dofIndex("root.y", "skeleton")] -= lowest;
  return pose;
}

}  // namespace

Skeleton humanoid(const HumanoidOptions& options) {
  detail::requirePositive(options.height, "height");
  detail::requirePositive(options.mass, "mass");
  const double h = options.height;
  std::vector<JointSpec> joints;
  std::vector<EffectorSpec> effectors;
  JointSpec root;
  root.name = "root";
  root.type = JointType::Free;
  root.dofs = {DofSpec{"root.x", 0.0, -kInf, kInf}, DofSpec{"root.y", kPelvisHeight * h, -kInf, kInf},
               DofSpec{"root.z", 0.0, -kInf, kInf}, DofSpec{"root.rx", 0.0, -kPi, kPi},
               DofSpec{"root.ry", 0.0, -kPi, kPi},  DofSpec{"root.rz", 0.0, -kPi, kPi}};
  joints.push_back(root);
  addBodyPart(joints, effectors, kTrunkJoints, kTrunkEffectors, "", 1.0, h);
  addBodyPart(joints, effectors, kLimbJoints, kLimbEffectors, "left_", 1.0, h);
  addBodyPart(joints, effectors, kLimbJoints, kLimbEffectors, "right_", -1.0, h);
  assignSegmentMasses(joints, h, options.mass);
  return Skeleton(std::move(joints), std::move(effectors), "humanoid");
}

std::vector<Eigen::VectorXd> humanoidExamplePoses(const Skeleton& skeleton) {
  std::vector<Eigen::VectorXd> poses;
  const auto add = [&](const PoseEditor& editor) { poses.push_back(grounded(skeleton, editor.pose())); };

  // Standing relaxed: arms at the sides, soft elbows and knees, feet flat.
  add(PoseEditor(skeleton)
          .both("shoulder.rz", 0.12)
          .both("elbow.flexion", 0.15)
          .both("knee.flexion", 0.03)
          .both("ankle.flexion", 0.03));

  // Walking, left heel strike: left leg forward, right leg pushing off, arms swinging opposite,
  // chest counter-rotating toward the forward arm.
  PoseEditor walk(skeleton);
  walk.limb("left", "hip.rx", -0.45)
      .limb("left", "knee.flexion", 0.1)
      .limb("right", "hip.rx", 0.3)
      .limb("right", "knee.flexion", 0.35)
      .limb("right", "ankle.flexion", -0.2)
      .both("shoulder.rz", 0.12)
      .limb("left", "shoulder.rx", 0.35)
      .limb("right", "shoulder.rx", -0.35)
      .limb("left", "elbow.flexion", 0.3)
      .limb("right", "elbow.flexion", 0.45)
      .set("chest.ry", 0.1);
  add(walk);
  // The other step is its mirror image.
  poses.push_back(grounded(skeleton, mirrorPose(skeleton, walk.pose())));

  // Reaching forward with the right hand, bending the trunk and hips a little into the reach, feet flat.
  add(PoseEditor(skeleton)
          .limb("right", "shoulder.rx", -1.45)
          .limb("right", "shoulder.rz", 0.1)
          .limb("right", "elbow.flexion", 0.15)
          .limb("right", "wrist.flexion", -0.2)
          .limb("left", "shoulder.rz", 0.12)
          .limb("left", "elbow.flexion", 0.2)
          .set("spine_lower.rx", 0.15)
          .set("spine_mid.rx", 0.12)
          .set("chest.rx", 0.08)
          .set("chest.ry", 0.15)
          .both("hip.rx", -0.1)
          .both("ankle.flexion", -0.1));

  // Both arms raised overhead, looking up.
  add(PoseEditor(skeleton)
          .both("clavicle.rz", 0.35)
          .both("shoulder.rz", 2.5)
          .both("elbow.flexion", 0.15)
          .set("neck.rx", -0.25));

  // Crouching on flat feet (ankle dorsiflexion = knee flexion - hip flexion), knees apart,
  // arms forward for balance, looking ahead.
  add(PoseEditor(skeleton)
          .both("hip.rx", -1.6)
          .both("hip.rz", 0.2)
          .both("hip.ry", 0.2)
          .both("knee.flexion", 2.0)
          .both("ankle.flexion", 0.4)
          .set("spine_lower.rx", 0.3)
          .set("spine_mid.rx", 0.2)
          .set("chest.rx", 0.1)
          .set("neck.rx", -0.4)
          .both("shoulder.rx", -1.1)
          .both("shoulder.rz", 0.15)
          .both("elbow.flexion", 0.5));

  // Sitting on a chair of knee height, hands resting on the thighs, palms down.
  add(PoseEditor(skeleton)
          .both("hip.rx", -1.5)
          .both("hip.rz", 0.1)
          .both("knee.flexion", 1.5)
          .set("spine_lower.rx", 0.1)
          .both("shoulder.rx", -0.35)
          .both("shoulder.rz", 0.1)
          .both("elbow.flexion", 1.2)
          .both("forearm.twist", -0.8));

  // Waving with the right hand raised above the shoulder, head turned toward it.
  add(PoseEditor(skeleton)
          .limb("right", "clavicle.rz", 0.25)
          .limb("right", "shoulder.rx", -2.1)
          .limb("right", "shoulder.rz", 0.5)
          .limb("right", "elbow.flexion", 0.7)
          .limb("right", "wrist.deviation", 0.2)
          .limb("left", "shoulder.rz", 0.12)
          .limb("left", "elbow.flexion", 0.15)
          .set("neck.ry", -0.3));

  // Looking back over the left shoulder: twist spread over the spine and neck.
  add(PoseEditor(skeleton)
          .set("spine_lower.ry", 0.1)
          .set("spine_mid.ry", 0.2)
          .set("chest.ry", 0.2)
          .set("neck.ry", 0.7)
          .set("head.rz", 0.1)
          .both("shoulder.rz", 0.2)
          .both("elbow.flexion", 0.3));
  return poses;
}

PosePrior humanoidExamplePrior(const Skeleton& skeleton) {
  return PosePrior::fit(humanoidExamplePoses(skeleton));
}

}  // namespace articulate
