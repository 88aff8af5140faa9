import { readFileSync } from 'node:fs';
import { defineConfig } from 'vite';
import { staticDynamicImports, withoutThreeDracoDefaults } from './vite.shared';

const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

const FIGURE = 'shading-viewports.standalone';
const LAB = 'shading-lab.standalone';

// The two standalone files, built together so that a page with both has one React, one three, one component and one
// shared renderer:
// - dist/shading-viewports.standalone.js, the element: one ES module with React, three, r3f, leva and the component
//   inside, no imports, for a plain <script type="module"> on a course page (copied alone, it works alone);
// - dist/shading-lab.standalone.js, the shader lab: its own code and CodeMirror only, importing the rest from
//   ./shading-viewports.standalone.js beside it (src/lab/standaloneLab.ts imports src/standalone.ts), so that the
//   browser runs that module once for the figures and the lab alike.
// Because the lab's entry imports the figure's, every module the figure reaches is in the figure's file (which gains
// the exports the lab needs), every other one in the lab's; the package's own lazy imports are static here
// (staticDynamicImports), so there is no third file. Built after the library build, into the same dist folder, with static/ (embed.html,
// lab.html) copied beside them.
export default defineConfig({
  plugins: [withoutThreeDracoDefaults(), staticDynamicImports()],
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
      entry: { [FIGURE]: 'src/standalone.ts', [LAB]: 'src/lab/standaloneLab.ts' },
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
