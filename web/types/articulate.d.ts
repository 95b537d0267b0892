// Type declarations of articulate-ik (web/src/articulate.mjs). Units: lengths in the skeleton's
// units (the 3D presets use meters), angles in radians, times in seconds. Every function throws
// an Error whose message is "field: problem" for bad input (e.g. `targets[0].position: expected 2
// or 3 numbers`); unknown option keys are errors too. The module keeps working after an error.

/** A list of numbers: a plain array or a typed array. */
export type NumberList = ArrayLike<number>;

/** Options of createArticulate(). */
export interface CreateOptions {
  /** Bytes of articulate_wasm.wasm, to skip loading it (e.g. when bundled). */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** Browser: maps the file name `articulate_wasm.wasm` to the URL to fetch it from. Default: next to the loader. */
  locateFile?: (path: string, scriptDirectory: string) => string;
}

/** Loads the WebAssembly module (Node: read from disk; browsers: fetched) and returns the API. */
export default function createArticulate(options?: CreateOptions): Promise<Articulate>;
export function createArticulate(options?: CreateOptions): Promise<Articulate>;

/** Why a solve stopped: the core's ToString(TerminationReason). */
export type Reason =
  | 'converged-on-residual' // every target within tolerance (or |r| below tolerance for leastSquares)
  | 'converged-on-gradient' // a (constrained) stationary point, e.g. closest reach of an unreachable target
  | 'converged-on-step' // the relative change of x fell below stepTolerance
  | 'converged-on-cost' // a step lowered the cost by at most costTolerance (relative)
  | 'iteration-limit' // maxIterations reached
  | 'time-limit' // maxSeconds of wall-clock time passed
  | 'stalled' // no further decrease possible
  | 'numerical-failure' // NaN or infinity met
  | 'start-outside-domain'; // the residual function rejected the start point
/** @deprecated since 0.2: renamed Reason. */
export type Status = Reason;

/** Update rule: Levenberg-Marquardt (default), Gauss-Newton, steepest descent. Long names also accepted. */
export type MethodName = 'lm' | 'gn' | 'sd' | 'levenberg-marquardt' | 'gauss-newton' | 'steepest-descent';
/** Stopping rule: 'change' (tolerances only), 'iterations' (exactly maxIterations), 'either' (default). */
export type StopName = 'change' | 'iterations' | 'either';

/** One iteration of a solve with `history: true`. */
export interface IterationRecord {
  /** 1-based iteration number. */
  iteration: number;
  /** Cost (sum of squared residuals) after the iteration. */
  cost: number;
  /** Length of the step taken (0 for a rejected step). */
  stepNorm: number;
  /** Infinity norm of the projected gradient J^T r before the step. */
  gradientNorm: number;
  /** Levenberg-Marquardt damping used, or the step scale taken by the other methods. */
  damping: number;
  /** Whether the step was accepted. */
  accepted: boolean;
  /** The iterate after the iteration. */
  x: Float64Array;
}

/** One joint of a skeleton (topological order: parents first). */
export interface JointInfo {
  name: string;
  /** Parent joint name, '' for a root. */
  parent: string;
  /** 'fixed' | 'planar-revolute' | 'revolute' | 'prismatic' | 'planar-translation' | 'ball' | 'free'. */
  type: string;
  /** Index of the joint's first DOF in a DOF vector. */
  firstDof: number;
  /** Number of DOFs (0, 1, 2, 3 or 6). */
  dofCount: number;
  /** Mass of the body the joint moves (kg or the skeleton's mass unit); 0 when massless. */
  mass: number;
  /** Centre of mass of that body in the joint frame, [x, y, z] length units. */
  centerOfMass: readonly [number, number, number];
  /** A ball joint's swing-twist limit, absent when it has none (for drawing the cone). */
  swingTwist?: SwingTwistInfo;
}

/**
 * Swing cone and twist range of a ball joint (docs/file-format.md `swingTwist`): the rotation is a
 * swing s = su u + sv v (|s| radians about that axis) after a twist about `axis`; it holds when
 * ((su - center[0]) / swing[0])^2 + ((sv - center[1]) / swing[1])^2 <= 1 and twist[0] <= twist <= twist[1].
 */
