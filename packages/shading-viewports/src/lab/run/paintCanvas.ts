/** Shows RGBA `data` of `width` × `height` on a 2D canvas (resized to it), or clears the canvas when there is none. */
export function paintCanvas(
  canvas: HTMLCanvasElement | null,
  width: number,
  height: number,
  data: ArrayLike<number> | null,
): void {
  if (!canvas) return;
  if (!data) {
    canvas.getContext('2d')?.clearRect(0, 0, canvas.width, canvas.height);
    return;
  }
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
  const image = new ImageData(width, height);
  image.data.set(data);
  canvas.getContext('2d')?.putImageData(image, 0, 0);
}
