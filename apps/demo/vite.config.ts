import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { defineConfig, type Plugin } from 'vite';

// The course teapot, as a file the demo loads by URL (the "course JSON file" choice): the package's own copy, served
// in development and emitted into the build, so the repository holds it once.
const TEAPOT = fileURLToPath(
  new URL('../../packages/shading-viewports/src/mesh/primitives/teapot.json', import.meta.url),
);

function courseTeapot(): Plugin {
  return {
    name: 'course-teapot',
    configureServer(server) {
      server.middlewares.use('/teapot.json', (_request, response) => {
        response.setHeader('Content-Type', 'application/json');
        response.end(readFileSync(TEAPOT));
      });
    },
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: 'teapot.json', source: readFileSync(TEAPOT) });
    },
  };
}

// The demo uses the package through its name, as a user's app does; `npm run build` at the root builds it first.
export default defineConfig({
  plugins: [react(), courseTeapot()],
  server: { port: 5173, strictPort: false },
  // Two pages: the figure (index.html) and the shader lab (lab.html).
  build: { rollupOptions: { input: { main: 'index.html', lab: 'lab.html' } } },
});
