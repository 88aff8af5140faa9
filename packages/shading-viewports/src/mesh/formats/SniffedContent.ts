/** What the content tests of the formats look at (sniffFormat.ts builds it once per file). */
export interface SniffedContent {
  bytes: Uint8Array;
  /** Up to 64 characters after a UTF-8 byte order mark and white space, one per byte (Latin-1). */
  head: string;
  /** The first 64 KiB, one character per byte (Latin-1), read on the first call. */
  text(): string;
}
