import type { Plugin } from 'vite';

/**
 * three's DRACOLoader names its own decoder files with `new URL('../libs/draco/…', import.meta.url)`, which a library
 * build inlines as base64 (over 1 MB). The package never uses those defaults (src/mesh/formats/gltf/gltfDecoders.ts points the
 * loader at dist/draco/), so here they become plain strings that nothing bundles.
 */
export function withoutThreeDracoDefaults(): Plugin {
  return {
    name: 'shading-viewports:without-three-draco-defaults',
    enforce: 'pre',
    transform(code, id) {
      if (!/DRACOLoader\.js$/.test(id)) return null;
      return code.replace(
        /new URL\(\s*('[^']+')\s*,\s*import\.meta\.url\s*\)/g,
        "new URL($1, 'https://unused.invalid/')",
      );
    },
  };
}
