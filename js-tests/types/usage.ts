// Compiled by js-tests/types.test.mjs with `tsc --noEmit` against web/types/articulate.d.ts.
import createArticulate, { type ForwardBuffer, type Reason, type SolveResult, type TargetList } from 'articulate-ik';

async function main(): Promise<number> {
  const ik = await createArticulate();
  const arm = ik.Skeleton.preset('two-link', { l1: 1, l2: 0.8 });
  const lamp = ik.Skeleton.preset('lamp', { p0: [0.3, -0.1] });
  const fk = arm.forward(Float64Array.of(0.3, 0.5));
  const tipX: number = fk.effectors[0];
  const jac: Float64Array = arm.jacobian([0.3, 0.5], 'tip');
  const two = ik.twoLinkIK({ l1: 1, l2: 0.8, x: 1.2, y: 0.4 });
  const first: [number, number] | undefined = two.solutions[0];
  const res: SolveResult = arm.solve({
    targets: [{ effector: 'tip', position: [1.2, 0.4], weight: 1, orientation: 0.5 }],
    method: 'gn', stopRule: 'either', jacobian: 'central', naturalness: { limitWeight: 1, prior: null }, history: true, maxSeconds: 0.004,
  });
  const status: Reason = res.reason;
  const positionError: number = res.targets[0].positionError;
  const list: TargetList = arm.targets([{ effector: 'tip', position: [1.2, 0.4] }]);
  list.setPosition(0, [1.1, 0.5]);
  const again = arm.solve({ targets: list, initial: res.dofs });
  const reused = arm.forward(again.dofs, fk);
  const buffer = arm.forwardBuffer();
  const inPlace: ForwardBuffer = arm.forward(again.dofs, buffer);
  const axisX: number = inPlace.effectorRotations[0] + inPlace.effectorOrientations[0] + buffer.dofs[0];
  buffer.dispose();
  const defaultIterations: number = ik.defaults.solve.maxIterations + ik.defaults.leastSquares.residualTolerance;
  const timedOut: boolean = status === 'time-limit' && ik.limits.maxTargets > 0;
  const ls = ik.leastSquares((x) => [3 * x[0] + 2 * x[1] - 5, 4 * x[0] - 5 * x[1] - 6], [0, 0], { method: 'lm', residualTolerance: 1e-12 });
  const clip = ik.Clip.preset('lamp-hop', lamp);
  const pose: Float64Array = clip.sample(clip.duration / 2);
  const prior = lamp.fitPrior([lamp.restPose, pose]);
  lamp.solve({ targets: [{ effector: 'head', position: [1, 1] }], naturalness: { prior, priorWeight: 0.1 } });
  // Centre of mass (issue 12)
  const com: [number, number, number] = lamp.centerOfMass(lamp.restPose);
  const mass: number = lamp.totalMass + lamp.joints[0].mass + lamp.joints[0].centerOfMass[1];
  lamp.solve({ targets: [{ centerOfMass: [com[0], 0], up: [0, 1, 0], weight: 2 }, { effector: 'foot', position: [0, 0] }] });
  ik.Skeleton.preset('humanoid', { height: 1.7, mass: 60 });
  // @ts-expect-error: 'newton' is not a method
  arm.solve({ targets: [], method: 'newton' });
  // @ts-expect-error: unknown option key
  arm.solve({ targets: [], maxIteration: 3 });
  // Swing-twist cones and look-at targets (issue 12)
  const body = ik.Skeleton.preset('humanoid');
  const cone = body.joints[4].swingTwist;
  const halfAngle: number = cone === undefined ? 0 : cone.swing[0] + cone.swingAxes[0][0];
  const clamped: Float64Array = body.clampToLimits(body.restPose);
  const look = body.solve({ targets: [{ effector: 'head', lookAt: [0, 1.6, 2], axis: [0, 0, 1], lookAtWeight: 1 }] });
  const lookAtError: number = look.targets[0].lookAtError + halfAngle + clamped[0];
  body.targets([{ effector: 'head', lookAt: [0, 1.6, 2] }]).setLookAt(0, [1, 1.6, 2]);
  // URDF and DH (issue 13)
  const robot = ik.Skeleton.fromURDF('<robot name="r"><link name="a"/></robot>', { useSafetyLimits: true });
  const shapes: readonly string[] = robot.urdfVisuals.map((v) => v.shape);
  const text: string = robot.toURDF();
  const dh = ik.Skeleton.fromDH([{ a: 0.1, alpha: 1.5, type: 'prismatic', lower: null }], { convention: 'modified' });
  // @ts-expect-error: unknown convention
  ik.Skeleton.fromDH([], { convention: 'craig' });
  void [shapes, text, dh];
  arm.dispose();
  return tipX + jac[0] + (first?.[0] ?? 0) + ls.x[0] + (status.length > 0 && !timedOut ? 1 : 0) + (res.history?.length ?? 0) + positionError + reused.joints[0] + axisX + defaultIterations + mass + lookAtError;
}

void main();
