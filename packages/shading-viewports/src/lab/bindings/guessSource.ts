import { ATTRIBUTE_TYPES } from '../../props/bindingVocabulary';
import { UNIFORM_TABLE, UNIFORM_TYPES } from '../../props/uniformTable';

// The names students give the package's values, written lower case without underscores, by the value they mean. A
// source the vocabulary does not have is left out when the tables are built, and each source's own name counts too.
const ATTRIBUTE_NAMES: Readonly<Record<string, readonly string[]>> = {
  position: ['position', 'positions', 'pos', 'vertex', 'vertexposition', 'vertexpos', 'vert'],
  normal: ['normal', 'normals', 'norm', 'vertexnormal', 'vertexnorm'],
  uv: [
    'uv',
    'uv0',
    'uvs',
    'texcoord',
    'texcoords',
    'texcoord0',
    'texturecoord',
    'texturecoords',
    'texturecoordinate',
    'vertextexcoord',
    'st',
  ],
};

const UNIFORM_NAMES: Readonly<Record<string, readonly string[]>> = {
  modelMatrix: [
    'modelmatrix',
    'mmatrix',
    'model',
    'modelmat',
    'mmat',
    'world',
    'worldmatrix',
    'worldmat',
    'objectmatrix',
  ],
  viewMatrix: ['viewmatrix', 'vmatrix', 'view', 'viewmat', 'vmat'],
  projectionMatrix: [
    'projectionmatrix',
    'pmatrix',
    'projection',
    'proj',
    'projmatrix',
    'projmat',
    'pmat',
    'perspectivematrix',
  ],
  modelViewMatrix: ['modelviewmatrix', 'mvmatrix', 'modelview', 'mv', 'mvmat'],
  normalMatrix: ['normalmatrix', 'nmatrix', 'normalmat', 'nmat'],
  cameraPosition: [
    'cameraposition',
    'camerapos',
    'campos',
    'eyeposition',
    'eyepos',
    'viewposition',
    'viewpos',
    'viewerposition',
  ],
  lightPosition: [
    'lightposition',
    'lightpos',
    'light',
    'lightpositionworld',
    'lightposworld',
    'worldlightposition',
    'worldlightpos',
  ],
  lightColor: ['lightcolor', 'lightcolour', 'lightcol'],
  ambient: ['ambient', 'ka', 'ambientcolor', 'ambientcolour', 'materialambient', 'matambient'],
  diffuse: [
    'diffuse',
    'kd',
    'diffusecolor',
    'diffusecolour',
    'materialdiffuse',
    'matdiffuse',
    'objcolor',
    'objectcolor',
    'objcolour',
    'objectcolour',
  ],
  specular: ['specular', 'ks', 'specularcolor', 'specularcolour', 'materialspecular', 'matspecular'],
  shininess: [
    'shininess',
    'ns',
    'shine',
    'specularexponent',
    'specexponent',
    'specexp',
    'phongexponent',
    'materialshininess',
  ],
  pointSize: ['pointsize'],
};

/** The words that say a position is in eye space, before or after its name (`uLightPosEye`, `eyeLightPos`). */
const EYE_SUFFIXES = ['eye', 'eyespace', 'ineye', 'view', 'viewspace'];

function table(names: Readonly<Record<string, readonly string[]>>, sources: readonly string[]): Map<string, string> {
  const map = new Map<string, string>();
  for (const source of sources) {
    for (const key of [source.toLowerCase(), ...(names[source] ?? [])]) if (!map.has(key)) map.set(key, source);
  }
  return map;
}

const ATTRIBUTE_GUESSES = table(ATTRIBUTE_NAMES, Object.keys(ATTRIBUTE_TYPES));
const UNIFORM_GUESSES = (() => {
  const map = table(UNIFORM_NAMES, Object.keys(UNIFORM_TYPES));
  // A uniform row with an eye-space twin (the light's position): its names with an eye word give the twin.
  for (const row of UNIFORM_TABLE) {
    if (!row.eyeBinding) continue;
    for (const base of [row.binding.toLowerCase(), ...(UNIFORM_NAMES[row.binding] ?? [])].filter(
      (b) => !b.includes('world'),
    )) {
      for (const eye of EYE_SUFFIXES) {
        map.set(`${base}${eye}`, row.eyeBinding);
        map.set(`${eye}${base}`, row.eyeBinding);
      }
    }
  }
  return map;
})();

/**
 * The name's readings, most literal first: as written, then without a prefix (`u_`, `a_`, `v_`, `in`, or `u`, `a`, `v`),
 * each lower case and without underscores. `ambient` is read as itself before `mbient`; `ulightpos` as `lightpos`.
 */
function readings(name: string): string[] {
  const forms = [
    name,
    name.replace(/^[uav]_/, ''),
    name.replace(/^in(?=[A-Z_])/, ''),
    name.replace(/^[uav](?=[A-Z])/, ''),
    name.replace(/^[uav]/, ''),
  ];
  return [...new Set(forms.map((form) => form.toLowerCase().replace(/_/g, '')))].filter((form) => form.length > 0);
}

/** The package value an attribute or uniform's name obviously means (`aVertexPosition` → `position`, `uKa` → `ambient`), or null. */
export function guessSource(kind: 'attribute' | 'uniform', name: string): string | null {
  const guesses = kind === 'attribute' ? ATTRIBUTE_GUESSES : UNIFORM_GUESSES;
  for (const reading of readings(name)) {
    const source = guesses.get(reading);
    if (source) return source;
  }
  return null;
}
