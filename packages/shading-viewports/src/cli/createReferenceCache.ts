import { mkdirSync, writeFileSync } from 'node:fs';
import { join, posix } from 'node:path';
import type { BufferGeometry } from 'three';
import type { Mistake } from '../diagnosis/Mistake';
import { renderReferenceFrame } from '../reference/renderReferenceFrame';
import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';
import { sceneInputsOf } from '../props/sceneProps';
import { encodePng } from './encodePng';
import type { GradingConfig } from '../grading/checkGradingConfig';
import type { GradingScene } from '../grading/configFields';
import type { ReferenceCache } from './ReferenceCache';

/** The class's reference cache, writing its PNGs under `out`/pictures/. */
export function createReferenceCache(
  config: GradingConfig,
  geometries: readonly BufferGeometry[],
  out: string,
): ReferenceCache {
  const frames = new Map<string, ReferenceFrame>();
  const written = new Set<string>();
  // The scene's props were checked by the component's own validation when the config was read.
  const sceneOptions = (i: number) =>
    ({ geometry: geometries[i] as BufferGeometry, ...sceneInputsOf(config.scenes[i] as GradingScene) }) as Omit<
      ReferenceOptions,
      'model' | 'width' | 'height'
    >;
  const key = (i: number, model: string, width: number, height: number, mistake: Mistake | null) =>
    `${i}-${model}-${width}x${height}${mistake ? `-${mistake.id.replace(/[^\w.-]+/g, '_')}` : ''}`;
  const frameOf = (i: number, options: ReferenceOptions, mistake: Mistake | null) => {
    const name = key(i, options.model, options.width, options.height, mistake);
    let frame = frames.get(name);
    if (!frame) {
      frame = renderReferenceFrame(options);
      frames.set(name, frame);
    }
    return frame;
  };
  const writeOnce = (file: string, frame: ReferenceFrame) => {
    if (written.has(file)) return;
    mkdirSync(join(out, posix.dirname(file)), { recursive: true });
    writeFileSync(join(out, file), encodePng(frame.width, frame.height, frame.pixels));
    written.add(file);
  };
  return {
    sceneOptions,
    correct(i, model, width, height) {
      const frame = frameOf(i, { ...sceneOptions(i), model, width, height }, null);
      const file = posix.join('pictures', 'reference', `${key(i, model, width, height, null)}.png`);
      writeOnce(file, frame);
      return { frame, file };
    },
    renderer: (i) => (options, mistake) => frameOf(i, options, mistake),
    mistakeFile(i, model, mistake, frame) {
      const file = posix.join('pictures', 'mistakes', `${key(i, model, frame.width, frame.height, mistake)}.png`);
      writeOnce(file, frame);
      return file;
    },
  };
}
