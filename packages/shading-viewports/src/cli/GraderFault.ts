/** What kept the grader itself from running: no submission is to blame, none is graded. */
export type GraderFaultCode = 'BROWSER_UNAVAILABLE' | 'PLAYWRIGHT_MISSING' | 'PAGE_CRASHED' | 'PAGE_UNRESPONSIVE';

/**
 * The grader could not run on this machine (no Chromium that starts, no Playwright, a grading page that crashes or
 * stops answering): a coded error with what happened and the fix in one sentence each. The CLI exits 3 and writes each
 * `--format`'s file saying so, never a grade.
 */
export class GraderFault extends Error {
  override readonly name = 'GraderFault';
  constructor(
    readonly code: GraderFaultCode,
    message: string,
    /** What to do about it, one sentence. */
    readonly fix: string,
  ) {
    super(message);
  }
}
