// KDL peer for Articulate benchmarks. See kdl_peer.h.
#include "kdl_peer.h"

#include <algorithm>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <limits>
#include <stdexcept>

namespace articulate_bench {

namespace {

constexpr int kDof = 7;
constexpr double kPi = 3.14159265358979323846;

// Panda modified-DH parameters (Craig). Index k = 0..6 holds a_{k}, alpha_{k}
// (the "pre-joint" terms of joint k+1) and d_{k+1}.
constexpr double kA[kDof] = {0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};
constexpr double kD[kDof] = {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
constexpr double kAlpha[kDof] = {0.0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
constexpr double kFlangeZ = 0.107;

constexpr double kLower[kDof] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
constexpr double kUpper[kDof] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};

constexpr int kLmaMaxIter = 500;
constexpr double kLmaEpsJoints = 1e-15;
constexpr double kDefaultEps = 1e-5;

KDL::Frame rotX(double angle) { return KDL::Frame(KDL::Rotation::RotX(angle)); }
KDL::Frame transX(double x) { return KDL::Frame(KDL::Vector(x, 0.0, 0.0)); }
KDL::Frame transZ(double z) { return KDL::Frame(KDL::Vector(0.0, 0.0, z)); }

// KDL segments are "joint, then tip frame": Segment::pose(q) = Joint::pose(q)
// * f_tip. The modified-DH product
//   T = prod_{i=1..7} [RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(q_i) TransZ(d_i)]
//       * TransZ(flange)
// is regrouped as
//   [RotX(alpha_0) TransX(a_0)]                                  (fixed segment)
//   * prod_{i=1..6} RotZ(q_i) [TransZ(d_i) RotX(alpha_i) TransX(a_i)]
//   * RotZ(q_7) [TransZ(d_7) TransZ(flange)]
// so joint i's tip frame carries its own TransZ(d_i) plus the pre-joint
// transform of joint i+1.
KDL::Chain buildPandaChain() {
  KDL::Chain chain;
  chain.addSegment(
      KDL::Segment("panda_base_fixed", KDL::Joint(KDL::Joint::Fixed), rotX(kAlpha[0]) * transX(kA[0])));
  for (int k = 0; k < kDof; ++k) {
    KDL::Frame tip = transZ(kD[k]);
    if (k + 1 < kDof) {
      tip = tip * rotX(kAlpha[k + 1]) * transX(kA[k + 1]);
    } else {
      tip = tip * transZ(kFlangeZ);
    }
    const std::string n = std::to_string(k + 1);
    chain.addSegment(KDL::Segment("panda_link" + n, KDL::Joint("panda_joint" + n, KDL::Joint::RotZ), tip));
  }
  return chain;
}

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  // KDL::Rotation::data is row-major 3x3.
  out.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.M.data);
  out.translation() = Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
  return out;
}

KDL::Frame toKdl(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d p = T.translation();
  return KDL::Frame(
      KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      KDL::Vector(p.x(), p.y(), p.z()));
}

void checkSize(const Eigen::VectorXd& q, const char* what) {
  if (q.size() != kDof) {
    throw std::invalid_argument(std::string("KdlPandaPeer: ") + what + " must have size 7");
  }
}

}  // namespace

struct KdlPandaPeer::Impl {
  // The KDL solvers keep references to the chain: the chain must be declared
  // first (constructed before, destroyed after the solvers) and Impl must
  // never move (it lives behind a unique_ptr).
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jacSolver;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
  double lmaEps = kDefaultEps;

  // Preallocated scratch, so the hot paths do not allocate.
  KDL::JntArray qIn;
  KDL::JntArray qOut;
  KDL::Frame frame;
  KDL::Jacobian kdlJac;

  Impl()
      : chain(buildPandaChain()),
        fk(chain),
        jacSolver(chain),
        qIn(chain.getNrOfJoints()),
        qOut(chain.getNrOfJoints()),
        kdlJac(chain.getNrOfJoints()) {
    if (static_cast<int>(chain.getNrOfJoints()) != kDof) {
      throw std::logic_error("KdlPandaPeer: chain does not have 7 joints");
    }
    rebuildLma(kDefaultEps);
  }

  void rebuildLma(double eps) {
    Eigen::Matrix<double, 6, 1> L;
    L.setOnes();  // equal position / orientation weights
    lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, L, eps, kLmaMaxIter, kLmaEpsJoints);
    lmaEps = eps;
  }
};

KdlPandaPeer::KdlPandaPeer() : impl(std::make_unique<Impl>()) {}

KdlPandaPeer::~KdlPandaPeer() = default;

int KdlPandaPeer::dofCount() const { return static_cast<int>(impl->chain.getNrOfJoints()); }

Eigen::Isometry3d KdlPandaPeer::forward(const Eigen::VectorXd& q) {
  checkSize(q, "q");
  impl->qIn.data = q;
  if (impl->fk.JntToCart(impl->qIn, impl->frame) < 0) {
    throw std::runtime_error("KdlPandaPeer: ChainFkSolverPos_recursive failed");
  }
  return toEigen(impl->frame);
}

void KdlPandaPeer::jacobian(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, 7>& jac) {
  checkSize(q, "q");
  impl->qIn.data = q;
  // ChainJntToJacSolver: rows (vx, vy, vz, wx, wy, wz), base-frame
  // coordinates, reference point at the chain tip (here: the flange).
  if (impl->jacSolver.JntToJac(impl->qIn, impl->kdlJac) < 0) {
    throw std::runtime_error("KdlPandaPeer: ChainJntToJacSolver failed");
  }
  jac = impl->kdlJac.data;
}

bool KdlPandaPeer::solvePose(const Eigen::Isometry3d& target, const Eigen::VectorXd& q0, Eigen::VectorXd& q,
                             double positionTolerance, double angleTolerance) {
  checkSize(q0, "q0");
  // KDL's stop test is ||L .* twist_error||_2 < eps (strict), which implies
  // both the position and the rotation error are below eps.
  double eps = std::min(positionTolerance, angleTolerance);
  if (!(eps > 0.0)) eps = std::numeric_limits<double>::min();
  if (eps != impl->lmaEps) impl->rebuildLma(eps);

  impl->qIn.data = q0;
  const KDL::Frame goal = toKdl(target);
  const int rc = impl->lma->CartToJnt(impl->qIn, goal, impl->qOut);
  q = impl->qOut.data;
  if (rc != KDL::SolverI::E_NOERROR) return false;

  // Independent re-measurement of the achieved error.
  const Eigen::Isometry3d achieved = forward(q);
  const double posErr = (achieved.translation() - target.translation()).norm();
  const double angErr = Eigen::AngleAxisd(target.linear().transpose() * achieved.linear()).angle();
  return posErr <= positionTolerance && angErr <= angleTolerance;
}

bool KdlPandaPeer::withinLimits(const Eigen::VectorXd& q) {
  if (q.size() != kDof) return false;
  for (int i = 0; i < kDof; ++i) {
    if (!(q[i] >= kLower[i] && q[i] <= kUpper[i])) return false;
  }
  return true;
}

}  // namespace articulate_bench