export interface SwingTwistInfo {
  /** Twist (bone) axis in the joint frame, unit. */
  axis: number[];
  /** Half angles of the elliptical cone about u and v, radians in (0, pi]. */
  swing: number[];
  /** Centre of the cone in swing coordinates (su, sv), radians. */
  center: number[];
  /** Twist range [lower, upper] about the axis, radians within [-pi, pi]. */
  twist: number[];
  /** The swing axes [u, v] in the joint frame (unit, perpendicular to axis). */
  swingAxes: number[][];
}

/** One effector: a point rigidly attached to a joint. */
export interface EffectorInfo {
  name: string;
  /** Joint it is attached to. */
  joint: string;
}

/** Result of Skeleton.forward(). */
export interface ForwardResult {
  /** World position of every joint origin, 3 numbers (x, y, z) per joint, in jointNames order. */
  joints: Float64Array;
  /** World orientation of every joint frame, a unit quaternion (w, x, y, z) per joint. */
  jointOrientations: Float64Array;
  /** World position of every effector, 3 numbers per effector, in effectorNames order. */
  effectors: Float64Array;
  /** World orientation of every effector frame, a quaternion (w, x, y, z) per effector. */
  effectorOrientations: Float64Array;
  /** The skeleton's jointNames (same array). */
  jointNames: readonly string[];
  /** The skeleton's effectorNames (same array). */
  effectorNames: readonly string[];
}

/**
 * A forward() result that lives in wasm memory (Skeleton.forwardBuffer()): `forward(q, buffer)`
 * computes into it in place, with no copy and no allocation. Its arrays are views of wasm memory:
 * read them from the buffer after each call, because one kept across a call that grows wasm
 * memory is left empty (length 0). Quaternions are computed from the rotations on first read.
 */
export interface ForwardBuffer extends ForwardResult {
  /** The DOFs of the last forward(); `forward(buffer.dofs, buffer)` recomputes in place. */
  readonly dofs: Float64Array;
  readonly joints: Float64Array;
  readonly jointOrientations: Float64Array;
  readonly effectors: Float64Array;
  readonly effectorOrientations: Float64Array;
  /** World rotation of every joint frame, 9 numbers per joint: 3 x 3 column-major (the frame's x, y, z axes). */
  readonly jointRotations: Float64Array;
  /** World rotation of every effector frame, 9 numbers per effector, column-major. */
  readonly effectorRotations: Float64Array;
  /** The skeleton that made it (forward() of another skeleton rejects it). */
  readonly skeleton: Skeleton;
  /** True after dispose(). */
  readonly disposed: boolean;
  /** Frees its wasm memory now (otherwise when collected); safe to call twice. */
  dispose(): void;
}

/** Where one effector should be. */
export interface Target {
  /** Effector name or index. */
  effector: string | number;
  /** World position: [x, y] or [x, y, z] for a 2D skeleton (z ignored), [x, y, z] for 3D. */
  position?: NumberList;
  /** Weight of the squared position error, >= 0 (0: report only). @default 1 */
  weight?: number;
  /** World orientation: a unit quaternion [w, x, y, z], or for a 2D skeleton an angle about z. */
  orientation?: NumberList | number;
  /** Weight of the squared orientation error (radians), >= 0: one radian counts as sqrt(w) length units, so position comes first. @default 0.1 */
  orientationWeight?: number;
  /** World point the effector's `axis` should point at: [x, y] or [x, y, z] in 2D, [x, y, z] in 3D. */
  lookAt?: NumberList;
  /** Look-at axis in the effector frame, any non-zero length; default [0, 0, 1] (2D: give an x-y axis). */
  axis?: NumberList;
  /** Weight of the squared look-at angle (radians), >= 0. @default 1 */
  lookAtWeight?: number;
}

/** Effector point p kept in the half-space normal . p >= offset + margin (hard, in every method). */
export interface HalfSpaceConstraint {
  kind: 'half-space';
  /** Effector name or index. */
  effector: string | number;
  /** Normal into the allowed side, non-zero ([x, y] or [x, y, 0] in 2D); normalized internally. */
  normal: NumberList;
  /** Plane offset along the unit normal, length units. */
  offset: number;
  /** Extra clearance from the plane, >= 0, length units. Default 0. */
  margin?: number;
}

