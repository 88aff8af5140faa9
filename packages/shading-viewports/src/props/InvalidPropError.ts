/** An invalid prop value; `code` is always `'PROP_INVALID'`. */
export class InvalidPropError extends Error {
  /** Stable error code. */
  readonly code = 'PROP_INVALID' as const;
  override readonly name = 'InvalidPropError';
}
