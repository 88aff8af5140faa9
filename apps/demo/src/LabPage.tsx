import { ShaderLab } from 'shading-viewports/lab';

/** The demo's lab page: the course's three models, the starters in the course's names, ?config= for a grading config. */
export function LabPage() {
  const config = new URLSearchParams(window.location.search).get('config');
  return (
    <main>
      <h1>Shader lab</h1>
      <p>
        Write the flat, Gouraud and Phong shaders; each is compiled again 0.3 s after you stop typing and drawn beside the
        reference, with the difference and the grader's verdict. <a href="/">Back to the figure</a>
      </p>
      <ShaderLab config={config} />
    </main>
  );
}
