// Proves the Next.js App Router recipe of docs/embedding.md: the packed package, installed beside next@16 and the
// peers from the registry in a fresh app, is imported by a Server Component page; `next build` succeeds, `next start`
// serves HTML that already holds the figure's root (server rendering), and in the browser the figure hydrates and
// draws shaded pictures without console errors. It does not test `next dev` nor the Pages Router.
import { execFileSync, spawn, type ChildProcess } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { packedPackage } from '../package/packPackage';
import { expect, expectShaded, pixelsOf, test } from '../visual/support';

let app = '';
let server: ChildProcess | undefined;
let url = '';

/** A port nothing listens on now. */
const freePort = () =>
  new Promise<number>((resolve) => {
    const probe = createServer().listen(0, '127.0.0.1', () => {
      const { port } = probe.address() as { port: number };
      probe.close(() => resolve(port));
    });
  });

// The recipe's page, as docs/embedding.md shows it: a Server Component importing the component.
const PAGE = `import { ShadingViewports } from 'shading-viewports';

export default function Lecture() {
  return (
    <main style={{ width: 964 }}>
      <h1>Flat, Gouraud and Phong shading</h1>
      <ShadingViewports mesh="teapot" material="silver" controls={false} />
    </main>
  );
}
`;

const LAYOUT = `export const metadata = { title: 'Lecture', icons: { icon: 'data:,' } };

export default function RootLayout({ children }) {
  return (
    <html lang="en">
      <body style={{ margin: 0 }}>{children}</body>
    </html>
  );
}
`;

test.beforeAll(async () => {
  test.setTimeout(900_000);
  app = mkdtempSync(join(tmpdir(), 'shading-viewports-nextjs-'));
  const env = { ...process.env, NEXT_TELEMETRY_DISABLED: '1' };
  const run = (command: string, args: string[], cwd: string) =>
    execFileSync(command, args, { cwd, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  // The suite's one packed tarball (packPackage.ts), copied in as a user's download would be.
  const tarball = basename(packedPackage());
  copyFileSync(packedPackage(), join(app, tarball));
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'nextjs-recipe', private: true }));
  mkdirSync(join(app, 'app'));
  writeFileSync(join(app, 'app/page.jsx'), PAGE);
  writeFileSync(join(app, 'app/layout.jsx'), LAYOUT);
  run(
    'npm',
    [
      'install',
      '--no-audit',
      '--no-fund',
      `./${tarball}`,
      'next@16',
      'react@~19.3.0',
      'react-dom@~19.3.0',
      'three@~0.187.0',
      '@react-three/fiber@^9.8.0',
      'leva@^0.10.1',
    ],
    app,
  );
  run('npx', ['next', 'build'], app);
  const port = await freePort();
  url = `http://127.0.0.1:${port}/`;
  server = spawn('npx', ['next', 'start', '-p', String(port), '-H', '127.0.0.1'], {
    cwd: app,
    env,
    stdio: 'ignore',
    detached: true,
  });
  for (let tries = 0; ; tries++) {
    try {
      if ((await fetch(url)).ok) break;
    } catch {
      // not listening yet
    }
    if (tries > 120) throw new Error('next start did not answer within 60 s');
    await new Promise((resolve) => setTimeout(resolve, 500));
  }
});

test.afterAll(() => {
  // The server's own process group: npx and the next server under it.
  if (server?.pid) process.kill(-server.pid, 'SIGTERM');
  if (app) rmSync(app, { recursive: true, force: true });
});

test('a Server Component page imports the component: next build, server-rendered HTML, then shaded pictures', async ({
  page,
}) => {
  const html = await (await fetch(url)).text();
  expect(html).toContain('data-shading-viewports');
  expect(html.match(/data-shading="(flat|gouraud|phong)"/g)).toHaveLength(3);
  await page.goto(url);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  for (const model of ['flat', 'gouraud', 'phong'])
    expectShaded(await pixelsOf(page.locator(`[data-shading="${model}"] canvas`)), model);
});
