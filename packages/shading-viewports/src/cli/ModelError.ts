/** Why a model of a submission cannot be graded, as results.json reports it. */
export interface ModelError {
  code: string;
  message: string;
  log: string;
}
