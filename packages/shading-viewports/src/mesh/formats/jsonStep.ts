import type { SniffedContent } from './SniffedContent';

/**
 * 'json', a detection step rather than a format: a .json file, or content that starts with "{", is parsed and its keys
 * then say which JSON format it is (readJson.ts's jsonKind: course JSON, three.js JSON or glTF). Its content test
 * comes between PLY's and ASCII STL's (see the orders in meshFormats.ts).
 */
export const JSON_STEP = {
  extensions: ['json'],
  sniff: { order: 40, test: (content: SniffedContent): boolean => content.head.startsWith('{') },
} as const;
