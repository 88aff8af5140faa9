import type { ViewEffect } from './ViewEffect';

/**
 * The `mode`, `normalMatrix` and `debug.normals` props, as defines of the shaders: `NO_FACES` (points and lines have no
 * face normal), `NAIVE_NORMAL_MATRIX` (the model-view mistake) and `DEBUG_NORMALS`. Our defines reach our shaders and
 * shader bodies; a complete student program is compiled as written, without them. A change recompiles (three's
 * program cache keeps each variant once per page).
 */
export const definesEffect: ViewEffect = {
  reads: ['mode', 'normalMatrix', 'debug', 'studentShaders'],
  apply(view, state) {
    const material = view.student?.material ?? view.material;
    const wanted: Record<string, string> = {};
    if (!view.student?.prepared.complete) {
      if (state.mode === 'lines' || state.mode === 'points') wanted.NO_FACES = '';
      if (state.normalMatrix === 'model-view') wanted.NAIVE_NORMAL_MATRIX = '';
      if (state.debug[view.model]?.normals) wanted.DEBUG_NORMALS = '';
    }
    if (Object.keys(wanted).join(',') !== Object.keys(material.defines ?? {}).join(',')) {
      material.defines = wanted;
      material.needsUpdate = true;
    }
  },
};
