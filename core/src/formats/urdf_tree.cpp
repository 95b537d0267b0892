// The link tree of a URDF document -> Skeleton: one root, no link with two parents, no cycles.

#include <Eigen/Geometry>
#include <unordered_set>

#include "articulate/error.h"
#include "articulate/formats/io.h"
#include "articulate/formats/urdf.h"
#include "formats/urdf_common.h"

namespace articulate {

using detail::UrdfModel;

namespace {

// The joint whose child each link is, -1 for roots.
std::vector<int> parentJoints(const UrdfModel& model) {
  std::vector<int> parent(model.links.size(), -1);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const size_t child = static_cast<size_t>(model.childLink[j]);
    if (parent[child] >= 0)
      throw Error(model.jointPaths[j] + "/child@link",
                  "link '" + model.links[child] + "' already has the parent joint '" +
                      model.joints[static_cast<size_t>(parent[child])].name + "' (" +
                      model.jointPaths[static_cast<size_t>(parent[child])] +
                      "); a link has at most one parent");
    parent[child] = static_cast<int>(j);
  }
  return parent;
}

int rootLink(const UrdfModel& model, const std::vector<int>& parentJoint) {
  std::vector<size_t> roots;
  for (size_t l = 0; l < parentJoint.size(); ++l)
    if (parentJoint[l] < 0) roots.push_back(l);
  if (roots.empty())
    throw Error("robot", "has no root link: every link is the child of a joint, so the joints form a cycle");
  if (roots.size() > 1) {
    std::string names;
    for (size_t k = 0; k < roots.size() && k < 5; ++k)
      names += (k ? ", '" : "'") + model.links[roots[k]] + "'";
    throw Error("robot", "has " + std::to_string(roots.size()) + " root links (" + names +
                             (roots.size() > 5 ? ", ..." : "") +
                             "); URDF needs exactly one, connect the others with joints");
  }
  return static_cast<int>(roots[0]);
}

[[noreturn]] void throwJointCycle(const UrdfModel& model, const std::vector<int>& parentJoint,
                                  const std::vector<char>& reached) {
  size_t link = 0;
  while (reached[link]) ++link;
  // Walking up as many steps as there are links lands on the cycle the unreached link hangs on.
  for (size_t s = 0; s < model.links.size(); ++s)
    link = static_cast<size_t>(model.parentLink[static_cast<size_t>(parentJoint[link])]);
  const size_t first = static_cast<size_t>(parentJoint[link]);
  std::string path = "'" + model.joints[first].name + "'";
  for (size_t l = static_cast<size_t>(model.parentLink[first]); l != link;
       l = static_cast<size_t>(model.parentLink[static_cast<size_t>(parentJoint[l])]))
    path += " -> '" + model.joints[static_cast<size_t>(parentJoint[l])].name + "'";
  throw Error(model.jointPaths[first] + "/parent@link",
              "the joints form a cycle: " + path + " -> '" + model.joints[first].name + "'");
}

// Joint indices in breadth-first order from the root link, children in document order.
std::vector<size_t> jointOrder(const UrdfModel& model, int root, const std::vector<int>& parentJoint) {
  std::vector<std::vector<size_t>> childJoints(model.links.size());
  for (size_t j = 0; j < model.joints.size(); ++j)
    childJoints[static_cast<size_t>(model.parentLink[j])].push_back(j);
  std::vector<size_t> links{static_cast<size_t>(root)}, order;
  std::vector<char> reached(model.links.size(), 0);
  reached[static_cast<size_t>(root)] = 1;
  for (size_t head = 0; head < links.size(); ++head) {
    for (size_t j : childJoints[links[head]]) {
      order.push_back(j);
      links.push_back(static_cast<size_t>(model.childLink[j]));
      reached[links.back()] = 1;
    }
  }
  if (links.size() != model.links.size()) throwJointCycle(model, parentJoint, reached);
  return order;
}

// A skeleton field such as `joints[4].mimic.joint` as a URDF location (`robot/joint[2]/mimic@joint`).
std::string urdfField(const std::string& field, const std::vector<std::string>& specPaths) {
  if (field.rfind("joints[", 0) != 0) return field;
  const size_t close = field.find(']');
  const size_t index = std::stoul(field.substr(7, close - 7));
  if (index >= specPaths.size()) return field;
  const std::string rest = field.substr(close + 1);
  static const std::pair<const char*, const char*> kMap[] = {{".mimic.joint", "/mimic@joint"},
                                                             {".mimic.multiplier", "/mimic@multiplier"},
                                                             {".mimic.offset", "/mimic@offset"},
                                                             {".mimic", "/mimic"},
                                                             {".name", "@name"},
                                                             {".dofs[0].lower", "/limit@lower"},
                                                             {".dofs[0].upper", "/limit@upper"},
                                                             {".axis", "/axis@xyz"},
                                                             {".offset", "/origin"},
                                                             {".dofs", "@type"},
                                                             {".type", "@type"}};
  for (const auto& [from, to] : kMap)
    if (rest.rfind(from, 0) == 0) return specPaths[index] + to;
  return specPaths[index] + rest;
}

struct SkeletonSpecs {
  std::vector<JointSpec> joints;
  std::vector<std::string> paths;  // URDF location of each spec
  std::vector<EffectorSpec> effectors;
};

std::string rootJointName(const UrdfModel& model, int root) {
  std::unordered_set<std::string> jointNames;
  for (const JointSpec& joint : model.joints) jointNames.insert(joint.name);
  std::string name = model.links[static_cast<size_t>(root)];
  while (jointNames.count(name) != 0) name += "_root";
  return name;
}

SkeletonSpecs buildSpecs(UrdfModel& model, int root, const std::vector<size_t>& order) {
  SkeletonSpecs out;
  std::vector<std::string> linkJoint(model.links.size());
  // Rotation from each link's skeleton-joint frame to the link frame: the identity except below a
  // planar joint whose axis is not +z, whose skeleton frame is turned to put z on the axis.
  std::vector<Eigen::Quaterniond> correction(model.links.size(), Eigen::Quaterniond::Identity());
  std::vector<char> corrected(model.links.size(), 0);
  JointSpec rootJoint;
  rootJoint.name = rootJointName(model, root);
  rootJoint.mass = model.linkMass[static_cast<size_t>(root)];
  rootJoint.centerOfMass = model.linkCenterOfMass[static_cast<size_t>(root)];
  linkJoint[static_cast<size_t>(root)] = rootJoint.name;
  out.joints.push_back(rootJoint);
  out.paths.push_back(model.linkPaths[static_cast<size_t>(root)]);
  for (size_t j : order) {
    JointSpec spec = std::move(model.joints[j]);
    const size_t parent = static_cast<size_t>(model.parentLink[j]),
                 child = static_cast<size_t>(model.childLink[j]);
    spec.parent = linkJoint[parent];
    if (corrected[parent]) {
      spec.offset.translation = correction[parent] * spec.offset.translation;
      spec.offset.rotation = correction[parent] * spec.offset.rotation;
    }
    if (spec.type == JointType::PlanarTranslation && spec.axis != Eigen::Vector3d::UnitZ()) {
      const Eigen::Quaterniond align = detail::rotationFromZ(spec.axis);
      spec.offset.rotation = (spec.offset.rotation * align).normalized();
      correction[child] = align.conjugate();
      corrected[child] = 1;
    }
    if (spec.type == JointType::PlanarTranslation) spec.axis = Eigen::Vector3d::UnitZ();
    // The link's inertial rides on the joint that moves it, expressed in that joint's frame.
    spec.mass = model.linkMass[child];
    spec.centerOfMass = correction[child] * model.linkCenterOfMass[child];
    linkJoint[child] = spec.name;
    out.joints.push_back(std::move(spec));
    out.paths.push_back(model.jointPaths[j]);
  }
  for (size_t l = 0; l < model.links.size(); ++l)
    out.effectors.push_back({model.links[l], linkJoint[l], Eigen::Vector3d::Zero(), correction[l]});
  return out;
}

}  // namespace

