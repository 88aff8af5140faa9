import { ColorManagement } from 'three';

/**
 * Runs a three loader's synchronous parse with colour management off, so the colours it reads stay the file's numbers.
 * PLYLoader and OBJLoader take a file's colours as sRGB and convert them to linear (PLYLoader then rounds a byte
 * colour to a byte again, which loses the dark shades); the canvases show colours as written, so the file's own
 * numbers are the ones to draw. Nothing else runs while a synchronous parse does, so no other code sees the switch.
 */
export function withFileColors<T>(parse: () => T): T {
  const enabled = ColorManagement.enabled;
  ColorManagement.enabled = false;
  try {
    return parse();
  } finally {
    ColorManagement.enabled = enabled;
  }
}
