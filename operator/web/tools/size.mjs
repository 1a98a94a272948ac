// Prints the built console's size, raw and gzipped, and fails over the limit (issue 14: the
// built assets <= 500 kB gzipped). Each file is gzipped alone, as a server would send it.
//   node tools/size.mjs DIST LIMIT_KB
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';

const [dir = 'dist', limitArg = '500'] = process.argv.slice(2);
const limit_kb = Number(limitArg);
if (!fs.existsSync(dir)) {
  console.error(`size: ${dir} does not exist (run the build first)`);
  process.exit(2);
}
let raw = 0;
let gz = 0;
const walk = (d) => fs.readdirSync(d, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(path.join(d, e.name)) : [path.join(d, e.name)]));
for (const f of walk(dir)) {
  const bytes = fs.readFileSync(f);
  const z = zlib.gzipSync(bytes, { level: 9 }).length;
  raw += bytes.length;
  gz += z;
  console.log(`  ${path.relative(dir, f).padEnd(40)} ${(bytes.length / 1000).toFixed(1).padStart(8)} kB  ${(z / 1000).toFixed(1).padStart(7)} kB gzipped`);
}
const ok = gz / 1000 <= limit_kb;
console.log(`web: built assets ${(raw / 1000).toFixed(1)} kB, ${(gz / 1000).toFixed(1)} kB gzipped (target <= ${limit_kb} kB): ${ok ? 'met' : 'MISSED'}`);
process.exit(ok ? 0 : 1);
