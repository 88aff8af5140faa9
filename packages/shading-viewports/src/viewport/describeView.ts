// The accessible name of one viewport: what its picture shows, in words, from the same state the picture is drawn
// from. Every prop that changes the picture (the table's scene parts, and the mode and debug views) has its phrase
// here; the table's type makes a new scene part a compile error until it has one. Loaded on first use (useViewName),
// so the main entry does not carry its sentences.
import { toHex } from '../core/parseColor';
import { DEBUG_VIEW_NAMES } from '../props/debugViews';
import { PROP_TABLE, type StoreProps } from '../props/propTable';
import type { ScenePropName } from '../props/sceneProps';
import type { Quaternion4 } from '../props/viewportProps';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import { VIEW_KEYS_SENTENCE } from './figureName';

/** What one viewport's picture is drawn from: the store's scene props, mode and debug views, and its own rotation now. */
export type ViewFacts = Pick<StoreProps, ScenePropName | 'mode' | 'debug'> & {
  /** The viewport's rotation now (the `rotation` prop's start, turned by drags and keys since). */
  turn: Quaternion4;
};

/** A number as a sentence says it: at most two decimals, no "-0". */
const say = (value: number) => String(Math.round(value * 100) / 100 || 0);
const triple = (values: readonly number[]) => `(${values.map(say).join(', ')})`;

/** "turned 30° about y", "turned 45° about (0.71, 0.71, 0)", or nothing for less than half a degree. */
export function describeTurn([x, y, z, w]: Quaternion4): string {
  const length = Math.hypot(x, y, z, w) || 1;
  const sign = w < 0 ? -1 : 1;
  const axis = [x, y, z].map((c) => (sign * c) / length);
  const degrees = (2 * Math.acos(Math.min(1, (sign * w) / length)) * 180) / Math.PI;
  if (Math.round(degrees) < 1) return '';
  const sine = Math.hypot(...axis) || 1;
  const unit = axis.map((c) => c / sine);
  const named = unit.findIndex((c) => Math.abs(c) > 0.995);
  const about = named >= 0 ? `${unit[named]! < 0 ? '-' : ''}${'xyz'[named]}` : triple(unit);
  return `turned ${Math.round(degrees)}° about ${about}`;
}

const MODE_PHRASES: Record<StoreProps['mode'], string> = {
  triangles: '',
  lines: 'drawn as lines (each edge once)',
  points: 'drawn as points (each vertex once)',
  colors: 'drawn in its vertex colours, unlit',
};

const DEBUG_PHRASES = { normals: 'normals as colours', wireframe: 'wireframe', light: 'the light as a marker' };

type Phrase = (facts: ViewFacts, model: ShadingModel) => string;

/** One phrase per prop that changes the picture, in the order the name says them; '' says nothing (a default). */
const PHRASES: { readonly [K in ScenePropName | 'mode' | 'debug']: Phrase } = {
  mode: ({ mode }) => MODE_PHRASES[mode] ?? `drawn as ${mode}`,
  material: ({ material }) =>
    material.name === 'custom' ? `a custom material (diffuse ${toHex(material.diffuse)})` : material.name,
  light: ({ light }) => {
    const colour = toHex(light.color);
    return `${colour === '#ffffff' ? 'light' : `${colour} light`} at ${triple(light.position)}`;
  },
  rotation: ({ turn }) => describeTurn(turn),
  zoom: ({ zoom }) => (zoom === 1 ? '' : `zoomed ${say(zoom)}×`),
  scale: ({ scale }) => (scale.every((s) => s === 1) ? '' : `scaled ${triple(scale)}`),
  normalMatrix: ({ normalMatrix }) =>
    normalMatrix === 'inverse-transpose' ? '' : `normals by the ${normalMatrix} matrix`,
  debug: ({ debug }, model) => {
    const views = DEBUG_VIEW_NAMES.filter((view) => debug[model]?.[view]).map((view) => DEBUG_PHRASES[view]);
    return views.length === 0 ? '' : `showing ${views.join(', ')}`;
  },
  uniforms: ({ uniforms }, model) => {
    const given = Object.entries(uniforms[model] ?? {});
    const value = (v: unknown) =>
      Array.isArray(v) ? triple(v.map(Number)) : typeof v === 'number' ? say(v) : String(v);
    return given.map(([name, v]) => `${name} ${value(v)}`).join(', ');
  },
  background: ({ background }) => {
    const colour = toHex(background);
    return colour === toHex(PROP_TABLE.background.default) ? '' : `on ${colour}`;
  },
};

/**
 * The viewport's name: "Phong shading of the teapot, gold, light at (3, 4, 5), turned 30° about y. Drag or use the
 * arrow keys to turn it; double-click, Home or 0 resets it."
 */
export function describeView(model: ShadingModel, mesh: string, facts: ViewFacts): string {
  const phrases = Object.values(PHRASES)
    .map((phrase) => phrase(facts, model))
    .filter(Boolean);
  const label = SHADING_MODEL_LABELS[model] ?? model;
  return `${[`${label} shading of ${mesh}`, ...phrases].join(', ')}. ${VIEW_KEYS_SENTENCE}`;
}
