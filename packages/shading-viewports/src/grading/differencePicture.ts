// The heat map of report.html and of the lab: one picture function for both.

/**
 * The difference of a picture and its reference as a heat map: black where they agree, brighter with the error (16
 * times the largest channel difference), red where a pixel is more than `tolerance` levels off, dark blue where the
 * comparison leaves the pixel out (silhouette, and triangle edges for flat shading).
 */
export function differencePicture(
  width: number,
  height: number,
  picture: ArrayLike<number>,
  reference: ArrayLike<number>,
  mask: ArrayLike<number>,
  tolerance: number,
): Uint8Array {
  const out = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; p++) {
    let error = 0;
    for (let c = 0; c < 3; c++)
      error = Math.max(error, Math.abs((picture[4 * p + c] as number) - (reference[4 * p + c] as number)));
    const rgb = !mask[p]
      ? [0, 0, 90]
      : error > tolerance
        ? [255, 0, 0]
        : [Math.min(255, error * 16), Math.min(255, error * 16), Math.min(255, error * 16)];
    out.set([rgb[0] as number, rgb[1] as number, rgb[2] as number, 255], 4 * p);
  }
  return out;
}