/** The whole link of a joint (origin to each child joint, or to its effectors) kept in the half-space. */
export interface LinkHalfSpaceConstraint {
  kind: 'link-half-space';
  /** Joint name or index. */
  joint: string | number;
  /** Normal into the allowed side, non-zero ([x, y] or [x, y, 0] in 2D); normalized internally. */
  normal: NumberList;
  /** Plane offset along the unit normal, length units. */
  offset: number;
  /** Extra clearance from the plane, >= 0, length units. Default 0. */
  margin?: number;
}

/**
 * Static balance: the ground projection of the centre of mass (the skeleton needs mass) stays inside
 * the convex polygon of the support effectors' ground projections (an interval in 2D).
 */
export interface BalanceConstraint {
  kind: 'balance';
  /** Support effector names or indices: at least 3 (2 in 2D), no repeats. */
  support: (string | number)[];
  /** Up direction defining the ground, non-zero. Default [0, 1, 0]. */
  up?: NumberList;
  /** Distance kept inside every polygon edge, >= 0, length units. Default 0. */
  margin?: number;
}

/** A hard inequality constraint of a solve. */
export type Constraint = HalfSpaceConstraint | LinkHalfSpaceConstraint | BalanceConstraint;

/** How one hard constraint stands at the returned pose. */
export interface ConstraintResult {
  /** At its bound: smallest slack <= 1e-7 length units. */
  active: boolean;
  /** max(0, -smallest slack), >= 0, length units. */
  violation: number;
}

/**
 * A target on the skeleton's centre of mass: its ground projection (the components perpendicular to
 * `up`; for a 2D skeleton the one in-plane direction perpendicular to `up`) at that of the point.
 * Needs a skeleton with mass (Skeleton.totalMass > 0). Reported like a target (positionError is the
 * ground distance).
 */
export interface CenterOfMassTarget {
  /** World point: [x, y] or [x, y, z] for a 2D skeleton, [x, y, z] for 3D. */
  centerOfMass: NumberList;
  /** Upward direction (any non-zero vector; not along z in 2D). Default [0, 1, 0]. */
  up?: NumberList;
  /** Weight of the squared ground-projection error, >= 0. Default 1. */
  weight?: number;
}

/** A Gaussian pose prior, from Skeleton.fitPrior(). Treated as immutable once used. */
export interface PosePrior {
  /** Number of DOFs covered. */
  readonly dofCount: number;
  /** Mean pose (dofCount numbers). */
  readonly mean: Float64Array;
  /** Whitening matrix W, dofCount x dofCount row-major, with W^T W = inverse covariance. */
  readonly whitening: Float64Array;
}

/** The naturalness term g(theta). */
export interface Naturalness {
  /** Weight of the soft joint-limit penalty, >= 0. @default 0 */
  limitWeight?: number;
  /** Width of the soft band inside each finite limit, > 0. @default 0.1 */
  limitMargin?: number;
  /** Weight of the pose prior, >= 0. @default 0 */
  priorWeight?: number;
  /** 'examples' (fitted to the humanoid's nine built-in poses; humanoid only) or a fitted prior. */
  prior?: 'examples' | PosePrior | { mean: NumberList; whitening: NumberList } | null;
}

/**
 * Options of Skeleton.solve(). Omitted options take the C++ defaults (IkOptions{}), which
 * `ik.defaults.solve` lists; the `@default` tags below are checked against them by a test.
 */
