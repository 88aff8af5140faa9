import { ERROR_COLORS } from '../core/viewConstants';
import { ELEMENT_NAME } from '../element/defineShadingViewportsElement';
import { ATTRIBUTE_NAMES, attributesToProps } from '../props/attributes';
import { errorMessage, postToParent, readyMessage } from './pageMessages';

const problemStyle = `margin:0 0 6px;padding:8px 10px;border-radius:4px;white-space:pre-wrap;font:13px/1.4 system-ui,sans-serif;background:${ERROR_COLORS.background};color:${ERROR_COLORS.text};border:1px solid ${ERROR_COLORS.border}`;

/**
 * The page of dist/embed.html: one `<shading-viewports>` filling the frame, each URL parameter set as the attribute of
 * the same name (a relative `mesh` URL resolves against this page, as any attribute would). An unknown parameter or
 * one that cannot be read is said in the frame and posted to the parent as an error; without `mesh` there is no
 * figure, only that message.
 */
export function startEmbedPage(): void {
  const params = new URLSearchParams(window.location.search);
  const problems: string[] = [];
  const unknown = [...new Set(params.keys())].filter((name) => !ATTRIBUTE_NAMES.includes(name));
  if (unknown.length > 0) {
    problems.push(
      `Unknown URL parameter ${unknown.map((name) => `"${name}"`).join(', ')}: the parameters are the attributes of <${ELEMENT_NAME}> (${ATTRIBUTE_NAMES.join(', ')}).`,
    );
  }
  const mesh = params.get('mesh');
  if (!mesh)
    problems.push(
      'No mesh: add mesh=teapot (a built-in mesh) or mesh=meshes/bunny.obj (a URL, relative to this page) to the URL.',
    );
  // Read here too only to post them: the element shows these itself.
  const unreadable = attributesToProps((name) => params.get(name)).problems;

  if (problems.length > 0) {
    const box = document.createElement('div');
    box.setAttribute('role', 'alert');
    box.setAttribute('data-shading-embed-problems', '');
    box.style.cssText = problemStyle;
    box.textContent = problems.join('\n');
    document.body.append(box);
  }
  if (problems.length + unreadable.length > 0) {
    postToParent(errorMessage(mesh ? 'PROP_INVALID' : 'MESH_EMPTY', [...problems, ...unreadable].join('\n')));
  }
  if (!mesh) return;

  const figure = document.createElement(ELEMENT_NAME);
  for (const name of ATTRIBUTE_NAMES) {
    const value = params.get(name);
    if (value !== null) figure.setAttribute(name, value);
  }
  figure.addEventListener('ready', () => postToParent(readyMessage()));
  figure.addEventListener('error', (event: Event) => {
    const error = (event as CustomEvent<Error & { code?: string }>).detail;
    postToParent(errorMessage(error.code ?? 'ERROR', error.message));
  });
  document.body.append(figure);
}
