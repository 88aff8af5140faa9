// Draws docs/models.png, the lessons' picture of the four example models, with the package's reference renderer:
// a sphere lit by each model at its uniforms' default values, side by side. Run `node examples/models/picture.mjs`
// after `npm run build`.
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { SphereGeometry } from 'three';
import { renderReferenceFrame } from 'shading-viewports/reference';

const NAMES = ['toon', 'two-lights', 'spotlight', 'cook-torrance'];
const SIZE = 240;
const GAP = 2;

/** The model's reference with its own uniforms' default values added to what the renderer gives it. */
function withDefaults(model) {
  const own = Object.fromEntries(model.uniforms.map((u) => [u.name, u.value]));
  const { reference } = model;
  return {
    usesNormals: reference.usesNormals ?? true,
    vertex: (position, normal, u) => reference.vertex(position, normal, { ...u, ...own }),
    fragment: (varyings, faceNormal, u) => reference.fragment(varyings, faceNormal, { ...u, ...own }),
  };
}

const picture = new PNG({ width: NAMES.length * SIZE + (NAMES.length - 1) * GAP, height: SIZE });
for (let i = 0; i < picture.data.length; i += 4) picture.data[i + 3] = 255;
const geometry = new SphereGeometry(1, 96, 64);
for (const [k, name] of NAMES.entries()) {
  const model = (await import(`./${name}.mjs`)).default;
  const frame = renderReferenceFrame({
    geometry,
    model: 'phong',
    shader: withDefaults(model),
    material: 'gold',
    width: SIZE,
    height: SIZE,
  });
  for (let y = 0; y < SIZE; y++)
    picture.data.set(
      frame.pixels.subarray(4 * y * SIZE, 4 * (y + 1) * SIZE),
      4 * (y * picture.width + k * (SIZE + GAP)),
    );
}
writeFileSync(new URL('../../docs/models.png', import.meta.url), PNG.sync.write(picture));
