// Runs the Khronos glTF-Validator (npm gltf-validator) on each file given: prints every message
// with its pointer and exits 1 when any file has an error or a warning (infos and hints are
// printed, not counted). Usage: node validate-gltf.mjs FILE.glb|FILE.gltf ...
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const severities = ['error', 'warning', 'info', 'hint'];
let failed = false;
if (process.argv.length < 3) {
  console.error('usage: node validate-gltf.mjs FILE.glb|FILE.gltf ...');
  process.exit(2);
}
for (const file of process.argv.slice(2)) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    failed = true;
    continue;
  }
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 200,
    externalResourceFunction: (uri) =>
      readFile(path.join(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const n = report.issues;
  console.log(`${file}: ${n.numErrors} errors, ${n.numWarnings} warnings, ${n.numInfos} infos, ${n.numHints} hints`);
  for (const m of n.messages)
    console.log(`  ${severities[m.severity] ?? m.severity}: ${m.code} at ${m.pointer ?? ''}: ${m.message}`);
  if (n.numErrors > 0 || n.numWarnings > 0) failed = true;
}
process.exit(failed ? 1 : 0);
