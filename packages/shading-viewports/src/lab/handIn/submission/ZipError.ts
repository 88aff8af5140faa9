/** A zip that `readZip` will not read, or files `writeZip` cannot write; the message is one sentence for the student. */
export class ZipError extends Error {
  override readonly name = 'ZipError';
}
