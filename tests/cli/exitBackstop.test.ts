// Proves that the built CLI ends once its answer is known even when something it started is still open: a preloaded
// module leaves a listening server behind (a handle that keeps Node alive for ever), and the CLI still exits, with the
// code it computed (0 for --help, 2 for a usage error), a few seconds after it answered, naming what was left open on
// stderr. It does not find what leaks in a real run (graderFaults.test.ts checks that a fault leaves nothing behind).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, expect, it } from 'vitest';

const cli = fileURLToPath(new URL('../../packages/shading-viewports/dist/cli.js', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'exit-backstop-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
// A server on a free port that nothing closes: without the backstop, `node` never exits.
const leak = join(dir, 'leak.mjs');
writeFileSync(leak, "import { createServer } from 'node:net';\ncreateServer().listen(0, '127.0.0.1');\n");

function run(args: string[]) {
  const started = performance.now();
  const result = spawnSync('node', ['--import', leak, cli, ...args], { encoding: 'utf8', timeout: 30_000 });
  return {
    code: result.status,
    signal: result.signal,
    stderr: result.stderr,
    seconds: (performance.now() - started) / 1000,
  };
}

it.each([
  { args: ['grade', '--help'], code: 0 },
  { args: ['grade', join(dir, 'nobody'), '--out', join(dir, 'out')], code: 2 },
])('$args with a handle left open exits $code within seconds, naming it', ({ args, code }) => {
  const result = run(args);
  expect(result.signal, 'killed by the test timeout: the CLI hung').toBeNull();
  expect(result.code, result.stderr).toBe(code);
  expect(result.stderr).toMatch(/resources left open after the run \(.*TCPServerWrap.*\); exiting/);
  // The backstop waits 5 s after the answer; Node's own start and the answer take well under 10 s more.
  expect(result.seconds).toBeGreaterThanOrEqual(5);
  expect(result.seconds).toBeLessThan(20);
});

it('without a leak the CLI exits by itself, before the backstop, naming nothing', () => {
  const result = spawnSync('node', [cli, 'grade', '--help'], { encoding: 'utf8', timeout: 30_000 });
  expect(result.status).toBe(0);
  // The backstop's timer is unref'd: a run that ends by itself never reaches its message.
  expect(result.stderr).not.toContain('resources left open');
});
