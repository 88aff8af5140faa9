// Proves the README stays a user's path: at most 15 kB, its first commands are the demo's and the tests' (the one CI
// runs, `npm ci && npm test`), and every docs/ file it links exists. It does not check that what the README says is true.
import { existsSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');

describe('README', () => {
  it('is at most 15 kB', () => {
    expect(Buffer.byteLength(readme)).toBeLessThanOrEqual(15_000);
  });
  it('opens with the two commands: the demo, then the tests', () => {
    const first = /```sh\n([\s\S]*?)```/.exec(readme)?.[1] ?? '';
    expect(first.split('\n').map((line) => line.split('#')[0]!.trim())).toEqual([
      'npm ci && npm run demo',
      'npm ci && npm test',
      '',
    ]);
  });
  it('links only docs/ files that exist', () => {
    const linked = [...readme.matchAll(/\]\((docs\/[^)#\s]+)/g)].map((m) => m[1] as string);
    expect(linked.length).toBeGreaterThan(5);
    expect(linked.filter((path) => !existsSync(join(ROOT, path)))).toEqual([]);
  });
});
