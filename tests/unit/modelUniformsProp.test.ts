// Proves that the `uniforms` prop reads a registered model's own uniforms by model and GLSL name, refuses what its
// declaration does not allow with a sentence (an unknown model, an unknown uniform, a value of another type or count),
// and that its attribute form (`uniforms="toon.uBands=3"`, arrays and bools too) reads back what it writes. It does not
// draw (tests/visual/customModels.spec.ts does).
import { beforeAll, describe, expect, it } from 'vitest';
import {
  defineShadingModel,
  registerShadingModel,
} from '../../packages/shading-viewports/src/models/defineShadingModel';
import { attributesToProps, propsToAttributes } from '../../packages/shading-viewports/src/props/attributes';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';

beforeAll(() => {
  registerShadingModel(
    defineShadingModel({
      name: 'lights',
      label: 'Lights',
      vertexShader: 'void main() {}',
      fragmentShader: 'void main() {}',
      uniforms: [
        { name: 'uBands', type: 'float', value: 4 },
        { name: 'uSteps', type: 'int', value: 2 },
        { name: 'uOn', type: 'bool', value: true },
        {
          name: 'uLights',
          type: 'vec3',
          count: 2,
          value: [
            [1, 2, 3],
            [4, 5, 6],
          ],
        },
      ],
    }),
  );
});

const read = (attributes: Record<string, string>) => attributesToProps((name) => attributes[name]);

describe('the uniforms prop', () => {
  it("keeps a registered model's values by GLSL name", () => {
    const { resolved, errors } = resolveProps({
      uniforms: {
        lights: {
          uBands: 3,
          uLights: [
            [0, 0, 1],
            [0, 1, 0],
          ],
        },
      },
    });
    expect(errors).toEqual([]);
    expect(resolved.uniforms).toEqual({
      lights: {
        uBands: 3,
        uLights: [
          [0, 0, 1],
          [0, 1, 0],
        ],
      },
    });
  });
  it('refuses an unknown model, an unknown uniform and a value of another type or count, each with a sentence', () => {
    const { resolved, errors } = resolveProps({
      uniforms: { nope: { uBands: 1 }, lights: { uBand: 1, uSteps: 1.5, uLights: [[1, 2, 3]], uBands: 2 } },
    });
    expect(errors).toEqual([
      'uniforms.nope must be { uniform: value } of a model made by defineShadingModel and used or registered on this page',
      'uniforms.lights.uBand: Lights declares no such uniform (it has uBands, uSteps, uOn, uLights)',
      'uniforms.lights.uSteps: an int takes a whole number, got 1.5',
      'uniforms.lights.uLights must be a list of 2 values (count is 2), got [[1,2,3]]',
    ]);
    expect(resolved.uniforms).toEqual({ lights: { uBands: 2 } });
  });
  it('reads the attribute form, arrays and bools included', () => {
    const { props, problems } = read({ uniforms: 'lights.uBands=3 lights.uOn=false lights.uLights=1,0,0,0,1,0' });
    expect(problems).toEqual([]);
    expect(props.uniforms).toEqual({
      lights: {
        uBands: 3,
        uOn: false,
        uLights: [
          [1, 0, 0],
          [0, 1, 0],
        ],
      },
    });
  });
  it('names an attribute entry it cannot read', () => {
    const { props, problems } = read({ uniforms: 'lights.uLights=1,2 toon uBands=2 lights.uBands=5' });
    expect(problems).toEqual([
      'uniforms="lights.uLights=1,2 toon uBands=2 lights.uBands=5": "lights.uLights=1,2" is not model.uniform=value of a registered model\'s uniform, such as "toon.uBands=3"',
      'uniforms="lights.uLights=1,2 toon uBands=2 lights.uBands=5": "toon" is not model.uniform=value of a registered model\'s uniform, such as "toon.uBands=3"',
      'uniforms="lights.uLights=1,2 toon uBands=2 lights.uBands=5": "uBands=2" is not model.uniform=value of a registered model\'s uniform, such as "toon.uBands=3"',
    ]);
    expect(props.uniforms).toEqual({ lights: { uBands: 5 } });
  });
  it('writes attributes that read back as the same values, and none for the declared ones', () => {
    const uniforms = {
      lights: {
        uBands: 2.5,
        uOn: false,
        uLights: [
          [0.5, 0, 1],
          [2, 3, 4],
        ],
      },
    };
    const written = propsToAttributes({ uniforms });
    expect(written).toEqual([['uniforms', 'lights.uBands=2.5 lights.uOn=false lights.uLights=0.5,0,1,2,3,4']]);
    expect(read(Object.fromEntries(written)).props.uniforms).toEqual(uniforms);
    expect(propsToAttributes({ uniforms: {} })).toEqual([]);
  });
});
