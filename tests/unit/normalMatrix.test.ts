// Proves the slides' claim about normals: three's normal matrix (the inverse transpose of the model-view matrix's
// upper 3x3, the one our shaders use) keeps normals perpendicular to the surface under non-uniform scaling, equals
// the SVD form R2 S^-1 R1, and plain M does not. It does not look at pixels.
import { Euler, Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';

function modelView(scale: Vector3, rotation: Euler, translation = new Vector3(0.3, -0.2, -3)): Matrix4 {
  const model = new Matrix4().compose(new Vector3(), new Quaternion().setFromEuler(rotation), scale);
  const view = new Matrix4().makeRotationY(0.4).setPosition(translation);
  return view.multiply(model);
}

// A tangent plane at a point: two tangents and the normal, not axis-aligned, so scaling skews them differently.
const tangentA = new Vector3(1, 1, 0).normalize();
const tangentB = new Vector3(0, 1, 1).normalize();
const normal = new Vector3().crossVectors(tangentA, tangentB).normalize();

describe('normal matrix', () => {
  const mv = modelView(new Vector3(3, 0.5, 1.5), new Euler(0.3, -0.7, 0.2));
  const upper = new Matrix3().setFromMatrix4(mv);
  const normalMatrix = new Matrix3().getNormalMatrix(mv);

  it('is the inverse transpose of the upper 3x3', () => {
    const expected = upper.clone().invert().transpose();
    normalMatrix.elements.forEach((e, i) => expect(e).toBeCloseTo(expected.elements[i] as number, 12));
  });

  it('keeps the normal perpendicular to the transformed surface under non-uniform scaling', () => {
    const n = normal.clone().applyMatrix3(normalMatrix).normalize();
    const a = tangentA.clone().applyMatrix3(upper);
    const b = tangentB.clone().applyMatrix3(upper);
    expect(Math.abs(n.dot(a))).toBeLessThan(1e-12);
    expect(Math.abs(n.dot(b))).toBeLessThan(1e-12);
  });

  it('plain M breaks: the naive normal leaves the surface', () => {
    const naive = normal.clone().applyMatrix3(upper).normalize();
    const a = tangentA.clone().applyMatrix3(upper).normalize();
    expect(Math.abs(naive.dot(a))).toBeGreaterThan(0.1);
  });

  it('equals R2 S^-1 R1 when M = R2 S R1 (the SVD route of the slides)', () => {
    const r1 = new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromEuler(new Euler(0.5, 0.1, -0.4)));
    const r2 = new Matrix3().setFromMatrix4(new Matrix4().makeRotationFromEuler(new Euler(-0.2, 0.9, 0.3)));
    const s = new Matrix3().set(2, 0, 0, 0, 0.25, 0, 0, 0, 4);
    const sInverse = new Matrix3().set(0.5, 0, 0, 0, 4, 0, 0, 0, 0.25);
    const m = r2.clone().multiply(s).multiply(r1);
    const svdForm = r2.clone().multiply(sInverse).multiply(r1);
    const m4 = new Matrix4().setFromMatrix3(m);
    const viaThree = new Matrix3().getNormalMatrix(m4);
    viaThree.elements.forEach((e, i) => expect(e).toBeCloseTo(svdForm.elements[i] as number, 12));
  });

  it('for a rotation with uniform scale it is the rotation itself, up to length', () => {
    const rigid = modelView(new Vector3(2, 2, 2), new Euler(0.3, 0.2, 0.1));
    const n = new Matrix3().getNormalMatrix(rigid);
    const r = new Matrix3().setFromMatrix4(rigid);
    const v = normal.clone().applyMatrix3(n).normalize();
    const w = normal.clone().applyMatrix3(r).normalize();
    expect(v.distanceTo(w)).toBeLessThan(1e-12);
  });
});
