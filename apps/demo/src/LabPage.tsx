import { useEffect, useMemo, useState } from 'react';
import { followLabHash, readLabHash, ShaderLab, type LabState } from 'shading-viewports/lab';

/**
 * The demo's lab page: the course's three models with the starters in the course's names; `?config=` names a grading
 * config, and the address keeps a share link of the whole state (`#s=…`).
 */
export function LabPage() {
  const config = new URLSearchParams(window.location.search).get('config');
  const [shared, setShared] = useState<{ state?: LabState; problem?: string } | null>(null);
  useEffect(() => {
    readLabHash().then(
      (state) => setShared(state ? { state } : {}),
      (error: Error) => setShared({ problem: error.message }),
    );
  }, []);
  const follow = useMemo(() => followLabHash(), []);
  return (
    <main>
      <h1>Shader lab</h1>
      <p>
        Write the flat, Gouraud and Phong shaders; each is compiled again 0.3 s after you stop typing and drawn beside
        the reference, with the difference and the grader's verdict. <a href="/">Back to the figure</a>
      </p>
      {shared?.problem && <p role="alert">{shared.problem}</p>}
      {shared && <ShaderLab config={config} initialState={shared.state} onStateChange={follow} />}
    </main>
  );
}
