#pragma once
/// \file
/// The skeleton model: a validated tree of joints with named DOFs, limits and effectors.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "articulate/detail/compiled_joint.h"
#include "articulate/model/joint.h"

namespace articulate {

/// An immutable, validated kinematic tree. Joints are stored in topological order (every parent
/// before its children) whatever order they were given in, so index-based loops run root to leaf.
/// DOFs are numbered joint by joint in that order. Copying is cheap enough for setup, never needed
/// in a solve.
class Skeleton {
 public:
  /// Validates and builds a skeleton. Joints may be listed in any order. Throws Error (naming the
  /// field, such as `joints[3].parent`) for: no joints, empty or duplicate names (joints, DOFs,
  /// effectors), unknown parents, cycles, non-finite numbers, non-unit axes or quaternions, a DOF
  /// list of the wrong length, lower limit above upper limit, rest value outside the limits, and
  /// effectors on unknown joints; for mimic joints (JointSpec::mimic): a leader that is unknown,
  /// the joint itself, not a 1-DOF joint, or part of a mimic cycle, a mimic joint that is not 1-DOF
  /// or lists DOFs, and a non-finite multiplier or offset; for masses: a negative or non-finite
  /// JointSpec::mass, a non-finite JointSpec::centerOfMass, or masses whose total overflows.
  Skeleton(std::vector<JointSpec> joints, std::vector<EffectorSpec> effectors, std::string name = "");

  /// Human-readable name, such as `lamp`. May be empty.
  const std::string& name() const { return name_; }

  /// Number of joints, including fixed ones.
  int jointCount() const { return static_cast<int>(joints_.size()); }
  /// Total number of scalar degrees of freedom: the length of every DOF vector.
  int dofCount() const { return static_cast<int>(dofNames_.size()); }
  /// Number of effectors.
  int effectorCount() const { return static_cast<int>(effectors_.size()); }
  /// 2 when every joint moves in the x-y plane and every offset and effector lies in it (the
  /// solver then ignores z), otherwise 3.
  int dimension() const { return dimension_; }

  /// Joint `index` in topological order, with DOF names and defaults filled in.
  const JointSpec& joint(int index) const { return joints_.at(static_cast<size_t>(index)); }
  /// All joints in topological order.
  const std::vector<JointSpec>& joints() const { return joints_; }
  /// Index of the named joint. Throws Error naming `field` when there is none.
  int jointIndex(const std::string& name, const std::string& field = "joint") const;
  /// Index of the named joint, or -1.
  int findJoint(const std::string& name) const;
  /// Index of the parent joint, or -1 for a root.
  int parentIndex(int joint) const { return parent_.at(static_cast<size_t>(joint)); }
  /// Index of the joint's first DOF in a DOF vector; its DOFs follow contiguously. For a joint
  /// without DOFs of its own (fixed or mimic), the index its DOFs would have had.
  int firstDof(int joint) const { return firstDof_.at(static_cast<size_t>(joint)); }
  /// Number of DOFs the joint owns: dofCount(type), or 0 for a mimic joint.
  int ownDofCount(int joint) const { return static_cast<int>(joint_(joint).dofs.size()); }
  /// True when the joint follows another joint's DOF (JointSpec::mimic) instead of owning one.
  bool isMimic(int joint) const { return compiled(joint).mimic; }
  /// For a mimic joint, the DOF it follows after resolving mimic chains; -1 otherwise.
  int mimicLeaderDof(int joint) const { return compiled(joint).mimic ? compiled(joint).firstDof : -1; }

  /// Effector `index`, in the order given.
  const EffectorSpec& effector(int index) const { return effectors_.at(static_cast<size_t>(index)); }
  /// All effectors.
  const std::vector<EffectorSpec>& effectors() const { return effectors_; }
  /// Index of the named effector. Throws Error naming `field` when there is none.
  int effectorIndex(const std::string& name, const std::string& field = "effector") const;
  /// Index of the named effector, or -1.
  int findEffector(const std::string& name) const;
  /// Index of the joint the effector is attached to.
  int effectorJoint(int effector) const { return effectorJoint_.at(static_cast<size_t>(effector)); }
  /// Names of all effectors, in order.
  std::vector<std::string> effectorNames() const;
  /// Joints that move (own DOFs or mimic one) on the path from the root to `joint` inclusive,
  /// root first.
  const std::vector<int>& movingAncestors(int joint) const {
    return movingAncestorLists_[static_cast<size_t>(movingAncestorList_.at(static_cast<size_t>(joint)))];
  }

