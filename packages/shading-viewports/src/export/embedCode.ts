import type { Quaternion } from 'three';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import type { MeshSource } from '../mesh/MeshSource';
import { attributesToProps, propsToAttributes } from '../props/attributes';
import { PROP_NAMES, STORE_PROP_NAMES, type ResolvedProps, type StoreProps } from '../props/propTable';
import type { Quaternion4, RotationState } from '../props/viewportProps';

/** What `embedCode()` gives: the figure as it is now (props, panel changes, each viewport's rotation) in three forms. */
export interface EmbedCode {
  /** A `<shading-viewports …>` tag, for a page that loads `shading-viewports.standalone.js` once. */
  html: string;
  /** An `<iframe>` of `embed.html` with the same state as URL parameters, for pages that allow no script (an LMS). */
  iframe: string;
  /** A `<ShadingViewports … />` element, for a React app. */
  jsx: string;
  /** The attributes all three carry (the iframe's URL parameters have the same names), in table order. */
  attributes: [name: string, value: string][];
}

/** Options of `embedCode()`. */
export interface EmbedCodeOptions {
  /**
   * The address of `embed.html` the iframe points at, default: the one beside `shading-viewports.standalone.js` when
   * the standalone bundle is what runs, otherwise jsDelivr's copy of this version of the package.
   */
  embedPage?: string;
}

/** What the figure is now: its props as resolved, and the store the panel and the drags have changed. */
export interface EmbedCodeSource {
  resolved: ResolvedProps;
  state: StoreProps & { rotations: readonly Quaternion[] };
  /** The figure's size in CSS pixels: the iframe keeps its shape. */
  size?: { width: number; height: number };
}

declare const __SHADING_VIEWPORTS_VERSION__: string | undefined;

const VERSION = typeof __SHADING_VIEWPORTS_VERSION__ === 'string' ? __SHADING_VIEWPORTS_VERSION__ : 'latest';
let defaultEmbedPage = `https://cdn.jsdelivr.net/npm/shading-viewports@${VERSION}/dist/embed.html`;

/** Makes `url` the iframe's default `embed.html` (the standalone bundle names the one in its own folder). */
export function setDefaultEmbedPage(url: string): void {
  defaultEmbedPage = url;
}

/** Each model's rotation as its first viewport shows it now; models not shown keep the `rotation` prop's. */
function currentRotation(state: EmbedCodeSource['state']): RotationState {
  const rotation: Record<ShadingModel, Quaternion4> = { ...state.rotation };
  const seen = new Set<ShadingModel>();
  state.models.forEach((model, slot) => {
    const q = state.rotations[slot];
    if (!q || seen.has(model)) return;
    seen.add(model);
    rotation[model] = [q.x, q.y, q.z, q.w];
  });
  return rotation;
}

/** What the snippet says about a mesh no attribute can hold, and the `mesh` text it writes instead; null for a URL or name. */
function meshStandIn(mesh: MeshSource | undefined): { note: string; text: string } | null {
  if (typeof mesh === 'string') return null;
  if (typeof File !== 'undefined' && mesh instanceof File) {
    return {
      note: `the mesh was the local file "${mesh.name}": put it on your site beside this page, or write its URL in mesh`,
      text: mesh.name,
    };
  }
  const kind =
    mesh === undefined || mesh === null
      ? 'not given'
      : typeof Blob !== 'undefined' && mesh instanceof Blob
        ? 'a Blob'
        : mesh instanceof ArrayBuffer
          ? 'an ArrayBuffer'
          : (mesh as { isBufferGeometry?: boolean }).isBufferGeometry
            ? 'a THREE.BufferGeometry'
            : 'a course-JSON object';
  return {
    note: `the mesh was ${kind} from JavaScript, which no attribute can hold: save it as a file on your site and write its URL in mesh`,
    text: 'YOUR-MESH-URL',
  };
}

