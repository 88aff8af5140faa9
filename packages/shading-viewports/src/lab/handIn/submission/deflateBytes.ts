// Deflate through the web platform's CompressionStream and DecompressionStream, in the two framings the lab uses:
// 'deflate-raw' (RFC 1951, a zip entry of method 8) and 'deflate' (RFC 1950: the same with a 2-byte header and an
// Adler-32 trailer, so a share link changed by one character is refused rather than read wrong). Both are in Chromium
// 103+, Firefox 113+, Safari 16.4+ and Node 20 (measured on Node 20.20), so no library is needed.

/** The two deflate framings: raw (zip) or zlib with its Adler-32 (share links). */
export type DeflateFormat = 'deflate-raw' | 'deflate';

/** Thrown by `inflateBytes` when the data would unpack to more than the bytes allowed (a zip bomb, a forged link). */
export class InflateLimitError extends Error {
  override readonly name = 'InflateLimitError';
}

/** `bytes` compressed with deflate in `format`. */
export async function deflateBytes(bytes: Uint8Array, format: DeflateFormat): Promise<Uint8Array> {
  return drain(bytes, new CompressionStream(format), Infinity);
}

/**
 * `bytes` (deflate in `format`) unpacked; rejects when the data is damaged, cut short or fails its checksum, and with
 * an `InflateLimitError` as soon as more than `maxBytes` come out, without unpacking the rest.
 */
export async function inflateBytes(bytes: Uint8Array, format: DeflateFormat, maxBytes: number): Promise<Uint8Array> {
  return drain(bytes, new DecompressionStream(format), maxBytes);
}

/** Writes `bytes` into the transform and reads all it gives, stopping past `maxBytes`; every promise is awaited or caught. */
async function drain(
  bytes: Uint8Array,
  transform: CompressionStream | DecompressionStream,
  maxBytes: number,
): Promise<Uint8Array> {
  const writer = transform.writable.getWriter();
  const reader = transform.readable.getReader();
  // The writes settle only as the output is read, and reject when the stream fails: collected here, reported by the read.
  const written = writer.write(new Uint8Array(bytes)).then(() => writer.close());
  written.catch(() => undefined);
  const chunks: Uint8Array[] = [];
  let length = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    length += value.byteLength;
    if (length > maxBytes) {
      await reader.cancel().catch(() => undefined);
      throw new InflateLimitError(`the data unpacks to more than ${maxBytes} bytes`);
    }
    chunks.push(value);
  }
  await written;
  const out = new Uint8Array(length);
  let offset = 0;
  for (const chunk of chunks) {
    out.set(chunk, offset);
    offset += chunk.byteLength;
  }
  return out;
}
