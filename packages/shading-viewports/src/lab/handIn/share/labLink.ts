// A LabState as a share link's text, `lab.html#s=<text>`: a version prefix, then the state's JSON (without its
// version), deflated in the zlib framing (its Adler-32 catches a changed character) and written in base64url. Three
// typical programs make a link of about 1 550 characters (tests/unit/lab/labLink.test.ts measures it), far below the
// ~32 000 a browser keeps in an address.
import { InflateLimitError, deflateBytes, inflateBytes } from '../submission/deflateBytes';
import type { LabState } from '../../state/LabState';
import { fromBase64url, toBase64url } from './base64url';
import { LabStateProblem, checkLabState } from './checkLabState';
import { LabLinkError } from './LabLinkError';

/** The format a link of this lab is written in; its text starts with `1.`. */
export const LAB_LINK_VERSION = 1;

/** The most bytes a link's JSON may unpack to (the CLI takes 256 kB per shader file; a lab's state is a few kB). */
const MAX_STATE_BYTES = 2 << 20;

const BROKEN = 'This share link is broken or cut short; copy the whole link again, up to its last character.';

/** The text of a share link for `state` (the part after `#s=`), URL-safe as it is. */
export async function encodeLabState(state: LabState): Promise<string> {
  const { version: _version, ...rest } = state;
  const json = new TextEncoder().encode(JSON.stringify(rest));
  return `${LAB_LINK_VERSION}.${toBase64url(await deflateBytes(json, 'deflate'))}`;
}

/**
 * The LabState a share link holds. `text` is the part after `#s=`, or a whole pasted address with `s=` in its
 * fragment or query. Rejects with a LabLinkError whose message is one sentence for the student when the link is
 * broken, cut short, of another version, or holds a state the lab does not write (an unknown model, a non-string
 * source, …); missing optional parts are filled from DEFAULT_LAB_STATE.
 */
export async function decodeLabState(text: string): Promise<LabState> {
  const trimmed = text.trim();
  const payload = /[#?&]s=([^&#]*)/.exec(trimmed)?.[1] ?? trimmed;
  const match = /^(\d{1,6})\.(.*)$/s.exec(payload);
  if (!match) throw new LabLinkError(BROKEN);
  const version = Number(match[1]);
  if (version !== LAB_LINK_VERSION) {
    const which = version > LAB_LINK_VERSION ? 'a newer' : 'an older';
    throw new LabLinkError(
      `This share link was made by ${which} version of the shader lab (format ${version}, this lab reads format ${LAB_LINK_VERSION}); open it in the lab it was made with, or ask for a new link.`,
    );
  }
  const packed = fromBase64url(match[2] as string);
  if (!packed) throw new LabLinkError(BROKEN);
  let json: unknown;
  try {
    json = JSON.parse(
      new TextDecoder('utf-8', { fatal: true }).decode(await inflateBytes(packed, 'deflate', MAX_STATE_BYTES)),
    );
  } catch (error) {
    if (error instanceof InflateLimitError)
      throw new LabLinkError(
        `This share link unpacks to more than ${MAX_STATE_BYTES >> 20} MB, far more than a lab's shaders; ask whoever sent it for a new link.`,
      );
    throw new LabLinkError(BROKEN);
  }
  try {
    return checkLabState(json);
  } catch (error) {
    if (!(error instanceof LabStateProblem)) throw error;
    throw new LabLinkError(
      `This share link cannot be opened: its ${error.message}; ask whoever sent it for a new link.`,
    );
  }
}