const escapeHtml = (text: string) =>
  text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** A URL parameter's value, encoded, with the commas, colons and slashes of our attribute forms left readable. */
const encodeParameter = (text: string) =>
  encodeURIComponent(text).replace(/%2C/g, ',').replace(/%3A/g, ':').replace(/%2F/g, '/');

/** A JavaScript literal of a prop value read from attributes (numbers, strings, booleans, arrays and plain objects). */
function literal(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map(literal).join(', ')}]`;
  if (value !== null && typeof value === 'object') {
    const entries = Object.entries(value).map(
      ([key, v]) => `${/^[A-Za-z_$][\w$]*$/.test(key) ? key : JSON.stringify(key)}: ${literal(v)}`,
    );
    return entries.length === 0 ? '{}' : `{ ${entries.join(', ')} }`;
  }
  return typeof value === 'string' ? `'${value.replace(/\\/g, '\\\\').replace(/'/g, "\\'")}'` : String(value);
}

/** The figure's embed code, from its current state through the prop table's attribute forms. */
export function embedCode(source: EmbedCodeSource, options: EmbedCodeOptions = {}): EmbedCode {
  const { resolved, state } = source;
  const current: ResolvedProps = { ...resolved };
  for (const name of STORE_PROP_NAMES) (current as Record<string, unknown>)[name] = state[name];
  current.rotation = currentRotation(state);

  const attributes = propsToAttributes(current);
  const notes: string[] = [];
  const standIn = meshStandIn(resolved.mesh);
  if (standIn) {
    notes.push(standIn.note);
    attributes.unshift(['mesh', standIn.text]);
  }
  const shaderModels = Object.keys(resolved.shaders);
  if (shaderModels.length > 0)
    notes.push(
      `the student shaders (${shaderModels.join(', ')}) are JavaScript only: set the shaders property as before`,
    );

  // A comment may hold any text but "--" (which could close it).
  const htmlNotes = notes.map((note) => `<!-- shading-viewports: ${note.replace(/-(?=-)/g, '- ')} -->\n`).join('');
  const tagAttributes = attributes.map(([name, value]) => ` ${name}="${escapeHtml(value)}"`).join('');
  const html = `${htmlNotes}<shading-viewports${tagAttributes}></shading-viewports>`;

  const page = options.embedPage ?? defaultEmbedPage;
  const query = attributes.map(([name, value]) => `${name}=${encodeParameter(value)}`).join('&');
  const src = query ? `${page}${page.includes('?') ? '&' : '?'}${query}` : page;
  const width = Math.round(source.size?.width || 960);
  const height = Math.round(source.size?.height || 320);
  const models = state.models.map((model) => SHADING_MODEL_LABELS[model]).join(', ');
  const title = `${models} shading${typeof resolved.mesh === 'string' ? ` of ${resolved.mesh}` : ''}`;
  const iframe =
    `${htmlNotes}<iframe src="${escapeHtml(src)}" title="${escapeHtml(title)}" width="100%" height="${height}" ` +
    `style="border:0;width:100%;height:auto;aspect-ratio:${width} / ${height}" sandbox="allow-scripts allow-same-origin" loading="lazy"></iframe>`;

  const byName = new Map(attributes);
  const { props } = attributesToProps((name) => byName.get(name));
  const jsxProps = PROP_NAMES.filter((name) => props[name] !== undefined).map((name) => {
    const value = props[name];
    return typeof value === 'string' && !/["{}<>]/.test(value) ? `${name}="${value}"` : `${name}={${literal(value)}}`;
  });
  const jsxNotes = notes.map((note) => `{/* shading-viewports: ${note.replace(/\*\//g, '* /')} */}\n`).join('');
  const jsx = `${jsxNotes}<ShadingViewports${jsxProps.length > 2 ? jsxProps.map((p) => `\n  ${p}`).join('') + '\n' : jsxProps.map((p) => ` ${p}`).join('') + ' '}/>`;

  return { html, iframe, jsx, attributes };
}