export interface SolveOptions {
  /** The targets (may be empty), or a reusable TargetList of this skeleton. */
  targets: (Target | CenterOfMassTarget)[] | TargetList;
  /** Hard constraints (default none), or a reusable ConstraintList of this skeleton. */
  constraints?: Constraint[] | ConstraintList;
  /** Warm start (dofCount numbers). Default: the rest pose. */
  initial?: NumberList;
  /** Update rule. @default 'levenberg-marquardt' */
  method?: MethodName;
  /** Stopping rule. @default 'either' */
  stopRule?: StopName;
  /** @deprecated since 0.2: renamed stopRule. */
  stop?: StopName;
  /** Analytic Jacobian ('automatic': the skeleton's analytic one; 'analytic' says so explicitly) or finite differences ('forward', 'central'). @default 'automatic' */
  jacobian?: 'analytic' | 'forward' | 'central' | 'automatic';
  /** Iteration limit per attempt, >= 1. @default 100 */
  maxIterations?: number;
  /** Step size lambda for 'gn' and 'sd', in (0, 10]. @default 1 */
  stepSize?: number;
  /** Halve 'gn'/'sd' steps that increase the cost. @default true */
  lineSearch?: boolean;
  /** Reach tolerance: a target is reached when its position error and orientation error are at most this. @default 1e-5 */
  tolerance?: number;
  /** Converged-on-step threshold (relative change of the DOF vector). @default 1e-12 */
  stepTolerance?: number;
  /**
   * Converged-on-cost threshold in [0, 1): an attempt ends once a step lowers the objective by at
   * most this fraction. Ends solves with minimal-change or prior terms at their minimum, and lets a
   * stuck attempt give way to a restart early; with restarts, Levenberg-Marquardt and no soft terms,
   * an attempt held at a joint limit ends once a step gains at most 3 %. @default 0.0001
   */
  costTolerance?: number;
  /**
   * Levenberg-Marquardt trust radius, > 0: each step is damped until the Euclidean norm of its
   * angular DOFs' components is at most this many radians (translations are not bounded), before
   * it is tried. Infinity turns it off. @default 2
   */
  maxStepNorm?: number;
  /** Keep every DOF within its limits. @default true */
  hardLimits?: boolean;
  /** Minimal-change weight lambda pulling toward `reference`, >= 0. @default 0 */
  regularization?: number;
  /** Reference pose for `regularization` (dofCount numbers). Default: the rest pose. */
  reference?: NumberList;
  /** Soft limits and pose prior. */
  naturalness?: Naturalness;
  /**
   * Extra attempts when the first one is stuck (a target unreached but not certainly out of reach;
   * with soft terms, only when the targets alone cannot be reached from the result either), in
   * [0, limits.maxRestarts]. They start near the start pose (when it came close), then from a
   * workspace sample nearest the targets, then from seeded uniform poses, and stop at the first
   * that reaches. @default 20
   */
  restarts?: number;
  /**
   * Whether a restart that reaches every target on a redundant skeleton is slid back along its
   * solution set toward the start (kept when it still reaches and lies nearer): minimal change
   * after a far restart, and no jump to a far branch when a drag loses its way. About 14 solver
   * iterations per restarted solve; false returns the restart's own solution (faster, farther
   * from the start). @default true
   */
  slideToStart?: boolean;
  /** Seed of the restart sampler (integer >= 0); same seed, same result on every platform. @default 1 */
  seed?: number;
  /** Record per-iteration history of the returned attempt. @default false */
  history?: boolean;
  /**
   * Wall-clock budget of the whole solve in seconds (> 0); Infinity means none. At least one
   * iteration runs; restarts stop when it is spent; reason 'time-limit' when it ran out. Results that
   * hit it depend on the machine's speed. @default Infinity
   */
  maxSeconds?: number;
}

/** How close one target came. */
export interface TargetResult {
  /** Distance from effector to target position (0 when unconstrained). Length units. */
  positionError: number;
  /** @deprecated since 0.2: renamed positionError. */
  readonly error: number;
  /** Angle between effector and target orientation in radians (0 when unconstrained). */
  orientationError: number;
  /** Angle between the look-at axis and the direction to the lookAt point, radians (0 when unconstrained). */
  lookAtError: number;
  /** Every error within tolerance. */
  reached: boolean;
}

