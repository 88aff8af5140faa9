import {
  DEBUG_VIEW_NAMES,
  NO_DEBUG_VIEWS,
  noDebugState,
  type DebugInput,
  type DebugState,
  type DebugViews,
} from './debugViews';
import { SHADING_MODELS, isShadingModel } from '../models/shadingModels';
import { MODEL_LIST, describe, isRecord, sameData } from './describe';
import type { PanelInput, PropSpec } from './PropSpec';

type DebugView = keyof DebugViews;

function resolveDebug(input: unknown, problems: string[]): DebugState {
  const debug = noDebugState();
  if (!isRecord(input)) {
    problems.push(
      `debug must be an object such as { phong: { normals: true, wireframe: true, light: true } }, got ${describe(input)}`,
    );
    return debug;
  }
  for (const [model, views] of Object.entries(input)) {
    if (views === undefined) continue;
    if (!isShadingModel(model)) {
      problems.push(`debug: unknown shading model ${describe(model)}; use ${MODEL_LIST}`);
      continue;
    }
    if (!isRecord(views)) {
      problems.push(
        `debug.${model} must be { normals?, wireframe?, light? } with true or false, got ${describe(views)}`,
      );
      continue;
    }
    const resolved: DebugViews = { ...NO_DEBUG_VIEWS, ...debug[model] };
    for (const [name, on] of Object.entries(views)) {
      if (on === undefined) continue;
      if (!(DEBUG_VIEW_NAMES as readonly string[]).includes(name))
        problems.push(`debug.${model}.${name} is not a debug view; use ${DEBUG_VIEW_NAMES.join(', ')}`);
      else if (typeof on !== 'boolean')
        problems.push(`debug.${model}.${name} must be true or false, got ${describe(on)}`);
      else resolved[name as DebugView] = on;
    }
    debug[model] = resolved;
  }
  return debug;
}

/** The checkbox of one model's debug view, in that model's folder. */
function checkbox(model: (typeof SHADING_MODELS)[number], view: DebugView): PanelInput<DebugState> {
  return {
    key: `${model}${view[0]!.toUpperCase()}${view.slice(1)}`,
    label: view,
    folder: { title: `debug ${model}`, model },
    read: (debug) => debug[model]?.[view] ?? false,
    write: (debug, on) =>
      (debug[model]?.[view] ?? false) === on
        ? undefined
        : { ...debug, [model]: { ...NO_DEBUG_VIEWS, ...debug[model], [view]: Boolean(on) } },
  };
}

/**
 * `debug`: per model, booleans `normals`, `wireframe`, `light`; a bad entry is left off (that view stays off). As an
 * attribute, `model:view,view` groups: `debug="phong:normals,wireframe flat:light"`.
 */
export const debugProp: PropSpec<DebugInput, DebugState> = {
  default: noDebugState(),
  resolve: resolveDebug,
  equal: sameData,
  attribute: {
    names: ['debug'],
    read(get, problems) {
      const text = get('debug');
      if (text === undefined) return undefined;
      const input: Record<string, Record<string, boolean>> = {};
      for (const group of text.split(/\s+/).filter(Boolean)) {
        const [model, views = ''] = group.split(':');
        if (!model || !views) {
          problems.push(`debug="${text}": "${group}" must be a model and its views, such as "phong:normals,wireframe"`);
          continue;
        }
        input[model] = Object.fromEntries(
          views
            .split(',')
            .filter(Boolean)
            .map((view) => [view, true]),
        );
      }
      return input as DebugInput;
    },
    write(debug) {
      const groups = SHADING_MODELS.map(
        (model) => [model, DEBUG_VIEW_NAMES.filter((view) => debug[model]?.[view])] as const,
      ).filter(([, views]) => views.length > 0);
      return groups.length === 0
        ? []
        : [['debug', groups.map(([model, views]) => `${model}:${views.join(',')}`).join(' ')]];
    },
  },
  panel: SHADING_MODELS.flatMap((model) => DEBUG_VIEW_NAMES.map((view) => checkbox(model, view))),
};
