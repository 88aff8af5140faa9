/**
 * Where one viewport's picture goes, and the one owner of the view's state in the shared renderer: its visible
 * canvas, its size in device pixels, whether it is on screen, and whether its picture is out of date. The viewport's
 * cell sizes it and says when it is on screen; the scene drawn into it attaches its frame request; frames take the
 * draw. Nobody else writes these fields.
 */
export class ViewTarget {
  /** The picture's size in device pixels (the canvas's own width and height); 0 before the cell has a size. */
  width = 0;
  height = 0;
  /** Device pixels per CSS pixel the picture is drawn at. */
  pixelRatio = 1;
  /** Whether the cell is on or near the screen: only then does it draw. */
  visible = true;
  /** Whether the picture is out of date (read by the frames; written here only). */
  stale = true;
  private frame: (() => void) | null = null;

  /** @param canvas The canvas in the viewport's cell, which receives each frame. */
  constructor(readonly canvas: HTMLCanvasElement) {}

  /** A new size or ratio; a change asks for a draw. */
  resize(width: number, height: number, pixelRatio: number): void {
    if (width === this.width && height === this.height && pixelRatio === this.pixelRatio) return;
    this.width = width;
    this.height = height;
    this.pixelRatio = pixelRatio;
    this.requestDraw();
  }

  /** On screen or not; coming back draws what changed meanwhile. */
  setVisible(visible: boolean): void {
    this.visible = visible;
    if (visible && this.stale) this.frame?.();
  }

  /**
   * The scene drawing into this target gives the function that asks its renderer for a frame; the picture is out of
   * date from then on. The returned function detaches it, unless another scene (a remount into another root) has
   * attached since: an old scene never silences its replacement.
   */
  attach(requestFrame: () => void): () => void {
    this.frame = requestFrame;
    this.requestDraw();
    return () => {
      if (this.frame === requestFrame) this.frame = null;
    };
  }

  /** Marks the picture out of date and asks for a frame (drawn when the target is on screen and has a size). */
  requestDraw(): void {
    this.stale = true;
    this.frame?.();
  }

  /** Whether a frame should draw this target now: out of date, on screen and of a size. */
  get needsDraw(): boolean {
    return this.stale && this.visible && this.width > 0 && this.height > 0;
  }

  /** Called by the frame that draws it. */
  drawn(): void {
    this.stale = false;
  }
}