/** Result of Skeleton.solve(). */
export interface SolveResult {
  /** The solved DOF vector. */
  dofs: Float64Array;
  /** Why the returned attempt stopped. */
  reason: Reason;
  /** @deprecated since 0.2: renamed reason. */
  readonly status: Reason;
  /** reason is one of the converged-on-* values. */
  converged: boolean;
  /** Iterations of the returned attempt. */
  iterations: number;
  /** Iterations over all attempts. */
  totalIterations: number;
  /** Attempts made (1 + restarts used). */
  attempts: number;
  /** Final cost (weighted sum of squares of all residual terms). */
  cost: number;
  /** Cost at the (clamped) start of the returned attempt. */
  initialCost: number;
  /** Infinity norm of the projected gradient at the result. */
  gradientNorm: number;
  /** Residual evaluations of the returned attempt. */
  residualEvaluations: number;
  /** Jacobian evaluations of the returned attempt. */
  jacobianEvaluations: number;
  /** Every target reached. */
  reached: boolean;
  /** Free DOFs outnumber the scalar constraints (infinitely many solutions). */
  redundant: boolean;
  /** Scalar constraints: 2 or 3 per position target, 1 or 3 per orientation target. */
  constraintCount: number;
  /** DOFs not locked by equal limits. */
  freeDofCount: number;
  /** One report per target, in the order given. */
  targets: TargetResult[];
  /** One report per hard constraint, in the order given (empty without constraints). */
  constraints: ConstraintResult[];
  /** Every hard constraint holds within 1e-9 (true without constraints); `reached` implies it. */
  feasible: boolean;
  /** Present when `history: true`. */
  history?: IterationRecord[];
}

/**
 * Targets validated once and kept encoded; move them with setPosition()/setOrientation() (checked,
 * no allocation) and pass the list as `targets` to solve() of the skeleton that made it.
 */
export interface TargetList {
  /** Number of targets. */
  readonly length: number;
  /** The skeleton the list belongs to. */
  readonly skeleton: Skeleton;
  /** Moves target `index` (which must have a position) to `position`. Returns the list. */
  setPosition(index: number, position: NumberList): TargetList;
  /** Turns target `index` (which must have an orientation) to a quaternion [w, x, y, z] or, in 2D, an angle. */
  setOrientation(index: number, orientation: NumberList | number): TargetList;
  /** Moves the point target `index` (which must have a lookAt) looks at. */
  setLookAt(index: number, point: NumberList): TargetList;
}

/**
 * Constraints validated once and kept encoded; move a plane with setPlane() (checked, no
 * allocation) and pass the list as `constraints` to solve() of the skeleton that made it.
 */
export interface ConstraintList {
  /** Number of constraints. */
  readonly length: number;
  /** The skeleton the list belongs to. */
  readonly skeleton: Skeleton;
  /** Moves (half-space or link-half-space) constraint `index`'s plane to `normal` . p >= `offset` (+ its margin). Returns the list. */
  setPlane(index: number, normal: NumberList, offset: number): ConstraintList;
}

/** Options of Skeleton.preset() per preset. */
export interface PresetOptions {
  'two-link': { l1?: number; l2?: number };
  lamp: { l0?: number; l1?: number; l2?: number; p0?: NumberList };
  arm7: Record<string, never>;
  humanoid: { height?: number; mass?: number };
}

