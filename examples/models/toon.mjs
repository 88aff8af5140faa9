// Toon (cel) shading with uBands bands: the model of shaders/examples/toon.frag.glsl, its reference and one
// catalogued mistake. The default export is the model, as the grading config's "models" reads it (docs/models.md).
import { dot, eyeSpaceVertex, fragmentInputs, normalize, readGlsl, reflect, saturate, scale, sub } from './glsl.mjs';

const vertexShader = await readGlsl('../../shaders/examples/eye.vert.glsl', import.meta.url);
const fragmentShader = await readGlsl('../../shaders/examples/toon.frag.glsl', import.meta.url);

/** The fragment stage of toon.frag.glsl; `level` turns N·L into the band's brightness. */
function toonFragment(level) {
  return (v, _faceNormal, u) => {
    const { P, N } = fragmentInputs(v);
    const L = normalize(sub(u.lightEye, P));
    const V = normalize(scale(P, -1));
    const lambert = Math.max(dot(N, L), 0);
    const band = level(lambert, Math.max(u.uBands, 1));
    const R = reflect(scale(L, -1), N);
    const highlight = lambert > 0 && Math.pow(Math.max(dot(R, V), 0), u.material.shininess) > 0.5 ? 1 : 0;
    const m = u.material;
    return saturate(
      [0, 1, 2].map((i) => m.ambient[i] + u.lightColor[i] * (m.diffuse[i] * band + m.specular[i] * highlight)),
    );
  };
}

export default {
  name: 'toon',
  label: 'Toon',
  vertexShader,
  fragmentShader,
  uniforms: [{ name: 'uBands', type: 'float', value: 4, min: 1, max: 8, step: 1, label: 'bands' }],
  reference: {
    usesNormals: true,
    vertex: eyeSpaceVertex,
    fragment: toonFragment((lambert, bands) => Math.ceil(lambert * bands) / bands),
  },
  mistakes: [
    {
      id: 'toon-floor',
      description:
        'floor() in place of ceil(): the brightest band is reached only where N·L is exactly 1, and the first lit band is black',
      reference: {
        usesNormals: true,
        vertex: eyeSpaceVertex,
        fragment: toonFragment((lambert, bands) => Math.floor(lambert * bands) / bands),
      },
    },
  ],
};
