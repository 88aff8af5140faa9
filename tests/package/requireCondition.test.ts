// Proves every subpath of the package's exports map resolves for a resolver that asks with the `require` condition
// (Node's require.resolve here; webpack in Docusaurus asks the same way for `require('shading-viewports')`), to the file
// its `import` condition names. It does not load the files (they are ES modules) nor run webpack (npm run test:platforms does).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const packageDir = fileURLToPath(new URL('../../packages/shading-viewports/', import.meta.url));
const { exports } = JSON.parse(readFileSync(join(packageDir, 'package.json'), 'utf8')) as {
  exports: Record<string, string | { import?: string }>;
};
// Resolved from the package's own folder, as a file inside it would be: self-reference goes through the exports map.
const require = createRequire(join(packageDir, 'package.json'));

describe('the exports map with the require condition', () => {
  for (const [subpath, target] of Object.entries(exports)) {
    if (typeof target === 'string') continue;
    it(`${subpath} resolves to ${target.import}`, () => {
      const specifier = subpath === '.' ? 'shading-viewports' : `shading-viewports/${subpath.slice(2)}`;
      expect(require.resolve(specifier)).toBe(join(packageDir, target.import ?? ''));
    });
  }
});