UrdfRobot robotFromUrdf(std::string_view xml, const UrdfOptions& options) {
  UrdfModel model = detail::readUrdfModel(xml, options);
  const std::vector<int> parentJoint = parentJoints(model);
  const int root = rootLink(model, parentJoint);
  const std::vector<size_t> order = jointOrder(model, root, parentJoint);
  SkeletonSpecs specs = buildSpecs(model, root, order);
  try {
    return UrdfRobot{Skeleton(std::move(specs.joints), std::move(specs.effectors), model.name),
                     std::move(model.visuals)};
  } catch (const Error& error) {
    const std::string what = error.what();
    throw Error(urdfField(error.field(), specs.paths),
                what.substr(std::min(what.size(), error.field().size() + 2)));
  }
}

Skeleton skeletonFromUrdf(std::string_view xml, const UrdfOptions& options) {
  return robotFromUrdf(xml, options).skeleton;
}

Skeleton loadUrdf(const std::string& path, const UrdfOptions& options) {
  const std::string text = readTextFile(path);
  try {
    return skeletonFromUrdf(text, options);
  } catch (const Error& error) {
    const std::string what = error.what();
    throw Error(error.field(),
                what.substr(std::min(what.size(), error.field().size() + 2)) + " (in file '" + path + "')");
  }
}

}  // namespace articulate
