import { readFileSync } from 'node:fs';

/**
 * The recipes of a Markdown file: each fenced block under a `<!-- recipe: site/path -->` line, by site and then by the
 * path it goes to in that site (`{ mkdocs: { 'mkdocs.yml': '…' } }`), the text exactly as the page shows it.
 */
export function readRecipes(markdownFile: string): Record<string, Record<string, string>> {
  const text = readFileSync(markdownFile, 'utf8');
  const recipes: Record<string, Record<string, string>> = {};
  for (const match of text.matchAll(/<!-- recipe: ([\w.-]+)\/([^\s]+) -->\n(`{3,})[^\n]*\n([\s\S]*?)\n\3\n/g)) {
    const [, site = '', path = '', , body = ''] = match;
    (recipes[site] ??= {})[path] = `${body}\n`;
  }
  return recipes;
}
