import { compileMessage, errorMessage, postToParent, readyMessage, verdictMessage } from '../../embed/pageMessages';
import { isShadingModel } from '../../models/shadingModels';
import type { LabCompileEvent } from '../run/compileEvent';
import type { LabVerdictEvent } from '../run/verdictEvent';
import type { LabState } from '../state/LabState';
import { LAB_ELEMENT_NAME } from '../element/defineShadingLabElement';
import { followLabHash, readLabHash } from './labHash';

const PARAMETERS = ['config', 'convention', 'models', 'mesh'];

/**
 * The page of dist/lab.html: one `<shading-lab>` filling the page, its attributes from the URL parameters (`config`,
 * `convention`, `models`, `mesh`), its whole state from a share link's `#s=…` (and the address kept a share link of
 * what is on the page). It posts `ready`, `compile`, `verdict` and `error` to a page that frames it (the
 * protocol of embed.html, PageMessage in embed/pageMessages.ts).
 */
export async function startLabPage(): Promise<void> {
  const params = new URLSearchParams(window.location.search);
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
    postToParent(errorMessage('PROP_INVALID', problems.join('\n')));
  }
  const follow = followLabHash();
  lab.addEventListener('statechange', (event) => follow((event as CustomEvent<LabState>).detail));
  lab.addEventListener('ready', () => postToParent(readyMessage()));
  lab.addEventListener('compile', (event) =>
    postToParent(compileMessage((event as CustomEvent<LabCompileEvent>).detail)),
  );
  lab.addEventListener('verdict', (event) =>
    postToParent(verdictMessage((event as CustomEvent<LabVerdictEvent>).detail)),
  );
  lab.addEventListener('error', (event) => {
    const error = (event as unknown as CustomEvent<Error & { code?: string }>).detail;
    postToParent(errorMessage(error.code ?? 'ERROR', error.message));
  });
  document.body.append(lab);
}
