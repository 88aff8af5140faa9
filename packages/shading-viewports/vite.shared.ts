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

/**
 * The package's own `import('…')` of a module it ships (a mesh format, the renderer, the lab's editor) becomes a static
 * import whose namespace the call resolves to, so that a build with two entries makes no chunk per lazy module: the
 * standalone build's two files stay two (vite.standalone.config.ts). Each module is then evaluated at start rather
 * than on first use; none of ours does anything when evaluated. A package's module stays lazy (a chunk of its own):
 * three's meshopt decoder instantiates WebAssembly as it is evaluated, which a page whose Content-Security-Policy has
 * no 'wasm-unsafe-eval' refuses, and which no page without a meshopt glTF needs. `import(/* @vite-ignore *\/ url)` of
 * a URL stays.
 */
export function staticDynamicImports(): Plugin {
  return {
    name: 'shading-viewports:static-dynamic-imports',
    transform(code, id) {
      if (id.includes('/node_modules/') || !/\/src\/.*\.tsx?$/.test(id)) return null;
      const hoisted: string[] = [];
      const replaced = code.replace(
        /\bimport\((['"])([^'"]+)\1\)/g,
        (call: string, quote: string, specifier: string) => {
          if (!/^[./]/.test(specifier)) return call;
          const name = `__svLazy${hoisted.length}`;
          hoisted.push(`import * as ${name} from ${quote}${specifier}${quote};`);
          return `Promise.resolve(${name})`;
        },
      );
      return hoisted.length === 0 ? null : { code: `${hoisted.join('\n')}\n${replaced}`, map: null };
    },
  };
}
