import { useId, type ReactNode } from 'react';

/** Props of a disclosure: a button that shows or hides what follows it. */
export interface DisclosureProps {
  title: string;
  open: boolean;
  onToggle: () => void;
  /** The panel's title bar or a folder's title: their looks (panelStyles.ts). */
  kind: 'title' | 'folder';
  children: ReactNode;
}

/**
 * A `<button aria-expanded>` and the content it controls. Hidden content is `hidden`, so none of its inputs is a Tab
 * stop or in the accessibility tree; its leva inputs stay registered in their store.
 */
export function Disclosure({ title, open, onToggle, kind, children }: DisclosureProps) {
  const id = useId();
  return (
    <>
      <button
        type="button"
        className={`svp-${kind}`}
        aria-expanded={open}
        aria-controls={id}
        onClick={onToggle}
        data-shading-disclosure={kind}
      >
        <svg className="svp-chevron" aria-hidden="true" viewBox="0 0 9 5" width="9" height="5">
          <path d="M3.8 4.4c.4.3 1 .3 1.4 0L8 1.7A1 1 0 007.4 0H1.6a1 1 0 00-.7 1.7l3 2.7z" fill="currentColor" />
        </svg>
        <span>{title}</span>
      </button>
      <div id={id} hidden={!open}>
        {children}
      </div>
    </>
  );
}
