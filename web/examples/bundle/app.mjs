// app.mjs — the bundler example: the page a user writes with `npm install articulate-ik`, bundled
// by esbuild and by Vite (build.mjs). The bundle does not know where the .wasm file went, so
// locateFile points at the copy next to the page (build.mjs puts it there; with Vite you can also
// `import wasmUrl from 'articulate-ik/build/wasm/articulate_wasm.wasm?url'`-style asset imports).
import createArticulate from 'articulate-ik';

const ik = await createArticulate({ locateFile: (file) => new URL(file, document.baseURI).href });
const arm = ik.Skeleton.preset('two-link');
const res = arm.solve({ targets: [{ effector: 'tip', position: [0.9, 0.9] }] });
const tip = arm.forward(res.dofs).effectors;
document.getElementById('out').textContent = `${res.status}: tip ${tip[0].toFixed(5)}, ${tip[1].toFixed(5)}`;
document.body.dataset.result = JSON.stringify({ reached: res.reached, tip: [tip[0], tip[1]] });
