// Hostile input through the JS API: non-finite, huge and tiny numbers, wrong lengths and types,
// unknown names, cycles, duplicates, very deep and oversized JSON. Every call must throw an Error
// whose message starts with the field, and the module must still solve correctly afterwards.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import createArticulate from '../web/src/articulate.mjs';
import { assertFieldError } from './support.mjs';

const ik = await createArticulate();
const arm = ik.Skeleton.preset('two-link');
const lamp = ik.Skeleton.preset('lamp');
const good = { targets: [{ effector: 'tip', position: [1.2, 0.4] }] };
const withTarget = (target) => ({ targets: [{ effector: 'tip', position: [1.2, 0.4], ...target }] });
const withOptions = (options) => ({ ...good, ...options });

const doc = (joints, effectors = []) =>
  JSON.stringify({ format: 'articulate-skeleton', version: 1, joints, effectors });
const jointA = (extra = {}) => ({ name: 'a', type: 'revolute', axis: [0, 0, 1], dofs: [{ name: 'q0', lower: -1, upper: 1 }], ...extra });
const withDof = (dof) => doc([jointA({ dofs: [{ name: 'q0', ...dof }] })]);
// JSON.stringify writes NaN and Infinity as null; a literal that overflows a double stands in for
// infinity in JSON text.
const overflow = (text, key) => text.replace(`"${key}"`, '1e999');
const skeleton = (text) => () => ik.Skeleton.fromJSON(text);

// Chains at the joint limit (so the whole tree is walked), one joint past it, and 100000-deep
// nesting, which the parser stops at ik.limits.maxJsonDepth.
const { maxJoints, maxJsonDepth, maxJsonBytes, maxTargets, maxIterations, maxRestarts, maxHistoryLength } = ik.limits;
const chainOf = (count) => {
  const joints = [{ name: 'j0', type: 'fixed' }];
  for (let i = 1; i < count; ++i) joints.push({ name: `j${i}`, parent: `j${i - 1}`, type: 'fixed' });
  return joints;
};
const chain = chainOf(maxJoints);
const brokenChain = doc(chain.map((j, i) => (i === maxJoints - 1 ? { ...j, parent: 'nowhere' } : j)));
const cycle = doc(chain.map((j, i) => (i === 0 ? { ...j, parent: `j${maxJoints - 1}` } : j)));
const tooManyJoints = doc(chainOf(maxJoints + 1));
const DEEP = 100000;
const deepArrays = `{"format": "articulate-skeleton", "version": 1, "joints": ${'['.repeat(DEEP)}${']'.repeat(DEEP)}}`;
// The array that would open level maxJsonDepth + 1 ("joints" is level 2).
const tooDeepPath = `joints${'[0]'.repeat(maxJsonDepth - 1)}`;
const overLimit = doc([jointA()]) + ' '.repeat(maxJsonBytes);
// Three-byte UTF-8 characters: within the limit in UTF-16 units, over it in bytes.
const overLimitInBytes = `{"format": "articulate-skeleton", "version": 1, "name": "${'\u20ac'.repeat(maxJsonBytes / 3 + 1)}"}`;
const manyTargets = { targets: Array.from({ length: maxTargets + 1 }, () => good.targets[0]) };
const oversized = `{"format": "articulate-skeleton", "version": 1, "name": "${'x'.repeat(8 << 20)}", "joints": [], "effectorz": []}`;

const poseDoc = (dofs) => JSON.stringify({ format: 'articulate-pose', version: 1, dofs });
const clipDoc = (fields) => JSON.stringify({ format: 'articulate-clip', version: 1, name: 'c', ...fields });