  /// Sum of every joint's JointSpec::mass: the mass of the whole skeleton, kilograms; 0 when no
  /// joint has a mass (the skeleton then has no centre of mass).
  double totalMass() const { return totalMass_; }
  /// Indices of the joints whose body has a positive mass, in topological order.
  const std::vector<int>& massiveJoints() const { return massiveJoints_; }

  /// Names of all DOFs, in DOF-vector order.
  const std::vector<std::string>& dofNames() const { return dofNames_; }
  /// Index of the named DOF. Throws Error naming `field` when there is none.
  int dofIndex(const std::string& name, const std::string& field = "dof") const;
  /// Joint that owns DOF `dof`.
  int dofJoint(int dof) const { return dofJoint_.at(static_cast<size_t>(dof)); }
  /// True for the DOF of a revolute joint: a plain angle that may wrap around by 2 pi (used when
  /// interpolating keyframes). False for translations and rotation-vector components.
  bool isWrappingAngle(int dof) const { return wrapping_.at(static_cast<size_t>(dof)) != 0; }
  /// Rest pose: every DOF at its `rest` value.
  const Eigen::VectorXd& restPose() const { return rest_; }
  /// Lower limits, `-infinity` where unbounded.
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  /// Upper limits, `+infinity` where unbounded.
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /// True when every DOF has finite lower and upper limits.
  bool fullyBounded() const;

  /// Throws Error naming `field` unless `dofs` has dofCount() entries, all finite.
  void checkDofs(const Eigen::VectorXd& dofs, const char* field = "dofs") const;
  /// Returns `dofs` clamped into every limit: each entry into its box limits, then each ball
  /// joint's rotation into its swing-twist limit (JointSpec::swingTwist), see
  /// projectToLimitsUnchecked(). Throws Error as checkDofs().
  Eigen::VectorXd clampToLimits(const Eigen::VectorXd& dofs) const;
  /// True when every entry lies within its box limits (inclusive) and every swing-twist limit
  /// holds (within 1e-9 radians).
  bool withinLimits(const Eigen::VectorXd& dofs) const;

  /// True when some ball joint has a swing-twist limit.
  bool hasSwingTwistLimits() const { return !swingTwist_.empty(); }
  /// One ball joint's swing-twist limit with the index of its first DOF.
  struct SwingTwistEntry {
    /// Index of the joint's rx DOF; ry and rz follow.
    int firstDof;
    /// The limit, as given in JointSpec::swingTwist.
    SwingTwistLimit limit;
  };
  /// Every swing-twist limit, in joint order.
  const std::vector<SwingTwistEntry>& swingTwistLimits() const { return swingTwist_; }
  /// True when every swing-twist limit holds for `dofs` (sized dofCount(), unchecked) within
  /// `slack` radians (see insideSwingTwist()).
  bool withinSwingTwistLimits(const Eigen::VectorXd& dofs, double slack = 1e-9) const;
  /// Projects every limited ball joint's rotation into its swing-twist limit, in place
  /// (projectSwingTwist()); `dofs` is not checked. True when anything changed. No allocation.
  bool projectSwingTwistUnchecked(Eigen::VectorXd& dofs) const;
  /// Rounds of projectToLimitsUnchecked() at most.
  static constexpr int kProjectionRounds = 8;
  /// After the box clamp: projects into the swing-twist limits, clamps to the box again, and so
  /// on while the clamp changes something (at most kProjectionRounds rounds); the swing-twist
  /// limits hold on return. Unchecked; leaves a pose already within every limit untouched.
  void projectToLimitsUnchecked(Eigen::VectorXd& dofs) const;
  /// Outward normals (in DOF space, unit, by central differences) of the swing-twist limits active
  /// at `dofs` (cone level or twist within 1e-9 of its bound), written into the first columns of
  /// `normals` (dofCount() x 2 swingTwistLimits().size()); returns how many. No allocation.
  int swingTwistNormals(const Eigen::VectorXd& dofs, Eigen::MatrixXd& normals) const;

