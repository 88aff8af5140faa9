// Size of what users download: the package's dist JavaScript, gzipped, peers not included (they are imports in the
// build, not bundled), and the standalone custom-element bundle once the build makes one. Shared by bench/run.mjs
// and tests/bench/size.test.ts.
//
// The package budget applies to what `import … from 'shading-viewports'` costs every app before any mesh is loaded:
// dist/index.js and its static imports ("up front"). The renderer (the page's shared WebGL renderer and the viewports'
// scenes, fetched when the first viewport mounts), loadMesh's reader, the code for a kind of mesh source (a
// geometry, the built-in teapot, a file of some format), the worker, the export composer, the panel and student
// programs are separate chunks loaded on first use; they are listed, with what the first picture of a geometry and of
// the teapot adds up to (the renderer, the reader and the kind's code), and the total of everything the entry can ever load, but
// they are not in the budget (the teapot's own data chunk is never counted).
// The other entry points of the exports map (./element, ./reference, ./testing) are listed with their own closures
// but are not in the budget; ./standalone has its own budget.
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { gzipSync } from 'node:zlib';

/**
 * Budgets in bytes of gzip (level 9); the size test fails above budget × (1 + SIZE_TOLERANCE). The package's was
 * 20 kB; the prop table (issue 10), the narrow-screen layout, touch gestures and the synchronous `embedCode()`
 * (issue 12), complete student programs with bindings (issue 13) and the point-cloud check (issue 14) took it to
 * 25.9 kB up front.
 * Since then the build minifies whitespace too (Vite leaves it in an ES library; 2.7 kB), and these load on first use:
 * the preparation of student programs (only for the `shaders` prop), loadMesh's option checks and per-kind reading
 * (fetched beside the kind's own code), the panel's download; the element shares the component's chunk. That is
 * 21.6 kB up front. The page's shared renderer (issue 11) added 0.8 kB, and then the whole of what draws — the shared
 * renderer, the viewports' scenes, the capture for toPNG and a failed compile's message — moved to a chunk fetched
 * when the first viewport mounts (`viewport/renderer.ts`): 18.4 kB up front, within the 20 kB budget again. What is
 * left up front is the component and its cells (19.8 kB with the model registry and Blinn-Phong's GLSL, the uniforms
 * derived from the prop table and the page's no-WebGL switch; the uniform objects and the WebGL probe load with the
 * renderer), the prop table with its checks and attribute forms, our GLSL with its
 * comments (`BUILT_IN_SHADERS`) and the synchronous `embedCode()`.
 * Vertex colours and the lab's error marks took it over 20 kB again; then the modules the element and the entry share
 * stayed in dist/index.js (vite.config.ts `preserveEntrySignatures: 'allow-extension'`, 0.3 kB less) and the colours
 * program moved to the renderer's chunk (`programs/colorsShaders.ts`): 19.99 kB up front with vertex colours, the lab's
 * marks and the Blinn-Phong model.
 */
export const SIZE_BUDGETS = { package: 20_000, standalone: 450_000 } as const;

/** How far over budget the size test tolerates before failing. */
export const SIZE_TOLERANCE = 0.1;

/** The standalone bundle's file name in dist/. */
export const STANDALONE_FILE = 'shading-viewports.standalone.js';

const TEAPOT_CHUNK = /^teapot-[\w-]+\.js$/;

/** One file of dist/ that the main entry can load. */
export interface DistFile {
  file: string;
  bytes: number;
  gzip: number;
  /** 'entry' (index.js), 'static' (loaded with it), 'lazy' (loaded by a dynamic import on first use). */
  loaded: 'entry' | 'static' | 'lazy';
  counted: boolean;
  /** Why a file does not count. */
  note?: string;
}

/** Another entry point of the exports map, with the gzip of everything it loads (static and lazy, teapot aside). */
export interface OtherEntry {
  subpath: string;
  file: string;
  gzip: number;
}

/** The sizes of one build. */
export interface DistSizes {
  files: DistFile[];
  /** gzip bytes of every counted file the entry can load, each gzipped on its own (as a server sends them). */
  packageGzip: number;
  /** gzip bytes of index.js and its static imports: what an app loads before any lazy chunk (the budgeted figure). */
  upFrontGzip: number;
  /** Up front plus the chunks the first picture needs, for a mesh given as a BufferGeometry and for mesh="teapot". */
  firstMeshGzip: { geometry: number | null; teapot: number | null };
  others: OtherEntry[];
  /** gzip bytes of the standalone bundle, or null when dist/ has none yet. */
  standaloneGzip: number | null;
}

const gzipCache = new Map<string, number>();
function gzipOf(path: string): number {
  let size = gzipCache.get(path);
  if (size === undefined) {
    size = gzipSync(readFileSync(path), { level: 9 }).byteLength;
    gzipCache.set(path, size);
  }
  return size;
}

