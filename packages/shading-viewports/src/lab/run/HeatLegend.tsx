/**
 * The heat map's legend, in words and numbers as well as colours: black where equal, grey brighter with the error (16
 * times the largest channel difference, as differencePicture draws it) up to the tolerance, red beyond it, dark blue
 * where the comparison leaves the pixel out (marked with a hatch and the words "not compared").
 */
export function HeatLegend({ tolerance }: { tolerance: number }) {
  const top = Math.floor(tolerance);
  const greys = top <= 4 ? Array.from({ length: top + 1 }, (_, level) => level) : [0, Math.round(top / 2), top];
  return (
    <ul className="sv-lab-legend" data-lab-legend="" aria-label="Colours of the difference">
      {greys.map((level) => {
        const v = Math.min(255, level * 16);
        return (
          <li key={level}>
            <span className="sv-lab-key" style={{ background: `rgb(${v},${v},${v})` }} aria-hidden="true" />
            {level === 0 ? '0 levels off' : `${level}`}
          </li>
        );
      })}
      <li>
        <span className="sv-lab-key" style={{ background: '#ff0000' }} aria-hidden="true" />
        more than {tolerance} (red)
      </li>
      <li>
        <span className="sv-lab-key sv-lab-key-left-out" aria-hidden="true" />
        not compared
      </li>
    </ul>
  );
}
