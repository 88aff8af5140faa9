// One small WebGL2 context per page compiles the students' programs as they are written: the bindings table lists
// their active names with it, the lab's warnings come from it.
let probe: WebGL2RenderingContext | null | undefined;

/** The page's one probe context (null without WebGL2, or without a document). */
export function probeContext(): WebGL2RenderingContext | null {
  if (probe === undefined)
    probe = typeof document === 'undefined' ? null : document.createElement('canvas').getContext('webgl2');
  return probe;
}
