import { defineConfig } from 'vite';

// The entries that run without React: the reference renderer (`shading-viewports/reference`, for Node or a browser)
// and the `shading-viewports` command (package.json "bin"). Built after the library build, into the same dist folder,
// with chunks of their own under dist/node/ (three stays an import: the user's copy).
export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: true,
    minify: true,
    target: 'es2022',
    lib: {
      entry: { reference: 'src/reference/index.ts', cli: 'src/cli/bin.ts' },
      formats: ['es'],
    },
    rollupOptions: {
      external: [/^three($|\/)/, /^node:/],
      output: {
        chunkFileNames: 'node/[name]-[hash].js',
        // The command starts with its interpreter line.
        banner: (chunk) => (chunk.isEntry && chunk.name === 'cli' ? '#!/usr/bin/env node' : ''),
      },
    },
  },
});
