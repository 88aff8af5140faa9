// Shared helpers of the mesh unit tests: fixture paths, triangle counts, normal checks. Not a test file.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { expect } from 'vitest';
import { MeshError, type MeshErrorCode } from '../../../packages/shading-viewports/src/mesh/MeshError';

/** Absolute path of a file in tests/fixtures/meshes. */
export function fixturePath(name: string): string {
  return fileURLToPath(new URL(`../../fixtures/meshes/${name}`, import.meta.url));
}

/** The bytes of a fixture as a fresh ArrayBuffer. */
export function fixtureBytes(name: string): ArrayBuffer {
  const buffer = readFileSync(fixturePath(name));
  return buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength) as ArrayBuffer;
}

/** The bytes of a file in tests/fixtures/real (files from public repositories; see its README). */
export function realBytes(name: string): ArrayBuffer {
  const buffer = readFileSync(fileURLToPath(new URL(`../../fixtures/real/${name}`, import.meta.url)));
  return buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength) as ArrayBuffer;
}

/** The course teapot (the same file the package ships). */
export function teapotText(): string {
  return readFileSync(
    fileURLToPath(new URL('../../../packages/shading-viewports/src/mesh/primitives/teapot.json', import.meta.url)),
    'utf8',
  );
}

/** Bytes of a string as an ArrayBuffer. */
export function textBytes(text: string): ArrayBuffer {
  return new TextEncoder().encode(text).buffer as ArrayBuffer;
}

/** Triangle count of a triangle geometry. */
export function triangleCount(geometry: THREE.BufferGeometry): number {
  const index = geometry.getIndex();
  return (index ? index.count : geometry.getAttribute('position').count) / 3;
}

/** The vertex number of each corner. */
export function corners(geometry: THREE.BufferGeometry): number[] {
  const index = geometry.getIndex();
  const count = index ? index.count : geometry.getAttribute('position').count;
  return Array.from({ length: count }, (_, i) => (index ? index.getX(i) : i));
}

/** The contract every returned geometry meets: Float32 position + unit normals, uv optional. */
export function expectContract(geometry: THREE.BufferGeometry): void {
  const position = geometry.getAttribute('position') as THREE.BufferAttribute;
  const normal = geometry.getAttribute('normal') as THREE.BufferAttribute;
  expect(position.array).toBeInstanceOf(Float32Array);
  expect(normal.array).toBeInstanceOf(Float32Array);
  expect(normal.count).toBe(position.count);
  let worstLength = 0;
  for (let i = 0; i < normal.count; i++) {
    worstLength = Math.max(worstLength, Math.abs(Math.hypot(normal.getX(i), normal.getY(i), normal.getZ(i)) - 1));
  }
  expect(worstLength, 'largest |normal length - 1|').toBeLessThan(1e-4);
  expect(Math.max(...corners(geometry))).toBeLessThan(position.count);
  expect(triangleCount(geometry) % 1).toBe(0);
}

/** Asserts a promise rejects with a MeshError of this code whose message matches. */
export async function expectMeshError(
  promise: Promise<unknown>,
  code: MeshErrorCode,
  message?: RegExp,
): Promise<MeshError> {
  let caught: unknown;
  try {
    await promise;
  } catch (error) {
    caught = error;
  }
  expect(caught, `expected a MeshError ${code}`).toBeInstanceOf(MeshError);
  const error = caught as MeshError;
  expect(error.code, error.message).toBe(code);
  if (message) expect(error.message).toMatch(message);
  return error;
}

/** Same for a synchronous call. */
export function expectMeshErrorSync(run: () => unknown, code: MeshErrorCode, message?: RegExp): MeshError {
  let caught: unknown;
  try {
    run();
  } catch (error) {
    caught = error;
  }
  expect(caught, `expected a MeshError ${code}`).toBeInstanceOf(MeshError);
  const error = caught as MeshError;
  expect(error.code, error.message).toBe(code);
  if (message) expect(error.message).toMatch(message);
  return error;
}
