import { MeshError } from '../../MeshError';
import { DEFAULT_MAX_TRIANGLES, checkTriangleCount } from '../../build/checkTriangleCount';

// The body of a PLY file after its header: elements walked in order, face lists read into triangles (parsePly.ts).

/** The file's name in messages. */
export const LABEL = 'The PLY file';

export const SIZES: Record<string, number> = {
  char: 1,
  int8: 1,
  uchar: 1,
  uint8: 1,
  short: 2,
  int16: 2,
  ushort: 2,
  uint16: 2,
  int: 4,
  int32: 4,
  uint: 4,
  uint32: 4,
  float: 4,
  float32: 4,
  double: 8,
  float64: 8,
};

export interface PlyProperty {
  name: string;
  /** The value type, or the item type of a list. */
  type: string;
  /** The count type of a list; undefined for a scalar. */
  countType?: string;
}

export interface PlyElement {
  name: string;
  count: number;
  /** Bytes of the fixed-size properties, plus the count field of each list. */
  minBytes: number;
  properties: PlyProperty[];
  /** The header lines of the element, from its "element" line on, for the vertex-only file handed to PLYLoader. */
  lines: string[];
}

/** Where an element's data lies in the file (bytes from the file's start). */
export interface Span {
  start: number;
  end: number;
}

/**
 * The body of a PLY file, walked element by element in the header's order: where each element's data starts and
 * ends (recorded once walked), and the face lists read into triangles. Binary and ASCII bodies differ only in how a
 * value is read and skipped.
 */
export abstract class PlyBody {
  /** The current read position. */
  protected at = 0;
  private readonly ends: number[] = [];

  constructor(
    protected readonly elements: PlyElement[],
    private readonly bodyStart: number,
  ) {}

  /** Where `element`'s data lies, walking over the elements before it. */
  span(element: PlyElement): Span {
    const i = this.elements.indexOf(element);
    while (this.ends.length <= i) this.walkOne();
    return { start: this.fileOffset(this.startOf(i)), end: this.fileOffset(this.ends[i] as number) };
  }

  /** The face corners, fanned into triangles: three entries per triangle, as read (checked by buildGeometry). */
  faces(face: PlyElement, indexProperty: PlyProperty, maxTriangles: number | undefined): Float64Array {
    const i = this.elements.indexOf(face);
    while (this.ends.length < i) this.walkOne();
    this.at = this.startOf(i);
    const corners = new Growing();
    const polygon: number[] = [];
    let triangles = 0;
    for (let f = 0; f < face.count; f++) {
      for (const p of face.properties) {
        if (p !== indexProperty) {
          this.skip(p, face);
          continue;
        }
        polygon.length = 0;
        const n = this.count(p, face);
        for (let k = 0; k < n; k++) polygon.push(this.value(p.type, face));
        triangles += fan(polygon, corners);
      }
      if (triangles > (maxTriangles ?? DEFAULT_MAX_TRIANGLES)) checkTriangleCount(triangles, maxTriangles, LABEL);
    }
    return corners.done();
  }

  private startOf(i: number): number {
    return i === 0 ? this.bodyStart : (this.ends[i - 1] as number);
  }

  private walkOne(): void {
    const i = this.ends.length;
    const element = this.elements[i] as PlyElement;
    this.at = this.startOf(i);
    this.skipItems(element);
    this.ends.push(this.at);
  }

  /** Moves past all items of an element. */
  protected skipItems(element: PlyElement): void {
    for (let k = 0; k < element.count; k++) for (const p of element.properties) this.skip(p, element);
  }

  private skip(p: PlyProperty, element: PlyElement): void {
    const n = p.countType === undefined ? 1 : this.count(p, element);
    this.skipValues(p.type, n, element);
  }

  /** Reads a list's length. */
  protected abstract count(p: PlyProperty, element: PlyElement): number;
  /** Reads one value of `type`. */
  protected abstract value(type: string, element: PlyElement): number;
  /** Moves past `n` values of `type`. */
  protected abstract skipValues(type: string, n: number, element: PlyElement): void;
  /** The file offset of a read position. */
  protected abstract fileOffset(at: number): number;

  protected truncated(element: PlyElement): MeshError {
    return new MeshError(
      'MESH_PARSE',
      `${LABEL} is truncated: its "${element.name}" data ends before the counts of its header are reached.`,
    );
  }
}

/** A binary body: read positions are file offsets; every read is checked against the file's length. */
export class BinaryBody extends PlyBody {
  private readonly view: DataView;

