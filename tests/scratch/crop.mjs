import { PNG } from 'pngjs';
import { readFileSync, writeFileSync } from 'node:fs';
const [file, out, x0, y0, w, h, scale] = process.argv.slice(2);
const src = PNG.sync.read(readFileSync(file));
const W = src.width / 3;
const S = Number(scale);
const dst = new PNG({ width: 3 * Number(w) * S, height: Number(h) * S });
for (let panel = 0; panel < 3; panel++) for (let y = 0; y < h * S; y++) for (let x = 0; x < w * S; x++) {
  const sx = panel * W + Number(x0) + Math.floor(x / S), sy = Number(y0) + Math.floor(y / S);
  const si = 4 * (sy * src.width + sx), di = 4 * (y * dst.width + panel * w * S + x);
  for (let k = 0; k < 4; k++) dst.data[di + k] = src.data[si + k];
}
writeFileSync(out, PNG.sync.write(dst));
