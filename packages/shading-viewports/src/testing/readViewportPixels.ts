import type { ShadingModel } from '../core/shadingModels';
import { decodePng, type RgbaImage } from './decodePng';
import { DEFAULT_SELECTOR, type PageLike } from './PageLike';
import { waitForShadingReady } from './waitForShadingReady';

/**
 * The picture of one viewport as the page shows it: waits for `data-ready`, takes a screenshot of the `model`
 * viewport's canvas (the first one inside `selector`) and decodes it. One pixel per canvas pixel when the page's
 * device scale factor is 1; what is drawn over the canvas (the model's label, an error message) is in it too.
 */
export async function readViewportPixels(page: PageLike, model: ShadingModel, selector: string = DEFAULT_SELECTOR): Promise<RgbaImage> {
  await waitForShadingReady(page, selector);
  const png = await page.locator(`${selector} [data-shading="${model}"] canvas`).first().screenshot({ animations: 'disabled', caret: 'hide' });
  return decodePng(png);
}
