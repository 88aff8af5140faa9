/**
 * What draws the viewports, loaded with the first viewport on the page (a chunk of its own, as the code for each kind
 * of mesh source is): the page's shared renderer and the scene each viewport has in it.
 */
export { addSharedView } from './sharedRenderer';
export { ViewportScene } from './ViewportScene';