/** A validated kinematic tree with its own solver. Free it with dispose() (or leave it to GC). */
export interface Skeleton {
  /** Name, e.g. 'lamp'; may be ''. */
  readonly name: string;
  /** 2 for planar skeletons (z ignored), else 3. */
  readonly dimension: 2 | 3;
  /** Length of every DOF vector. */
  readonly dofCount: number;
  readonly dofNames: readonly string[];
  /** Sum of the joints' masses (0 when massless: then centerOfMass() throws). */
  readonly totalMass: number;
  readonly joints: readonly JointInfo[];
  readonly jointNames: readonly string[];
  readonly effectors: readonly EffectorInfo[];
  readonly effectorNames: readonly string[];
  /** Limits per DOF (fresh copies; -Infinity / Infinity where unbounded). */
  readonly limits: { lower: Float64Array; upper: Float64Array };
  /** Rest pose (a fresh copy). */
  readonly restPose: Float64Array;
  /** True after dispose(). */
  readonly disposed: boolean;
  /**
   * Forward kinematics at `dofs` (dofCount numbers). Pass a forwardBuffer() as `out` to compute in
   * place in wasm memory (the fastest per-frame path), or an earlier result to have its arrays
   * overwritten instead of allocated; `out` is returned.
   */
  forward<Out extends ForwardResult = ForwardResult>(dofs: NumberList, out?: Out): Out;
  /** A forward() result in wasm memory for forward(q, buffer) (see ForwardBuffer), holding the rest pose's. */
  forwardBuffer(): ForwardBuffer;
  /** A reusable, pre-validated target list for solve() (throws like solve() for a bad target). */
  targets(targets: (Target | CenterOfMassTarget)[]): TargetList;
  /** A reusable, pre-validated constraint list for solve() (throws like solve() for a bad constraint). */
  constraints(constraints: Constraint[]): ConstraintList;
  /** World centre of mass [x, y, z] at `dofs`; throws (field `skeleton.totalMass`) for a massless skeleton. */
  centerOfMass(dofs: NumberList): [number, number, number];
  /** 6 x dofCount geometric Jacobian, row-major: rows dx, dy, dz (position), wx, wy, wz (angular velocity). Default effector 0. */
  jacobian(dofs: NumberList, effector?: string | number): Float64Array;
  /** `dofs` clamped into every limit: the DOF boxes, then the ball joints' swing-twist cones. */
  clampToLimits(dofs: NumberList): Float64Array;
  /** Inverse kinematics. */
  solve(options: SolveOptions): SolveResult;
  /** Effector index of a name or index. */
  effectorIndex(effector: string | number): number;
  /** Fits a Gaussian prior to example poses (varianceFloor > 0 added to the covariance diagonal; default 0.05). */
  fitPrior(poses: NumberList[], options?: { varianceFloor?: number }): PosePrior;
  /** The `articulate-skeleton` JSON document. */
  toJSON(): string;
  /** A DOF vector as an `articulate-pose` JSON document. */
  poseToJSON(dofs: NumberList): string;
  /** Parses an `articulate-pose` JSON document. */
  poseFromJSON(text: string): Float64Array;
  /** Frees the C++ object now; later calls throw. Safe to call twice. */
  dispose(): void;
  // --- URDF (issue 13) ---
  /** The kinematics as a URDF document (docs/file-format.md, "URDF"); throws for ball joints. */
  toURDF(): string;
  /** Primitive `<visual>` shapes of a skeleton read by Skeleton.fromURDF() (empty otherwise). */
  readonly urdfVisuals: readonly UrdfVisual[];
}

// --- URDF and DH (issue 13) ---
/** One `<visual>` shape of a URDF link, in the frame of the effector named `link`. */
export interface UrdfVisual {
  readonly link: string;
  readonly shape: 'box' | 'cylinder' | 'sphere' | 'mesh';
  /** Meters: box [x, y, z]; cylinder [radius, length, 0] along z; sphere [radius, 0, 0]; mesh: scale. */
  readonly size: readonly [number, number, number];
  /** Mesh file name as written (package:// not resolved); '' for primitives. */
  readonly mesh: string;
  /** Pose in the link frame: translation (m) and quaternion [w, x, y, z]. */
  readonly origin: { readonly translation: readonly number[]; readonly rotation: readonly number[] };
}

export interface UrdfOptions {
  /** Use `<safety_controller soft_lower_limit soft_upper_limit>` instead of `<limit>` where given. Default false. */
  useSafetyLimits?: boolean;
}

/** One DH row: lengths in meters, angles in radians. */
export interface DhRow {
  a?: number;
  alpha?: number;
  d?: number;
  /** Joint angle offset (added to the joint value of a revolute row). */
  theta?: number;
  /** Default 'revolute'. */
  type?: 'revolute' | 'prismatic';
  /** Limits of the joint value; null or absent for none. */
  lower?: number | null;
  upper?: number | null;
  /** Joint and DOF name; default `joint<i>` (1-based). */
  name?: string;
}

export interface DhOptions {
  /** 'standard' (distal, default) or 'modified' (proximal, Craig). */
  convention?: 'standard' | 'modified';
  /** Fixed transform after the last DH frame to the `flange` effector. */
  tool?: { translation?: NumberList; rotation?: NumberList };
}

export interface SkeletonStatic {
  /** Parses a URDF document: one effector per link, DOFs named after joints, mimic joints coupled. */
  fromURDF(text: string, options?: UrdfOptions): Skeleton;
  /** A serial arm from a DH table: effectors `base`, `link1`..`linkN`, `flange`. */
  fromDH(rows: DhRow[], options?: DhOptions): Skeleton;
  /** A ready-made skeleton: 'two-link' (l1 = 1, l2 = 0.8), 'lamp' (l0 = 0.2, l1 = l2 = 1, p0 = [0.3, -0.15]), 'arm7' (Panda-like), 'humanoid' (height = 1.75 m). */
  preset<K extends keyof PresetOptions>(name: K, options?: PresetOptions[K]): Skeleton;
  preset(name: string, options?: Record<string, unknown>): Skeleton;
  /** Parses an `articulate-skeleton` JSON document. */
  fromJSON(text: string): Skeleton;
}

