import { useCallback, useEffect, useRef, useState, type RefObject } from 'react';
import { attributesToProps, type ShadingViewportsHandle, type ShadingViewportsProps } from 'shading-viewports';

type FigureProps = Omit<ShadingViewportsProps, 'mesh'>;

/** A URL parameter's value with the commas, colons and slashes of the attribute forms left readable. */
const parameter = (text: string) => encodeURIComponent(text).replace(/%2C/g, ',').replace(/%3A/g, ':').replace(/%2F/g, '/');

/**
 * The demo's address follows its figure, so a link reopens it as it was: the figure's attributes (its embed code's,
 * with what the panel changed and each viewport's rotation) are the URL parameters, `mesh` being the demo's own name
 * of the mesh picked (none for a file of the visitor's). `props` are the figure's props read from the address it
 * opened with; `onReady` and the drags and keys on the page bring the address up to date.
 */
export function useUrlFollowsFigure(figure: RefObject<ShadingViewportsHandle | null>, meshName: string | null): { props: FigureProps; onReady: () => void } {
  const [props] = useState(() => {
    const { mesh: _mesh, ...read } = attributesToProps((name) => new URLSearchParams(window.location.search).get(name)).props;
    return read as FigureProps;
  });
  const meshRef = useRef(meshName);
  meshRef.current = meshName;
  const timer = useRef(0);
  const follow = useCallback(() => {
    window.clearTimeout(timer.current);
    // After the gesture's last frame, once.
    timer.current = window.setTimeout(() => {
      const code = figure.current?.embedCode();
      if (!code) return;
      const attributes = code.attributes.filter(([name]) => name !== 'mesh');
      if (meshRef.current) attributes.unshift(['mesh', meshRef.current]);
      const query = attributes.map(([name, value]) => `${name}=${parameter(value)}`).join('&');
      window.history.replaceState(null, '', query ? `?${query}` : window.location.pathname);
    }, 150);
  }, [figure]);
  // Drags, arrow keys and double-clicks turn a viewport without a new `ready`.
  useEffect(() => {
    const events = ['pointerup', 'keyup', 'dblclick'] as const;
    for (const type of events) document.addEventListener(type, follow, true);
    return () => {
      for (const type of events) document.removeEventListener(type, follow, true);
      window.clearTimeout(timer.current);
    };
  }, [follow]);
  return { props, onReady: follow };
}
