// `npm pack` of packages/shading-viewports, made once for every test that installs or inspects the tarball: the vitest
// files of the "packed" project (vitest.config.ts, through packedTarball.globalSetup.ts), Playwright's consumer spec and
// the Next.js spec. The tarball is kept in node_modules/.cache/ and packed again only when a file it is made from
// (dist/, package.json, the README) is newer than it.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, renameSync, rmSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../../', import.meta.url));
const packageDir = join(root, 'packages/shading-viewports');
const cache = join(root, 'node_modules/.cache/shading-viewports-tests');

/** The latest modification time of a file or of any file under a folder. */
function newest(path: string): number {
  const stat = statSync(path);
  if (!stat.isDirectory()) return stat.mtimeMs;
  return Math.max(stat.mtimeMs, ...readdirSync(path).map((name) => newest(join(path, name))));
}

/** The path of the packed package's tarball, packed now if the kept one is older than what it is made from. */
export function packedPackage(): string {
  const { name, version } = JSON.parse(readFileSync(join(packageDir, 'package.json'), 'utf8')) as {
    name: string;
    version: string;
  };
  const tarball = join(cache, `${name}-${version}.tgz`);
  const inputs = [join(packageDir, 'dist'), join(packageDir, 'package.json'), join(root, 'README.md')];
  if (existsSync(tarball) && statSync(tarball).mtimeMs > Math.max(...inputs.map(newest))) return tarball;
  mkdirSync(cache, { recursive: true });
  // Packed into a folder of its own, then moved into place: a run beside this one never sees half a tarball.
  const folder = mkdtempSync(join(cache, 'pack-'));
  try {
    const output = execFileSync('npm', ['pack', '--json', '--pack-destination', folder], {
      cwd: packageDir,
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    const [{ filename }] = JSON.parse(output) as [{ filename: string }];
    renameSync(join(folder, filename), tarball);
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
  return tarball;
}
