import { defineConfig } from 'vite';

// Library build: one ES module per entry, GLSL inlined as strings, peers and dependencies left as imports so the
// user's single copy of three, React, r3f and leva is the one used.
const external = [/^three($|\/)/, /^react($|\/)/, /^react-dom($|\/)/, /^@react-three\/fiber($|\/)/, /^leva($|\/)/, /^zustand($|\/)/];

export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: true,
    target: 'es2022',
    lib: {
      // The reference renderer and the command are built on their own (vite.node.config.ts): sharing modules with the
      // main entry would split those into chunks of their own, which gzip worse (1.6 kB more up front, measured).
      entry: { index: 'src/index.ts', element: 'src/element.ts', testing: 'src/testing/index.ts' },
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