// Hard constraints (issue 12): the plane y >= -5 on the arm's tip, one field broken per case.
function constraintCases() {
  const floor = { kind: 'half-space', effector: 0, normal: [0, 1], offset: -5 };
  const solveWith = (edit, count = 1) => () => arm.solve({
    ...good, constraints: Array.from({ length: count }, (_, i) => (i === count - 1 ? { ...floor, ...edit } : floor)),
  });
  return [
    ['constraint normal zero', solveWith({ normal: [0, 0] }), 'constraints[0].normal'],
    ['constraint normal NaN', solveWith({ normal: [NaN, 1] }), 'constraints[0].normal'],
    ['constraint normal out of the plane', solveWith({ normal: [0, 1, 1] }), 'constraints[0].normal'],
    ['constraint normal of one number', solveWith({ normal: [1] }), 'constraints[0].normal'],
    ['constraint offset missing', solveWith({ offset: undefined }), 'constraints[0].offset'],
    ['constraint offset Infinity', solveWith({ offset: Infinity }), 'constraints[0].offset'],
    ['constraint margin negative', solveWith({ margin: -1e-300 }), 'constraints[0].margin'],
    ['constraint unknown effector', solveWith({ effector: 'nope' }, 2), 'constraints[1].effector'],
    ['constraint unknown joint', solveWith({ kind: 'link-half-space', effector: undefined, joint: 'nope' }), 'constraints[0].joint'],
    ['constraint unknown kind', solveWith({ kind: 'balance-beam' }), 'constraints[0].kind'],
    ['constraint unknown key', solveWith({ effektor: 0 }), 'constraints[0].effektor'],
    ['constraint not an object', () => arm.solve({ ...good, constraints: [null] }), 'constraints[0]'],
    ['constraints not an array', () => arm.solve({ ...good, constraints: 3 }), 'constraints'],
    ['one constraint more than maxConstraints', solveWith({}, ik.limits.maxConstraints + 1), 'constraints'],
    ['balance support not an array', () => arm.solve({ ...good, constraints: [{ kind: 'balance', support: 'tip' }] }), 'constraints[0].support'],
    ['balance support unknown effector', () => arm.solve({ ...good, constraints: [{ kind: 'balance', support: [0, 'nope'] }] }), 'constraints[0].support[1]'],
    ['balance on a massless skeleton', () => ik.Skeleton.fromJSON(doc([jointA()], [{ name: 'e', joint: 'a' }]))
      .solve({ targets: [{ effector: 'e', position: [0, 0] }], constraints: [{ kind: 'balance', support: [0, 0] }] }), 'constraints[0].kind'],
    ['balance with a normal', () => arm.solve({ ...good, constraints: [{ kind: 'balance', support: [0, 0], normal: [0, 1] }] }), 'constraints[0].normal'],
  ];
}

