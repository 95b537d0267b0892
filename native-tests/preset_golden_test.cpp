// Every preset, bit for bit: each joint and effector field, the humanoid's example poses and prior,
// written as text with every double's bit pattern and compared against data/presets_golden.txt,
// which the presets' construction before they became data tables wrote. A preset that changes on
// purpose regenerates the file: ARTICULATE_WRITE_GOLDEN=1 ./articulate_tests --gtest_filter='PresetGolden.*'.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "articulate/presets/presets.h"
#include "articulate/problems/pose_prior.h"

namespace articulate {
namespace {

/// Writes values as hexadecimal bit patterns, so that -0 and every last bit count.
class Dump {
 public:
  Dump& text(const std::string& label, const std::string& value) {
    out_ << label << ' ' << value << '\n';
    return *this;
  }
  template <typename Derived>
  Dump& values(const std::string& label, const Eigen::DenseBase<Derived>& values) {
    out_ << label;
    for (Eigen::Index i = 0; i < values.size(); ++i) word(values.derived().data()[i]);
    out_ << '\n';
    return *this;
  }
  Dump& value(const std::string& label, double value) {
    out_ << label;
    word(value);
    out_ << '\n';
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  void word(double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    char hex[20];
    std::snprintf(hex, sizeof hex, " %016llx", static_cast<unsigned long long>(bits));
    out_ << hex;
  }
  std::ostringstream out_;
};

void dumpJoint(Dump& dump, const JointSpec& joint) {
  dump.text("joint", joint.name).text(" parent", joint.parent).text(" type", ToString(joint.type));
  dump.values(" offset.translation", joint.offset.translation)
      .values(" offset.rotation", joint.offset.rotation.coeffs());
  dump.values(" axis", joint.axis).value(" mass", joint.mass).values(" centerOfMass", joint.centerOfMass);
  for (const DofSpec& dof : joint.dofs)
    dump.text(" dof", dof.name)
        .value("  rest", dof.rest)
        .value("  lower", dof.lower)
        .value("  upper", dof.upper);
  dump.text(" mimic.joint", joint.mimic.joint).value(" mimic.multiplier", joint.mimic.multiplier);
  dump.value(" mimic.offset", joint.mimic.offset);
  const SwingTwistLimit& limit = joint.swingTwist;
  dump.text(" swingTwist.enabled", limit.enabled ? "true" : "false").values(" swingTwist.axis", limit.axis);
  dump.values(" swingTwist.swing", limit.swing).values(" swingTwist.center", limit.center);
  dump.values(" swingTwist.twist", limit.twist);
}

void dumpSkeleton(Dump& dump, const std::string& label, const Skeleton& skeleton) {
  dump.text("skeleton", label).text("name", skeleton.name());
  for (const JointSpec& joint : skeleton.joints()) dumpJoint(dump, joint);
  for (const EffectorSpec& effector : skeleton.effectors()) {
    dump.text("effector", effector.name).text(" joint", effector.joint).values(" point", effector.point);
    dump.values(" rotation", effector.rotation.coeffs());
  }
  dump.values("restPose", skeleton.restPose());
}

std::string dumpPresets() {
  Dump dump;
  for (const std::string& name : presetNames()) dumpSkeleton(dump, name, makePreset(name));
  dumpSkeleton(dump, "two-link 0.7 1.9", twoLinkArm({0.7, 1.9}));
  LampOptions lampOptions;
  lampOptions.l0 = 1.3;
  lampOptions.l1 = 0.45;
  lampOptions.l2 = 2.2;
  lampOptions.p0 = Eigen::Vector2d(0.3, -0.15);
  dumpSkeleton(dump, "lamp 1.3 0.45 2.2 (0.3 -0.15)", lamp(lampOptions));
  dumpSkeleton(dump, "humanoid 1.37 43.5", humanoid({1.37, 43.5}));
  dumpSkeleton(dump, "humanoid 2.05 101", makePreset("humanoid", {{"height", {2.05}}, {"mass", {101.0}}}));
  for (const double height : {1.75, 1.37}) {
    const Skeleton body = humanoid({height});
    for (const Eigen::VectorXd& pose : humanoidExamplePoses(body)) dump.values("examplePose", pose);
    const PosePrior prior = humanoidExamplePrior(body);
    dump.values("prior.mean", prior.mean).values("prior.whitening", prior.whitening);
  }
  dump.values("pandaReadyPose", pandaReadyPose());
  return dump.str();
}

const char* goldenPath() { return ARTICULATE_TEST_DATA_DIR "/presets_golden.txt"; }

TEST(PresetGolden, EveryPresetMatchesBitForBit) {
  const std::string actual = dumpPresets();
  if (std::getenv("ARTICULATE_WRITE_GOLDEN") != nullptr)
    std::ofstream(goldenPath(), std::ios::binary) << actual;
  std::ifstream file(goldenPath(), std::ios::binary);
  ASSERT_TRUE(file) << "missing " << goldenPath();
  std::stringstream expected;
  expected << file.rdbuf();
  // Line by line, so that a failure names the first field that differs.
  std::istringstream a(actual), e(expected.str());
  std::string actualLine, expectedLine;
  int line = 0;
  while (std::getline(e, expectedLine)) {
    ++line;
    ASSERT_TRUE(std::getline(a, actualLine)) << "line " << line << ": output ends early";
    ASSERT_EQ(actualLine, expectedLine) << "line " << line;
  }
  EXPECT_FALSE(std::getline(a, actualLine)) << "more output than the golden file after line " << line;
}

}  // namespace
}  // namespace articulate
