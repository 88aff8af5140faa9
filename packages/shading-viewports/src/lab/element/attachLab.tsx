import { createRef } from 'react';
import { createRoot } from 'react-dom/client';
import { ShaderLab } from '../ShaderLab';
import type { ShaderLabHandle } from '../useLabHandle';
import type { AttachLab, LabElementProps } from './LabController';

/**
 * The lab inside a `<shading-lab>`: a React root in a container of its own; the lab's callbacks become DOM events on
 * the element (`compile` and `verdict` with their objects as `detail`, `statechange` with the state, `ready` once every
 * model has its first verdict or error, `error` with an Error).
 */
export const attachLab: AttachLab = (host, initial) => {
  const container = document.createElement('div');
  host.appendChild(container);
  const root = createRoot(container);
  const handle = createRef<ShaderLabHandle>();
  // compile, verdict, statechange and ready bubble (a page may listen on document); error does not, as on <shading-viewports>.
  const fire = (type: string, detail?: unknown) =>
    host.dispatchEvent(new CustomEvent(type, { detail, bubbles: type !== 'error' }));
  let readyFired = false;
  const seen = new Set<string>();
  const render = (props: LabElementProps) =>
    root.render(
      <ShaderLab
        ref={handle}
        config={props.config}
        allowModelOrigins={props.allowModelOrigins}
        initialState={props.state}
        onCompile={(event) => {
          fire('compile', event);
          if (!event.ok) seen.add(event.model);
          checkReady();
        }}
        onVerdict={(event) => {
          fire('verdict', event);
          seen.add(event.model);
          checkReady();
        }}
        onStateChange={(state) => fire('statechange', state)}
        onError={(error) => fire('error', error)}
      />,
    );
  const checkReady = () => {
    const models = handle.current?.getState().models ?? [];
    if (!readyFired && models.length > 0 && models.every((m) => seen.has(m))) {
      readyFired = true;
      fire('ready');
    }
  };
  render(initial);
  return {
    update: render,
    inspect: (model, x, y) => handle.current?.inspect(model, x, y) ?? null,
    getState: () => handle.current?.getState() ?? null,
    verdicts: () => handle.current?.verdicts() ?? {},
    unmount: () => {
      root.unmount();
      container.remove();
    },
  };
};
