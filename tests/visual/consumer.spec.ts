// Proves the packed package works for a user exactly as they would use it: `npm pack` (the suite's one tarball,
// tests/package/packPackage.ts), installed into a fresh Vite + React app outside the workspace next to the peers from
// the registry, built, and rendered in the browser.
import { execFileSync } from 'node:child_process';
import {
  copyFileSync,
  createReadStream,
  existsSync,
  mkdtempSync,
  readdirSync,
  rmSync,
  statSync,
  writeFileSync,
  mkdirSync,
} from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { basename, extname, join } from 'node:path';
import { packedPackage } from '../package/packPackage';
import { expect, expectShaded, pixelsOf, test } from './support';

let app = '';
let server: Server | undefined;
let url = '';

test.beforeAll(async () => {
  test.setTimeout(300_000);
  app = mkdtempSync(join(tmpdir(), 'shading-viewports-consumer-'));
  const run = (command: string, args: string[], cwd: string) =>
    execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  // The suite's one packed tarball (packPackage.ts), copied in as a user's download would be.
  const tarball = basename(packedPackage());
  copyFileSync(packedPackage(), join(app, tarball));
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  writeFileSync(
    join(app, 'vite.config.js'),
    "import react from '@vitejs/plugin-react';\nexport default { plugins: [react()] };\n",
  );
  writeFileSync(
    join(app, 'index.html'),
    '<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>consumer</title></head>' +
      '<body style="margin:0"><div id="root" style="width:964px"></div><script type="module" src="/src/main.jsx"></script></body></html>',
  );
  mkdirSync(join(app, 'src'));
  writeFileSync(
    join(app, 'src/main.jsx'),
    "import { createRoot } from 'react-dom/client';\nimport { ShadingViewports } from 'shading-viewports';\n" +
      'createRoot(document.getElementById(\'root\')).render(<ShadingViewports mesh="teapot" material="silver" />);\n',
  );
  run(
    'npm',
    [
      'install',
      '--no-audit',
      '--no-fund',
      `./${tarball}`,
      'three@~0.187.0',
      'react@~19.3.0',
      'react-dom@~19.3.0',
      '@react-three/fiber@^9.8.0',
      'leva@^0.10.1',
      'vite@^8.4.0',
      '@vitejs/plugin-react@^6.3.0',
    ],
    app,
  );
  run('npx', ['vite', 'build', '--logLevel', 'error'], app);
  const dist = join(app, 'dist');
  server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', 'http://x').pathname;
    const file = join(dist, path === '/' ? 'index.html' : path);
    if (!file.startsWith(dist) || !existsSync(file) || !statSync(file).isFile())
      return void response.writeHead(404).end();
    const type = { '.html': 'text/html', '.js': 'text/javascript' }[extname(file)] ?? 'application/octet-stream';
    response.writeHead(200, { 'Content-Type': type });
    createReadStream(file).pipe(response);
  });
  await new Promise<void>((resolve) => server!.listen(0, '127.0.0.1', resolve));
  url = `http://127.0.0.1:${(server!.address() as AddressInfo).port}/`;
});

test.afterAll(async () => {
  await new Promise<void>((resolve) => (server ? server.close(() => resolve()) : resolve()));
  if (app) rmSync(app, { recursive: true, force: true });
});

test('the packed tarball renders in a fresh Vite + React app with its own peers', async ({ page }) => {
  await page.goto(url);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  for (const model of ['flat', 'gouraud', 'phong'])
    expectShaded(await pixelsOf(page.locator(`[data-shading="${model}"] canvas`)), model);
  await expect(page.getByLabel('light x', { exact: true })).toBeVisible();
  // One copy of three: the app's.
  expect(readdirSync(join(app, 'node_modules')).filter((name) => name === 'three')).toHaveLength(1);
  expect(existsSync(join(app, 'node_modules/shading-viewports/node_modules/three'))).toBe(false);
});
