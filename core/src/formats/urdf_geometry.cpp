// Rotations and visual shapes of URDF documents.

#include <algorithm>
#include <cmath>

#include "articulate/error.h"
#include "formats/urdf_common.h"

namespace articulate {

const char* ToString(UrdfShape shape) {
  switch (shape) {
    case UrdfShape::Box:
      return "box";
    case UrdfShape::Cylinder:
      return "cylinder";
    case UrdfShape::Sphere:
      return "sphere";
    case UrdfShape::Mesh:
      return "mesh";
  }
  return "unknown";
}

namespace detail {

Eigen::Quaterniond rpyToQuaternion(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .normalized();
}

Eigen::Quaterniond rotationFromZ(const Eigen::Vector3d& direction) {
  // Eigen's formula step for step (same bits), except for the axis when nearly opposite.
  const Eigen::Vector3d v0 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d v1 = direction.normalized();
  const double c = v1.dot(v0);
  Eigen::Quaterniond q;
  if (c < -1.0 + Eigen::NumTraits<double>::dummy_precision()) {
    const Eigen::Vector3d across = v0.cross(v1);
    const double norm = across.norm();
    const Eigen::Vector3d axis =
        norm > 0.0 ? Eigen::Vector3d(across / norm) : Eigen::Vector3d(-1.0, 0.0, 0.0);
    const double w2 = (1.0 + std::max(c, -1.0)) * 0.5;
    q.w() = std::sqrt(w2);
    q.vec() = axis * std::sqrt(1.0 - w2);
    return q;
  }
  const Eigen::Vector3d axis = v0.cross(v1);
  const double s = std::sqrt((1.0 + c) * 2.0);
  const double invs = 1.0 / s;
  q.vec() = axis * invs;
  q.w() = s * 0.5;
  return q;
}

Eigen::Vector3d quaternionToRpy(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  if (std::abs(std::cos(pitch)) < 1e-12) {  // gimbal lock: put all of the z rotation into yaw
    return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Quaterniond parseQuaternion(const std::string& text, const std::string& field) {
  double v[4];
  size_t pos = 0;
  for (double& value : v) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    size_t end = pos;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    if (end == pos) throw Error(field, "needs four numbers w x y z, got '" + text + "'");
    value = parseNumber(std::string_view(text).substr(pos, end - pos), field);
    pos = end;
  }
  const Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  if (std::abs(q.norm() - 1.0) > 1e-9) throw Error(field, "must be a unit quaternion");
  return q;
}

namespace {

bool readShape(const XmlElement& geometry, UrdfVisual& visual) {
  if (const XmlElement box = geometry.child("box"); box.node != nullptr) {
    visual.shape = UrdfShape::Box;
    visual.size = box.vector3("size", Eigen::Vector3d::Zero());
  } else if (const XmlElement cylinder = geometry.child("cylinder"); cylinder.node != nullptr) {
    visual.shape = UrdfShape::Cylinder;
    visual.size = {cylinder.number("radius", 0.0), cylinder.number("length", 0.0), 0.0};
  } else if (const XmlElement sphere = geometry.child("sphere"); sphere.node != nullptr) {
    visual.shape = UrdfShape::Sphere;
    visual.size = {sphere.number("radius", 0.0), 0.0, 0.0};
  } else if (const XmlElement mesh = geometry.child("mesh"); mesh.node != nullptr) {
    visual.shape = UrdfShape::Mesh;
    visual.mesh = mesh.required("filename");
    visual.size = mesh.vector3("scale", Eigen::Vector3d::Ones());
  } else {
    return false;
  }
  return true;
}

}  // namespace

void readVisuals(const XmlElement& link, const std::string& name, std::vector<UrdfVisual>& out) {
  for (const XmlElement& element : link.children("visual")) {
    UrdfVisual visual;
    visual.link = name;
    const XmlElement origin = element.child("origin");
    if (origin.node != nullptr) {
      visual.origin.translation = origin.vector3("xyz", Eigen::Vector3d::Zero());
      visual.origin.rotation = rpyToQuaternion(origin.vector3("rpy", Eigen::Vector3d::Zero()));
    }
    if (readShape(element.child("geometry"), visual)) out.push_back(std::move(visual));
  }
}

}  // namespace detail

}  // namespace articulate
