import type { PageOfCli } from './launchChromium';

/** One Chromium for the class, restarted when a submission hangs it: pages are opened in the current one. */
export interface ChromiumSession {
  executable: string;
  /** Bumped at every restart: a page of an older generation is gone. */
  readonly generation: number;
  /** A new page (in a context of its own) of the current browser, set up by `prepare`. */
  newPage(): Promise<{ page: PageOfCli; generation: number; close(): Promise<void> }>;
  /** Closes the browser of `generation` (unless already restarted) and starts another. */
  restart(generation: number): Promise<void>;
  close(): Promise<void>;
}
