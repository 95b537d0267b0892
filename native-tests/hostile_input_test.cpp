// Hostile input: one table of malformed, non-finite, huge, mistyped, cyclic and very deep inputs
// to every entry point that takes outside data (skeleton, pose and clip JSON, skeleton specs, IK
// targets, initial poses, options). Each must throw articulate::Error naming the exact field and
// nothing else, and a correct solve must still work afterwards. Crash inputs found by the fuzzers
// (fuzz/) are kept here too.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "articulate/animation/animation.h"
#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "articulate/formats/urdf.h"
#include "articulate/limits.h"
#include "articulate/presets/presets.h"
#include "articulate/problems/ik.h"

namespace articulate {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A skeleton document around the given joints and effectors arrays.
std::string skeletonDoc(const std::string& joints, const std::string& effectors = "[]") {
  return R"({"format": "articulate-skeleton", "version": 1, "joints": )" + joints + R"(, "effectors": )" +
         effectors + "}";
}

// One revolute joint `a` whose offset, axis and DOF fields can be replaced one at a time.
std::string jointA(const std::string& translation = "[0, 0, 0]", const std::string& axis = "[0, 0, 1]",
                   const std::string& dof = R"({"name": "q0", "rest": 0, "lower": -1, "upper": 1})",
                   const std::string& rotation = "[1, 0, 0, 0]") {
  return R"({"name": "a", "type": "revolute", "offset": {"translation": )" + translation +
         R"(, "rotation": )" + rotation + R"(}, "axis": )" + axis + R"(, "dofs": [)" + dof + "]}";
}

std::string oneJoint(const std::string& joint, const std::string& effectors = "[]") {
  return skeletonDoc("[" + joint + "]", effectors);
}

// `count` fixed joints j0 <- j1 <- ... in one chain; the last one's parent is `lastParent`.
std::string deepChain(int count, const std::string& lastParent) {
  std::string joints = "[";
  for (int i = 0; i < count; ++i) {
    const std::string parent = i == 0           ? std::string()
                               : i + 1 == count ? lastParent
                                                : "j" + std::to_string(i - 1);
    joints += (i ? ", " : "") + std::string(R"({"name": "j)") + std::to_string(i) + R"(", "type": "fixed")" +
              (parent.empty() ? "" : R"(, "parent": ")" + parent + "\"") + "}";
  }
  return skeletonDoc(joints + "]");
}

// `count` fixed joints in one cycle: j0's parent is the last joint.
std::string deepCycle(int count) {
  std::string joints = "[";
  for (int i = 0; i < count; ++i)
    joints += (i ? ", " : "") + std::string(R"({"name": "j)") + std::to_string(i) +
              R"(", "type": "fixed", "parent": "j)" + std::to_string((i + count - 1) % count) + "\"}";
  return skeletonDoc(joints + "]");
}

// A URDF robot with links a, b and one revolute joint j whose body is `inner` (the limit comes last,
// so an `inner` limit wins).
std::string urdfJoint(const std::string& inner) {
  return "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent "
         "link=\"a\"/><child link=\"b\"/>" +
         inner + "<limit lower=\"-1\" upper=\"1\"/></joint></robot>";
}

// One valid planar revolute joint `root` with effector `tip`, for Skeleton-constructor cases.
std::vector<JointSpec> specJoints() {
  JointSpec joint;
  joint.name = "root";
  joint.type = JointType::Revolute;
  joint.offset.translation = Eigen::Vector3d(0, 0, 0);
  joint.dofs = {DofSpec{"q", 0.0, -1.0, 1.0}};
  return {joint};
}
std::vector<EffectorSpec> specEffectors() {
  EffectorSpec effector;
  effector.name = "tip";
  effector.joint = "root";
  effector.point = Eigen::Vector3d(1, 0, 0);
  return {effector};
}
void buildSpec(const std::function<void(JointSpec&, EffectorSpec&)>& edit) {
  std::vector<JointSpec> joints = specJoints();
  std::vector<EffectorSpec> effectors = specEffectors();
  edit(joints[0], effectors[0]);
  const Skeleton skeleton(std::move(joints), std::move(effectors));
}

const char* const kClipHead = R"({"format": "articulate-clip", "version": 1, "name": "c", )";

TEST(HostileInput, EveryBadInputThrowsErrorNamingTheFieldAndASolveStillWorks) {
  const Skeleton armSkeleton = twoLinkArm();
  IkSolver arm(armSkeleton);
  const IkTarget good = IkTarget::atPosition(0, Eigen::Vector3d(1.2, 0.4, 0));
  auto solveWith = [&arm, &good](const std::function<void(IkTarget&, Eigen::VectorXd&, IkOptions&)>& edit) {
    return [&arm, &good, edit] {
      std::vector<IkTarget> targets{good};
      Eigen::VectorXd initial;
      IkOptions options;
      edit(targets[0], initial, options);
      arm.solve(targets, initial, options);
    };
  };
  auto target = [&solveWith](const std::function<void(IkTarget&)>& edit) {
    return solveWith([edit](IkTarget& t, Eigen::VectorXd&, IkOptions&) { edit(t); });
  };
  auto options = [&solveWith](const std::function<void(IkOptions&)>& edit) {
    return solveWith([edit](IkTarget&, Eigen::VectorXd&, IkOptions& o) { edit(o); });
  };
  auto initial = [&solveWith](Eigen::VectorXd value) {
    return solveWith([value](IkTarget&, Eigen::VectorXd& i, IkOptions&) { i = value; });
  };
  // Hard constraints (constraints.h): the last of `count` constraints edited.
  auto constraint = [&arm, &good](const std::function<void(IkConstraint&)>& edit, size_t count = 1) {
    return [&arm, &good, edit, count] {
      std::vector<IkConstraint> constraints(count,
                                            IkConstraint::halfSpace(0, Eigen::Vector3d::UnitY(), -5.0));
      edit(constraints.back());
      arm.solve({good}, constraints, Eigen::VectorXd(), IkOptions{});
    };
  };
  auto skeletonJson = [](std::string text) { return [text] { skeletonFromJson(text); }; };
  auto poseJson = [&armSkeleton](std::string text) {
    return [text, &armSkeleton] { poseFromJson(text, armSkeleton); };
  };
  auto clipJson = [&armSkeleton](std::string text) {
    return [text, &armSkeleton] { clipFromJson(kClipHead + text + "}", armSkeleton); };
  };

  // Nested arrays 100000 deep: the parser must stop at limits::kMaxJsonDepth before building them
  // (and neither recurse nor spend quadratic memory on paths). The error names the array that
  // would open level kMaxJsonDepth + 1: "joints" is level 2, so that array is its element
  // [0][0]...[0] with kMaxJsonDepth - 1 indices.
  const int kDeep = 100000;
  const std::string deepArrays = skeletonDoc(std::string(kDeep, '[') + std::string(kDeep, ']'));
  std::string tooDeepPath = "joints";
  for (int i = 0; i + 1 < limits::kMaxJsonDepth; ++i) tooDeepPath += "[0]";
  // A duplicate key as deep as the limit allows, whose path the error must spell out.
  const int kAllowedArrays = limits::kMaxJsonDepth - 2;  // plus the root and the innermost object
  std::string deepPath = "joints";
  for (int i = 0; i < kAllowedArrays; ++i) deepPath += "[0]";
  const std::string deepDuplicate =
      skeletonDoc(std::string(static_cast<size_t>(kAllowedArrays), '[') + R"({"k": 1, "k": 2})" +
                  std::string(static_cast<size_t>(kAllowedArrays), ']'));
  // One byte over limits::kMaxJsonBytes: rejected before parsing.
  const std::string tooLong = oneJoint(jointA()) + std::string(limits::kMaxJsonBytes, ' ');
  // 8 MB of name followed by a misspelt field.
  const std::string oversized = R"({"format": "articulate-skeleton", "version": 1, "name": ")" +
                                std::string(8 << 20, 'x') + R"(", "joints": [)" + jointA() +
                                R"(], "effectorz": []})";

