import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

const ENTRY = fileURLToPath(new URL('./src/index.ts', import.meta.url));

/**
 * The lab's modules import the component, loadMesh and the registry from the package's entry (`../index`): in this
 * build that import stays `shading-viewports`, the package itself, so an app that shows figures and a lab has one copy
 * of the component and one renderer on its page.
 */
function packageEntryStaysAnImport(): Plugin {
  return {
    name: 'shading-viewports:package-entry-stays-an-import',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      if (!importer || !source.startsWith('.')) return null;
      const resolved = await this.resolve(source, importer, { ...options, skipSelf: true });
      return resolved?.id === ENTRY ? { id: 'shading-viewports', external: true } : null;
    },
  };
}

// `shading-viewports/lab` (React): built on its own after the library build, into the same dist folder, so that the
// main entry's chunks (and its up-front size) are not split by modules the two share; CodeMirror stays an import.
export default defineConfig({
  plugins: [packageEntryStaysAnImport()],
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: true,
    minify: true,
    target: 'es2022',
    lib: { entry: { lab: 'src/lab/index.ts' }, formats: ['es'] },
    rollupOptions: {
      external: [
        /^three($|\/)/,
        /^react($|\/)/,
        /^react-dom($|\/)/,
        /^@react-three\/fiber($|\/)/,
        /^leva($|\/)/,
        /^zustand($|\/)/,
        /^@codemirror\//,
        /^@lezer\//,
        /^shading-viewports$/,
      ],
      output: {
        chunkFileNames: 'lab/[name]-[hash].js',
        banner: (chunk) => (chunk.isEntry ? "'use client';" : ''),
        minify: { codegen: { removeWhitespace: true } },
      },
    },
  },
});
