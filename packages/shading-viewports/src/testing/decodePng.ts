import type { RgbaImage } from '../grading/RgbaImage';

const SIGNATURE = [137, 80, 78, 71, 13, 10, 26, 10];
// Samples per pixel of each PNG colour type that we read: greyscale, RGB, greyscale + alpha, RGBA.
const CHANNELS: Record<number, number> = { 0: 1, 2: 3, 4: 2, 6: 4 };

async function inflate(bytes: Uint8Array): Promise<Uint8Array> {
  // PNG data is a zlib stream, which the Compression Streams API calls "deflate" (Node 18+ and every browser).
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

function paeth(a: number, b: number, c: number): number {
  const p = a + b - c;
  const pa = Math.abs(p - a);
  const pb = Math.abs(p - b);
  const pc = Math.abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/**
 * Decodes a PNG (8-bit greyscale, RGB, greyscale + alpha or RGBA, not interlaced: what browsers and Playwright write)
 * into RGBA pixels, with no dependency: the Compression Streams API inflates the data.
 */
export async function decodePng(png: Uint8Array): Promise<RgbaImage> {
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  if (png.length < 8 || SIGNATURE.some((byte, i) => png[i] !== byte)) throw new Error('decodePng: not a PNG file');
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat: Uint8Array[] = [];
  for (let offset = 8; offset + 8 <= png.length;) {
    const length = view.getUint32(offset);
    const type = String.fromCharCode(...png.subarray(offset + 4, offset + 8));
    const body = png.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = view.getUint32(offset + 8);
      height = view.getUint32(offset + 12);
      const bitDepth = body[8];
      const colourType = body[9] as number;
      const interlace = body[12];
      channels = CHANNELS[colourType] ?? 0;
      if (bitDepth !== 8 || channels === 0 || interlace !== 0) {
        throw new Error(
          `decodePng: only 8-bit, non-interlaced greyscale/RGB(A) PNGs are read (bit depth ${bitDepth}, colour type ${colourType}, interlace ${interlace})`,
        );
      }
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    offset += 12 + length;
  }
  if (width === 0 || height === 0 || idat.length === 0)
    throw new Error('decodePng: the PNG has no image header or no image data');
  const compressed = new Uint8Array(idat.reduce((n, chunk) => n + chunk.length, 0));
  let at = 0;
  for (const chunk of idat) {
    compressed.set(chunk, at);
    at += chunk.length;
  }
  const raw = await inflate(compressed);
  const stride = width * channels;
  if (raw.length < height * (stride + 1)) throw new Error('decodePng: the image data is shorter than the header says');

  // Undo the per-row filters (PNG specification, section 9), in place into `rows`.
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)] as number;
    const source = y * (stride + 1) + 1;
    const row = y * stride;
    const above = row - stride;
    for (let i = 0; i < stride; i++) {
      const x = raw[source + i] as number;
      const a = i >= channels ? (rows[row + i - channels] as number) : 0;
      const b = y > 0 ? (rows[above + i] as number) : 0;
      const c = y > 0 && i >= channels ? (rows[above + i - channels] as number) : 0;
      let value: number;
      if (filter === 0) value = x;
      else if (filter === 1) value = x + a;
      else if (filter === 2) value = x + b;
      else if (filter === 3) value = x + ((a + b) >> 1);
      else if (filter === 4) value = x + paeth(a, b, c);
      else throw new Error(`decodePng: unknown row filter ${filter}`);
      rows[row + i] = value & 0xff;
    }
  }

  const data = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; p++) {
    const s = p * channels;
    const grey = channels < 3;
    data[4 * p] = rows[s] as number;
    data[4 * p + 1] = rows[grey ? s : s + 1] as number;
    data[4 * p + 2] = rows[grey ? s : s + 2] as number;
    data[4 * p + 3] = channels === 4 ? (rows[s + 3] as number) : channels === 2 ? (rows[s + 1] as number) : 255;
  }
  return { width, height, data };
}
