import { useCallback, useRef, useState, type RefObject } from 'react';
import { embedCode as makeEmbedCode, type EmbedCode, type EmbedCodeOptions } from '../export/embedCode';
import type { ResolvedProps } from '../props/propTable';
import type { ShadingStore } from '../store/createShadingStore';

/** Whether the panel's embed-code button got the tag onto the clipboard. */
export type CopyState = 'copying' | 'copied' | 'blocked';

/** The instance's embed code: the handle's `embedCode()`, and the box the panel's button opens. */
export interface EmbedCodeHook {
  embedCode: (options?: EmbedCodeOptions) => EmbedCode;
  /** The code the box shows, and the clipboard's answer; null while the box is closed. */
  shown: { code: EmbedCode; copy: CopyState } | null;
  /** The panel's button: copies the `<shading-viewports>` tag and opens the box with all three forms. */
  show: () => void;
  hide: () => void;
}

/**
 * `embedCode()` reads the store at the moment it is called (the panel's changes, each viewport's rotation) and the
 * latest resolved props; the root's size gives the iframe its shape. The button copies in its own click, while the
 * browser still counts it as the user's gesture.
 */
export function useEmbedCode(store: ShadingStore, resolved: ResolvedProps, rootRef: RefObject<HTMLElement | null>): EmbedCodeHook {
  const latest = useRef(resolved);
  latest.current = resolved;
  const embedCode = useCallback(
    (options?: EmbedCodeOptions) => {
      const rect = rootRef.current?.getBoundingClientRect();
      return makeEmbedCode({ resolved: latest.current, state: store.getState(), size: rect && { width: rect.width, height: rect.height } }, options);
    },
    [store, rootRef],
  );
  const [shown, setShown] = useState<EmbedCodeHook['shown']>(null);
  const show = useCallback(() => {
    const code = embedCode();
    setShown({ code, copy: 'copying' });
    const answer = (copy: CopyState) => setShown((now) => (now?.code === code ? { code, copy } : now));
    const clipboard = typeof navigator !== 'undefined' ? navigator.clipboard : undefined;
    if (!clipboard) answer('blocked');
    else clipboard.writeText(code.html).then(() => answer('copied'), () => answer('blocked'));
  }, [embedCode]);
  const hide = useCallback(() => setShown(null), []);
  return { embedCode, shown, show, hide };
}
