import { Matrix3, Matrix4, Vector3, Vector4, type Camera, type IUniform, type Object3D } from 'three';
import type { NormalMatrixMode } from '../props/resolveProps';
import type { ShadingUniforms } from '../props/uniformTable';
import type { DrawUniformSource } from '../props/bindingVocabulary';
import { UNIFORM_TABLE } from '../props/uniformTable';
import type { PlannedUniform } from './checkBindings';

/** What a draw knows when it writes the bound uniforms. */
export interface DrawContext {
  object: Object3D;
  camera: Camera;
  uniforms: ShadingUniforms;
  normalMatrix: NormalMatrixMode;
}

/** One bound uniform: the object three uploads, and how to refresh its value before a draw. */
export interface BoundUniform {
  name: string;
  uniform: IUniform;
  write(context: DrawContext): void;
}

const modelView = new Matrix4();
const normal3 = new Matrix3();
const scratch = new Vector3();

function setVec(target: Vector3 | Vector4, v: Vector3, w: number): void {
  if (target instanceof Vector4) target.set(v.x, v.y, v.z, w);
  else target.copy(v);
}

/** The normal matrix of a draw: the inverse transpose of the model-view's upper 3x3, or that 3x3 itself (the naive mistake). */
function normalMatrixOf(context: DrawContext): Matrix3 {
  modelView.multiplyMatrices(context.camera.matrixWorldInverse, context.object.matrixWorld);
  normal3.setFromMatrix4(modelView);
  if (context.normalMatrix === 'inverse-transpose') normal3.invert().transpose();
  return normal3;
}

/**
 * Makes the uniform object and writer for one planned binding, in the uniform's own type: a position as a `vec4`
 * gets w = 1 and a colour a = 1, a normal matrix as a `mat4` holds the 3x3 with (0, 0, 0, 1) around it, and a
 * constant is written as given (matrices column by column).
 */
export function createBoundUniform(planned: PlannedUniform): BoundUniform {
  const { name, type, source } = planned;
  if (typeof source === 'number')
    return { name, uniform: { value: type === 'bool' ? source !== 0 : source }, write: () => {} };
  if (typeof source !== 'string') {
    // Integer and boolean vectors go to uniform{2,3,4}iv, unsigned ones to uniform{2,3,4}uiv, the rest as floats.
    const value = /^[ib]vec/.test(type)
      ? Int32Array.from(source)
      : type.startsWith('uvec')
        ? Uint32Array.from(source)
        : Float32Array.from(source);
    return { name, uniform: { value }, write: () => {} };
  }
  const vector = type === 'vec4' ? new Vector4() : type === 'vec3' ? new Vector3() : null;
  const matrix = type === 'mat4' ? new Matrix4() : type === 'mat3' ? new Matrix3() : null;
  const uniform: IUniform = { value: vector ?? matrix ?? 0 };
  const draw: Partial<Record<string, (c: DrawContext) => void>> = {
    modelMatrix: (c) => (matrix as Matrix4).copy(c.object.matrixWorld),
    viewMatrix: (c) => (matrix as Matrix4).copy(c.camera.matrixWorldInverse),
    projectionMatrix: (c) => (matrix as Matrix4).copy(c.camera.projectionMatrix),
    modelViewMatrix: (c) => (matrix as Matrix4).multiplyMatrices(c.camera.matrixWorldInverse, c.object.matrixWorld),
    normalMatrix: (c) => {
      const n = normalMatrixOf(c);
      if (matrix instanceof Matrix3) matrix.copy(n);
      else (matrix as Matrix4).setFromMatrix3(n);
    },
    cameraPosition: (c) => setVec(vector!, scratch.setFromMatrixPosition(c.camera.matrixWorld), 1),
  } satisfies Record<DrawUniformSource, (c: DrawContext) => void>;
  return { name, uniform, write: draw[source] ?? tableWriter(source, uniform, vector) };
}

/**
 * The writer of a source of the prop table: its shared uniform's value, copied in the bound uniform's type, or moved
 * to eye space by the camera for a row's `eyeBinding`.
 */
function tableWriter(
  source: string,
  uniform: IUniform,
  vector: Vector3 | Vector4 | null,
): (context: DrawContext) => void {
  const row = UNIFORM_TABLE.find((entry) => entry.binding === source || entry.eyeBinding === source);
  if (!row) throw new Error(`shading-viewports: no uniform provides the binding '${source}'`);
  const eye = row.eyeBinding === source;
  if (row.type === 'float') return (c) => (uniform.value = c.uniforms[row.name]?.value as number);
  return (c) => {
    scratch.copy(c.uniforms[row.name]?.value as Vector3);
    if (eye) scratch.applyMatrix4(c.camera.matrixWorldInverse);
    setVec(vector!, scratch, 1);
  };
}
