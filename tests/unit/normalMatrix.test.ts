// Proves the slides' claim about normals on the matrices our reference renderer builds (the same scene graph as the
// component: rotation · the `scale` prop · normalisation, then the camera's view): with normalMatrix
// 'inverse-transpose' the normal matrix is (M₃ₓ₃⁻¹)ᵀ, equals the SVD form R₂S⁻¹R₁ and keeps normals perpendicular to
// the surface under non-uniform scaling; 'model-view' (the classic mistake) is plain M and tilts them. Pixels are
// compared with the GPU in tests/visual/reference.spec.ts.
import { Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { referenceMatrices } from '../../packages/shading-viewports/src/reference/referenceMatrices';

const rotation = new Quaternion().setFromAxisAngle(new Vector3(1, 2, -0.5).normalize(), 0.9);
const input = {
  center: [0.2, -0.1, 0.4] as const,
  radius: 2.5,
  scale: [1.6, 0.6, 1] as const,
  rotation: [rotation.x, rotation.y, rotation.z, rotation.w] as const,
  zoom: 1,
  aspect: 1.3,
};
const right = referenceMatrices({ ...input, normalMatrix: 'inverse-transpose' });
const naive = referenceMatrices({ ...input, normalMatrix: 'model-view' });
const upper = new Matrix3().setFromMatrix4(right.modelView);

// A tangent plane of the object: two tangents and the normal, not axis-aligned, so the scale skews them differently.
const tangentA = new Vector3(1, 1, 0).normalize();
const tangentB = new Vector3(0, 1, 1).normalize();
const normal = new Vector3().crossVectors(tangentA, tangentB).normalize();

function expectSame(a: Matrix3, b: Matrix3) {
  a.elements.forEach((e, i) => expect(e).toBeCloseTo(b.elements[i] as number, 12));
}

describe('normal matrix', () => {
  it("is the inverse transpose of the model-view's upper 3x3", () => {
    expectSame(right.normalMatrix, upper.clone().invert().transpose());
  });

  it('keeps the normal perpendicular to the transformed surface under non-uniform scaling; plain M does not', () => {
    const a = tangentA.clone().applyMatrix3(upper).normalize();
    const b = tangentB.clone().applyMatrix3(upper).normalize();
    const n = normal.clone().applyMatrix3(right.normalMatrix).normalize();
    expect(Math.abs(n.dot(a))).toBeLessThan(1e-12);
    expect(Math.abs(n.dot(b))).toBeLessThan(1e-12);
    const tilted = normal.clone().applyMatrix3(naive.normalMatrix).normalize();
    expect(Math.abs(tilted.dot(a))).toBeGreaterThan(0.05);
  });

  it('equals R2 S^-1 R1 when M = R2 S R1 (the SVD route of the slides)', () => {
    // Here M = V · R · U · (1 / radius): R1 = identity (the scale is along the object's axes), S = U / radius,
    // R2 = V · R (the view and the viewport's rotation, both rigid).
    const view = new Matrix3().setFromMatrix4(right.view);
    const r2 = view.multiply(new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromQuaternion(rotation)));
    const s = input.scale.map((x) => x / input.radius);
    const sInverse = new Matrix3().set(1 / s[0]!, 0, 0, 0, 1 / s[1]!, 0, 0, 0, 1 / s[2]!);
    expectSame(right.normalMatrix, r2.clone().multiply(sInverse));
    expectSame(upper, r2.clone().multiply(new Matrix3().set(s[0]!, 0, 0, 0, s[1]!, 0, 0, 0, s[2]!)));
  });

  it('for a uniform scale both choices give the same normal direction', () => {
    const uniform = { ...input, scale: [1.5, 1.5, 1.5] as const };
    const a = normal
      .clone()
      .applyMatrix3(referenceMatrices({ ...uniform, normalMatrix: 'inverse-transpose' }).normalMatrix)
      .normalize();
    const b = normal
      .clone()
      .applyMatrix3(referenceMatrices({ ...uniform, normalMatrix: 'model-view' }).normalMatrix)
      .normalize();
    expect(a.distanceTo(b)).toBeLessThan(1e-12);
  });
});
