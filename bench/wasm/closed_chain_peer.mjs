// closed-chain-ik (gkjohnson) on the Panda chain: Link -> Joint (fixed offset as the joint frame,
// one EZ degree of freedom with limits) -> Link ... -> fixed flange Joint -> flange Link, and a Goal
// restricted to the X, Y, Z degrees of freedom (position only) closed onto the flange link.
// The library stores frames and joint values in Float32Array, so its FK agrees with Articulate's
// only to float32 precision (~1e-7 m), which is checked and reported.

import { DOF, Goal, Joint, Link, Solver, SOLVE_STATUS } from 'closed-chain-ik/src/core/index.js';

import { FLANGE_D, LOWER, MID, UPPER, jointOffset } from './panda.mjs';

/** A closed-chain-ik Solver for the Panda flange position. */
export class ClosedChainPanda {
  constructor({ maxIterations = 100, tolerance = 1e-5 } = {}) {
    const base = new Link();
    this.joints = [];
    let parent = base;
    for (let i = 0; i < 7; i++) {
      const { position, alpha } = jointOffset(i);
      const joint = new Joint();
      joint.name = `panda_joint${i + 1}`;
      joint.setPosition(...position);
      joint.setQuaternion(Math.sin(0.5 * alpha), 0, 0, Math.cos(0.5 * alpha)); // x, y, z, w
      joint.setDoF(DOF.EZ);
      joint.setMinLimits(LOWER[i]);
      joint.setMaxLimits(UPPER[i]);
      const link = new Link();
      parent.addChild(joint);
      joint.addChild(link);
      this.joints.push(joint);
      parent = link;
    }
    const flangeJoint = new Joint(); // no degrees of freedom: a fixed offset
    flangeJoint.setPosition(0, 0, FLANGE_D);
    this.flange = new Link();
    parent.addChild(flangeJoint);
    flangeJoint.addChild(this.flange);

    this.goal = new Goal();
    this.goal.setDoF(DOF.X, DOF.Y, DOF.Z); // position-only goal
    this.goal.makeClosure(this.flange);

    this.solver = new Solver([base, this.goal]);
    this.solver.maxIterations = maxIterations;
    this.solver.translationConvergeThreshold = tolerance;
    // The default stall threshold (1e-4 rad) ends solves well before 1e-5 m is reached.
    this.solver.stallThreshold = 1e-7;
    this.position = new Float64Array(3);
    this.setJoints(MID);
  }

  /** Sets the joint angles (radians; stored as float32 by the library). */
  setJoints(q) {
    for (let i = 0; i < 7; i++) this.joints[i].setDoFValues(q[i]);
  }

  /** Flange world position (m) for joint angles q. */
  forward(q) {
    this.setJoints(q);
    this.flange.updateMatrixWorld();
    this.flange.getWorldPosition(this.position);
    return Array.from(this.position);
  }

  /** Resets to mid-limits and solves for the flange position; returns true when the solver reports convergence. */
  solve(position, out, offset) {
    this.setJoints(MID);
    this.goal.setPosition(position[0], position[1], position[2]);
    const status = this.solver.solve();
    for (let i = 0; i < 7; i++) out[offset + i] = this.joints[i].dofValues[DOF.EZ];
    return status[0] === SOLVE_STATUS.CONVERGED;
  }
}
