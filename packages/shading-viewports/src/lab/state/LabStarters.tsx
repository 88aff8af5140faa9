import { useState } from 'react';
import type { LabConvention } from './LabState';
import { LAB_CONVENTIONS } from './starters';

export interface LabStartersProps {
  convention: LabConvention;
  /** Replaces every model's text and the bindings by the starters of `convention` (the scene stays). */
  onChoose: (convention: LabConvention) => void;
}

/** Starting again from the starters, in the course's names or three's: asked twice, since it replaces the student's text. */
export function LabStarters({ convention, onChoose }: LabStartersProps) {
  const [asked, setAsked] = useState<LabConvention | null>(null);
  return (
    <div className="sv-lab-toolbar" role="group" aria-label="Starters">
      <label>
        starters in
        <select
          value={asked ?? convention}
          onChange={(event) => setAsked(event.target.value as LabConvention)}
          data-lab-starters=""
        >
          {(Object.keys(LAB_CONVENTIONS) as LabConvention[]).map((name) => (
            <option key={name} value={name} title={LAB_CONVENTIONS[name]}>
              {name === 'course' ? "the course's names (#version 300 es)" : "three's names (shader bodies)"}
            </option>
          ))}
        </select>
      </label>
      {asked && (
        <>
          <span role="alert">This replaces all your shaders and bindings by the starters.</span>
          <button
            type="button"
            onClick={() => {
              onChoose(asked);
              setAsked(null);
            }}
            data-lab-action="starters"
          >
            Replace them
          </button>
          <button type="button" onClick={() => setAsked(null)}>
            Keep mine
          </button>
        </>
      )}
    </div>
  );
}
