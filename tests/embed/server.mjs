// A plain static file server for the embed pages: no bundler, as on a course website. Serves the built package
// under /dist, test fixtures under /fixtures, the course teapot at /teapot.json, the example models under /examples
// and /shaders, and the pages of tests/embed/pages.
// Pages named csp-*.html are sent with a strict Content-Security-Policy (script-src 'self', no unsafe-eval).
// With --parent-port it serves the same files on a second port too: another origin, for a page that frames
// dist/embed.html as an LMS page does.
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const option = (name, fallback) =>
  process.argv.includes(name) ? Number(process.argv[process.argv.indexOf(name) + 1]) : fallback;
const port = option('--port', 5175);
const parentPort = option('--parent-port', 0);
const mounts = [
  ['/dist/', join(root, 'packages/shading-viewports/dist')],
  ['/fixtures/', join(root, 'tests/fixtures')],
  ['/teapot.json', join(root, 'packages/shading-viewports/src/mesh/primitives/teapot.json')],
  // The example models (their modules and GLSL), as a course serves its own models next to its config.
  ['/examples/', join(root, 'examples')],
  ['/shaders/', join(root, 'shaders')],
  ['/', join(root, 'tests/embed/pages')],
];
const types = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.json': 'application/json',
  '.obj': 'text/plain',
  '.map': 'application/json',
  '.mjs': 'text/javascript',
  '.glsl': 'text/plain',
};

function serve(request, response) {
  const path = decodeURIComponent(new URL(request.url ?? '/', 'http://localhost').pathname);
  for (const [prefix, folder] of mounts) {
    if (!path.startsWith(prefix)) continue;
    const file = prefix.endsWith('/') ? normalize(join(folder, path.slice(prefix.length) || 'index.html')) : folder;
    if (!file.startsWith(folder) || !existsSync(file) || !statSync(file).isFile()) break;
    const headers = { 'Content-Type': types[extname(file)] ?? 'application/octet-stream', 'Cache-Control': 'no-store' };
    if (/\/csp-[^/]*\.html$/.test(path)) headers['Content-Security-Policy'] = "script-src 'self'";
    // The models' files and configs may be read from the other origin (a page that allows it, docs/models.md).
    if (/^\/(examples|shaders|fixtures\/models)\//.test(path)) headers['Access-Control-Allow-Origin'] = '*';
    response.writeHead(200, headers);
    createReadStream(file).pipe(response);
    return;
  }
  response.writeHead(404, { 'Content-Type': 'text/plain' });
  response.end('not found');
}

for (const each of parentPort ? [port, parentPort] : [port]) {
  createServer(serve).listen(each, '127.0.0.1', () => console.log(`embed pages on http://127.0.0.1:${each}/`));
}
