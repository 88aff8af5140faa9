import { defineConfig } from 'vite';

// The standalone element: one ES module with React, three, r3f and leva inside, no bare imports, for a plain
// <script type="module"> on a course page. Built after the library build, into the same dist folder.
export default defineConfig({
  define: { 'process.env.NODE_ENV': JSON.stringify('production') },
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: process.env.STANDALONE_SOURCEMAP === '1',
    minify: true,
    target: 'es2022',
    lib: {
      entry: 'src/standalone.ts',
      formats: ['es'],
      fileName: () => 'shading-viewports.standalone.js',
    },
    rollupOptions: {
      output: { codeSplitting: false },
    },
  },
});
