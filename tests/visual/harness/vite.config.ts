import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { defineConfig } from 'vite';

// The page the Playwright checks drive: it imports the built package by name and renders the instances a test asks for.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  publicDir: fileURLToPath(new URL('../../fixtures', import.meta.url)),
  // No single-page fallback: a missing file is a 404, as on a plain static server.
  appType: 'mpa',
  plugins: [react()],
  build: {
    outDir: fileURLToPath(new URL('../../../node_modules/.cache/harness-dist', import.meta.url)),
    emptyOutDir: true,
    // ssr.html: a server-rendered React page with the element; both.html: the component and the element on one page;
    // models.html: models made by defineShadingModel in the component and the element.
    rollupOptions: {
      input: Object.fromEntries(
        ['index', 'ssr', 'both', 'models'].map((page) => [
          page,
          fileURLToPath(new URL(`./${page}.html`, import.meta.url)),
        ]),
      ),
    },
  },
});