// [description, call, field named by the message]
const cases = [
  // Skeleton JSON: overflowing numbers in every numeric field.
  ['translation overflows', skeleton(overflow(doc([jointA({ offset: { translation: ['X', 0, 0] } })]), 'X')), 'joints[0].offset.translation[0]'],
  ['rotation overflows', skeleton(overflow(doc([jointA({ offset: { rotation: [1, 0, 'X', 0] } })]), 'X')), 'joints[0].offset.rotation[2]'],
  ['angle overflows', skeleton(overflow(doc([{ name: 'a', type: 'fixed', offset: { angle: 'X' } }]), 'X')), 'joints[0].offset.angle'],
  ['axis overflows', skeleton(overflow(doc([jointA({ axis: [0, 0, 'X'] })]), 'X')), 'joints[0].axis[2]'],
  ['rest overflows', skeleton(overflow(withDof({ rest: 'X' }), 'X')), 'joints[0].dofs[0].rest'],
  ['lower overflows', skeleton(overflow(withDof({ lower: 'X' }), 'X')), 'joints[0].dofs[0].lower'],
  ['upper overflows', skeleton(overflow(withDof({ upper: 'X' }), 'X')), 'joints[0].dofs[0].upper'],
  ['effector point overflows', skeleton(overflow(doc([jointA()], [{ name: 'e', joint: 'a', point: [0, 'X'] }]), 'X')), 'effectors[0].point[1]'],
  ['NaN literal', skeleton(doc([jointA()]).replace('[0,0,1]', '[0,NaN,1]')), 'json'],
  // Huge and tiny values.
  ['zero axis', skeleton(doc([jointA({ axis: [0, 0, 0] })])), 'joints[0].axis'],
  ['huge axis', skeleton(doc([jointA({ axis: [1e300, 0, 0] })])), 'joints[0].axis'],
  ['tiny axis', skeleton(doc([jointA({ axis: [5e-324, 0, 0] })])), 'joints[0].axis'],
  ['huge rest outside the limits', skeleton(withDof({ rest: 1e300, upper: 1 })), 'joints[0].dofs[0].rest'],
  ['lower above upper', skeleton(withDof({ lower: 1, upper: -1 })), 'joints[0].dofs[0].lower'],
  // Wrong lengths, unknown names, cycles, duplicates.
  ['translation of one number', skeleton(doc([jointA({ offset: { translation: [1] } })])), 'joints[0].offset.translation'],
  ['rotation of five numbers', skeleton(doc([jointA({ offset: { rotation: [1, 0, 0, 0, 0] } })])), 'joints[0].offset.rotation'],
  ['two DOFs on a revolute joint', skeleton(doc([jointA({ dofs: [{}, {}] })])), 'joints[0].dofs'],
  ['unknown joint type', skeleton(doc([{ name: 'a', type: 'hinge' }])), 'joints[0].type'],
  ['unknown parent', skeleton(doc([jointA(), { name: 'b', parent: 'zz', type: 'fixed' }])), 'joints[1].parent'],
  ['self parent', skeleton(doc([{ name: 'a', parent: 'a', type: 'fixed' }])), 'joints[0].parent'],
  ['duplicate joint name', skeleton(doc([jointA(), jointA()])), 'joints[1].name'],
  ['duplicate effector name', skeleton(doc([jointA()], [{ name: 'e', joint: 'a' }, { name: 'e', joint: 'a' }])), 'effectors[1].name'],
  ['duplicate JSON key', skeleton('{"format": "articulate-skeleton", "format": "x"}'), 'format'],
  ['effector on an unknown joint', skeleton(doc([jointA()], [{ name: 'e', joint: 'hand' }])), 'effectors[0].joint'],
  // Deep, truncated, oversized, mistyped.
  [`chain of ${maxJoints} joints with an unknown parent at the bottom`, skeleton(brokenChain), `joints[${maxJoints - 1}].parent`],
  [`cycle of ${maxJoints} joints`, skeleton(cycle), 'joints[0].parent'],
  [`${maxJoints + 1} joints`, skeleton(tooManyJoints), 'joints'],
  ['100000-deep nested arrays', skeleton(deepArrays), tooDeepPath],
  ['document one byte over maxJsonBytes', skeleton(overLimit), 'json'],
  ['document over maxJsonBytes in UTF-8 only', skeleton(overLimitInBytes), 'json'],
  ['pose array with one value more than maxJsonValues', () => arm.poseFromJSON(`[${'0,'.repeat(ik.limits.maxJsonValues - 1)}0]`), `dofs[${ik.limits.maxJsonValues - 1}]`],
  ['truncated document', skeleton(doc([jointA()]).slice(0, 50)), 'json'],
  ['empty text', skeleton(''), 'json'],
  ['8 MB name then a misspelt field', skeleton(oversized), 'effectorz'],
  ['JSON text is a number', () => ik.Skeleton.fromJSON(42), 'json'],
  ['joints is a string', skeleton(doc('a')), 'joints'],
  ['rest is a string', skeleton(withDof({ rest: '0' })), 'joints[0].dofs[0].rest'],
  // Targets.
  ['target x NaN', () => arm.solve(withTarget({ position: [NaN, 0.4] })), 'targets[0].position[0]'],
  ['target y Infinity', () => arm.solve(withTarget({ position: [1.2, Infinity] })), 'targets[0].position[1]'],
  ['target z -Infinity', () => arm.solve(withTarget({ position: [1.2, 0.4, -Infinity] })), 'targets[0].position[2]'],
  ['target position of four numbers', () => arm.solve(withTarget({ position: [1, 2, 3, 4] })), 'targets[0].position'],
  ['target weight NaN', () => arm.solve(withTarget({ weight: NaN })), 'targets[0].weight'],
  ['target weight -Infinity', () => arm.solve(withTarget({ weight: -Infinity })), 'targets[0].weight'],
  ['target orientation weight Infinity', () => arm.solve(withTarget({ orientation: [1, 0, 0, 0], orientationWeight: Infinity })), 'targets[0].orientationWeight'],
  ['target orientation NaN', () => arm.solve(withTarget({ orientation: [NaN, 0, 0, 0] })), 'targets[0].orientation[3]'],
  ['target orientation huge', () => arm.solve(withTarget({ orientation: [1e300, 0, 0, 0] })), 'targets[0].orientation'],
  ['target orientation of three numbers', () => arm.solve(withTarget({ orientation: [1, 0, 0] })), 'targets[0].orientation'],
  ['unknown effector', () => arm.solve(withTarget({ effector: 'nose' })), 'targets[0].effector'],
  ['look-at point NaN', () => arm.solve(withTarget({ lookAt: [NaN, 0], axis: [1, 0, 0] })), 'targets[0].lookAt[0]'],
  ['look-at point of four numbers', () => arm.solve(withTarget({ lookAt: [1, 2, 3, 4], axis: [1, 0, 0] })), 'targets[0].lookAt'],
  ['look-at axis zero', () => arm.solve(withTarget({ lookAt: [1, 1], axis: [0, 0, 0] })), 'targets[0].axis'],
  ['look-at axis along z in 2D', () => arm.solve(withTarget({ lookAt: [1, 1] })), 'targets[0].axis'],
  ['look-at axis Infinity', () => arm.solve(withTarget({ lookAt: [1, 1], axis: [Infinity, 0, 0] })), 'targets[0].axis[0]'],
  ['look-at axis without lookAt', () => arm.solve(withTarget({ axis: [1, 0, 0] })), 'targets[0].axis'],
  ['look-at weight NaN', () => arm.solve(withTarget({ lookAt: [1, 1], axis: [1, 0, 0], lookAtWeight: NaN })), 'targets[0].lookAtWeight'],
  ['swing-twist swing zero', skeleton(doc([{ name: 'b', type: 'ball', swingTwist: { axis: [0, 1, 0], swing: [0, 1], twist: [-1, 1] } }])), 'joints[0].swingTwist.swing[0]'],
  ['swing-twist twist reversed', skeleton(doc([{ name: 'b', type: 'ball', swingTwist: { axis: [0, 1, 0], swing: [1, 1], twist: [1, -1] } }])), 'joints[0].swingTwist.twist'],
  ['swing-twist axis zero', skeleton(doc([{ name: 'b', type: 'ball', swingTwist: { axis: [0, 0, 0], swing: [1, 1], twist: [-1, 1] } }])), 'joints[0].swingTwist.axis'],
  ['swing-twist on a revolute joint', skeleton(doc([jointA({ swingTwist: { axis: [0, 1, 0], swing: [1, 1], twist: [-1, 1] } })])), 'joints[0].swingTwist'],
  ['clampToLimits NaN', () => arm.clampToLimits([NaN, 0]), 'dofs[0]'],
  ['effector index out of range', () => arm.solve(withTarget({ effector: 7 })), 'targets[0].effector'],
  ['second target NaN', () => arm.solve({ targets: [good.targets[0], { effector: 'tip', position: [0, NaN] }] }), 'targets[1].position[1]'],
  ['targets is an object', () => arm.solve({ targets: {} }), 'targets'],
  // Masses and centre-of-mass targets (issue 12).
  ['mass negative', skeleton(doc([{ name: 'a', type: 'fixed', mass: -1 }])), 'joints[0].mass'],
  ['mass overflows', skeleton(overflow(doc([{ name: 'a', type: 'fixed', mass: 'X' }]), 'X')), 'joints[0].mass'],
  ['mass a string', skeleton(doc([{ name: 'a', type: 'fixed', mass: 'heavy' }])), 'joints[0].mass'],
  ['centre of mass overflows', skeleton(overflow(doc([{ name: 'a', type: 'fixed', centerOfMass: [0, 'X', 0] }]), 'X')), 'joints[0].centerOfMass[1]'],
  ['centre of mass of massless skeleton', () => ik.Skeleton.fromJSON(doc([jointA()])).centerOfMass([0]), 'skeleton.totalMass'],
  ['com target NaN', () => arm.solve({ targets: [{ centerOfMass: [NaN, 0] }] }), 'targets[0].centerOfMass[0]'],
  ['com target with an effector', () => arm.solve({ targets: [{ centerOfMass: [0, 0], effector: 'tip' }] }), 'targets[0].effector'],
  ['com target up along z (2D)', () => arm.solve({ targets: [{ centerOfMass: [0, 0], up: [0, 0, 1] }] }), 'targets[0].up'],
  ['com target up of two numbers', () => arm.solve({ targets: [{ centerOfMass: [0, 0], up: [0, 1] }] }), 'targets[0].up'],
  ['com target weight negative', () => arm.solve({ targets: [{ centerOfMass: [0, 0], weight: -1 }] }), 'targets[0].weight'],
  ['com target on a massless skeleton', () => ik.Skeleton.fromJSON(doc([jointA()], [{ name: 'e', joint: 'a' }])).solve({ targets: [{ centerOfMass: [0, 0, 0] }] }), 'targets[0].centerOfMass'],
  // Initial pose and options.
  ['initial NaN', () => arm.solve(withOptions({ initial: [0, NaN] })), 'initial[1]'],
  ['initial too long', () => arm.solve(withOptions({ initial: [0, 0, 0] })), 'initial'],
  ['maxIterations NaN', () => arm.solve(withOptions({ maxIterations: NaN })), 'options.maxIterations'],
  ['maxIterations huge', () => arm.solve(withOptions({ maxIterations: 1e300 })), 'options.maxIterations'],
  ['maxIterations -Infinity', () => arm.solve(withOptions({ maxIterations: -Infinity })), 'options.maxIterations'],
  ['stepSize NaN', () => arm.solve(withOptions({ stepSize: NaN })), 'options.stepSize'],
  ['stepSize Infinity', () => arm.solve(withOptions({ stepSize: Infinity })), 'options.stepSize'],
  ['stepSize tiny negative', () => arm.solve(withOptions({ stepSize: -5e-324 })), 'options.stepSize'],
  ['tolerance NaN', () => arm.solve(withOptions({ tolerance: NaN })), 'options.tolerance'],
  ['tolerance 0', () => arm.solve(withOptions({ tolerance: 0 })), 'options.tolerance'],
  ['stepTolerance Infinity', () => arm.solve(withOptions({ stepTolerance: Infinity })), 'options.stepTolerance'],
  ['regularization NaN', () => arm.solve(withOptions({ regularization: NaN })), 'options.regularization'],
  ['reference Infinity', () => arm.solve(withOptions({ reference: [Infinity, 0] })), 'options.reference[0]'],
  ['limitWeight NaN', () => arm.solve(withOptions({ naturalness: { limitWeight: NaN } })), 'options.naturalness.limitWeight'],
  ['limitMargin -Infinity', () => arm.solve(withOptions({ naturalness: { limitMargin: -Infinity } })), 'options.naturalness.limitMargin'],
  ['priorWeight Infinity', () => arm.solve(withOptions({ naturalness: { priorWeight: Infinity } })), 'options.naturalness.priorWeight'],
  ['restarts huge', () => arm.solve(withOptions({ restarts: 2 ** 40 })), 'options.restarts'],
  ['restarts one over the limit', () => arm.solve(withOptions({ restarts: maxRestarts + 1 })), 'options.restarts'],
  ['maxIterations one over the limit', () => arm.solve(withOptions({ maxIterations: maxIterations + 1 })), 'options.maxIterations'],
  ['history longer than maxHistoryLength', () => arm.solve(withOptions({ history: true, maxIterations: maxHistoryLength + 1 })), 'options.maxIterations'],
  ['one target more than maxTargets', () => arm.solve(manyTargets), 'targets'],
  ...constraintCases(),
  ['leastSquares with more parameters than maxParameters', () => ik.leastSquares((x) => [x[0]], new Float64Array(ik.limits.maxParameters + 1)), 'x0'],
  ['leastSquares with more residuals than maxResiduals', () => ik.leastSquares(() => new Float64Array(ik.limits.maxResiduals + 1), [0]), 'residuals'],
  ['restarts NaN', () => arm.solve(withOptions({ restarts: NaN })), 'options.restarts'],
  ['maxStepNorm NaN', () => arm.solve(withOptions({ maxStepNorm: NaN })), 'options.maxStepNorm'],
  ['maxStepNorm 0', () => arm.solve(withOptions({ maxStepNorm: 0 })), 'options.maxStepNorm'],
  ['maxStepNorm -Infinity', () => arm.solve(withOptions({ maxStepNorm: -Infinity })), 'options.maxStepNorm'],
  ['maxSeconds NaN', () => arm.solve(withOptions({ maxSeconds: NaN })), 'options.maxSeconds'],
  ['maxSeconds -Infinity', () => arm.solve(withOptions({ maxSeconds: -Infinity })), 'options.maxSeconds'],
  ['method is a number', () => arm.solve(withOptions({ method: 1 })), 'options.method'],
  // Forward kinematics, poses and clips.
  ['forward with NaN', () => arm.forward([NaN, 0]), 'dofs[0]'],
  ['forward with too many DOFs', () => arm.forward([0, 0, 0]), 'dofs'],
  ['pose with an unknown DOF', () => arm.poseFromJSON(poseDoc({ nope: 1 })), 'dofs.nope'],
  ['pose value overflows', () => arm.poseFromJSON(poseDoc({ theta1: 'X' }).replace('"X"', '1e999')), 'dofs.theta1'],
  ['pose array too short', () => arm.poseFromJSON('[0]'), 'dofs'],
  ['poseToJSON with Infinity', () => arm.poseToJSON([Infinity, 0]), 'pose[0]'],
  ['clip key time overflows', () => ik.Clip.fromJSON(clipDoc({ keys: [{ time: 'X', values: [0, 0] }] }).replace('"X"', '-1e999'), arm), 'keys[0].time'],
  ['clip key times not increasing', () => ik.Clip.fromJSON(clipDoc({ keys: [{ time: 1, values: [0, 0] }, { time: 0, values: [0, 0] }] }), arm), 'keys[1].time'],
  ['clip values too long', () => ik.Clip.fromJSON(clipDoc({ keys: [{ time: 0, values: [0, 0, 0] }] }), arm), 'keys[0].values'],
  ['clip for the lamp with an arm DOF', () => ik.Clip.fromJSON(clipDoc({ dofs: ['theta9'], keys: [{ time: 0, values: [0] }] }), lamp), 'dofs[0]'],
  ['clip sample at NaN', () => ik.Clip.preset('arm-motion').sample(NaN), 't'],
];

