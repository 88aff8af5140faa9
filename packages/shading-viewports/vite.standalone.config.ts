import { readFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';
import { fileURLToPath } from 'node:url';
import { staticDynamicImports, withoutThreeDracoDefaults } from './vite.shared';

const source = (path: string) => fileURLToPath(new URL(path, import.meta.url));
const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

const FIGURE = 'shading-viewports.standalone';
const LAB = 'shading-lab.standalone';
// The lab's entry: the figure bundle first (its module holds React, three and the component), then the lab. Here rather
// than in src/, where lab/ importing standalone.ts (which defines the light <shading-lab>) would be a cycle of folders.
const LAB_ENTRY = 'virtual:shading-lab-standalone';
const ENTRY_MODULES = [source('src/standalone.ts'), source('src/lab/standaloneLab.ts')];
const labEntry: Plugin = {
  name: 'shading-viewports:lab-standalone-entry',
  enforce: 'pre',
  // Vite may hand the entry on as a path under the root. The two modules it imports run for what they do (define the
  // elements, start lab.html), which package.json's sideEffects would otherwise let the bundler drop.
  resolveId: (id) =>
    id.endsWith(LAB_ENTRY) ? `\0${LAB_ENTRY}` : ENTRY_MODULES.includes(id) ? { id, moduleSideEffects: true } : null,
  load: (id) =>
    id === `\0${LAB_ENTRY}`
      ? `import ${JSON.stringify(ENTRY_MODULES[0])};\nexport * from ${JSON.stringify(ENTRY_MODULES[1])};`
      : null,
};

// The two standalone files, built together so that a page with both has one React, one three, one component and one
// shared renderer:
// - dist/shading-viewports.standalone.js, the element: one ES module with React, three, r3f, leva and the component
//   inside, no imports, for a plain <script type="module"> on a course page (copied alone, it works alone);
// - dist/shading-lab.standalone.js, the shader lab: its own code and CodeMirror only, importing the rest from
//   ./shading-viewports.standalone.js beside it (the lab's entry, LAB_ENTRY below, imports src/standalone.ts before
//   src/lab/standaloneLab.ts), so that the browser runs that module once for the figures and the lab alike.
// Because the lab's entry imports the figure's, every module the figure reaches is in the figure's file (which gains
// the exports the lab needs), every other one in the lab's; the package's own lazy imports are static here
// (staticDynamicImports), so there is no third file. Built after the library build, into the same dist folder, with static/ (embed.html,
// lab.html) copied beside them.
export default defineConfig({
  plugins: [withoutThreeDracoDefaults(), staticDynamicImports(), labEntry],
  define: {
    'process.env.NODE_ENV': JSON.stringify('production'),
    __SHADING_VIEWPORTS_VERSION__: JSON.stringify(version),
  },
  publicDir: 'static',
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: process.env.STANDALONE_SOURCEMAP === '1',
    minify: true,
    target: 'es2022',
    copyPublicDir: true,
    lib: {
      entry: { [FIGURE]: 'src/standalone.ts', [LAB]: LAB_ENTRY },
      formats: ['es'],
      fileName: (_format, name) => `${name}.js`,
    },
    rollupOptions: {
      // The lab's file imports what it shares from the figure's, which keeps its own exports and gains those.
      preserveEntrySignatures: 'allow-extension',
      // Whitespace minified too, which Vite leaves in an ES library (see vite.config.ts).
      output: { minify: { codegen: { removeWhitespace: true } } },
    },
  },
});
