// ik-worker.mjs — a module Web Worker that owns an Articulate instance and solves off the main
// thread. Import maps do not reach workers, so import by URL (relative to this file), or bundle
// the worker. Messages in: {id, preset, solve: SolveOptions}. Messages out: {id, dofs, status,
// reached, effectors} or {id, error: 'field: problem'} (the Error's message, never an empty one).
import createArticulate from '../src/articulate.mjs';

const ready = createArticulate();
const skeletons = new Map();  // preset name -> Skeleton, created on first use

self.onmessage = async ({ data }) => {
  const { id } = data ?? {};
  try {
    const ik = await ready;
    if (typeof data?.preset !== 'string') throw new Error('preset: expected a preset name');
    if (!skeletons.has(data.preset)) skeletons.set(data.preset, ik.Skeleton.preset(data.preset));
    const sk = skeletons.get(data.preset);
    const res = sk.solve(data.solve);
    const { effectors } = sk.forward(res.dofs);
    // Typed arrays are copied by postMessage; transfer their buffers to avoid the copy.
    self.postMessage({ id, dofs: res.dofs, status: res.status, reached: res.reached, effectors }, [res.dofs.buffer, effectors.buffer]);
  } catch (e) {
    self.postMessage({ id, error: e instanceof Error ? e.message : String(e) });
  }
};
