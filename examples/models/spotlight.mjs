// A spotlight with a direction, a cone angle and a smooth edge: the model of shaders/examples/spotlight.frag.glsl,
// its reference and one catalogued mistake. The default export is the model (docs/models.md).
import {
  dot,
  eyeSpaceVertex,
  fragmentInputs,
  normalize,
  readGlsl,
  reflect,
  saturate,
  scale,
  smoothstep,
  sub,
} from './glsl.mjs';

const vertexShader = await readGlsl('../../shaders/examples/eye.vert.glsl', import.meta.url);
const fragmentShader = await readGlsl('../../shaders/examples/spotlight.frag.glsl', import.meta.url);

const radians = (degrees) => (degrees * Math.PI) / 180;

/** cos θ as spotlight.frag.glsl computes it, 1 − 2·sin²(θ/2). */
function coneCos(angle) {
  const s = Math.sin(0.5 * angle);
  return 1 - 2 * s * s;
}

/** The fragment stage of spotlight.frag.glsl; `edge(degrees)` is the cosine of the cone's outer edge. */
function spotlightFragment(edge) {
  return (v, _faceNormal, u) => {
    const { P, N } = fragmentInputs(v);
    const L = normalize(sub(u.lightEye, P));
    const V = normalize(scale(P, -1));
    // The view matrix turns nothing (the camera only moves back): the direction is the same in eye space.
    const D = normalize(u.uSpotDirection);
    const outer = edge(u.uSpotAngle);
    const inner = coneCos(radians(Math.max(u.uSpotAngle - Math.max(u.uSpotSoftness, 0.1), 0)));
    const spot = smoothstep(outer, inner, dot(scale(L, -1), D));
    const m = u.material;
    const lambert = dot(N, L);
    const highlight = lambert > 0 ? Math.pow(Math.max(dot(reflect(scale(L, -1), N), V), 0), m.shininess) : 0;
    return saturate(
      [0, 1, 2].map(
        (c) =>
          m.ambient[c] + spot * u.lightColor[c] * (m.diffuse[c] * Math.max(lambert, 0) + m.specular[c] * highlight),
      ),
    );
  };
}

export default {
  name: 'spotlight',
  label: 'Spotlight',
  vertexShader,
  fragmentShader,
  uniforms: [
    {
      name: 'uSpotDirection',
      type: 'vec3',
      value: [-0.52, -0.56, -0.64],
      min: -1,
      max: 1,
      step: 0.01,
      label: 'direction',
    },
    { name: 'uSpotAngle', type: 'float', value: 6, min: 1, max: 90, step: 0.5, label: 'cone angle°' },
    { name: 'uSpotSoftness', type: 'float', value: 2, min: 0.1, max: 30, step: 0.1, label: 'soft edge°' },
  ],
  reference: {
    usesNormals: true,
    vertex: eyeSpaceVertex,
    fragment: spotlightFragment((degrees) => coneCos(radians(degrees))),
  },
  mistakes: [
    {
      id: 'spot-degrees-as-radians',
      description: 'the cone angle used in degrees, without radians(): the cone has the wrong size',
      reference: {
        usesNormals: true,
        vertex: eyeSpaceVertex,
        fragment: spotlightFragment((degrees) => coneCos(degrees)),
      },
    },
  ],
};
