#pragma once
// Pieces shared by the URDF reader and writer. Private to the library.

#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "articulate/formats/urdf.h"
#include "formats/xml_reader.h"

namespace articulate::detail {

/// Attribute of `<origin>` in which skeletonToUrdf() stores the exact rotation as `w x y z`.
constexpr const char* kQuaternionAttribute = "articulate:quaternion";

/// URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll), rpy = (roll, pitch, yaw) radians.
Eigen::Quaterniond rpyToQuaternion(const Eigen::Vector3d& rpy);
/// The inverse of rpyToQuaternion(), pitch in [-pi/2, pi/2].
Eigen::Vector3d quaternionToRpy(const Eigen::Quaterniond& q);
/// The shortest-arc rotation taking +z onto `direction` (nonzero): Eigen's
/// Quaternion::FromTwoVectors(UnitZ, direction) in closed form. The same bits except within
/// 1.4e-6 rad of -z, where Eigen takes the axis from a 2x3 JacobiSVD (about 15 KB of WebAssembly)
/// and this takes the exact z x direction, or -x for -z itself (Eigen's choice there).
Eigen::Quaterniond rotationFromZ(const Eigen::Vector3d& direction);
/// Four numbers `w x y z` forming a unit quaternion (normalized if within 1e-9 of unit length).
Eigen::Quaterniond parseQuaternion(const std::string& text, const std::string& field);

/// Appends the primitive `<visual>` shapes of `link` (skipping unknown geometry kinds).
void readVisuals(const XmlElement& link, const std::string& name, std::vector<UrdfVisual>& out);

/// A URDF document read element by element, before the tree is checked: links and joints in
/// document order, with their XPath-like locations. Joint parents are not filled in.
struct UrdfModel {
  std::string name;
  std::vector<std::string> links, linkPaths;
  std::vector<JointSpec> joints;
  std::vector<std::string> jointPaths;
  std::vector<int> parentLink, childLink;  // per joint, link indices
  std::vector<UrdfVisual> visuals;
  std::vector<double> linkMass;                   // per link, `<inertial><mass value>`, 0 without one
  std::vector<Eigen::Vector3d> linkCenterOfMass;  // per link, `<inertial><origin xyz>` (link frame)
};

/// Reads the elements of a URDF document (see robotFromUrdf() for the errors).
UrdfModel readUrdfModel(std::string_view xml, const UrdfOptions& options);

}  // namespace articulate::detail
