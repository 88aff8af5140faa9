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
      `${reason === 'lost' ? 'The browser lost its WebGL context and gave no new one' : 'This browser gives no WebGL 2'}: the pictures are drawn on the CPU instead (slower, without debug views, lines or points, and without student shaders). To draw on the GPU, turn on WebGL or hardware acceleration in the browser's settings, or open the page in another browser.`,
      options,
    );
    this.name = 'WebGLUnavailableError';
  }
}
