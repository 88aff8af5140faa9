import type { FileContext } from './FileContext';

/** What a format's parser reads: the file's bytes, how messages name it, its context, and its JSON when it is JSON. */
export interface FormatInput {
  bytes: ArrayBuffer;
  /** `' "name"'` for messages, or `''`. */
  where: string;
  context: FileContext;
  /** The parsed JSON of the bytes (MESH_PARSE when they are not JSON), parsed once: the JSON step may have read it. */
  json(): unknown;
}
