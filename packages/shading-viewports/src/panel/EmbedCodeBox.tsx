import { useLayoutEffect, useRef, useState, type CSSProperties } from 'react';
import type { EmbedCode } from '../export/embedCode';

/** Whether the panel's embed-code button got the tag onto the clipboard. */
export type CopyState = 'copying' | 'copied' | 'blocked';

/** Props of the box the panel's embed-code button opens. */
export interface EmbedCodeBoxProps {
  code: EmbedCode;
  /** Whether the tag reached the clipboard when the button was pressed. */
  copy: CopyState;
  /** Closes the box (its close button, or Escape inside it); the panel gives focus back to its button. */
  onClose: () => void;
}

const FORMS = [
  { key: 'html', label: 'HTML (a page with the standalone script)' },
  { key: 'iframe', label: 'iframe (an LMS page, no script allowed)' },
  { key: 'jsx', label: 'React' },
] as const;

const boxStyle: CSSProperties = {
  background: '#181c20',
  color: '#d7dbe0',
  padding: '8px 10px',
  font: '12px/1.4 system-ui, sans-serif',
  borderTop: '1px solid #8a90a0',
};
const headStyle: CSSProperties = {
  display: 'flex',
  justifyContent: 'space-between',
  alignItems: 'center',
  fontWeight: 600,
  marginBottom: 4,
};
const textStyle: CSSProperties = {
  display: 'block',
  width: '100%',
  boxSizing: 'border-box',
  margin: '2px 0 6px',
  font: '11px/1.35 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace',
  background: '#101316',
  color: '#e8e8e8',
  border: '1px solid #8a90a0',
  resize: 'vertical',
};
const buttonStyle: CSSProperties = { font: 'inherit', fontSize: 11, padding: '1px 6px', cursor: 'pointer' };

const COPY_TEXT: Record<CopyState, string> = {
  copying: 'Copying the HTML tag…',
  copied: 'The HTML tag is on the clipboard.',
  blocked: 'The browser did not allow copying here: select a box and copy it.',
};

/**
 * The figure's embed code in its three forms, each selectable and with its own copy button. It takes focus when it
 * opens (it comes right after the button that opens it, in the Tab order too) and closes on Escape.
 */
export function EmbedCodeBox({ code, copy, onClose }: EmbedCodeBoxProps) {
  const [copied, setCopied] = useState<string | null>(null);
  const boxRef = useRef<HTMLDivElement>(null);
  useLayoutEffect(() => boxRef.current?.focus(), []);
  const copyForm = (key: (typeof FORMS)[number]['key']) => {
    void navigator.clipboard?.writeText(code[key]).then(
      () => setCopied(key),
      () => setCopied('blocked'),
    );
  };
  return (
    <div
      ref={boxRef}
      tabIndex={-1}
      style={boxStyle}
      data-shading-embed-code=""
      role="region"
      aria-label="Embed code"
      onKeyDown={(event) => {
        if (event.key !== 'Escape') return;
        event.stopPropagation();
        onClose();
      }}
    >
      <div style={headStyle}>
        <span>Embed code</span>
        <button type="button" style={buttonStyle} onClick={onClose} aria-label="Close the embed code">
          ×
        </button>
      </div>
      <div aria-live="polite">
        {copied === 'blocked'
          ? COPY_TEXT.blocked
          : copied
            ? `Copied: ${FORMS.find((f) => f.key === copied)?.label}.`
            : COPY_TEXT[copy]}
      </div>
      {FORMS.map(({ key, label }) => (
        <div key={key} style={{ marginTop: 6 }}>
          <div style={{ display: 'flex', justifyContent: 'space-between' }}>
            <span>{label}</span>
            <button type="button" style={buttonStyle} onClick={() => copyForm(key)} aria-label={`copy the ${key} code`}>
              copy
            </button>
          </div>
          <textarea
            readOnly
            aria-label={label}
            style={textStyle}
            rows={key === 'jsx' ? 6 : 3}
            value={code[key]}
            data-embed-form={key}
            onFocus={(event) => event.currentTarget.select()}
          />
        </div>
      ))}
    </div>
  );
}