/** A keyframe animation of a skeleton's whole DOF vector. */
export interface Clip {
  readonly name: string;
  readonly dofNames: readonly string[];
  readonly dofCount: number;
  readonly keyCount: number;
  /** Seconds. */
  readonly startTime: number;
  readonly endTime: number;
  /** endTime - startTime; the period of a looping clip. */
  readonly duration: number;
  readonly loop: boolean;
  /** 'step' | 'linear' | 'cubic' | 'monotone-cubic'. */
  readonly interpolation: string;
  /** Every key, in time order (fresh copies). */
  readonly keys: { time: number; values: Float64Array }[];
  readonly disposed: boolean;
  /** Pose at time t (clamped to the ends, or wrapped for a loop). */
  sample(t: number): Float64Array;
  /** The `articulate-clip` JSON document. */
  toJSON(): string;
  dispose(): void;
}

export interface ClipStatic {
  /** 'lamp-hop' (for the lamp) or 'arm-motion' (for the two-link arm); `skeleton` defaults to that preset. */
  preset(name: 'lamp-hop' | 'arm-motion' | string, skeleton?: Skeleton): Clip;
  /** Parses an `articulate-clip` JSON document for `skeleton`. */
  fromJSON(text: string, skeleton: Skeleton): Clip;
}

/** Result of twoLinkIK(). */
export interface TwoLinkResult {
  /** At least one solution exists. */
  reachable: boolean;
  case: 'unreachable' | 'one-solution' | 'infinitely-many' | 'two-solutions';
  /** Exact solutions [theta1, theta2]; with two, the first has theta2 > 0 (elbow down). */
  solutions: [number, number][];
  /** The reachable pose nearest the target and its tip. */
  closest: { angles: [number, number]; tip: [number, number] };
  /** |closest.tip - target|. */
  distance: number;
}

/**
 * Options of leastSquares(). Omitted options take the C++ defaults (SolverOptions{}), which
 * `ik.defaults.leastSquares` lists; the `@default` tags below are checked against them by a test.
 */
export interface LeastSquaresOptions {
  /** @default 'levenberg-marquardt' */
  method?: MethodName;
  /** @default 'either' */
  stopRule?: StopName;
  /** @deprecated since 0.2: renamed stopRule. */
  stop?: StopName;
  /** A Jacobian function (returns m rows of n numbers, or m * n numbers row-major), or finite differences ('automatic' = central without a function). @default 'automatic' */
  jacobian?: ((x: Float64Array) => NumberList[] | NumberList) | 'automatic' | 'forward' | 'central';
  /** @default 100 */
  maxIterations?: number;
  /** For 'gn' and 'sd', in (0, 10]. @default 1 */
  stepSize?: number;
  /** @default true */
  lineSearch?: boolean;
  /** @default 1e-12 */
  stepTolerance?: number;
  /** Converged-on-cost threshold in [0, 1): relative decrease of an accepted step; 0 turns it off. @default 0 */
  costTolerance?: number;
  /** Converged-on-residual threshold on |r|_2, residual units. @default 1e-10 */
  residualTolerance?: number;
  /** @deprecated since 0.2: renamed residualTolerance (solve()'s `tolerance` is a reach tolerance). */
  tolerance?: number;
  /** @default 1e-14 */
  gradientTolerance?: number;
  /** Box constraints (both or neither; n numbers each, +-Infinity for unbounded). */
  lower?: NumberList;
  upper?: NumberList;
  /** Record per-iteration history. @default false */
  history?: boolean;
  /** Finite-difference relative step; 0 picks sqrt(eps) (forward) or cbrt(eps) (central). @default 0 */
  finiteDifferenceStep?: number;
  /** Initial Levenberg-Marquardt damping scale (levmar's tau). @default 0.001 */
  initialDamping?: number;
  /** Levenberg-Marquardt trust radius on |dx|_2, > 0: longer steps are damped further before they are tried. @default Infinity */
  maxStepNorm?: number;
  /** Wall-clock budget in seconds (> 0); Infinity means none. Reason 'time-limit' when it ran out. @default Infinity */
  maxSeconds?: number;
}

