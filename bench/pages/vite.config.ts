import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { defineConfig } from 'vite';

// The benchmark pages: the component imported by its package name (the built dist, as a user gets it), and a bare
// three.js page without React. Both builds are production builds, unminified so that CPU profiles name functions.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  appType: 'mpa',
  mode: 'production',
  // React's production builds whatever NODE_ENV the calling process has (Vite's module runner, used by run.mjs to
  // read playwright.config.ts, sets it to "development", which would otherwise give React's development build).
  define: { 'process.env.NODE_ENV': JSON.stringify('production') },
  plugins: [react()],
  build: {
    outDir: fileURLToPath(new URL('../../node_modules/.cache/shading-viewports-bench', import.meta.url)),
    emptyOutDir: true,
    minify: false,
    sourcemap: true,
    target: 'es2022',
    rollupOptions: {
      checks: { pluginTimings: false },
      input: {
        component: fileURLToPath(new URL('component.html', import.meta.url)),
        profiling: fileURLToPath(new URL('profiling.html', import.meta.url)),
        baseline: fileURLToPath(new URL('baseline.html', import.meta.url)),
        parse: fileURLToPath(new URL('parse.html', import.meta.url)),
      },
    },
  },
});
