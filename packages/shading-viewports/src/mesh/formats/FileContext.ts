/** What a parser may need besides the bytes: where they came from and the files given with them. */
export interface FileContext {
  /** URL or file name, for the extension, the folder of a .gltf's buffers and messages. */
  name?: string;
  /** Cancels a parse running in the worker. */
  signal?: AbortSignal;
  /** The `dracoPath` option: where the Draco decoder's files are; default: the copy shipped in dist/draco/. */
  dracoPath?: string;
  /** The other files given with this one (a .gltf's .bin and images): the bytes of one by its relative URI. */
  resolveFile?: (uri: string) => Promise<ArrayBuffer | undefined>;
  /** Names of the other files given, for messages. */
  fileNames?: readonly string[];
}