/** Result of leastSquares(). */
export interface LeastSquaresResult {
  x: Float64Array;
  reason: Reason;
  /** @deprecated since 0.2: renamed reason. */
  readonly status: Reason;
  converged: boolean;
  iterations: number;
  /** Final sum of squared residuals. */
  cost: number;
  initialCost: number;
  gradientNorm: number;
  residualEvaluations: number;
  jacobianEvaluations: number;
  history?: IterationRecord[];
}

/** The API of one module instance. */
export interface Articulate {
  Skeleton: SkeletonStatic;
  Clip: ClipStatic;
  /** Closed-form IK of the planar two-link arm with its base at the origin. */
  twoLinkIK(args: { l1: number; l2: number; x: number; y: number }): TwoLinkResult;
  /** Minimizes sum r_i(x)^2; `residuals` returns the residual list, or null when x is outside its domain. */
  leastSquares(
    residuals: (x: Float64Array) => NumberList | null | undefined,
    x0: NumberList,
    options?: LeastSquaresOptions,
  ): LeastSquaresResult;
  /** 'two-link', 'lamp', 'arm7', 'humanoid'. */
  readonly presetNames: readonly string[];
  /** 'lamp-hop', 'arm-motion'. */
  readonly clipNames: readonly string[];
  /** Every Reason, indexed by the core's TerminationReason value. */
  readonly reasonNames: readonly Reason[];
  /** @deprecated since 0.2: renamed reasonNames. */
  readonly statusNames: readonly Reason[];
  /** The C++ defaults of every option (what an omitted option means). */
  readonly defaults: {
    readonly solve: Readonly<Required<Omit<SolveOptions, 'targets' | 'initial' | 'reference' | 'naturalness' | 'stop'>>> & {
      readonly naturalness: Readonly<Required<Omit<Naturalness, 'prior'>>>;
    };
    readonly leastSquares: Readonly<Required<Omit<LeastSquaresOptions, 'lower' | 'upper' | 'stop' | 'tolerance' | 'jacobian'>>> & {
      readonly jacobian: 'automatic' | 'forward' | 'central';
    };
  };
  /** The layouts, enum names and option tables the C++ bindings publish (bindings/contract.cpp). */
  readonly contract: unknown;
  /** Size bounds of every input (core/include/articulate/limits.h); exceeding one throws an Error. */
  readonly limits: Readonly<Limits>;
  /** Linear memory bytes, malloc'd bytes and the wasm stack pointer, for leak checks. */
  memory(): { heapBytes: number; mallocBytes: number; stackPointer: number };
}

/** Size bounds enforced on every input, so hostile documents and requests cannot exhaust memory or time. */
export interface Limits {
  /** Largest JSON document, in UTF-8 bytes (16 MiB). */
  maxJsonBytes: number;
  /** Most values (numbers, strings, arrays, objects, ...) in one JSON document (2^21). */
  maxJsonValues: number;
  /** Deepest nesting of JSON arrays and objects. */
  maxJsonDepth: number;
  /** Most joints in a skeleton (fixed joints count). */
  maxJoints: number;
  /** Most DOFs in a skeleton. */
  maxDofs: number;
  /** Most effectors in a skeleton. */
  maxEffectors: number;
  /** Most targets in one solve(). */
  maxTargets: number;
  /** Most hard constraints in one solve(). */
  maxConstraints: number;
  /** Largest `maxIterations`. */
  maxIterations: number;
  /** Largest `restarts`. */
  maxRestarts: number;
  /** Largest `maxIterations` when `history` is on. */
  maxHistoryLength: number;
  /** Most numbers a history may hold: `maxIterations` x parameters, when `history` is on. */
  maxHistoryValues: number;
  /** Most entries of `x0` in leastSquares(). */
  maxParameters: number;
  /** Most residuals in leastSquares(). */
  maxResiduals: number;
  /** Most Jacobian entries (residuals x parameters) in leastSquares(). */
  maxJacobianEntries: number;
  /** Largest URDF document, bytes (UTF-8). */
  maxUrdfBytes: number;
  /** Most XML elements in a URDF document. */
  maxUrdfElements: number;
}
