// Proves the packed package is clean: publint (strict) and arethetypeswrong (ESM-only profile: the package ships ES
// modules only, on purpose) report nothing on the tarball the run packed (packedTarball.globalSetup.ts), and the
// tarball holds only dist, the README and package.json, with the iframe page (dist/embed.html) beside the standalone
// bundle it loads by a relative URL.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { packedTarball } from './packedTarball';

const packageDir = fileURLToPath(new URL('../../packages/shading-viewports/', import.meta.url));
const run = (command: string, args: string[]) =>
  execFileSync(command, args, { cwd: packageDir, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

describe('package hygiene', () => {
  it('publint --strict reports nothing', () => {
    const output = run('npx', ['publint', '--strict', packedTarball()]);
    expect(output).toContain('All good!');
  }, 180_000);

  it('arethetypeswrong finds no problem', () => {
    // attw exits non-zero (execFileSync throws) on any problem that the profile does not ignore.
    const output = run('npx', ['attw', packedTarball(), '--profile', 'esm-only']);
    const problems = output.split('\n').filter((line) => /🥴|💀|❌|⚠️/.test(line) && !line.includes('(ignored'));
    expect(problems).toEqual([]);
    // About 30 s on 2 cores, over a minute beside the course's grading on a loaded machine.
  }, 300_000);

  it('ships only dist, the README and package.json', () => {
    // npm writes every file of a package under package/ in its tarball.
    const listing = run('tar', ['-tzf', packedTarball()]).trim().split('\n');
    expect(listing.filter((f) => !f.startsWith('package/'))).toEqual([]);
    const files = listing.map((f) => f.slice('package/'.length));
    expect(files.filter((f) => !f.startsWith('dist/') && f !== 'README.md' && f !== 'package.json')).toEqual([]);
    expect(files).toContain('dist/shading-viewports.standalone.js');
    expect(files).toContain('dist/embed.html');
    expect(files).toContain('README.md');
    expect(files).toContain('package.json');
  });

  it('ships embed.html loading the standalone bundle from its own folder, and nothing else', () => {
    const html = readFileSync(join(packageDir, 'dist/embed.html'), 'utf8');
    const scripts = [...html.matchAll(/<script\b[^>]*>/g)].map((m) => m[0]);
    expect(scripts).toEqual(['<script type="module" src="./shading-viewports.standalone.js">']);
    expect(html).toContain('data-shading-viewports-embed');
  });
});
