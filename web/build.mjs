// SPDX-License-Identifier: BSD-3-Clause
// Bundles web/src/report.js and web/src/replay.js into one minified IIFE each,
// OUT_DIR/report.bundle.js and OUT_DIR/replay.bundle.js, which the C++ writer inlines into the pages.
// Usage: node build.mjs OUT_DIR (run by the CMake target sinew_web, after `npm ci` in web/).
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT_DIR');
  process.exit(2);
}
if (!existsSync(join(here, 'node_modules', 'esbuild'))) {
  console.error(`sinew_web: ${join(here, 'node_modules')} has no esbuild: run 'npm ci' in ${here} first`);
  process.exit(1);
}
const esbuild = await import('esbuild');
await esbuild.build({
  entryPoints: { report: join(here, 'src/report.js'), replay: join(here, 'src/replay.js') },
  entryNames: '[name].bundle',
  outdir: out,
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  loader: { '.css': 'text' },
  logLevel: 'warning',
});
