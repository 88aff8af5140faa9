import type { MeshFormat } from '../mesh/formats/MeshFormat';
import type { MeshSource } from '../mesh/MeshSource';
import { describe } from './describe';
import { flagProp, numberProp, numberText, readNumber } from './propKinds';
import type { InputOf, PropSpec, ValueOf } from './PropSpec';
import { shadersProp } from './shadersProp';
import { textProp } from './textProp';
import { STORE_PROPS } from './storeProps';
import { uniformRows, uniformTypes } from './uniformRows';

export { NORMAL_MATRIX_MODES, type NormalMatrixMode } from './storeProps';

/** A loader option passed on as given: the loader checks it and says what is wrong (`MESH_FORMAT`, …). */
function loaderOption<T>(
  attribute: string,
  read: (get: (name: string) => string | undefined, problems: string[]) => T | undefined,
): PropSpec<T, T | undefined> {
  return {
    default: undefined,
    resolve: (input) => input as T,
    attribute: {
      names: [attribute],
      read,
      write: (value) =>
        value === undefined ? [] : [[attribute, typeof value === 'number' ? numberText(value) : String(value)]],
    },
  };
}

// The two loader props that check their own value (the entries' doc lines are in LOAD_PROPS).
const meshProp: PropSpec<MeshSource, MeshSource | undefined> = {
  default: undefined,
  resolve: (input) => input as MeshSource,
  attribute: {
    names: ['mesh'],
    read: (get) => get('mesh') || undefined,
    write: (mesh) => (typeof mesh === 'string' ? [['mesh', mesh]] : []),
  },
};

const dracoPathProp: PropSpec<string, string | undefined> = {
  default: undefined,
  resolve(input, problems) {
    if (typeof input === 'string' && input.trim() !== '') return input;
    problems.push(
      `dracoPath must be the URL of a folder holding draco_wasm_wrapper.js and draco_decoder.wasm (a non-empty string), e.g. "/draco/", got ${describe(input)}`,
    );
    return undefined;
  },
  attribute: {
    names: ['draco-path'],
    read: (get) => get('draco-path') || undefined,
    write: (path) => (path === undefined ? [] : [['draco-path', path]]),
  },
};

/** Props the mesh loader reads (a change loads the mesh again). */
const LOAD_PROPS = {
  /**
   * The one mesh all viewports show, required: a built-in name (`'teapot'`, `'sphere'`, …), a URL (course JSON, OBJ,
   * STL, PLY, glTF/GLB, three JSON), a `File`/`Blob`, several files (`File[]`/`FileList`: a .gltf with its .bin and
   * images), an `ArrayBuffer`, a course-JSON object or a `THREE.BufferGeometry`.
   * Objects are compared by identity: keep the same object to keep the same mesh.
   */
  mesh: meshProp,
  /** File format, when neither the URL's extension nor the content tells it, default: detected. */
  format: loaderOption<MeshFormat>('format', (get) => get('format') as MeshFormat | undefined),
  /** Faces meeting at more than this angle (degrees) keep a hard edge when normals are computed, default: 60. */
  creaseAngle: loaderOption<number>('crease-angle', (get, problems) => readNumber(get, 'crease-angle', problems)),
  /** Compute normals even when the file has them, default: false. */
  recomputeNormals: loaderOption<boolean>('recompute-normals', (get) => {
    const text = get('recompute-normals');
    return text === undefined ? undefined : text.toLowerCase() !== 'false';
  }),
  /** A mesh with more triangles is refused (`MESH_TOO_LARGE`) before it is read into memory, default: 5 000 000. */
  maxTriangles: loaderOption<number>('max-triangles', (get, problems) => readNumber(get, 'max-triangles', problems)),
  /** The URL of a folder holding the Draco decoder (`draco_wasm_wrapper.js`, `draco_decoder.wasm`), default: the package's own `dist/draco/`. */
  dracoPath: dracoPathProp,
};

