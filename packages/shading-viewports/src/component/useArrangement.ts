import { useLayoutEffect, useState, type RefObject } from 'react';
import { layoutSize } from '../viewport/layoutSize';
import { arrangeViewports, BESIDE, sameArrangement, type Arrangement } from '../layout/arrangeViewports';

/**
 * The arrangement for the root's current width (arrangeViewports), measured before the first paint and again whenever
 * the root is resized; React renders again only when the arrangement changes, not on every pixel of a resize. Before
 * it is measured (and on the server) it is the wide layout.
 */
export function useArrangement(rootRef: RefObject<HTMLElement | null>, count: number, withPanel: boolean): Arrangement {
  const [arrangement, setArrangement] = useState<Arrangement>(BESIDE);
  useLayoutEffect(() => {
    const root = rootRef.current;
    if (!root) return;
    const measure = () => {
      const { width } = layoutSize(root);
      if (width <= 0) return;
      const next = arrangeViewports(width, count, withPanel);
      setArrangement((current) => (sameArrangement(current, next) ? current : next));
    };
    measure();
    if (typeof ResizeObserver === 'undefined') return;
    const observer = new ResizeObserver(measure);
    observer.observe(root);
    return () => observer.disconnect();
  }, [rootRef, count, withPanel]);
  return arrangement;
}
