// Parsing, in Node: the course-JSON load of a mesh (parseCourseMesh of the parsed object, and loadMesh of the file's
// bytes, which is what the component does with a URL once fetched) against JSON.parse of the same text alone.
// Run by bench/run.mjs through Vite's module runner (this file is TypeScript); it also writes the generated
// 1M-triangle file that the browser parse page fetches.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { BufferGeometry, SphereGeometry } from 'three';
import { loadMesh } from '../packages/shading-viewports/src/mesh/loadMesh';
import { parseCourseMesh } from '../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';

/** Timings (ms) of one file: one sample per round for each operation, the operations interleaved within a round. */
export interface ParseSamples {
  name: string;
  bytes: number;
  triangles: number;
  jsonParse: number[];
  parseCourseMesh: number[];
  loadMeshBytes: number[];
  /** CPU geometries made by one loadMesh call (a geometry per mesh is the target). */
  geometriesPerLoad: number;
}

/** Course JSON of a geometry, numbers to 6 decimals as in the course's files. */
export function courseJsonOf(geometry: SphereGeometry): string {
  const round = (v: number) => Math.round(v * 1e6) / 1e6;
  const index = geometry.getIndex();
  return JSON.stringify({
    vertexPositions: Array.from(geometry.getAttribute('position').array, round),
    vertexNormals: Array.from(geometry.getAttribute('normal').array, round),
    vertexTextureCoords: Array.from(geometry.getAttribute('uv').array, round),
    indices: index ? Array.from(index.array) : undefined,
  });
}

/** Writes a course-JSON sphere with exactly 1 000 000 triangles (1000 × 501 segments) to `path`. */
export function writeMillionTriangleFile(path: string): void {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, courseJsonOf(new SphereGeometry(1, 1000, 501)));
}

function time(run: () => void): number {
  const start = performance.now();
  run();
  return performance.now() - start;
}

async function timeAsync(run: () => Promise<void>): Promise<number> {
  const start = performance.now();
  await run();
  return performance.now() - start;
}

/** How many BufferGeometry objects get a position attribute while `run` runs (temporary copies included). */
async function countGeometries(run: () => Promise<void>): Promise<number> {
  const setAttribute = BufferGeometry.prototype.setAttribute;
  let count = 0;
  BufferGeometry.prototype.setAttribute = function (this: BufferGeometry, name, attribute) {
    if (name === 'position' && !this.hasAttribute('position')) count++;
    return setAttribute.call(this, name, attribute);
  } as typeof setAttribute;
  try {
    await run();
  } finally {
    BufferGeometry.prototype.setAttribute = setAttribute;
  }
  return count;
}

const gc = (globalThis as { gc?: () => void }).gc;

/** Times the three operations on the file at `path`: `rounds` samples each, `perRound` calls averaged per sample. */
export async function benchParseFile(
  name: string,
  path: string,
  rounds: number,
  perRound: number,
): Promise<ParseSamples> {
  const buffer = readFileSync(path);
  const text = buffer.toString('utf8');
  const bytes = buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength) as ArrayBuffer;
  const probe = parseCourseMesh(JSON.parse(text));
  const index = probe.getIndex();
  const triangles = (index ? index.count : probe.getAttribute('position').count) / 3;
  const samples: ParseSamples = {
    name,
    bytes: buffer.byteLength,
    triangles,
    jsonParse: [],
    parseCourseMesh: [],
    loadMeshBytes: [],
    geometriesPerLoad: 0,
  };
  // A warm-up of each, so the first round does not pay for compiling the parser.
  JSON.parse(text);
  parseCourseMesh(JSON.parse(text)).dispose();
  (await loadMesh(bytes.slice(0))).dispose();
  for (let round = 0; round < rounds; round++) {
    gc?.();
    samples.jsonParse.push(
      time(() => {
        for (let i = 0; i < perRound; i++) JSON.parse(text);
      }) / perRound,
    );
    gc?.();
    samples.parseCourseMesh.push(
      time(() => {
        for (let i = 0; i < perRound; i++) parseCourseMesh(JSON.parse(text));
      }) / perRound,
    );
    gc?.();
    // loadMesh may transfer or keep the buffer, so each call gets its own copy (copied outside the timing).
    const copies = Array.from({ length: perRound }, () => bytes.slice(0));
    samples.loadMeshBytes.push(
      (await timeAsync(async () => {
        for (const copy of copies) await loadMesh(copy);
      })) / perRound,
    );
  }
  samples.geometriesPerLoad = await countGeometries(() => loadMesh(bytes.slice(0)).then((g) => g.dispose()));
  return samples;
}
