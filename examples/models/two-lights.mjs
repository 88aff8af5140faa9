// Two point lights with attenuation 1 / (1 + k·d²): the model of shaders/examples/two-lights.frag.glsl, with uniform
// arrays of two (uPointLights, uPointColors), its reference and one catalogued mistake. The default export is the
// model (docs/models.md).
import {
  dot,
  eyeFromWorld,
  eyeSpaceVertex,
  fragmentInputs,
  length,
  normalize,
  readGlsl,
  reflect,
  saturate,
  scale,
  sub,
} from './glsl.mjs';

const vertexShader = await readGlsl('../../shaders/examples/eye.vert.glsl', import.meta.url);
const fragmentShader = await readGlsl('../../shaders/examples/two-lights.frag.glsl', import.meta.url);

/** The fragment stage of two-lights.frag.glsl; `attenuation(k, d)` is the factor of a light at distance d. */
function twoLightsFragment(attenuation) {
  return (v, _faceNormal, u) => {
    const { P, N } = fragmentInputs(v);
    const V = normalize(scale(P, -1));
    const m = u.material;
    const colour = [...m.ambient];
    for (let i = 0; i < 2; i++) {
      const toLight = sub(eyeFromWorld(u.uPointLights[i]), P);
      const L = normalize(toLight);
      const light = scale(u.uPointColors[i], attenuation(u.uAttenuation, length(toLight)));
      const lambert = dot(N, L);
      const highlight = lambert > 0 ? Math.pow(Math.max(dot(reflect(scale(L, -1), N), V), 0), m.shininess) : 0;
      for (let c = 0; c < 3; c++)
        colour[c] += light[c] * (m.diffuse[c] * Math.max(lambert, 0) + m.specular[c] * highlight);
    }
    return saturate(colour);
  };
}

export default {
  name: 'two-lights',
  label: 'Two lights',
  vertexShader,
  fragmentShader,
  uniforms: [
    {
      name: 'uPointLights',
      type: 'vec3',
      count: 2,
      value: [
        [-2, 1.5, 1.5],
        [2, -0.5, 2],
      ],
      min: -6,
      max: 6,
      step: 0.1,
      label: 'light',
    },
    {
      name: 'uPointColors',
      type: 'vec3',
      count: 2,
      color: true,
      value: [
        [1, 0.55, 0.35],
        [0.35, 0.6, 1],
      ],
      label: 'colour',
    },
    { name: 'uAttenuation', type: 'float', value: 0.04, min: 0, max: 2, step: 0.01, label: 'attenuation k' },
  ],
  reference: {
    usesNormals: true,
    vertex: eyeSpaceVertex,
    fragment: twoLightsFragment((k, d) => 1 / (1 + k * d * d)),
  },
  mistakes: [
    {
      id: 'attenuation-linear',
      description: 'the distance not squared: 1 / (1 + k·d) in place of 1 / (1 + k·d²)',
      reference: { usesNormals: true, vertex: eyeSpaceVertex, fragment: twoLightsFragment((k, d) => 1 / (1 + k * d)) },
    },
  ],
};