/** Props the component itself reads. */
const COMPONENT_PROPS = {
  /** Shows the instance's own leva panel, default: true. */
  controls: flagProp({ default: true, attribute: 'controls', propName: 'controls' }),
  /** Multisample antialiasing of the canvases, default: true. */
  antialias: flagProp({ default: true, attribute: 'antialias', propName: 'antialias' }),
  /**
   * The most device pixels per CSS pixel the canvases draw at: they follow the screen's `devicePixelRatio` up to this
   * (a phone at 3 draws at 2, with 2.25 times fewer pixels to shade), default: 2.
   */
  pixelRatio: numberProp({
    default: 2,
    attribute: 'pixel-ratio',
    propName: 'pixelRatio',
    valid: (ratio) => ratio > 0,
    must: 'a positive number of device pixels per CSS pixel (the canvases follow the screen up to it; 2 = default)',
  }),
  /**
   * The user's own GLSL for some models: shader bodies in three's names (`{ phong: { vertexShader, fragmentShader } }`,
   * compiled with our prefix, uniforms and includes) or complete programs as students write them, with `bindings` from
   * their names to ours (docs/student-shaders.md), default: the built-in shaders.
   */
  shaders: shadersProp(tableUniformSources),
  /** The figure's accessible name, in the course's words, default: the models and the mesh ("Flat, Gouraud and Phong shading of the teapot"). */
  label: textProp({ attribute: 'label', propName: 'label' }),
  /** What the figure shows or asks, read by screen readers after its name (the element's own text when not given), default: none. */
  description: textProp({ attribute: 'description', propName: 'description' }),
};

/**
 * Every prop of `<ShadingViewports>` but its callbacks, `ref`, `className` and `style`, defined once, grouped by where
 * the value goes. The props type, the validator, the store's visual state, the element's attributes and properties, URL
 * parameters and the panel's inputs are all read from here: adding a prop is one entry plus the code that uses its
 * value. Panel inputs appear in table order. Each entry's doc line is the prop's documentation in the editor (the props
 * type maps over this table).
 */
export const PROP_TABLE = { ...LOAD_PROPS, ...STORE_PROPS, ...COMPONENT_PROPS };

// The uniform sources student programs may bind: read from the table when the `shaders` prop is first resolved.
let uniformSources: readonly string[] | undefined;
function tableUniformSources(): readonly string[] {
  return (uniformSources ??= Object.keys(
    uniformTypes(uniformRows(Object.fromEntries(PROP_NAMES.map((name) => [name, specOf(name)])))),
  ));
}

/** The table's prop names. */
export type PropName = keyof typeof PROP_TABLE;

/** The props a user may pass, as the table defines them (each with its doc line). */
export type TableProps = { [K in PropName]?: InputOf<(typeof PROP_TABLE)[K]> };

/** Every prop's resolved value: what the viewports use. */
export type ResolvedProps = { -readonly [K in PropName]: ValueOf<(typeof PROP_TABLE)[K]> };

/** The props the store holds. */
export type StoreProps = Pick<ResolvedProps, keyof typeof STORE_PROPS>;

/** The table's entries, in order, for loops over all props. */
export const PROP_NAMES = Object.keys(PROP_TABLE) as PropName[];

/** The names of the props the store holds. */
export const STORE_PROP_NAMES = Object.keys(STORE_PROPS) as (keyof StoreProps)[];

/** The names of the props the mesh loader reads. */
export const LOAD_PROP_NAMES = Object.keys(LOAD_PROPS) as (keyof typeof LOAD_PROPS)[];

/** The spec of one prop, typed loosely enough to loop over (each entry is checked by its own type above). */
export function specOf(name: PropName): PropSpec<unknown, unknown> {
  return PROP_TABLE[name] as unknown as PropSpec<unknown, unknown>;
}

/** Whether two resolved values of `name` draw the same. */
export function sameValue(name: PropName, a: unknown, b: unknown): boolean {
  const spec = specOf(name);
  return spec.equal ? spec.equal(a, b) : Object.is(a, b);
}
