// three.js CCDIKSolver (three/examples/jsm/animation/CCDIKSolver.js) on the Panda chain, built as a
// SkinnedMesh bone hierarchy: per joint a fixed "offset" bone (RotX(alpha) TransX(a) TransZ(d)) and a
// joint bone that only rotates about its local z (CCD link with `limitation` = z and z limits).

import { Bone, BufferGeometry, MeshBasicMaterial, Skeleton, SkinnedMesh, Vector3 } from 'three';
import { CCDIKSolver } from 'three/examples/jsm/animation/CCDIKSolver.js';

import { FLANGE_D, LOWER, MID, UPPER, jointOffset, wrapToLimits } from './panda.mjs';

/** A CCDIKSolver for the Panda flange position; `passes` is CCD's `iteration` budget per solve. */
export class ThreeCcdPanda {
  constructor({ passes = 100 } = {}) {
    const bones = [];
    const add = (bone, parent) => {
      if (parent) parent.add(bone);
      bones.push(bone);
      return bone;
    };
    const base = add(new Bone(), null);
    this.joints = [];
    let parent = base;
    for (let i = 0; i < 7; i++) {
      const { position, alpha } = jointOffset(i);
      const offset = add(new Bone(), parent);
      offset.position.set(...position);
      offset.rotation.set(alpha, 0, 0);
      const joint = add(new Bone(), offset);
      joint.name = `panda_joint${i + 1}`;
      this.joints.push({ bone: joint, index: bones.length - 1 });
      parent = joint;
    }
    this.flange = add(new Bone(), parent);
    this.flange.position.set(0, 0, FLANGE_D);
    const flangeIndex = bones.length - 1;
    this.target = add(new Bone(), base);
    const targetIndex = bones.length - 1;

    this.mesh = new SkinnedMesh(new BufferGeometry(), new MeshBasicMaterial());
    this.mesh.add(base);
    this.mesh.bind(new Skeleton(bones));

    const z = new Vector3(0, 0, 1);
    // CCD links run from the effector's joint toward the base.
    const links = this.joints
      .map(({ index }, i) => ({
        index,
        limitation: z,
        rotationMin: new Vector3(0, 0, LOWER[i]),
        rotationMax: new Vector3(0, 0, UPPER[i]),
      }))
      .reverse();
    this.ik = { target: targetIndex, effector: flangeIndex, links, iteration: passes };
    // CCDIKSolver warns that consecutive links are not parent and child: the fixed offset bones sit
    // between them by design (a CCD link must rotate about one local axis only).
    const warn = console.warn;
    console.warn = () => {};
    try {
      this.solver = new CCDIKSolver(this.mesh, [this.ik]);
    } finally {
      console.warn = warn;
    }
    this.effectorPosition = new Vector3();
    this.setJoints(MID);
  }

  /** Sets the joint angles (radians) and updates every world matrix. */
  setJoints(q) {
    for (let i = 0; i < 7; i++) this.joints[i].bone.quaternion.set(0, 0, Math.sin(0.5 * q[i]), Math.cos(0.5 * q[i]));
    this.mesh.updateMatrixWorld(true);
  }

  /** Flange world position (m) for joint angles q. */
  forward(q) {
    this.setJoints(q);
    return this.effectorPosition.setFromMatrixPosition(this.flange.matrixWorld).toArray();
  }

  /** Writes the current joint angles into out[offset..offset+7), mapped into each joint's limit window. */
  readJoints(out, offset = 0) {
    for (let i = 0; i < 7; i++) {
      const { z, w } = this.joints[i].bone.quaternion;
      out[offset + i] = wrapToLimits(i, 2 * Math.atan2(z, w));
    }
  }

  /** CCD as shipped: resets to mid-limits and runs `passes` CCD passes (it stops early only when no link moves). */
  solve(position, out, offset) {
    this.setJoints(MID);
    this.target.position.set(position[0], position[1], position[2]);
    this.target.updateMatrixWorld(true);
    this.solver.update();
    this.readJoints(out, offset);
  }

  /**
   * CCD with a convergence test: one pass at a time, stopping once the flange is within `tolerance`
   * meters of the target (the test CCDIKSolver itself lacks), at most `passes` passes.
   * @returns the number of passes run.
   */
  solveUntil(position, tolerance, out, offset) {
    this.setJoints(MID);
    this.target.position.set(position[0], position[1], position[2]);
    this.target.updateMatrixWorld(true);
    const passes = this.ik.iteration;
    this.ik.iteration = 1;
    const tol2 = tolerance * tolerance;
    let n = 0;
    try {
      while (n < passes) {
        this.solver.updateOne(this.ik);
        n++;
        const e = this.effectorPosition.setFromMatrixPosition(this.flange.matrixWorld);
        const dx = e.x - position[0], dy = e.y - position[1], dz = e.z - position[2];
        if (dx * dx + dy * dy + dz * dz <= tol2) break;
      }
    } finally {
      this.ik.iteration = passes;
    }
    this.readJoints(out, offset);
    return n;
  }
}
