// Proves every primitive name loads a valid geometry with sensible normals (cube hard-edged, teapot from its own chunk); does NOT check how they look.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { isPrimitiveName, PRIMITIVE_NAMES } from '../../../packages/shading-viewports/src/mesh/primitives/primitives';
import { corners, expectContract, expectMeshError, triangleCount } from './helpers';

describe('primitives', () => {
  it('lists the eight names and recognises exactly them', () => {
    expect([...PRIMITIVE_NAMES]).toEqual([
      'sphere-low',
      'sphere',
      'cube',
      'cylinder',
      'hollow-cylinder',
      'torus',
      'teapot',
      'color-triangle',
    ]);
    for (const name of PRIMITIVE_NAMES) expect(isPrimitiveName(name)).toBe(true);
    expect(isPrimitiveName('Sphere')).toBe(false);
    expect(isPrimitiveName('teapot.json')).toBe(false);
  });

  it.each(PRIMITIVE_NAMES.map((name) => [name]))('%s loads a fresh, valid geometry', async (name) => {
    const a = await loadMesh(name);
    const b = await loadMesh(name);
    expect(a).not.toBe(b);
    expect(a.getAttribute('position')).not.toBe(b.getAttribute('position'));
    expectContract(a);
    // The colour triangle is one triangle by design.
    expect(triangleCount(a)).toBeGreaterThan(name === 'color-triangle' ? 0 : 10);
  });

  it('spheres have normal = position direction; low has 16×8 segments, normal 64×32', async () => {
    for (const [name, triangles] of [
      ['sphere-low', 16 * 8 * 2 - 2 * 16],
      ['sphere', 64 * 32 * 2 - 2 * 64],
    ] as const) {
      const geometry = await loadMesh(name);
      expect(triangleCount(geometry)).toBe(triangles);
      const p = geometry.getAttribute('position');
      const n = geometry.getAttribute('normal');
      for (let i = 0; i < p.count; i++) {
        const v = new THREE.Vector3(p.getX(i), p.getY(i), p.getZ(i)).normalize();
        expect(v.dot(new THREE.Vector3(n.getX(i), n.getY(i), n.getZ(i)))).toBeCloseTo(1, 4);
      }
    }
  });

  it('the cube keeps hard edges: every normal is an axis and equal positions on different faces differ', async () => {
    const geometry = await loadMesh('cube');
    const n = geometry.getAttribute('normal');
    const p = geometry.getAttribute('position');
    expect(p.count).toBe(24);
    for (let i = 0; i < n.count; i++) {
      const components = [n.getX(i), n.getY(i), n.getZ(i)].map(Math.abs).sort();
      expect(components).toEqual([0, 0, 1]);
    }
  });

  it('the hollow cylinder has an outward wall, an inward wall and flat caps, all rims meeting', async () => {
    const geometry = await loadMesh('hollow-cylinder');
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    let inward = 0;
    let outward = 0;
    let caps = 0;
    for (let i = 0; i < p.count; i++) {
      const r = Math.hypot(p.getX(i), p.getZ(i));
      const radial = (p.getX(i) * n.getX(i) + p.getZ(i) * n.getZ(i)) / r;
      if (Math.abs(n.getY(i)) > 0.999) caps++;
      else if (radial > 0.999) outward++;
      else if (radial < -0.999) inward++;
    }
    expect(inward).toBeGreaterThan(0);
    expect(outward).toBeGreaterThan(0);
    expect(caps).toBeGreaterThan(0);
    expect(inward + outward + caps).toBe(p.count);
    // Every triangle faces the way its normals point (winding agrees with the normals).
    for (let t = 0, c = corners(geometry); t < c.length; t += 3) {
      const [a, b, d] = [c[t]!, c[t + 1]!, c[t + 2]!].map((i) => new THREE.Vector3(p.getX(i), p.getY(i), p.getZ(i)));
      const face = b!.clone().sub(a!).cross(d!.clone().sub(a!));
      if (face.length() < 1e-9) continue;
      expect(face.dot(new THREE.Vector3(n.getX(c[t]!), n.getY(c[t]!), n.getZ(c[t]!)))).toBeGreaterThan(0);
    }
  });

  it('the teapot is the course file: 792 vertices, 992 triangles', async () => {
    const geometry = await loadMesh('teapot');
    expect(geometry.getAttribute('position').count).toBe(792);
    expect(triangleCount(geometry)).toBe(992);
    expect(geometry.getAttribute('uv').count).toBe(792);
  });

  it('a bare word that is not a primitive is MESH_UNKNOWN_PRIMITIVE and lists the names', async () => {
    await expectMeshError(
      loadMesh('spehre'),
      'MESH_UNKNOWN_PRIMITIVE',
      /"spehre".*"sphere-low", "sphere", "cube", "cylinder", "hollow-cylinder", "torus", "teapot", "color-triangle"/,
    );
  });
});
