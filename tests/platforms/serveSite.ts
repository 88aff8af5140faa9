import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.wasm': 'application/wasm',
  '.woff2': 'font/woff2',
  '.xml': 'application/xml',
};

/**
 * Serves a built site's folder under `prefix` (`/` or `/course/`, as GitHub Pages serves a project site), as a plain
 * static host does: `dir/` gives `dir/index.html`, `page` gives `page.html`, anything outside the prefix is a 404.
 * A favicon request gets an empty answer (the generators' own favicons are not what is tested).
 */
export async function serveSite(folder: string, prefix: string): Promise<{ url: string; close(): Promise<void> }> {
  const server: Server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://localhost').pathname);
    if (path.endsWith('/favicon.ico')) return void response.writeHead(204).end();
    if (!path.startsWith(prefix)) return void response.writeHead(404).end('not found');
    const local = normalize(join(folder, path.slice(prefix.length)));
    const file = [local, join(local, 'index.html'), `${local}.html`].find(
      (each) => existsSync(each) && statSync(each).isFile(),
    );
    if (!file || !file.startsWith(folder)) return void response.writeHead(404).end('not found');
    response.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream' });
    createReadStream(file).pipe(response);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  return {
    url: `http://127.0.0.1:${(server.address() as AddressInfo).port}${prefix}`,
    close: () => new Promise<void>((resolve) => server.close(() => resolve())),
  };
}
