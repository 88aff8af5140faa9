import { SHADING_MODEL_LABELS } from '../models/shadingModels';
import type { LabInspection } from './inspectLabPixel';

const swatch = (rgb: readonly number[]) => <span className="sv-lab-swatch" style={{ background: `rgb(${rgb.join(',')})` }} />;

/** The inspector's panel: what is behind the pixel pointed at. */
export function LabInspector({ inspection }: { inspection: LabInspection | null }) {
  if (!inspection) return <p className="sv-lab-inspector" data-lab-inspector="">Point at a pixel of any picture (or tap it) to see the values behind it.</p>;
  const { model, x, y, student, reference, difference } = inspection;
  return (
    <div className="sv-lab-inspector" data-lab-inspector="" aria-live="polite">
      <div>
        {SHADING_MODEL_LABELS[model]}, pixel ({x}, {y})
      </div>
      <div>
        yours {student ? <>{swatch(student)}{student.join(', ')}</> : '—'} · reference {swatch(reference)}
        {reference.join(', ')}
        {difference !== null ? ` · off by ${difference}` : ''}
      </div>
    </div>
  );
}
