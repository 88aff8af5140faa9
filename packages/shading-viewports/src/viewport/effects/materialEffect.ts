import { onFirstUse } from '../../core/onFirstUse';
import type { ViewEffect } from './ViewEffect';

// Student programs' materials are code an app without the `shaders` prop never runs: loaded on first use, once a page.
/** The student-material code, loaded once a page when a viewport first needs it. */
export const studentMaterials = onFirstUse(() => import('../../programs/StudentMaterial'));

/**
 * The `shaders` prop: the viewport's own material for a student program (or none, for ours). Until the student
 * material's code has loaded, the view waits (the scene asks for that code and syncs again once it is there).
 */
export const materialEffect: ViewEffect = {
  reads: ['studentShaders', 'uniforms'],
  apply(view, state) {
    const prepared = state.studentShaders[view.model];
    if (view.student?.prepared !== prepared) {
      view.student?.dispose();
      view.student =
        prepared && studentMaterials.loaded
          ? new studentMaterials.loaded.StudentMaterial(view.model, prepared, view.uniforms)
          : null;
    }
    view.waiting = !!prepared && !view.student;
    // A model's own uniforms (the `uniforms` prop, the panel): written into its material; the frame that follows shows them.
    view.student?.writeOwn(state.uniforms[view.model]);
  },
};