function assertStillSolves() {
  const res = arm.solve(good);
  assert.equal(res.reached, true);
  const [t1, t2] = res.dofs;
  assert.ok(Math.abs(Math.cos(t1) + 0.8 * Math.cos(t1 + t2) - 1.2) < 1e-5, `tip x after ${res.dofs}`);
  assert.ok(Math.abs(Math.sin(t1) + 0.8 * Math.sin(t1 + t2) - 0.4) < 1e-5, `tip y after ${res.dofs}`);
}

test('ik.limits publishes the core\'s size bounds (limits.h), frozen', () => {
  assert.deepEqual({ ...ik.limits }, {
    maxJsonBytes: 16 * 2 ** 20, maxJsonValues: 2 ** 21, maxJsonDepth: 64, maxJoints: 10000, maxDofs: 1000, maxEffectors: 1000,
    maxTargets: 1000, maxConstraints: 1000, maxIterations: 100000, maxRestarts: 100, maxHistoryLength: 10000, maxHistoryValues: 2 ** 24,
    maxParameters: 10000, maxResiduals: 1000000, maxJacobianEntries: 2 ** 24, maxUrdfBytes: 16 * 2 ** 20,
    maxUrdfElements: 10000,
  });
  assert.ok(Object.isFrozen(ik.limits));
});

