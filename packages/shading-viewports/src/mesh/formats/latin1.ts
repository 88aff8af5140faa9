/** The text of bytes read one character per byte (Latin-1), in chunks small enough for `String.fromCharCode`'s arguments. */
export function latin1(bytes: Uint8Array, start: number, end: number): string {
  let text = '';
  for (let at = start; at < end; at += 8192)
    text += String.fromCharCode(...bytes.subarray(at, Math.min(end, at + 8192)));
  return text;
}
