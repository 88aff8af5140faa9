// Small helpers of the cross-browser spec for the processes it starts: a free port, and waiting for a server.
import { createServer } from 'node:net';

/** A free TCP port on 127.0.0.1. */
export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const address = server.address();
      server.close(() =>
        address && typeof address === 'object' ? resolve(address.port) : reject(new Error('no port')),
      );
    });
  });
}

/** Resolves once the URL gives any HTTP answer that `accept` takes, or rejects after `timeout` ms. */
export async function waitForUrl(
  url: string,
  timeout: number,
  accept: (response: Response) => boolean = () => true,
): Promise<void> {
  const end = Date.now() + timeout;
  for (;;) {
    try {
      if (accept(await fetch(url))) return;
    } catch {
      // Not listening yet.
    }
    if (Date.now() > end) throw new Error(`nothing answers at ${url} within ${timeout / 1000} s`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}
