/** A property of a parsed JSON value, or undefined when the value is no object or has no such own property. */
export function field(object: unknown, key: string | number): unknown {
  if (typeof object !== 'object' || object === null) return undefined;
  return Object.prototype.hasOwnProperty.call(object, key) ? (object as Record<string, unknown>)[key] : undefined;
}

/** A parsed JSON value as a list: itself when it is an array, else empty. */
export function list(value: unknown): unknown[] {
  return Array.isArray(value) ? value : [];
}
