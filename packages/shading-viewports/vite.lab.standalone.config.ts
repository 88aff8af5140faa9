import { readFileSync } from 'node:fs';
import { defineConfig } from 'vite';
import { withoutThreeDracoDefaults } from './vite.shared';

const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

// dist/shading-lab.standalone.js: the shader lab as one ES module with React, three, r3f, the component and CodeMirror
// inside, for dist/lab.html and for <shading-lab> on a plain page (the figure bundle loads it when a lab appears).
// Built after the figure bundle, which copies static/ (lab.html with embed.html) into dist/.
export default defineConfig({
  plugins: [withoutThreeDracoDefaults()],
  define: {
    'process.env.NODE_ENV': JSON.stringify('production'),
    __SHADING_VIEWPORTS_VERSION__: JSON.stringify(version),
  },
  publicDir: false,
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: process.env.STANDALONE_SOURCEMAP === '1',
    minify: true,
    target: 'es2022',
    lib: { entry: 'src/lab/standaloneLab.ts', formats: ['es'], fileName: () => 'shading-lab.standalone.js' },
    rollupOptions: { output: { codeSplitting: false, minify: { codegen: { removeWhitespace: true } } } },
  },
});
