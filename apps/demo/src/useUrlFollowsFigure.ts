import { useCallback, useEffect, useRef, useState, type RefObject } from 'react';
import { attributesToProps, type ShadingViewportsHandle, type ShadingViewportsProps } from 'shading-viewports';

type FigureProps = Omit<ShadingViewportsProps, 'mesh'>;

/** A URL parameter's value with the commas, colons and slashes of the attribute forms left readable. */
const parameter = (text: string) =>
  encodeURIComponent(text).replace(/%2C/g, ',').replace(/%3A/g, ':').replace(/%2F/g, '/');

/**
 * The demo's address follows its figure, so a link reopens it as it was: the figure's attributes (its embed code's,
 * with what the panel changed and each viewport's rotation) are the URL parameters, `mesh` being the demo's own name
 * of the mesh picked (none for a file of the visitor's). `props` are the figure's props read from the address it
 * opened with; `onReady`, which fires after every change the figure draws (a prop, the panel, a drag, a key), brings
 * the address up to date.
 */
export function useUrlFollowsFigure(
  figure: RefObject<ShadingViewportsHandle | null>,
  meshName: string | null,
): { props: FigureProps; onReady: () => void } {
  const [props] = useState(() => {
    const { mesh: _mesh, ...read } = attributesToProps((name) =>
      new URLSearchParams(window.location.search).get(name),
    ).props;
    return read as FigureProps;
  });
  const meshRef = useRef(meshName);
  meshRef.current = meshName;
  const timer = useRef(0);
  const follow = useCallback(() => {
    window.clearTimeout(timer.current);
    // Once after the last of many frames (a drag is ready after each of its frames).
    timer.current = window.setTimeout(() => {
      const code = figure.current?.embedCode();
      if (!code) return;
      const attributes = code.attributes.filter(([name]) => name !== 'mesh');
      if (meshRef.current) attributes.unshift(['mesh', meshRef.current]);
      const query = attributes.map(([name, value]) => `${name}=${parameter(value)}`).join('&');
      window.history.replaceState(null, '', query ? `?${query}` : window.location.pathname);
    }, 150);
  }, [figure]);
  useEffect(() => () => window.clearTimeout(timer.current), []);
  return { props, onReady: follow };
}
