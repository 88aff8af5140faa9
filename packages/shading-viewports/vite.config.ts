import { defineConfig } from 'vite';

// Library build: one ES module per entry, GLSL inlined as strings, peers and dependencies left as imports so the
// user's single copy of three, React, r3f and leva is the one used.
const external = [/^three($|\/)/, /^react($|\/)/, /^react-dom($|\/)/, /^@react-three\/fiber($|\/)/, /^leva($|\/)/, /^zustand($|\/)/, /^node:/];

export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: true,
    target: 'es2022',
    lib: {
      // cli: the `shading-viewports` command (package.json "bin"), for Node.
      entry: { index: 'src/index.ts', reference: 'src/reference/index.ts', element: 'src/element.ts', testing: 'src/testing/index.ts', cli: 'src/cli/bin.ts' },
      formats: ['es'],
    },
    rollupOptions: {
      external,
      output: {
        // The entry is a client component for React Server Components frameworks (Next.js App Router).
        // The command starts with its interpreter line.
        banner: (chunk) => (chunk.isEntry ? (chunk.name === 'cli' ? '#!/usr/bin/env node' : "'use client';") : ''),
      },
    },
  },
});
