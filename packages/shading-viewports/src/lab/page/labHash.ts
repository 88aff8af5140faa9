import type { LabState } from '../state/LabState';
import { decodeLabState, encodeLabState } from '../handIn/share/labLink';

/** The state a share link carries (`#s=…` in the page's address), null when there is none; rejects with the link's problem in a sentence. */
export async function readLabHash(hash: string = location.hash): Promise<LabState | null> {
  const match = /^#s=(.+)$/.exec(hash);
  return match ? decodeLabState(match[1] as string) : null;
}

/**
 * Keeps the page's address a share link of the lab: each state written after `#s=` (replacing the history entry, so
 * Back still leaves the page), at most every `delay` ms. Returns the function to call with each new state.
 */
export function followLabHash(delay = 400): (state: LabState) => void {
  let timer: ReturnType<typeof setTimeout> | undefined;
  let written = 0;
  return (state) => {
    clearTimeout(timer);
    const turn = ++written;
    timer = setTimeout(() => {
      encodeLabState(state).then(
        (text) => {
          if (turn === written) history.replaceState(history.state, '', `#s=${text}`);
        },
        () => undefined,
      );
    }, delay);
  };
}
