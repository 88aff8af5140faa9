import type { ReactNode } from 'react';
import type { Vec3 } from '../../core/lightingEquation';
import { SHADING_MODEL_LABELS } from '../../models/shadingModels';
import type { LabInspection } from './inspectLabPixel';

const swatch = (rgb: readonly number[]) => (
  <span className="sv-lab-swatch" style={{ background: `rgb(${rgb.join(',')})` }} aria-hidden="true" />
);
const n = (value: number) => value.toFixed(4);
const vec = (v: Vec3 | readonly number[] | null) => (v ? `(${Array.from(v, (c) => n(c)).join(', ')})` : '—');
const bytes = (rgb: readonly number[]) => rgb.map((c) => Math.round(c * 255));
const colour = (rgb: readonly number[]) => (
  <>
    {swatch(bytes(rgb))}
    {vec(rgb)}
  </>
);

function Row({ name, children }: { name: string; children: ReactNode }) {
  return (
    <tr>
      <th scope="row">{name}</th>
      <td>{children}</td>
    </tr>
  );
}

/** Where the three terms add up to more than 1 in some channel, the sum (the colour shown is clamped to 1 there). */
function overOne(lighting: { ambient: Vec3; diffuse: Vec3; specular: Vec3 }) {
  const sum = [0, 1, 2].map((c) => lighting.ambient[c]! + lighting.diffuse[c]! + lighting.specular[c]!);
  return sum.some((c) => c > 1) ? sum : null;
}

export interface LabInspectorProps {
  inspection: LabInspection | null;
  /** The pixel stays where it is while the mouse moves (a tap, a click or Enter pinned it). */
  pinned?: boolean;
  onUnpin?: () => void;
}

/** The inspector's panel: what is behind the pixel pointed at, as the reference computed it, beside the student's colour. */
export function LabInspector({ inspection, pinned = false, onUnpin }: LabInspectorProps) {
  if (!inspection)
    return (
      <p className="sv-lab-inspector sv-lab-inspector-hint" data-lab-inspector="">
        Point at a pixel of a picture (tap or click to pin it), or focus a picture and use the arrow keys (Enter pins),
        to see the values behind it.
      </p>
    );
  const { model, x, y, student, reference, difference, pixel } = inspection;
  const lighting = pixel?.lighting ?? null;
  const weights = pixel?.weights;
  const corners = pixel?.vertices;
  const sum = lighting ? overOne(lighting) : null;
  return (
    <div className="sv-lab-inspector" data-lab-inspector="" data-lab-pinned={pinned ? 'true' : 'false'}>
      <div aria-live="polite">
        {SHADING_MODEL_LABELS[model]}, pixel ({x}, {y}){pinned ? ' (pinned)' : ''}
        {pinned && onUnpin && (
          <button type="button" className="sv-lab-unpin" onClick={onUnpin}>
            unpin
          </button>
        )}
      </div>
      <div>
        yours{' '}
        {student ? (
          <>
            {swatch(student)}
            {student.join(', ')}
          </>
        ) : (
          '—'
        )}{' '}
        · reference {swatch(reference)}
        {reference.join(', ')}
        {difference !== null ? ` · off by ${difference}` : ''}
      </div>
      {!pixel && <div>the background: no triangle here</div>}
      {pixel && (
        <table>
          <tbody>
            <Row name="triangle">
              {pixel.triangle}, corners {pixel.vertexIndices.join(', ')}
              {pixel.clipped ? ' (cut by the near plane)' : ''}
            </Row>
            {lighting && (
              <>
                <Row name="N">{vec(lighting.N)}</Row>
                <Row name="L">{vec(lighting.L)}</Row>
                <Row name="V">{vec(lighting.V)}</Row>
                {lighting.R && <Row name="R">{vec(lighting.R)}</Row>}
                {lighting.H && <Row name="H">{vec(lighting.H)}</Row>}
                <Row name="N·L">{n(lighting.NdotL)}</Row>
                {lighting.RdotV !== null && <Row name="R·V">{n(lighting.RdotV)}</Row>}
                {lighting.NdotH !== null && <Row name="N·H">{n(lighting.NdotH)}</Row>}
                <Row name="ambient">{colour(lighting.ambient)}</Row>
                <Row name="diffuse">{colour(lighting.diffuse)}</Row>
                <Row name="specular">{colour(lighting.specular)}</Row>
                {sum && <Row name="sum">{vec(sum)}</Row>}
                <Row name="colour">
                  {colour(lighting.color)}
                  {sum && (
                    <div className="sv-lab-clamped" data-lab-clamped="">
                      the terms add up to more than 1: the colour shown is clamped to 1
                    </div>
                  )}
                </Row>
              </>
            )}
            {weights && corners && !lighting && (
              <>
                {corners.map((corner, i) => (
                  <Row key={i} name={`c${'₀₁₂'[i]}`}>
                    {colour(corner.lighting?.color ?? corner.varyings)}
                    {corner.lighting ? ` · N·L ${n(corner.lighting.NdotL)}` : ''}
                  </Row>
                ))}
                <Row name="α β γ">
                  {weights.areaRatios
                    ? `${weights.areaRatios.map(n).join(', ')} (area ratios on the screen)`
                    : '— (clipped)'}
                </Row>
                <Row name="α′ β′ γ′">
                  {weights.perspective.map(n).join(', ')} (perspective-correct: what the picture blends with)
                </Row>
                <Row name="c = Σ α′cᵢ">{colour(pixel.blendedVertexColor ?? pixel.varyings.slice(0, 3))}</Row>
              </>
            )}
          </tbody>
        </table>
      )}
    </div>
  );
}
