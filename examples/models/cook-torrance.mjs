// Cook-Torrance with the GGX distribution, Schlick's Fresnel and Smith's geometry term: the model of
// shaders/examples/cook-torrance.frag.glsl (uRoughness, uF0), its reference and one catalogued mistake. The default
// export is the model (docs/models.md).
import { add, dot, eyeSpaceVertex, fragmentInputs, normalize, readGlsl, saturate, scale, sub } from './glsl.mjs';

const vertexShader = await readGlsl('../../shaders/examples/eye.vert.glsl', import.meta.url);
const fragmentShader = await readGlsl('../../shaders/examples/cook-torrance.frag.glsl', import.meta.url);

/** Smith's masking of one direction, Schlick's approximation for GGX. */
const smithG1 = (NdotX, k) => NdotX / (NdotX * (1 - k) + k);

/** The fragment stage of cook-torrance.frag.glsl; `alphaSquared(r)` is GGX's α² from the roughness. */
function cookTorranceFragment(alphaSquared) {
  return (v, _faceNormal, u) => {
    const { P, N } = fragmentInputs(v);
    const L = normalize(sub(u.lightEye, P));
    const V = normalize(scale(P, -1));
    const H = normalize(add(L, V));
    const NdotL = Math.max(dot(N, L), 0);
    const NdotV = Math.max(dot(N, V), 0);
    const NdotH = Math.max(dot(N, H), 0);
    const VdotH = Math.max(dot(V, H), 0);
    const r = Math.max(u.uRoughness, 0.02);
    const a2 = alphaSquared(r);
    const q = NdotH * NdotH * (a2 - 1) + 1;
    const D = a2 / (Math.PI * q * q);
    const m5 = 1 - VdotH;
    const F = u.uF0 + (1 - u.uF0) * (m5 * m5) * (m5 * m5) * m5;
    const k = ((r + 1) * (r + 1)) / 8;
    const G = smithG1(NdotL, k) * smithG1(NdotV, k);
    const specular = (D * F * G) / Math.max(4 * NdotL * NdotV, 1e-4);
    const m = u.material;
    return saturate(
      [0, 1, 2].map((c) => m.ambient[c] + u.lightColor[c] * (m.diffuse[c] + m.specular[c] * specular) * NdotL),
    );
  };
}

export default {
  name: 'cook-torrance',
  label: 'Cook-Torrance',
  vertexShader,
  fragmentShader,
  uniforms: [
    { name: 'uRoughness', type: 'float', value: 0.35, min: 0.02, max: 1, step: 0.01, label: 'roughness' },
    { name: 'uF0', type: 'float', value: 0.2, min: 0, max: 1, step: 0.01, label: 'F0' },
  ],
  reference: {
    usesNormals: true,
    vertex: eyeSpaceVertex,
    fragment: cookTorranceFragment((r) => r * r * r * r),
  },
  mistakes: [
    {
      id: 'ggx-alpha-roughness',
      description: 'α = roughness in place of α = roughness²: the highlight is much wider and dimmer',
      reference: { usesNormals: true, vertex: eyeSpaceVertex, fragment: cookTorranceFragment((r) => r * r) },
    },
  ],
};
