// Bundles the viewer (web/viewer/main.js with three.js from node_modules) into one classic script
// with esbuild's API. Usage: node bundle-viewer.mjs OUT.js
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';

const out = process.argv[2];
if (!out) {
  console.error('usage: node bundle-viewer.mjs OUT.js');
  process.exit(2);
}
await build({
  entryPoints: [fileURLToPath(new URL('../viewer/main.js', import.meta.url))],
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  outfile: out,
  logLevel: 'warning',
  legalComments: 'eof',
});
