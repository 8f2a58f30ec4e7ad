// Builds the studio's page into the folder given as the first argument (CMake passes
// <build>/web): bundles src/main.ts with esbuild and copies public/. Type checking is `tsc`,
// run before this by `npm run build`. Uses only what `npm ci` installed; downloads nothing.
import { build } from 'esbuild';
import { cpSync, mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outdir = resolve(process.argv[2] ?? resolve(here, 'dist'));
mkdirSync(outdir, { recursive: true });
await build({
  entryPoints: [resolve(here, 'src/main.ts')],
  bundle: true,
  format: 'esm',
  target: 'es2020',
  sourcemap: true,
  minify: true,
  outfile: resolve(outdir, 'studio.js'),
  logLevel: 'warning',
});
cpSync(resolve(here, 'public'), outdir, { recursive: true });
