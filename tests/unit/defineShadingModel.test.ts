// Proves that defineShadingModel checks a declaration and says each problem in a sentence (a built-in's name, an
// unknown type, a value of the wrong size, a count that does not match), that the model it returns is frozen, that
// registration opens the registry to its name, and that its reference gets the standard values and its own uniforms.
// It does not compile GLSL (tests/visual/customModels.spec.ts does).
import { describe, expect, it } from 'vitest';
import { BoxGeometry } from 'three';
import {
  defineShadingModel,
  registerShadingModel,
} from '../../packages/shading-viewports/src/models/defineShadingModel';
import {
  SHADING_MODELS,
  SHADING_MODEL_LABELS,
  isShadingModel,
} from '../../packages/shading-viewports/src/models/shadingModels';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference/renderReferenceFrame';
import { TOON_DEFINITION } from '../fixtures/models/toonModel';

const base = { name: 'cel', label: 'Cel', vertexShader: 'void main() {}', fragmentShader: 'void main() {}' };
const bad = (change: object) => () => defineShadingModel({ ...base, ...change } as typeof base);

describe('defineShadingModel', () => {
  it('refuses a built-in model name', () => {
    expect(bad({ name: 'phong' })).toThrow(/name "phong" is a built-in shading model's/);
  });
  it('refuses a name that attributes cannot carry', () => {
    expect(bad({ name: 'My Toon' })).toThrow(/name must be lower case letters/);
  });
  it('refuses an unknown uniform type and names the uniform', () => {
    expect(bad({ uniforms: [{ name: 'uBands', type: 'float3', value: 1 }] })).toThrow(
      /uniforms\[0\]\.type is "float3"; use float, int, bool, vec2, vec3 or vec4/,
    );
  });
  it('refuses a value that does not fit the type', () => {
    expect(bad({ uniforms: [{ name: 'uTint', type: 'vec3', value: [1, 0] }] })).toThrow(
      /uniforms\[0\]\.value: a vec3 takes 3 numbers, got \[1,0\]/,
    );
    expect(bad({ uniforms: [{ name: 'uSteps', type: 'int', value: 2.5 }] })).toThrow(/an int takes a whole number/);
    expect(bad({ uniforms: [{ name: 'uOn', type: 'bool', value: 1 }] })).toThrow(/a bool takes true or false/);
  });
  it('refuses an array whose value has another count of items, or items of another type', () => {
    expect(bad({ uniforms: [{ name: 'uLights', type: 'vec3', count: 2, value: [[1, 2, 3]] }] })).toThrow(
      /uniforms\[0\]\.value must be a list of 2 values \(count is 2\)/,
    );
    expect(bad({ uniforms: [{ name: 'uK', type: 'float', count: 2, value: [1, 'x'] }] })).toThrow(
      /uniforms\[0\]\.value\[1\]: a float takes a number/,
    );
  });
  it('says every problem at once, and refuses a duplicate and a reference without stages', () => {
    const error = (() => {
      try {
        bad({
          label: '',
          uniforms: [
            { name: 'uA', type: 'float', value: 1 },
            { name: 'uA', type: 'float', value: 1 },
          ],
          reference: { vertex: () => [] },
        })();
      } catch (e) {
        return (e as Error).message;
      }
      return '';
    })();
    expect(error).toMatch(/label must be a non-empty string/);
    expect(error).toMatch(/the uniform "uA" is declared twice/);
    expect(error).toMatch(/reference must be \{ vertex\(positionEye, normalEye, u\), fragment/);
  });
  it('refuses min not below max, and colour on something else than a vec3', () => {
    expect(bad({ uniforms: [{ name: 'uA', type: 'float', value: 1, min: 2, max: 1 }] })).toThrow(
      /min \(2\) must be less than max \(1\)/,
    );
    expect(bad({ uniforms: [{ name: 'uA', type: 'float', value: 1, color: true }] })).toThrow(
      /color is only for a vec3/,
    );
  });
  it('returns a frozen model, and registering makes its name a shading model', () => {
    const toon = defineShadingModel(TOON_DEFINITION);
    expect(Object.isFrozen(toon)).toBe(true);
    expect(Object.isFrozen(toon.uniforms[1])).toBe(true);
    expect(toon.kind).toBe('shading-model');
    expect(isShadingModel('toon')).toBe(false);
    registerShadingModel(toon);
    registerShadingModel(toon);
    expect(isShadingModel('toon')).toBe(true);
    expect(SHADING_MODELS.filter((m) => m === 'toon')).toHaveLength(1);
    expect(SHADING_MODEL_LABELS.toon).toBe('Toon');
    expect(() => registerShadingModel(defineShadingModel(TOON_DEFINITION))).toThrow(/already registered/);
  });
  it("draws its reference with the standard values and its own uniforms in u, the uniforms' values over the declared ones", () => {
    const geometry = new BoxGeometry(1, 1, 1);
    const seen: unknown[] = [];
    const probe = defineShadingModel({
      ...base,
      name: 'probe',
      uniforms: [{ name: 'uGrey', type: 'float', value: 0.25 }],
      reference: {
        vertex: (p) => [...p],
        fragment: (_v, _f, u) => {
          if (seen.length === 0) seen.push(u.material.diffuse, u.lightEye);
          const g = Number(u.uGrey);
          return [g, g, g];
        },
      },
    });
    registerShadingModel(probe);
    const at = (frame: { pixels: Uint8ClampedArray; width: number }) => frame.pixels[4 * (frame.width * 16 + 16)];
    const declared = renderReferenceFrame({ geometry, model: 'probe', width: 32, height: 32, material: 'gold' });
    expect(at(declared)).toBe(64); // 0.25 * 255 = 63.75
    expect(seen[0]).toHaveLength(3);
    const set = renderReferenceFrame({
      geometry,
      model: 'probe',
      width: 32,
      height: 32,
      uniforms: { probe: { uGrey: 1 } },
    });
    expect(at(set)).toBe(255);
  });
  it('says in one sentence that a model without a reference has none', () => {
    registerShadingModel(defineShadingModel({ ...base, name: 'sketch', label: 'Sketch' }));
    expect(() => renderReferenceFrame({ geometry: new BoxGeometry(), model: 'sketch', width: 8, height: 8 })).toThrow(
      'Sketch shading has no reference, so its pictures are drawn but not compared or graded.',
    );
  });
});
