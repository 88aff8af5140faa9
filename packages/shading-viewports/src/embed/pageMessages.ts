// The messages dist/embed.html and dist/lab.html post to a page that frames them, in one place: their type, how each is
// made, and how it is posted.

/** Tells these messages from other messages a page gets. */
export const MESSAGE_SOURCE = 'shading-viewports';

/** One error of a `compile` message: where it is, its sentence, and the problem's data beside it (the lab's CompileFailure). */
export interface CompileMessageError {
  stage: string;
  line: number | null;
  message: string;
  kind: string;
  name: string | null;
  severity: 'error' | 'warning';
  reportedLine?: number;
}

/**
 * What embed.html and lab.html post to the page that frames them (`window.parent.postMessage(message, '*')`): `ready`
 * each time the figure shows its parameters (again after a change made in its panel; lab.html: once every model has
 * its first verdict or error), `error` with the `code` and `message` of what went wrong (also shown in the frame).
 * lab.html posts `compile` (a model compiled, or not, with its errors on the student's lines) and `verdict` (a model's
 * verdict in a scene, in the grading CLI's numbers) too.
 */
export type PageMessage =
  | { source: typeof MESSAGE_SOURCE; type: 'ready' }
  | { source: typeof MESSAGE_SOURCE; type: 'error'; code: string; message: string }
  | { source: typeof MESSAGE_SOURCE; type: 'compile'; model: string; ok: boolean; errors: CompileMessageError[] }
  | {
      source: typeof MESSAGE_SOURCE;
      type: 'verdict';
      model: string;
      scene: string;
      meanError: number;
      offFraction: number;
      worstError: number;
      passed: boolean;
      compared: number;
    };

/** The earlier name of PageMessage. */
export type EmbedMessage = PageMessage;

/** The `ready` message. */
export const readyMessage = (): PageMessage => ({ source: MESSAGE_SOURCE, type: 'ready' });

/** The `error` message of `code` (e.g. `PROP_INVALID`, `MESH_EMPTY`, an error's own code, or `ERROR`). */
export const errorMessage = (code: string, message: string): PageMessage => ({
  source: MESSAGE_SOURCE,
  type: 'error',
  code,
  message,
});

/** The `compile` message of a lab's `compile` event. */
export const compileMessage = (event: { model: string; ok: boolean; errors: CompileMessageError[] }): PageMessage => ({
  source: MESSAGE_SOURCE,
  type: 'compile',
  model: event.model,
  ok: event.ok,
  errors: event.errors,
});

/** The `verdict` message of a lab's `verdict` event (verdictEvent), field for field. */
export const verdictMessage = (event: {
  model: string;
  scene: string;
  meanError: number;
  offFraction: number;
  worstError: number;
  passed: boolean;
  compared: number;
  judged: boolean;
}): PageMessage => ({ source: MESSAGE_SOURCE, type: 'verdict', ...event });

/** Posts `message` to the page that frames this one; nothing when the page is not framed. */
export function postToParent(message: PageMessage): void {
  if (window.parent !== window) window.parent.postMessage(message, '*');
}
