// Runs the Khronos glTF validator (npm's gltf-validator) on a .glb or .gltf and prints its
// report's counts and first messages as JSON.   node validate-gltf.mjs FILE
import validator from '../../web/node_modules/gltf-validator/index.js';
import fs from 'fs';

const file = process.argv[2];
try {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    maxIssues: 50,
    externalResourceFunction: () => Promise.reject(new Error('no external resources')),
  });
  const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
  console.log(JSON.stringify({ numErrors, numWarnings, numInfos, numHints, messages: messages.slice(0, 10) }));
} catch (e) {  // not glTF at all
  console.log(JSON.stringify({ numErrors: 1, numWarnings: 0, numInfos: 0, numHints: 0, messages: [{ code: 'UNREADABLE', message: String(e) }] }));
}
