import { readFileSync } from 'node:fs';
import { defineConfig } from 'vite';

const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

// Library build: one ES module per entry, GLSL inlined as strings, peers and dependencies left as imports so the
// user's single copy of three, React, r3f and leva is the one used.
const external = [/^three($|\/)/, /^react($|\/)/, /^react-dom($|\/)/, /^@react-three\/fiber($|\/)/, /^leva($|\/)/, /^zustand($|\/)/];

export default defineConfig({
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
      entry: { index: 'src/index.ts', reference: 'src/reference/index.ts', element: 'src/element.ts', testing: 'src/testing/index.ts' },
      formats: ['es'],
    },
    rollupOptions: {
      external,
      output: {
        // The entry is a client component for React Server Components frameworks (Next.js App Router).
        banner: (chunk) => (chunk.isEntry ? "'use client';" : ''),
      },
    },
  },
});