  /// Internal (detail/compiled_joint.h): per-joint data the kinematics loops read.
  using CompiledJoint = detail::CompiledJoint;
  /// Internal (detail/compiled_joint.h): one term of a Jacobian column on a mimic path.
  using ColumnTerm = detail::ColumnTerm;
  /// Compiled form of joint `index`.
  const CompiledJoint& compiled(int index) const { return compiled_[static_cast<size_t>(index)]; }
  /// Number of motion slots: dofCount() plus one per mimic joint.
  int motionSlotCount() const { return motionSlotCount_; }
  /// True when a mimic joint lies on the path from the root to `joint`.
  bool pathHasMimic(int joint) const {
    return !columnTermLists_[static_cast<size_t>(movingAncestorList_.at(static_cast<size_t>(joint)))].empty();
  }
  /// Jacobian terms of the path from the root to `joint`, grouped by DOF (each DOF's terms are
  /// contiguous); empty unless pathHasMimic(joint).
  const std::vector<ColumnTerm>& columnTerms(int joint) const {
    return columnTermLists_[static_cast<size_t>(movingAncestorList_.at(static_cast<size_t>(joint)))];
  }
  /// Effector rotation relative to its joint, as a matrix (precomputed from EffectorSpec::rotation).
  const Eigen::Matrix3d& effectorRotation(int effector) const {
    return effectorRotation_[static_cast<size_t>(effector)];
  }
  /// Internal (detail/compiled_joint.h): the revolute-z forward-kinematics pass, empty unless every
  /// joint qualifies.
  const detail::ZPass& zPass() const { return zPass_; }
  /// Internal (detail/compiled_joint.h): what effectorJacobian() needs to know of effector
  /// `effector` (in range).
  const detail::CompiledEffector& compiledEffector(int effector) const {
    return compiledEffectors_[static_cast<size_t>(effector)];
  }

 private:
  const JointSpec& joint_(int index) const { return joints_.at(static_cast<size_t>(index)); }
  void storeJoints(std::vector<JointSpec>& joints, const std::vector<size_t>& order,
                   const std::vector<int>& inputParent);
  void buildAncestorLists();
  void compileJoints(const std::vector<int>& mimicLeader, const std::vector<double>& multiplier,
                     const std::vector<double>& offset);
  void storeEffectors(std::vector<EffectorSpec> effectors);
  void buildZPass();
  void compileEffectors();
  void addMass(double mass, size_t input);

  std::string name_;
  std::vector<JointSpec> joints_;
  std::vector<EffectorSpec> effectors_;
  std::vector<int> parent_, firstDof_, effectorJoint_, dofJoint_;
  std::vector<char> wrapping_;
  // One list per joint with DOFs (plus an empty one); a joint without DOFs shares the list of its
  // nearest moving ancestor, so memory is O(DOFs^2) however many fixed joints there are.
  std::vector<std::vector<int>> movingAncestorLists_;
  std::vector<int> movingAncestorList_;
  std::vector<std::vector<ColumnTerm>> columnTermLists_;  // parallel to movingAncestorLists_
  std::vector<CompiledJoint> compiled_;
  int motionSlotCount_ = 0;
  std::vector<Eigen::Matrix3d> effectorRotation_;
  detail::ZPass zPass_;
  std::vector<detail::CompiledEffector> compiledEffectors_;
  std::vector<std::string> dofNames_;
  Eigen::VectorXd rest_, lower_, upper_;
  std::vector<SwingTwistEntry> swingTwist_;
  int dimension_ = 3;
  double totalMass_ = 0.0;
  std::vector<int> massiveJoints_;
};

}  // namespace articulate
