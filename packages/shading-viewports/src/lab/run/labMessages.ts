/** What the lab says, in every model, when the page has no WebGL: the component then draws only the reference. */
export const NO_WEBGL =
  'This browser gives the page no WebGL 2 (a blocked GPU, or a browser without it), so no student shader can be compiled or drawn here, and there is no verdict. Open the lab in a browser with WebGL, or hand in and let the grader run it.';
