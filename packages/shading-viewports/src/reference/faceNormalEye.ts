import { Vector3 } from 'three';
import type { Vec3 } from '../core/lightingEquation';

/**
 * The unit normal of triangle (a, b, c)'s plane in eye space, for flat shading: the cross product of two edges,
 * turned to the camera's side. The camera is the eye-space origin, so "towards the viewer" means N · positionEye < 0
 * for any point of the plane. `eyePositions` holds x, y, z per vertex.
 */
export function faceNormalEye(eyePositions: ArrayLike<number>, a: number, b: number, c: number): Vec3 {
  const ea = new Vector3().fromArray(eyePositions, 3 * a);
  const face = new Vector3()
    .fromArray(eyePositions, 3 * b)
    .sub(ea)
    .cross(new Vector3().fromArray(eyePositions, 3 * c).sub(ea))
    .normalize();
  if (face.dot(ea) > 0) face.negate();
  return [face.x, face.y, face.z];
}
