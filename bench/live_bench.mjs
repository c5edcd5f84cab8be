// The same slider steps as bench/live_bench.cpp, in the WebAssembly module on node (V8, the
// engine Chromium runs it on).
//   node bench/live_bench.mjs factstudio-live.js MODEL.json STEPS.json
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';

const [modulePath, model, steps] = process.argv.slice(2);
const factLiveModule = createRequire(import.meta.url)(resolve(modulePath));
const M = await factLiveModule();
const load = M.cwrap('factLiveLoad', 'string', ['string', 'string']);
const solve = M.cwrap('factLiveSolve', 'string', ['number', 'string']);
const robot = JSON.parse(load(readFileSync(model, 'utf8'), model));
if (robot.error) throw new Error(robot.error);
const plan = JSON.parse(readFileSync(steps, 'utf8'));
const request = (values) => JSON.stringify({ values, model: plan.model });
let t0 = performance.now();
JSON.parse(solve(robot.id, request(plan.values[0])));
const first = performance.now() - t0;
let converged = 0;
t0 = performance.now();
for (let k = 1; k < plan.values.length; ++k) converged += JSON.parse(solve(robot.id, request(plan.values[k]))).converged ? 1 : 0;
const n = plan.values.length - 1;
console.log(JSON.stringify({ steps: n, converged, ms_per_step: (performance.now() - t0) / n, first_ms: first }));
