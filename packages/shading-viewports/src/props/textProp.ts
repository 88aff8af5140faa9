import { describe } from './describe';
import type { PropSpec } from './PropSpec';

/**
 * A sentence of the page author's, such as the figure's accessible name: any text, trimmed, its runs of white space
 * made one space (as a screen reader reads it); empty text is no text. As an attribute, the same text.
 */
export function textProp(options: { attribute: string; propName: string }): PropSpec<string, string | undefined> {
  const { attribute } = options;
  return {
    default: undefined,
    resolve(input, problems) {
      if (typeof input === 'string') return input.replace(/\s+/g, ' ').trim() || undefined;
      problems.push(`${options.propName} must be text, got ${describe(input)}`);
      return undefined;
    },
    attribute: {
      names: [attribute],
      read: (get) => get(attribute) || undefined,
      write: (text) => (text === undefined ? [] : [[attribute, text]]),
    },
  };
}
