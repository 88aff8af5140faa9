/** Extensions as a message writes them: `['obj', 'stl', 'json']` → ".obj, .stl or .json". */
export function extensionList(extensions: readonly string[]): string {
  const dotted = extensions.map((extension) => `.${extension}`);
  return dotted.length < 2 ? dotted.join('') : `${dotted.slice(0, -1).join(', ')} or ${dotted[dotted.length - 1]}`;
}
