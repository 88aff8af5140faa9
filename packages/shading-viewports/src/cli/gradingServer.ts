import { readFile } from 'node:fs/promises';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { basename } from 'node:path';

/** The page the CLI drives: the standalone element, nothing else. */
const PAGE = `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <link rel="icon" href="data:," />
    <title>shading-viewports grading</title>
    <style>body { margin: 0; background: #101010; } shading-viewports { display: block; }</style>
    <script type="module" src="/shading-viewports.standalone.js"></script>
  </head>
  <body></body>
</html>
`;

/** A local server for the grading page: the page, the standalone bundle, and the scenes' mesh files. */
export interface GradingServer {
  url: string;
  /** The URL the page loads a mesh file from. */
  meshUrl(file: string): string;
  close(): Promise<void>;
}

/** Serves the grading page on 127.0.0.1 at a free port; only the files it was given can be fetched. */
export async function startGradingServer(standalonePath: string, meshFiles: readonly string[]): Promise<GradingServer> {
  const meshes = new Map(meshFiles.map((file, i) => [`/mesh/${i}/${encodeURIComponent(basename(file))}`, file]));
  const server: Server = createServer((request, response) => {
    const path = (request.url ?? '/').split('?')[0] as string;
    const send = (status: number, type: string, body: string | Buffer) => {
      response.writeHead(status, { 'content-type': type, 'cache-control': 'no-store' });
      response.end(body);
    };
    if (path === '/') return send(200, 'text/html; charset=utf-8', PAGE);
    const file = path === '/shading-viewports.standalone.js' ? standalonePath : meshes.get(path);
    if (!file) return send(404, 'text/plain', 'not found');
    readFile(file).then(
      (bytes) => send(200, file.endsWith('.js') ? 'text/javascript' : 'application/octet-stream', bytes),
      (error: Error) => send(500, 'text/plain', error.message),
    );
  });
  await new Promise<void>((done, fail) => {
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => done());
  });
  const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  const byFile = new Map([...meshes].map(([path, file]) => [file, path]));
  return {
    url,
    meshUrl: (file) => `${url}${byFile.get(file) ?? ''}`,
    // Kept-alive connections of a browser would hold close() open: they are ended with it.
    close: () =>
      new Promise((done) => {
        server.close(() => done());
        server.closeAllConnections();
      }),
  };
}
