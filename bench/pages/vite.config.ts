import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { defineConfig, type Plugin } from 'vite';

// Reads the package's dist files together with their source maps, so the bench bundle's map leads straight to
// packages/shading-viewports/src (CPU profiles then name the package's own functions, not the minifier's names),
// and a later rebuild of dist cannot mismatch code and map.
function distSourceMaps(): Plugin {
  return {
    name: 'bench-dist-source-maps',
    load(id) {
      if (!/[\\/]packages[\\/]shading-viewports[\\/]dist[\\/][^\\/]+\.js$/.test(id) || !existsSync(`${id}.map`))
        return null;
      return { code: readFileSync(id, 'utf8'), map: JSON.parse(readFileSync(`${id}.map`, 'utf8')) as never };
    },
  };
}

// The benchmark pages: the component imported by its package name (the built dist, as a user gets it), and a bare
// three.js page without React. Both builds are production builds, unminified so that CPU profiles name functions.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  appType: 'mpa',
  mode: 'production',
  // React's production builds whatever NODE_ENV the calling process has (Vite's module runner, used by run.mjs to
  // read playwright.config.ts, sets it to "development", which would otherwise give React's development build).
  define: { 'process.env.NODE_ENV': JSON.stringify('production') },
  plugins: [distSourceMaps(), react()],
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
        handoff: fileURLToPath(new URL('handoff.html', import.meta.url)),
        wall: fileURLToPath(new URL('wall.html', import.meta.url)),
        parse: fileURLToPath(new URL('parse.html', import.meta.url)),
        loadPaths: fileURLToPath(new URL('loadPaths.html', import.meta.url)),
      },
    },
  },
});
