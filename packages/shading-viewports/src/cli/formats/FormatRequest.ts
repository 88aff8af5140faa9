/** A `--format` value read: the system, and the file to write for a run of one submission (or none: into --out). */
export interface FormatRequest {
  name: 'gradescope' | 'prairielearn' | 'github-classroom';
  file: string | null;
}
