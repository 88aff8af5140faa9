import { readFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';

/**
 * three's DRACOLoader names its own decoder files with `new URL('../libs/draco/…', import.meta.url)`, which a library
 * build inlines as base64 (over 1 MB). The package never uses those defaults (src/mesh/formats/gltf/gltfDecoders.ts points the
 * loader at dist/draco/), so here they become plain strings that nothing bundles.
 */
function withoutThreeDracoDefaults(): Plugin {
  return {
    name: 'shading-viewports:without-three-draco-defaults',
    enforce: 'pre',
    transform(code, id) {
      if (!/DRACOLoader\.js$/.test(id)) return null;
      return code.replace(/new URL\(\s*('[^']+')\s*,\s*import\.meta\.url\s*\)/g, "new URL($1, 'https://unused.invalid/')");
    },
  };
}

const { version } = JSON.parse(readFileSync(new URL('./package.json', import.meta.url), 'utf8')) as { version: string };

// The standalone element: one ES module with React, three, r3f and leva inside, no bare imports, for a plain
// <script type="module"> on a course page. Built after the library build, into the same dist folder, with the iframe
// page (static/embed.html) copied beside it.
export default defineConfig({
  plugins: [withoutThreeDracoDefaults()],
  define: { 'process.env.NODE_ENV': JSON.stringify('production'), __SHADING_VIEWPORTS_VERSION__: JSON.stringify(version) },
  publicDir: 'static',
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: process.env.STANDALONE_SOURCEMAP === '1',
    minify: true,
    target: 'es2022',
    copyPublicDir: true,
    lib: {
      entry: 'src/standalone.ts',
      formats: ['es'],
      fileName: () => 'shading-viewports.standalone.js',
    },
    rollupOptions: {
      // One file; whitespace minified too, which Vite leaves in an ES library (see vite.config.ts).
      output: { codeSplitting: false, minify: { codegen: { removeWhitespace: true } } },
    },
  },
});
