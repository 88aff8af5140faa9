import { readFileSync } from 'node:fs';
import { defineConfig } from 'vite';
import { withoutThreeDracoDefaults } from './vite.shared';

const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

// The standalone element: one ES module with React, three, r3f and leva inside, no bare imports, for a plain
// <script type="module"> on a course page. Built after the library build, into the same dist folder, with the iframe
// page (static/embed.html) copied beside it.
export default defineConfig({
  plugins: [withoutThreeDracoDefaults()],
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
      entry: 'src/standalone.ts',
      formats: ['es'],
      fileName: () => 'shading-viewports.standalone.js',
    },
    rollupOptions: {
      // One file; whitespace minified too, which Vite leaves in an ES library (see vite.config.ts).
      output: { codeSplitting: false, minify: { codegen: { removeWhitespace: true } } },
    },
  },
});
