import { Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import { CAMERA } from '../core/viewConstants';
import type { NormalMatrixMode } from './referenceTypes';

/** The matrices of one draw call, the same ones three hands to the shaders as uniforms. */
export interface ReferenceMatrices {
  /** Object space to world space: rotation · scale · normalisation. */
  model: Matrix4;
  /** World space to eye space (the inverse of the camera's world matrix); three's `viewMatrix`. */
  view: Matrix4;
  /** view · model; three's `modelViewMatrix`. */
  modelView: Matrix4;
  /** Eye space to clip space; three's `projectionMatrix`. */
  projection: Matrix4;
  /** Object-space normals to eye space; three's `normalMatrix`, or the naive upper 3x3 of `modelView`. */
  normalMatrix: Matrix3;
}

/** What the matrices depend on. */
export interface ReferenceMatricesInput {
  center: readonly [number, number, number];
  radius: number;
  scale: readonly [number, number, number];
  rotation: readonly [number, number, number, number];
  zoom: number;
  aspect: number;
  normalMatrix: NormalMatrixMode;
}

/**
 * The perspective projection of `THREE.PerspectiveCamera` (OpenGL conventions): the view volume, a frustum with
 * vertical opening `fovDegrees` seen from the eye-space origin down −z, becomes the cube [−1, 1]³ after the divide
 * by w. The frustum's half height at the near plane is near · tan(fov / 2) / zoom, its half width that times aspect.
 */
export function perspectiveMatrix(
  fovDegrees: number,
  aspect: number,
  near: number,
  far: number,
  zoom: number,
): Matrix4 {
  const top = (near * Math.tan((fovDegrees * Math.PI) / 360)) / zoom;
  const right = top * aspect;
  // Row by row: x and y are scaled so the frustum's sides map to ±1 once divided by w = −z_eye, and z is mapped so
  // that z_eye = −near gives −1 and z_eye = −far gives +1.
  return new Matrix4().set(
    near / right,
    0,
    0,
    0,
    0,
    near / top,
    0,
    0,
    0,
    0,
    -(far + near) / (far - near),
    (-2 * far * near) / (far - near),
    0,
    0,
    -1,
    0,
  );
}

/**
 * Builds the matrices the component's scene graph produces: a rotation group (the viewport's quaternion) holding a
 * scale group (the `scale` prop) holding the mesh (moved by −centre and scaled by 1 / radius), seen by the camera
 * of `viewConstants.ts` on +z at distance 3, looking at the origin with +y up.
 */
export function referenceMatrices(input: ReferenceMatricesInput): ReferenceMatrices {
  const [cx, cy, cz] = input.center;
  const s = 1 / input.radius;
  // N: translate the bounding-box centre to the origin, then shrink the bounding sphere to radius 1.
  const normalisation = new Matrix4().makeScale(s, s, s).multiply(new Matrix4().makeTranslation(-cx, -cy, -cz));
  // U: the non-uniform scale; R: the rotation.
  const scaling = new Matrix4().makeScale(input.scale[0], input.scale[1], input.scale[2]);
  const [qx, qy, qz, qw] = input.rotation;
  const rotating = new Matrix4().makeRotationFromQuaternion(new Quaternion(qx, qy, qz, qw).normalize());
  const model = rotating.multiply(scaling).multiply(normalisation);

  // The camera's world matrix places it at the eye point and turns its −z towards the target; the view matrix
  // undoes that, so that the camera sits at the origin of eye space looking down −z.
  const eye = new Vector3(0, 0, CAMERA.distance);
  const cameraWorld = new Matrix4().lookAt(eye, new Vector3(0, 0, 0), new Vector3(0, 1, 0)).setPosition(eye);
  const view = cameraWorld.clone().invert();

  const modelView = view.clone().multiply(model);
  const projection = perspectiveMatrix(CAMERA.fov, input.aspect, CAMERA.near, CAMERA.far, input.zoom);

  // A normal is not a point or a direction along the surface: it must stay perpendicular to the surface's
  // tangents. If M maps tangents, then (M⁻¹)ᵀ keeps n·t = 0, since ((M⁻¹)ᵀn)·(Mt) = n·t. Under a rotation with
  // uniform scale both have the same direction; under non-uniform scale only the inverse transpose is right.
  const upper = new Matrix3().setFromMatrix4(modelView);
  const normalMatrix = input.normalMatrix === 'model-view' ? upper : upper.clone().invert().transpose();
  return { model, view, modelView, projection, normalMatrix };
}