  constructor(
    bytes: ArrayBuffer,
    headerLength: number,
    elements: PlyElement[],
    private readonly little: boolean,
  ) {
    super(elements, headerLength);
    this.view = new DataView(bytes);
  }

  protected override skipItems(element: PlyElement): void {
    // Elements of fixed-size properties only (the vertices, usually) are stepped over in one move.
    if (element.properties.some((p) => p.countType !== undefined)) return super.skipItems(element);
    this.skipValues(
      'uchar',
      element.count * element.properties.reduce((sum, p) => sum + (SIZES[p.type] as number), 0),
      element,
    );
  }

  protected count(p: PlyProperty, element: PlyElement): number {
    return this.value(p.countType as string, element);
  }

  protected value(type: string, element: PlyElement): number {
    const at = this.at;
    this.skipValues(type, 1, element);
    const { view, little } = this;
    switch (type) {
      case 'char':
      case 'int8':
        return view.getInt8(at);
      case 'uchar':
      case 'uint8':
        return view.getUint8(at);
      case 'short':
      case 'int16':
        return view.getInt16(at, little);
      case 'ushort':
      case 'uint16':
        return view.getUint16(at, little);
      case 'int':
      case 'int32':
        return view.getInt32(at, little);
      case 'uint':
      case 'uint32':
        return view.getUint32(at, little);
      case 'float':
      case 'float32':
        return view.getFloat32(at, little);
      default:
        return view.getFloat64(at, little);
    }
  }

  protected skipValues(type: string, n: number, element: PlyElement): void {
    this.at += n * (SIZES[type] as number);
    if (this.at > this.view.byteLength) throw this.truncated(element);
  }

  protected fileOffset(at: number): number {
    return at;
  }
}

/**
 * An ASCII body, read token by token (white space separates values; line breaks carry no meaning, as for PLYLoader):
 * read positions are offsets in its Latin-1 text, one character per byte.
 */
export class AsciiBody extends PlyBody {
  private readonly text: string;
  private readonly tokens = /\S+/g;

  constructor(
    bytes: ArrayBuffer,
    private readonly headerLength: number,
    elements: PlyElement[],
  ) {
    super(elements, 0);
    this.text = new TextDecoder('latin1').decode(new Uint8Array(bytes, headerLength));
  }

  protected count(p: PlyProperty, element: PlyElement): number {
    const word = this.token(element);
    const n = Number(word);
    if (!Number.isInteger(n) || n < 0)
      throw new MeshError(
        'MESH_PARSE',
        `${LABEL}: a "${p.name}" list of "${element.name}" has the length "${word}"; it must be a whole number.`,
      );
    return n;
  }

  protected value(_type: string, element: PlyElement): number {
    return Number(this.token(element));
  }

  protected skipValues(_type: string, n: number, element: PlyElement): void {
    for (let k = 0; k < n; k++) this.token(element);
  }

  protected fileOffset(at: number): number {
    return this.headerLength + at;
  }

  private token(element: PlyElement): string {
    this.tokens.lastIndex = this.at;
    const found = this.tokens.exec(this.text);
    if (!found) throw this.truncated(element);
    this.at = this.tokens.lastIndex;
    return found[0];
  }
}

/** Triangles of one polygon, fanned from its first corner (a quad 0 1 2 3 gives 0 1 2 and 0 2 3); fewer than 3 corners give none. */
export function fan(polygon: number[], into: Growing): number {
  const a = polygon[0] as number;
  for (let k = 2; k < polygon.length; k++) into.push3(a, polygon[k - 1] as number, polygon[k] as number);
  return Math.max(0, polygon.length - 2);
}

/** Corners as read (doubles, so a damaged index is reported as it is in the file), in a buffer that grows by doubling. */
export class Growing {
  private data = new Float64Array(3072);
  private length = 0;

  push3(a: number, b: number, c: number): void {
    if (this.length + 3 > this.data.length) {
      const bigger = new Float64Array(this.data.length * 2);
      bigger.set(this.data);
      this.data = bigger;
    }
    this.data[this.length++] = a;
    this.data[this.length++] = b;
    this.data[this.length++] = c;
  }

  done(): Float64Array {
    return this.data.subarray(0, this.length);
  }
}

export function concat(a: Uint8Array, b: Uint8Array): Uint8Array {
  const out = new Uint8Array(a.length + b.length);
  out.set(a);
  out.set(b, a.length);
  return out;
}