// URDF (issue 13): XPath-like fields, 1-based.
const urdfJoint = (inner) => '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute">'
  + `<parent link="a"/><child link="b"/>${inner}<limit lower="-1" upper="1"/></joint></robot>`;
cases.push(
  ['urdf truncated', () => ik.Skeleton.fromURDF('<robot name="r"><link name="a"/><jo'), 'xml'],
  ['urdf without robot', () => ik.Skeleton.fromURDF('<robo/>'), 'robot'],
  ['urdf huge number', () => ik.Skeleton.fromURDF(urdfJoint('<origin xyz="1e999 0 0"/>')), 'robot/joint[1]/origin@xyz'],
  ['urdf zero axis', () => ik.Skeleton.fromURDF(urdfJoint('<axis xyz="0 0 0"/>')), 'robot/joint[1]/axis@xyz'],
  ['urdf mimic of unknown', () => ik.Skeleton.fromURDF(urdfJoint('<mimic joint="ghost"/>')), 'robot/joint[1]/mimic@joint'],
  ['urdf too many elements', () => ik.Skeleton.fromURDF(`<robot>${'<'.repeat(30001)}`), 'xml'],
  ['urdf oversized', () => ik.Skeleton.fromURDF(' '.repeat(16 * 2 ** 20 + 1)), 'urdf'],
  ['dh non-finite', () => ik.Skeleton.fromDH([{ d: Infinity }]), 'rows[0].d'],
);

test('the hostile table has at least 40 entries', () => {
  assert.ok(cases.length >= 40, `${cases.length} cases`);
});

for (const [description, call, field] of cases) {
  test(`hostile input: ${description} -> "${field}: ..." and the next solve works`, () => {
    assertFieldError(call, field);
    assertStillSolves();
  });
}
