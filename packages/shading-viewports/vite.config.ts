import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const LAB_ENTRY = fileURLToPath(new URL('./src/lab/index.ts', import.meta.url));
const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

// Library build: one ES module per entry, GLSL inlined as strings, peers and dependencies (CodeMirror, which the lab
// loads with its editor, too) left as imports so the user's single copy of three, React, r3f and leva is the one used.
const external = [
  /^three($|\/)/,
  /^react($|\/)/,
  /^react-dom($|\/)/,
  /^@react-three\/fiber($|\/)/,
  /^leva($|\/)/,
  /^zustand($|\/)/,
  /^@codemirror\//,
  /^@lezer\//,
];

/**
 * Ships the Draco decoder (three's glTF build of it) in dist/draco/, where src/mesh/formats/gltf/gltfDecoders.ts finds it with
 * `new URL('./draco/…', import.meta.url)`; only a Draco-compressed file ever downloads it. The source marks those
 * URLs `@vite-ignore` (this build must not resolve or inline them); the marks are taken out of the output, so that an
 * app's bundler sees the plain `new URL('./draco/…', import.meta.url)` pattern and copies the files along.
 */
function dracoDecoderFiles(): Plugin {
  const folder = join(
    dirname(createRequire(import.meta.url).resolve('three/examples/jsm/loaders/DRACOLoader.js')),
    '../libs/draco/gltf',
  );
  return {
    name: 'shading-viewports:draco-decoder',
    renderChunk(code) {
      if (!code.includes('./draco/')) return null;
      return code.replace(
        /new URL\(\s*\/\* @vite-ignore \*\/\s*("\.\/draco\/[\w.]+")\s*,\s*import\.meta\.url\s*\)/g,
        'new URL($1, import.meta.url)',
      );
    },
    generateBundle() {
      for (const file of ['draco_wasm_wrapper.js', 'draco_decoder.wasm']) {
        this.emitFile({ type: 'asset', fileName: `draco/${file}`, source: readFileSync(join(folder, file)) });
      }
    },
  };
}

/**
 * The minifier writes strings as template literals; the relative URLs of `import()` and `new URL(…, import.meta.url)`
 * are put back in double quotes (same length, so the source maps still hold), the form every app's bundler follows.
 */
function quotedRelativeUrls(): Plugin {
  return {
    name: 'shading-viewports:quoted-relative-urls',
    generateBundle(_options, bundle) {
      for (const chunk of Object.values(bundle)) {
        if (chunk.type !== 'chunk') continue;
        chunk.code = chunk.code.replace(/\b(import\(|new URL\()`(\.\/[^`$\\]+)`/g, '$1"$2"');
      }
    },
  };
}

/**
 * `shading-viewports/lab` (dist/lab.js) is an entry of this build, so that it imports the component, the prop table, the
 * models and the reference from the main entry's own chunks instead of carrying copies of them
 * (tests/package/labChunks.test.ts). Its signature is strict: the modules it shares with the main entry's lazy chunks
 * go to chunks of their own rather than into dist/lab.js, which the main entry then never loads.
 */
function labEntry(): Plugin {
  return {
    name: 'shading-viewports:lab-entry',
    buildStart() {
      this.emitFile({ type: 'chunk', id: LAB_ENTRY, name: 'lab', fileName: 'lab.js', preserveSignature: 'strict' });
    },
  };
}

export default defineConfig({
  plugins: [dracoDecoderFiles(), quotedRelativeUrls(), labEntry()],
  // The version names the CDN copy of embed.html that embed codes point at.
  define: { __SHADING_VIEWPORTS_VERSION__: JSON.stringify(version) },
  // static/ holds embed.html, which belongs beside the standalone bundle: its build copies it.
  publicDir: false,
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: true,
    target: 'es2022',
    lib: {
      // The reference renderer and the command are built on their own (vite.node.config.ts): sharing modules with the
      // main entry would split those into chunks of their own, which gzip worse (1.6 kB more up front, measured).
      entry: { index: 'src/index.ts', element: 'src/element.ts', testing: 'src/testing/index.ts' },
      formats: ['es'],
    },
    rollupOptions: {
      external,
      // The modules the element (or the lab) and the main entry share stay in dist/index.js (which may then export a few
      // more, minified names) instead of a common chunk behind a re-exporting index.js: 0.3 kB less up front (measured).
      preserveEntrySignatures: 'allow-extension',
      output: {
        // The entry is a client component for React Server Components frameworks (Next.js App Router).
        banner: (chunk) => (chunk.isEntry ? "'use client';" : ''),
        // Vite leaves the whitespace of an ES library in place (for the pure annotations, its comment says); the minifier
        // keeps those annotations anyway, and taking the whitespace out saves 2.7 kB of gzip up front (measured).
        minify: { codegen: { removeWhitespace: true } },
      },
    },
  },
});