/** The relative chunks a dist file imports, statically and dynamically. */
function importsOf(path: string): { statics: string[]; lazies: string[] } {
  const code = readFileSync(path, 'utf8');
  const statics = new Set<string>();
  const lazies = new Set<string>();
  for (const match of code.matchAll(/\b(from|import)\s*(\()?\s*["'](\.\/[^"']+\.js)["']/g)) {
    const file = (match[3] as string).slice(2);
    (match[2] ? lazies : statics).add(file);
  }
  return { statics: [...statics], lazies: [...lazies] };
}

/** Every file `entry` loads: the entry itself, then static imports, then lazy ones (a file loaded both ways is static). */
function closure(distDir: string, entry: string): Map<string, DistFile['loaded']> {
  const loaded = new Map<string, DistFile['loaded']>([[entry, 'entry']]);
  const queue: [string, 'static' | 'lazy'][] = [];
  const visit = (file: string, how: 'static' | 'lazy') => {
    const before = loaded.get(file);
    if (before === 'entry' || before === 'static' || (before === 'lazy' && how === 'lazy')) return;
    loaded.set(file, how);
    queue.push([file, how]);
  };
  const expand = (file: string, how: 'static' | 'lazy') => {
    const path = join(distDir, file);
    if (!existsSync(path)) return;
    const { statics, lazies } = importsOf(path);
    for (const s of statics) visit(s, how === 'lazy' ? 'lazy' : 'static');
    for (const l of lazies) visit(l, 'lazy');
  };
  expand(entry, 'static');
  while (queue.length > 0) {
    const [file, how] = queue.shift() as [string, 'static' | 'lazy'];
    expand(file, how);
  }
  return loaded;
}

/** The `import` target of each subpath of the package's exports map that lies in dist/. */
function exportEntries(distDir: string): { subpath: string; file: string }[] {
  const manifest = join(dirname(distDir), 'package.json');
  if (!existsSync(manifest)) return [{ subpath: '.', file: 'index.js' }];
  const exports = (JSON.parse(readFileSync(manifest, 'utf8')) as { exports?: Record<string, unknown> }).exports ?? {};
  const entries: { subpath: string; file: string }[] = [];
  for (const [subpath, target] of Object.entries(exports)) {
    const file = typeof target === 'string' ? target : (target as { import?: unknown } | null)?.import;
    if (typeof file === 'string' && file.startsWith('./dist/') && file.endsWith('.js'))
      entries.push({ subpath, file: file.slice('./dist/'.length) });
  }
  return entries;
}

/** Measures dist/ (see the header for what counts). Throws when dist/index.js is missing. */
export function measureDist(distDir: string): DistSizes {
  if (!existsSync(join(distDir, 'index.js')))
    throw new Error(`${distDir}/index.js is missing: run \`npm run build\` first`);
  const files: DistFile[] = [];
  for (const [file, loaded] of closure(distDir, 'index.js')) {
    const path = join(distDir, file);
    if (!existsSync(path)) continue;
    const entry: DistFile = { file, bytes: readFileSync(path).byteLength, gzip: gzipOf(path), loaded, counted: true };
    if (TEAPOT_CHUNK.test(file)) {
      entry.counted = false;
      entry.note = 'the built-in teapot\'s data, loaded only for mesh="teapot"';
    }
    files.push(entry);
  }
  const packageGzip = files.filter((f) => f.counted).reduce((sum, f) => sum + f.gzip, 0);
  const upFront = files.filter((f) => f.loaded !== 'lazy');
  const upFrontGzip = upFront.reduce((sum, f) => sum + f.gzip, 0);
  // The chunks loadMesh imports for a kind of source (its reader and the kind's own code), with their own static
  // imports, on top of what is loaded up front.
  const withChunks = (...prefixes: RegExp[]): number | null => {
    const chunks = prefixes.map((prefix) => files.find((f) => prefix.test(f.file)));
    if (chunks.some((chunk) => !chunk)) return null;
    const needed = new Set(upFront.map((f) => f.file));
    for (const chunk of chunks as DistFile[]) {
      // The chunk and what it imports statically: what loading it fetches before it runs.
      for (const [file, how] of closure(distDir, chunk.file)) if (how !== 'lazy') needed.add(file);
    }
    return files.filter((f) => f.counted && needed.has(f.file)).reduce((sum, f) => sum + f.gzip, 0);
  };
  const firstMeshGzip = {
    geometry: withChunks(/^renderer-/, /^readMeshSource-/, /^fromBufferGeometry-/),
    teapot: withChunks(/^renderer-/, /^readMeshSource-/, /^createPrimitive-/),
  };
  const others: OtherEntry[] = [];
  for (const { subpath, file } of exportEntries(distDir)) {
    if (subpath === '.' || file === STANDALONE_FILE || !existsSync(join(distDir, file))) continue;
    let gzip = 0;
    for (const f of closure(distDir, file).keys())
      if (!TEAPOT_CHUNK.test(f) && existsSync(join(distDir, f))) gzip += gzipOf(join(distDir, f));
    others.push({ subpath, file, gzip });
  }
  const standalone = join(distDir, STANDALONE_FILE);
  return {
    files,
    packageGzip,
    upFrontGzip,
    firstMeshGzip,
    others,
    standaloneGzip: existsSync(standalone) ? gzipOf(standalone) : null,
  };
}
