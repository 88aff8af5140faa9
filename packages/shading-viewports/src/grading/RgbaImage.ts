/** An RGBA image, 8 bits a channel, the top row first. */
export interface RgbaImage {
  width: number;
  height: number;
  /** `width * height * 4` bytes: red, green, blue, alpha of each pixel, row by row. */
  data: Uint8Array;
}
