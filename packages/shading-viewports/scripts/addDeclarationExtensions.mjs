// tsc writes declaration imports as we write them in the sources (`./ShadingViewports`, bundler style); Node's ESM
// resolution, which TypeScript users under "moduleResolution": "node16" get, needs the full file name. This gives
// every relative specifier in dist/**/*.d.ts its `.js` (or `/index.js`) ending.
import { existsSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const dist = fileURLToPath(new URL('../dist', import.meta.url));
// A bare `.` or `..` counts too: tsc writes inferred types as `import("..").Rgb` (the folder's index).
const SPECIFIER = /(\bfrom\s+|\bimport\s*\(\s*)(['"])(\.{1,2}(?:\/[^'"]*?)?)\2/g;

function declarations(folder) {
  return readdirSync(folder).flatMap((name) => {
    const path = join(folder, name);
    if (statSync(path).isDirectory()) return declarations(path);
    return name.endsWith('.d.ts') ? [path] : [];
  });
}

let changed = 0;
for (const file of declarations(dist)) {
  const source = readFileSync(file, 'utf8');
  const fixed = source.replace(SPECIFIER, (whole, keyword, quote, specifier) => {
    if (/\.(js|json)$/.test(specifier)) return whole;
    const base = join(dirname(file), specifier);
    if (existsSync(`${base}.d.ts`)) return `${keyword}${quote}${specifier}.js${quote}`;
    if (existsSync(join(base, 'index.d.ts'))) return `${keyword}${quote}${specifier}/index.js${quote}`;
    throw new Error(`${file}: cannot resolve ${specifier}`);
  });
  if (fixed !== source) {
    writeFileSync(file, fixed);
    changed++;
  }
}
console.log(`declarations: full import paths in ${changed} files`);
