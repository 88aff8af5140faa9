import type { Vec3 } from '../core/lightingEquation';
import type { PhongMaterial, Rgb } from '../core/materialPresets';
import type { MistakeChoices } from './MistakeChoices';

/** The lighting equation's signature, as `phongLighting` of core/lightingEquation.ts. */
type LightingFunction = (
  normal: Vec3,
  positionEye: Vec3,
  lightEye: Vec3,
  material: PhongMaterial,
  lightColor: Rgb,
) => Rgb;

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
function unit(a: Vec3): Vec3 {
  const length = Math.hypot(a[0], a[1], a[2]);
  return length > 0 ? [a[0] / length, a[1] / length, a[2] / length] : [0, 0, 0];
}

/**
 * The course's lighting equation with a mistake's choices: with none (and `halfVector` as the model has it) it is
 * `phongLighting` or `blinnPhongLighting` term for term, which tests/cli/diagnosis.test.ts checks pixel for pixel.
 */
export function variantLighting(choices: MistakeChoices): LightingFunction {
  const guard = choices.guard ?? true;
  const clamp = choices.clamp ?? true;
  const ambient = choices.ambient ?? true;
  const sign = choices.reflectSign ?? -1;
  const flip = choices.normalSign ?? 1;
  return (normal, P, lightEye, material, lightColor) => {
    const N: Vec3 = flip === 1 ? normal : [-normal[0], -normal[1], -normal[2]];
    const L = unit([lightEye[0] - P[0], lightEye[1] - P[1], lightEye[2] - P[2]]);
    const V = choices.viewTowardsLight ? L : unit([-P[0], -P[1], -P[2]]);
    const lambert = dot(N, L);
    let base: number;
    if (choices.halfVector) {
      base = dot(N, unit([L[0] + V[0], L[1] + V[1], L[2] + V[2]]));
    } else {
      // reflect(I, N) = I − 2 (N·I) N with I = sign · L.
      const I: Vec3 = [sign * L[0], sign * L[1], sign * L[2]];
      const d = dot(N, I);
      base = dot(unit([I[0] - 2 * d * N[0], I[1] - 2 * d * N[1], I[2] - 2 * d * N[2]]), V);
    }
    const highlight = !guard || lambert > 0 ? Math.pow(Math.max(base, 0), material.shininess) : 0;
    const diffuse = clamp ? Math.max(lambert, 0) : lambert;
    const channel = (i: 0 | 1 | 2) => {
      const c =
        (ambient ? material.ambient[i] : 0) +
        lightColor[i] * material.diffuse[i] * diffuse +
        lightColor[i] * material.specular[i] * highlight;
      return clamp ? Math.min(1, Math.max(0, c)) : c;
    };
    return [channel(0), channel(1), channel(2)];
  };
}
