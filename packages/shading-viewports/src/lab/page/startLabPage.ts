import type { EmbedMessage } from '../../embed/startEmbedPage';
import { isShadingModel } from '../../models/shadingModels';
import type { LabCompileEvent, LabVerdictEvent } from '../ShaderLab';
import type { LabState } from '../state/LabState';
import { LAB_ELEMENT_NAME } from '../element/defineShadingLabElement';
import { followLabHash, readLabHash } from './labHash';

const PARAMETERS = ['config', 'convention', 'models', 'mesh'];

/**
 * The page of dist/lab.html: one `<shading-lab>` filling the page, its attributes from the URL parameters (`config`,
 * `convention`, `models`, `mesh`), its whole state from a share link's `#s=…` (and the address kept a share link of
 * what is on the page). It posts `ready`, `compile`, `verdict` and `error` to a page that frames it (the
 * protocol of embed.html, EmbedMessage).
 */
export async function startLabPage(): Promise<void> {
  const params = new URLSearchParams(window.location.search);
  const post = (message: EmbedMessage) => {
    if (window.parent !== window) window.parent.postMessage(message, '*');
  };
  const unknown = [...new Set(params.keys())].filter((name) => !PARAMETERS.includes(name));
  const lab = document.createElement(LAB_ELEMENT_NAME) as HTMLElement & { state?: Partial<LabState> };
  for (const name of PARAMETERS) {
    const value = params.get(name);
    if (value !== null) lab.setAttribute(name, value);
  }
  const badModels = (params.get('models') ?? '').split(',').filter((m) => m.trim() !== '' && !isShadingModel(m.trim()));
  const problems = [
    ...(unknown.length > 0
      ? [
          `Unknown URL parameter ${unknown.map((n) => `"${n}"`).join(', ')}: the parameters are ${PARAMETERS.join(', ')}.`,
        ]
      : []),
    ...(badModels.length > 0 ? [`models: ${badModels.map((m) => `"${m}"`).join(', ')} is not a shading model.`] : []),
  ];
  try {
    const shared = await readLabHash();
    if (shared) lab.state = shared;
  } catch (error) {
    problems.push((error as Error).message);
  }
  if (problems.length > 0) {
    const box = document.createElement('p');
    box.setAttribute('role', 'alert');
    box.setAttribute('data-shading-embed-problems', '');
    box.textContent = problems.join('\n');
    document.body.append(box);
    post({ source: 'shading-viewports', type: 'error', code: 'PROP_INVALID', message: problems.join('\n') });
  }
  const follow = followLabHash();
  lab.addEventListener('statechange', (event) => follow((event as CustomEvent<LabState>).detail));
  lab.addEventListener('ready', () => post({ source: 'shading-viewports', type: 'ready' }));
  lab.addEventListener('compile', (event) => {
    const { model, ok, errors } = (event as CustomEvent<LabCompileEvent>).detail;
    post({ source: 'shading-viewports', type: 'compile', model, ok, errors });
  });
  lab.addEventListener('verdict', (event) => {
    const { model, scene, meanError, offFraction, worstError, passed } = (event as CustomEvent<LabVerdictEvent>).detail;
    post({ source: 'shading-viewports', type: 'verdict', model, scene, meanError, offFraction, worstError, passed });
  });
  lab.addEventListener('error', (event) => {
    const error = (event as unknown as CustomEvent<Error & { code?: string }>).detail;
    post({ source: 'shading-viewports', type: 'error', code: error.code ?? 'ERROR', message: error.message });
  });
  document.body.append(lab);
}
