// A problem of a student's program or of a config, as data: made where it is found (the binding check, the driver's
// log, the include resolution, the config check) and turned into a sentence only where a person reads it. The editor
// marks its line from `stage` and `line`; no layer parses another's `message`. This file imports nothing, so that
// every folder (props, programs, grading, lab, cli) can use it without a cycle.

/** What kind of check found it: the driver's compile or link, our `#include`, the bindings, or a config's value. */
export type ProblemKind = 'compile' | 'link' | 'include' | 'binding' | 'config';

/** One problem: where it is (`stage`, `line`), what it is about (`name`) and the sentence a person reads. */
export interface Problem {
  kind: ProblemKind;
  /** The stage whose text it is in; null when it is in neither (a config key, a link log that names nothing). */
  stage: 'vertex' | 'fragment' | null;
  /** The line (1-based) of the student's own text of `stage`; null when there is no line to point at. */
  line: number | null;
  /** The attribute, uniform, varying, include file or config key it is about; null when it names none. */
  name: string | null;
  /** The sentence a person reads, e.g. `uniform vec3 uKa is not bound: add bindings.uniforms.uKa = …`. */
  message: string;
  /** `'warning'`: the driver's warning, which does not stop the program; everything else is an `'error'`. */
  severity: 'error' | 'warning';
  /** The line the driver's log gave, when `line` is another one (a syntax error reported at the next token). */
  reportedLine?: number;
}

/** A problem of `kind` with `message`; stage, line and name unknown unless given. */
export function problem(kind: ProblemKind, message: string, where: Partial<Omit<Problem, 'kind' | 'message'>> = {}) {
  const made: Problem = { kind, stage: null, line: null, name: null, message, severity: 'error', ...where };
  return made;
}
