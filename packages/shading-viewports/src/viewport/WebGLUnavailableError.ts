/** Why the GPU renderer cannot draw: the browser gives no WebGL 2 context, or lost it for good. */
export type WebGLUnavailableReason = 'no-context' | 'lost';

/**
 * The figure draws without WebGL (code `WEBGL_UNAVAILABLE`): the browser gives no WebGL 2 context (a GPU blocked on a
 * school computer, WebGL turned off, headless Firefox) or lost it for good. The pictures are then drawn on the CPU by
 * the reference renderer, and the message says so and what to do.
 */
export class WebGLUnavailableError extends Error {
  readonly code = 'WEBGL_UNAVAILABLE';
  constructor(
    readonly reason: WebGLUnavailableReason,
    options?: { cause?: unknown },
  ) {
    super(
      `${reason === 'lost' ? 'The browser lost its WebGL context for good' : 'This browser gives no WebGL 2'}: drawn on the CPU instead (no debug views, lines, points or student shaders). For the GPU, turn on WebGL or hardware acceleration, or use another browser.`,
      options,
    );
    this.name = 'WebGLUnavailableError';
  }
}
