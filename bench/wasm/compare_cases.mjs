// The benchmarks of bench/wasm/compare.mjs for one build; compare.mjs imports this module once per
// build (under a distinct URL), so every build's calls have their own type feedback in V8.

import { makeHumanoidRestCases } from './humanoid.mjs';
import { makeArmTargets } from './targets.mjs';

/** The benchmarks of one build: name -> { run() (one pass; returns the item count), digest(hash) }. */
export function makeBenchmarks(ik) {
  const arm = ik.Skeleton.preset('arm7');
  const targets = makeArmTargets(arm);
  const body = ik.Skeleton.preset('humanoid');
  const cases = makeHumanoidRestCases(body);
  const rest = body.restPose;
  const solves = (skeleton, problems, prepare) => {
    const out = [];
    return {
      run() {
        out.length = 0;
        for (let i = 0; i < problems.length; i++) {
          if (prepare) prepare(i);
          const r = skeleton.solve(problems[i]);
          out.push(r);
        }
        return problems.length;
      },
      digest(hash) {
        for (const r of out) {
          hash.update(new Uint8Array(Float64Array.from(r.dofs).buffer));
          hash.update(`${r.reached} ${r.attempts} ${r.totalIterations};`);
        }
      },
    };
  };
  const list = arm.targets([{ effector: 'flange', position: targets[0].position }]);
  const listRequest = { targets: list, restarts: 10 };
  const buffer = arm.forwardBuffer();
  const fkPositions = new Float64Array(3 * targets.length);
  const inner = 20;
  return {
    'PositionIk7, target arrays (us/solve)': solves(arm, targets.map((t) => ({ targets: [{ effector: 'flange', position: t.position }], restarts: 10 }))),
    'PositionIk7, one TargetList (us/solve)': solves(arm, targets.map(() => listRequest), (i) => list.setPosition(0, targets[i].position)),
    'PoseIk7 iter30_restarts25 (us/solve)': solves(arm, targets.map((t) => ({
      targets: [{ effector: 'flange', position: t.position, orientation: t.orientation }],
      tolerance: 1e-5, hardLimits: true, maxIterations: 30, restarts: 25,
    }))),
    'Fk7, forward(q, forwardBuffer()) (ns/call)': {
      run() {
        for (let r = 0; r < inner; r++)
          for (let i = 0; i < targets.length; i++) {
            const e = arm.forward(targets[i].dofs, buffer).effectors;
            fkPositions[3 * i] = e[0];
            fkPositions[3 * i + 1] = e[1];
            fkPositions[3 * i + 2] = e[2];
          }
        return inner * targets.length;
      },
      digest(hash) { hash.update(new Uint8Array(fkPositions.buffer)); },
      ns: true,
    },
    'HumanoidIk5 natural from rest (us/solve)': solves(body, cases.map((t) => ({
      targets: t, initial: rest, reference: rest, regularization: 1e-3, maxIterations: 30,
      naturalness: { prior: 'examples', priorWeight: 1e-3 },
    }))),
  };
}