  struct Case {
    const char* description;
    std::function<void()> call;
    std::string field;
  };
  const std::vector<Case> cases = {
      // Skeleton JSON: numbers that overflow a double (JSON has no NaN or infinity literal).
      {"translation x overflows", skeletonJson(oneJoint(jointA("[1e999, 0, 0]"))),
       "joints[0].offset.translation[0]"},
      {"translation z -overflows", skeletonJson(oneJoint(jointA("[0, 0, -1e999]"))),
       "joints[0].offset.translation[2]"},
      {"rotation w overflows",
       skeletonJson(oneJoint(jointA("[0, 0, 0]", "[0, 0, 1]", R"({"name": "q0"})", "[1e999, 0, 0, 0]"))),
       "joints[0].offset.rotation[0]"},
      {"offset angle overflows",
       skeletonJson(oneJoint(R"({"name": "a", "type": "fixed", "offset": {"angle": -1e400}})")),
       "joints[0].offset.angle"},
      {"axis y overflows", skeletonJson(oneJoint(jointA("[0, 0, 0]", "[0, 1e999, 0]"))), "joints[0].axis[1]"},
      {"rest overflows", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"rest": 1e999})"))),
       "joints[0].dofs[0].rest"},
      {"lower overflows", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"lower": -1e999})"))),
       "joints[0].dofs[0].lower"},
      {"upper overflows", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"upper": 1e999})"))),
       "joints[0].dofs[0].upper"},
      {"effector point overflows",
       skeletonJson(oneJoint(jointA(), R"([{"name": "tip", "joint": "a", "point": [1e999, 0]}])")),
       "effectors[0].point[0]"},
      {"effector rotation overflows",
       skeletonJson(oneJoint(jointA(), R"([{"name": "tip", "joint": "a", "rotation": [1, 0, 0, 1e999]}])")),
       "effectors[0].rotation[3]"},
      {"version overflows",
       skeletonJson(R"({"format": "articulate-skeleton", "version": 1e999, "joints": []})"), "version"},
      {"NaN literal", skeletonJson(oneJoint(jointA("[NaN, 0, 0]"))), "json"},
      {"Infinity literal", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"upper": Infinity})"))),
       "json"},
      // Huge and tiny values that parse but make no sense.
      {"zero axis", skeletonJson(oneJoint(jointA("[0, 0, 0]", "[0, 0, 0]"))), "joints[0].axis"},
      {"huge axis", skeletonJson(oneJoint(jointA("[0, 0, 0]", "[1e300, 0, 0]"))), "joints[0].axis"},
      {"tiny axis", skeletonJson(oneJoint(jointA("[0, 0, 0]", "[1e-300, 0, 0]"))), "joints[0].axis"},
      {"huge rotation",
       skeletonJson(oneJoint(jointA("[0, 0, 0]", "[0, 0, 1]", R"({"name": "q0"})", "[1e200, 0, 0, 0]"))),
       "joints[0].offset.rotation"},
      {"lower above upper",
       skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"lower": 2, "upper": 1})"))),
       "joints[0].dofs[0].lower"},
      {"rest outside the limits",
       skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"rest": 1e300, "upper": 1})"))),
       "joints[0].dofs[0].rest"},
      // Wrong lengths.
      {"translation of one number", skeletonJson(oneJoint(jointA("[1]"))), "joints[0].offset.translation"},
      {"translation of four numbers", skeletonJson(oneJoint(jointA("[1, 2, 3, 4]"))),
       "joints[0].offset.translation"},
      {"rotation of three numbers",
       skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"name": "q0"})", "[1, 0, 0]"))),
       "joints[0].offset.rotation"},
      {"two DOFs on a revolute joint",
       skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"name": "p"}, {"name": "q"})"))),
       "joints[0].dofs"},
      {"no joints", skeletonJson(skeletonDoc("[]")), "joints"},
      // Unknown names.
      {"unknown joint type", skeletonJson(oneJoint(R"({"name": "a", "type": "hinge"})")), "joints[0].type"},
      {"misspelt DOF field", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"lowr": -1})"))),
       "joints[0].dofs[0].lowr"},
      {"unknown parent",
       skeletonJson(skeletonDoc("[" + jointA() + R"(, {"name": "b", "parent": "zz", "type": "fixed"}])")),
       "joints[1].parent"},
      {"effector on an unknown joint",
       skeletonJson(oneJoint(jointA(), R"([{"name": "tip", "joint": "hand"}])")), "effectors[0].joint"},
      {"wrong format", skeletonJson(R"({"format": "articulate-pose", "version": 1, "joints": []})"),
       "format"},
      {"future version", skeletonJson(R"({"format": "articulate-skeleton", "version": 2, "joints": []})"),
       "version"},
      // Cycles and duplicates.
      {"self parent", skeletonJson(oneJoint(R"({"name": "a", "parent": "a", "type": "fixed"})")),
       "joints[0].parent"},
      {"two-joint cycle",
       skeletonJson(skeletonDoc(
           R"([{"name": "a", "parent": "b", "type": "fixed"}, {"name": "b", "parent": "a", "type": "fixed"}])")),
       "joints[0].parent"},
      {"duplicate joint name", skeletonJson(skeletonDoc("[" + jointA() + ", " + jointA() + "]")),
       "joints[1].name"},
      {"duplicate DOF name",
       skeletonJson(
           skeletonDoc("[" + jointA() + R"(, {"name": "b", "type": "revolute", "dofs": [{"name": "q0"}]}])")),
       "joints[1].dofs[0].name"},
      {"duplicate effector name",
       skeletonJson(oneJoint(jointA(), R"([{"name": "e", "joint": "a"}, {"name": "e", "joint": "a"}])")),
       "effectors[1].name"},
      {"duplicate JSON key", skeletonJson(oneJoint(R"({"name": "a", "type": "fixed", "name": "b"})")),
       "joints[0].name"},
      // Deep trees and deep nesting.
      {"chain of kMaxJoints joints with an unknown parent at the bottom",
       skeletonJson(deepChain(limits::kMaxJoints, "nowhere")),
       "joints[" + std::to_string(limits::kMaxJoints - 1) + "].parent"},
      {"cycle of kMaxJoints joints", skeletonJson(deepCycle(limits::kMaxJoints)), "joints[0].parent"},
      {"kMaxJoints + 1 joints", skeletonJson(deepChain(limits::kMaxJoints + 1, "j0")), "joints"},
      {"100000-deep nested arrays", skeletonJson(deepArrays), tooDeepPath},
      {"duplicate key as deep as allowed", skeletonJson(deepDuplicate), deepPath + ".k"},
      // Truncated, oversized and mistyped documents.
      {"empty text", skeletonJson(""), "json"},
      {"truncated document", skeletonJson(oneJoint(jointA()).substr(0, 60)), "json"},
      {"trailing garbage", skeletonJson(oneJoint(jointA()) + " }"), "json"},
      {"8 MB name then a misspelt field", skeletonJson(oversized), "effectorz"},
      {"document one byte over kMaxJsonBytes", skeletonJson(tooLong), "json"},
      {"document is an array", skeletonJson("[1, 2]"), "json"},
      {"joints is an object", skeletonJson(skeletonDoc("{}")), "joints"},
      {"joint name is a number", skeletonJson(oneJoint(R"({"name": 5, "type": "fixed"})")), "joints[0].name"},
      {"translation is a string", skeletonJson(oneJoint(jointA(R"("up")"))), "joints[0].offset.translation"},
      {"rest is a string", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"rest": "0"})"))),
       "joints[0].dofs[0].rest"},
      {"lower is a boolean", skeletonJson(oneJoint(jointA("[0, 0]", "[0, 0, 1]", R"({"lower": true})"))),
       "joints[0].dofs[0].lower"},
      {"version is a string",
       skeletonJson(R"({"format": "articulate-skeleton", "version": "1", "joints": []})"), "version"},
      {"effectors is a number", skeletonJson(oneJoint(jointA(), "7")), "effectors"},
      {"parent is an array",
       skeletonJson(skeletonDoc("[" + jointA() + R"(, {"name": "b", "parent": ["a"], "type": "fixed"}])")),
       "joints[1].parent"},
      // Skeleton specs built in code, where NaN and infinities can be given directly.
      {"spec translation NaN",
       [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.offset.translation.x() = kNan; }); },
       "joints[0].offset.translation[0]"},
      {"spec rotation w NaN",
       [] {
         buildSpec(
             [](JointSpec& j, EffectorSpec&) { j.offset.rotation = Eigen::Quaterniond(kNan, 0, 0, 0); });
       },
       "joints[0].offset.rotation[3]"},
      {"spec axis z infinite",
       [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.axis = Eigen::Vector3d(0, 0, kInf); }); },
       "joints[0].axis[2]"},
      {"spec lower NaN", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.dofs[0].lower = kNan; }); },
       "joints[0].dofs[0].lower"},
      {"spec lower +infinity", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.dofs[0].lower = kInf; }); },
       "joints[0].dofs[0].lower"},
      {"spec upper NaN", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.dofs[0].upper = kNan; }); },
       "joints[0].dofs[0].upper"},
      {"spec upper -infinity",
       [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.dofs[0].upper = -kInf; }); },
       "joints[0].dofs[0].upper"},
      {"spec rest NaN", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.dofs[0].rest = kNan; }); },
       "joints[0].dofs[0].rest"},
      {"spec rest infinite", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.dofs[0].rest = -kInf; }); },
       "joints[0].dofs[0].rest"},
      {"spec effector point NaN", [] { buildSpec([](JointSpec&, EffectorSpec& e) { e.point.y() = kNan; }); },
       "effectors[0].point[1]"},
      {"spec effector rotation infinite",
       [] { buildSpec([](JointSpec&, EffectorSpec& e) { e.rotation = Eigen::Quaterniond(1, kInf, 0, 0); }); },
       "effectors[0].rotation[0]"},
      {"spec empty joint name", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.name.clear(); }); },
       "joints[0].name"},
      // IK targets.
      {"target x NaN", target([](IkTarget& t) { t.position.x() = kNan; }), "targets[0].position[0]"},
      {"target y infinite", target([](IkTarget& t) { t.position.y() = kInf; }), "targets[0].position[1]"},
      {"com target with an orientation",
       target([](IkTarget& t) { t.centerOfMass = t.constrainOrientation = true; }),
       "targets[0].constrainOrientation"},
      {"com target up along z in 2D", target([](IkTarget& t) {
         t.centerOfMass = true;
         t.up = Eigen::Vector3d::UnitZ();
       }),
       "targets[0].up"},
      {"com target up NaN", target([](IkTarget& t) {
         t.centerOfMass = true;
         t.up.x() = kNan;
       }),
       "targets[0].up[0]"},
      {"com target position infinite", target([](IkTarget& t) {
         t.centerOfMass = true;
         t.position.y() = kInf;
       }),
       "targets[0].position[1]"},
      {"target weight NaN", target([](IkTarget& t) { t.weight = kNan; }), "targets[0].weight"},
      {"target weight -infinity", target([](IkTarget& t) { t.weight = -kInf; }), "targets[0].weight"},
      {"target weight negative", target([](IkTarget& t) { t.weight = -1e-300; }), "targets[0].weight"},
      {"target orientation weight infinite", target([](IkTarget& t) { t.orientationWeight = kInf; }),
       "targets[0].orientationWeight"},
      // Look-at targets (the arm is 2D: its look-at axis needs an x-y part).
      {"look-at point NaN", target([](IkTarget& t) { t.constrainLookAt = true; t.lookAtAxis = Eigen::Vector3d::UnitX(); t.lookAtPoint.y() = kNan; }),
       "targets[0].lookAtPoint[1]"},
      {"look-at axis zero", target([](IkTarget& t) { t.constrainLookAt = true; t.lookAtAxis.setZero(); }),
       "targets[0].lookAtAxis"},
      {"look-at axis along z in 2D", target([](IkTarget& t) { t.constrainLookAt = true; }), "targets[0].lookAtAxis"},
      {"look-at axis infinite", target([](IkTarget& t) { t.constrainLookAt = true; t.lookAtAxis.x() = kInf; }),
       "targets[0].lookAtAxis[0]"},
      {"look-at weight NaN", target([](IkTarget& t) { t.lookAtWeight = kNan; }), "targets[0].lookAtWeight"},
      // Swing-twist limits.
      {"swing-twist swing zero", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 1, 0], "swing": [0, 1], "twist": [-1, 1]}}]})"),
       "joints[0].swingTwist.swing[0]"},
      {"swing-twist swing above pi", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 1, 0], "swing": [1, 4], "twist": [-1, 1]}}]})"),
       "joints[0].swingTwist.swing[1]"},
      {"swing-twist swing overflows", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 1, 0], "swing": [1e999, 1], "twist": [-1, 1]}}]})"),
       "joints[0].swingTwist.swing[0]"},
      {"swing-twist twist reversed", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 1, 0], "swing": [1, 1], "twist": [1, -1]}}]})"),
       "joints[0].swingTwist.twist"},
      {"swing-twist twist beyond pi", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 1, 0], "swing": [1, 1], "twist": [-1, 4]}}]})"),
       "joints[0].swingTwist.twist[1]"},
      {"swing-twist axis zero", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 0, 0], "swing": [1, 1], "twist": [-1, 1]}}]})"),
       "joints[0].swingTwist.axis"},
      {"swing-twist axis overflows", skeletonJson(R"({"format": "articulate-skeleton", "version": 1, "joints": [{"name": "b", "type": "ball", "swingTwist": {"axis": [0, 1e999, 0], "swing": [1, 1], "twist": [-1, 1]}}]})"),
       "joints[0].swingTwist.axis[1]"},
      {"swing-twist on a revolute joint",
       [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.swingTwist.enabled = true; }); }, "joints[0].swingTwist"},
      {"target orientation w NaN", target([](IkTarget& t) {
         t.constrainOrientation = true;
         t.orientation = Eigen::Quaterniond(kNan, 0, 0, 0);
       }),
       "targets[0].orientation[3]"},
      {"target orientation huge", target([](IkTarget& t) {
         t.constrainOrientation = true;
         t.orientation = Eigen::Quaterniond(1e300, 0, 0, 0);
       }),
       "targets[0].orientation"},
      {"target effector -1", target([](IkTarget& t) { t.effector = -1; }), "targets[0].effector"},
      {"target effector past the end", target([](IkTarget& t) { t.effector = 1; }), "targets[0].effector"},
      {"second target z NaN",
       [&arm, &good] {
         IkTarget bad = good;
         bad.position.z() = kNan;
         arm.solve({good, bad}, Eigen::VectorXd(), IkOptions{});
       },
       "targets[1].position[2]"},
      // Initial poses.
      {"initial too short", initial(Eigen::VectorXd::Zero(1)), "initial"},
      {"initial too long", initial(Eigen::VectorXd::Zero(3)), "initial"},
      {"initial NaN", initial(Eigen::Vector2d(0, kNan)), "initial[1]"},
      {"initial infinite", initial(Eigen::Vector2d(-kInf, 0)), "initial[0]"},
      // Options.
      {"maxIterations 0", options([](IkOptions& o) { o.maxIterations = 0; }), "options.maxIterations"},
      {"maxIterations INT_MIN",
       options([](IkOptions& o) { o.maxIterations = std::numeric_limits<int>::min(); }),
       "options.maxIterations"},
      {"stepSize NaN", options([](IkOptions& o) { o.stepSize = kNan; }), "options.stepSize"},
      {"stepSize infinite", options([](IkOptions& o) { o.stepSize = kInf; }), "options.stepSize"},
      {"stepSize huge", options([](IkOptions& o) { o.stepSize = 1e300; }), "options.stepSize"},
      {"stepSize 0", options([](IkOptions& o) { o.stepSize = 0; }), "options.stepSize"},
      {"tolerance NaN", options([](IkOptions& o) { o.tolerance = kNan; }), "options.tolerance"},
      {"tolerance 0", options([](IkOptions& o) { o.tolerance = 0; }), "options.tolerance"},
      {"stepTolerance infinite", options([](IkOptions& o) { o.stepTolerance = kInf; }),
       "options.stepTolerance"},
      {"regularization NaN", options([](IkOptions& o) { o.regularization = kNan; }),
       "options.regularization"},
      {"regularization -infinity", options([](IkOptions& o) { o.regularization = -kInf; }),
       "options.regularization"},
      {"reference too long", options([](IkOptions& o) { o.reference = Eigen::VectorXd::Zero(5); }),
       "options.reference"},
      {"reference NaN", options([](IkOptions& o) { o.reference = Eigen::Vector2d(kNan, 0); }),
       "options.reference[0]"},
      {"limitWeight NaN", options([](IkOptions& o) { o.naturalness.limitWeight = kNan; }),
       "options.naturalness.limitWeight"},
      {"limitMargin 0", options([](IkOptions& o) { o.naturalness.limitMargin = 0; }),
       "options.naturalness.limitMargin"},
      {"priorWeight infinite", options([](IkOptions& o) { o.naturalness.priorWeight = kInf; }),
       "options.naturalness.priorWeight"},
      {"maxStepNorm NaN", options([](IkOptions& o) { o.maxStepNorm = kNan; }), "options.maxStepNorm"},
      {"maxStepNorm 0", options([](IkOptions& o) { o.maxStepNorm = 0; }), "options.maxStepNorm"},
      {"maxStepNorm negative", options([](IkOptions& o) { o.maxStepNorm = -1; }), "options.maxStepNorm"},
      {"maxSeconds NaN", options([](IkOptions& o) { o.maxSeconds = kNan; }), "options.maxSeconds"},
      {"maxSeconds 0", options([](IkOptions& o) { o.maxSeconds = 0; }), "options.maxSeconds"},
      {"maxSeconds -infinity", options([](IkOptions& o) { o.maxSeconds = -kInf; }), "options.maxSeconds"},
      {"restarts -1", options([](IkOptions& o) { o.restarts = -1; }), "options.restarts"},
      {"constraint normal zero", constraint([](IkConstraint& c) { c.normal.setZero(); }),
       "constraints[0].normal"},
      {"constraint normal NaN", constraint([](IkConstraint& c) { c.normal.x() = kNan; }),
       "constraints[0].normal"},
      {"constraint normal infinite", constraint([](IkConstraint& c) { c.normal.y() = kInf; }),
       "constraints[0].normal"},
      {"constraint normal out of the plane", constraint([](IkConstraint& c) { c.normal.z() = 1.0; }),
       "constraints[0].normal"},
      {"constraint offset NaN", constraint([](IkConstraint& c) { c.offset = kNan; }),
       "constraints[0].offset"},
      {"constraint offset infinite", constraint([](IkConstraint& c) { c.offset = -kInf; }),
       "constraints[0].offset"},
      {"constraint margin negative", constraint([](IkConstraint& c) { c.margin = -1e-300; }),
       "constraints[0].margin"},
      {"constraint margin overflows the offset", constraint([](IkConstraint& c) {
         c.offset = 1.7e308;
         c.margin = 1.7e308;
       }),
       "constraints[0].margin"},
      {"constraint effector out of range", constraint([](IkConstraint& c) { c.effector = 99; }, 2),
       "constraints[1].effector"},
      {"constraint effector negative", constraint([](IkConstraint& c) { c.effector = -1; }),
       "constraints[0].effector"},
      {"constraint joint out of range",
       constraint([](IkConstraint& c) { c = IkConstraint::linkHalfSpace(7, Eigen::Vector3d::UnitY(), 0.0); }),
       "constraints[0].joint"},
      {"constraint kind unknown",
       constraint([](IkConstraint& c) { c.kind = static_cast<IkConstraint::Kind>(9); }),
       "constraints[0].kind"},
      {"too many constraints", constraint([](IkConstraint&) {}, limits::kMaxConstraints + 1), "constraints"},
      {"restarts huge", options([](IkOptions& o) { o.restarts = std::numeric_limits<int>::max(); }),
       "options.restarts"},
      // Pose and clip JSON for the two-link arm.
      {"pose with an unknown DOF",
       poseJson(R"({"format": "articulate-pose", "version": 1, "dofs": {"nope": 1}})"), "dofs.nope"},
      {"pose value overflows",
       poseJson(R"({"format": "articulate-pose", "version": 1, "dofs": {"theta1": 1e999}})"), "dofs.theta1"},
      {"pose array too short", poseJson("[0]"), "dofs"},
      {"pose array with a string", poseJson(R"([0, "1"])"), "dofs[1]"},
      {"clip key time overflows", clipJson(R"("keys": [{"time": 1e999, "values": [0, 0]}])"), "keys[0].time"},
      {"clip key times not increasing",
       clipJson(R"("keys": [{"time": 1, "values": [0, 0]}, {"time": 1, "values": [0, 0]}])"), "keys[1].time"},
      {"clip values too short", clipJson(R"("keys": [{"time": 0, "values": [0]}])"), "keys[0].values"},
      {"clip unknown DOF", clipJson(R"("dofs": ["elbow"], "keys": [{"time": 0, "values": [0]}])"), "dofs[0]"},
      {"clip without keys", clipJson(R"("keys": [])"), "keys"},
      // URDF (issue 13): the field is an XPath-like location, 1-based.
      {"urdf truncated", [] { skeletonFromUrdf("<robot name=\"r\"><link name=\"a\"/><jo"); }, "xml"},
      {"urdf without robot", [] { skeletonFromUrdf("<?xml version=\"1.0\"?><robo/>"); }, "robot"},
      {"urdf huge number", [] { skeletonFromUrdf(urdfJoint("<origin xyz=\"1e999 0 0\"/>")); },
       "robot/joint[1]/origin@xyz"},
      {"urdf nan limit", [] { skeletonFromUrdf(urdfJoint("<limit lower=\"nan\" upper=\"1\"/>")); },
       "robot/joint[1]/limit@lower"},
      {"urdf hex number", [] { skeletonFromUrdf(urdfJoint("<axis xyz=\"0x1 0 0\"/>")); },
       "robot/joint[1]/axis@xyz"},
      {"urdf tiny axis", [] { skeletonFromUrdf(urdfJoint("<axis xyz=\"1e-300 0 0\"/>")); },
       "robot/joint[1]/axis@xyz"},
      {"urdf mimic of unknown", [] { skeletonFromUrdf(urdfJoint("<mimic joint=\"ghost\"/>")); },
       "robot/joint[1]/mimic@joint"},
      {"urdf mimic multiplier inf",
       [] { skeletonFromUrdf(urdfJoint("<mimic joint=\"j\" multiplier=\"inf\"/>")); },
       "robot/joint[1]/mimic@multiplier"},
      // Masses (issue 12): JSON, specs and URDF <inertial>.
      {"skeleton mass negative", skeletonJson(oneJoint(R"({"name": "a", "type": "fixed", "mass": -1})")),
       "joints[0].mass"},
      {"skeleton mass a string", skeletonJson(oneJoint(R"({"name": "a", "type": "fixed", "mass": "heavy"})")),
       "joints[0].mass"},
      {"skeleton mass overflows", skeletonJson(oneJoint(R"({"name": "a", "type": "fixed", "mass": 1e999})")),
       "joints[0].mass"},
      {"skeleton centre of mass too short",
       skeletonJson(oneJoint(R"({"name": "a", "type": "fixed", "centerOfMass": [1]})")),
       "joints[0].centerOfMass"},
      {"spec mass nan", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.mass = kNan; }); },
       "joints[0].mass"},
      {"spec mass -inf", [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.mass = -kInf; }); },
       "joints[0].mass"},
      {"spec centre of mass inf",
       [] { buildSpec([](JointSpec& j, EffectorSpec&) { j.centerOfMass = Eigen::Vector3d(0, kInf, 0); }); },
       "joints[0].centerOfMass[1]"},
      {"urdf negative mass",
       [] {
         skeletonFromUrdf(
             "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><mass value=\"-2\"/></inertial>"
             "</link><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child "
             "link=\"b\"/></joint></robot>");
       },
       "robot/link[2]/inertial/mass@value"},
      {"urdf nan mass",
       [] {
         skeletonFromUrdf(
             "<robot name=\"r\"><link name=\"a\"><inertial><mass value=\"nan\"/></inertial></link>"
             "</robot>");
       },
       "robot/link[1]/inertial/mass@value"},
      {"urdf inertial origin unparsable",
       [] {
         skeletonFromUrdf(
             "<robot name=\"r\"><link name=\"a\"><inertial><origin xyz=\"0 x 0\"/><mass "
             "value=\"1\"/></inertial></link></robot>");
       },
       "robot/link[1]/inertial/origin@xyz"},
      {"urdf too many elements",
       [] { skeletonFromUrdf("<robot>" + std::string(3 * limits::kMaxUrdfElements, '<')); }, "xml"},
      {"urdf oversized", [] { skeletonFromUrdf(std::string(limits::kMaxUrdfBytes + 1, ' ')); }, "xml"},
  };
  ASSERT_GE(cases.size(), 40u);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.description);
    bool threw = false;
    try {
      c.call();
    } catch (const Error& error) {
      threw = true;
      EXPECT_EQ(error.field(), c.field) << error.what();
    } catch (const std::exception& other) {
      threw = true;
      ADD_FAILURE() << "threw something other than articulate::Error: " << other.what();
    }
    EXPECT_TRUE(threw) << "no Error was thrown";
    // The solver that just rejected input must still solve: tip = (1.2, 0.4) within tolerance.
    const IkResult result = arm.solve({good}, Eigen::VectorXd(), IkOptions{});
    ASSERT_TRUE(result.reached);
    const double t1 = result.dofs[0], t2 = result.dofs[1];
    EXPECT_NEAR(std::cos(t1) + 0.8 * std::cos(t1 + t2), 1.2, 1e-5);
    EXPECT_NEAR(std::sin(t1) + 0.8 * std::sin(t1 + t2), 0.4, 1e-5);
  }
}

}  // namespace
}  // namespace articulate
