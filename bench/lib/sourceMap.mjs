// @ts-check
// Just enough of source maps to name the functions of a CPU profile: decodes the VLQ mappings of a version-3 map
// and finds the original source, line and name of a generated position. Used by profile.mjs.
import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const DIGIT = new Map([...BASE64].map((c, i) => [c, i]));

function decodeVlq(segment) {
  const values = [];
  let value = 0;
  let shift = 0;
  for (const char of segment) {
    const digit = /** @type {number} */ (DIGIT.get(char));
    value += (digit & 31) << shift;
    if (digit & 32) {
      shift += 5;
    } else {
      values.push(value & 1 ? -(value >>> 1) : value >>> 1);
      value = 0;
      shift = 0;
    }
  }
  return values;
}

/** A decoded map: per generated line, sorted segments [column, source, line, column, name?]. */
export class SourceMap {
  /** @param {string} mapPath */
  constructor(mapPath) {
    const map = JSON.parse(readFileSync(mapPath, 'utf8'));
    const root = dirname(mapPath);
    this.sources = map.sources.map((s) => resolve(root, map.sourceRoot ?? '', s));
    this.names = map.names ?? [];
    this.lines = [];
    let source = 0;
    let line = 0;
    let column = 0;
    let name = 0;
    for (const text of map.mappings.split(';')) {
      const segments = [];
      let generated = 0;
      for (const part of text.split(',')) {
        if (!part) continue;
        const v = decodeVlq(part);
        generated += v[0];
        if (v.length >= 4) {
          source += v[1];
          line += v[2];
          column += v[3];
          if (v.length >= 5) {
            name += v[4];
            segments.push([generated, source, line, column, name]);
          } else segments.push([generated, source, line, column]);
        }
      }
      this.lines.push(segments);
    }
  }

  /**
   * The original position of generated (line, column), both 0-based, and the name mapped nearest before it on that
   * line (V8 places a function at its parameter list, so its own name is the named segment just before), else the
   * first name after it, or undefined.
   */
  lookup(line, column) {
    const segments = this.lines[line];
    if (!segments || segments.length === 0) return null;
    let found = null;
    for (const s of segments) {
      if (s[0] <= column) found = s;
      else break;
    }
    found ??= segments[0];
    let name;
    for (const s of segments) {
      if (s[0] >= column) break;
      if (s.length === 5) name = this.names[s[4]];
    }
    if (name === undefined) {
      const after = segments.find((s) => s[0] >= column && s.length === 5);
      if (after) name = this.names[after[4]];
    }
    return { source: this.sources[found[1]], line: found[2], column: found[3], name };
  }
}

const cache = new Map();

/** The map of a generated file (`file.map` next to it), or null when it has none. */
export function mapFor(file) {
  if (!cache.has(file)) cache.set(file, existsSync(`${file}.map`) ? new SourceMap(`${file}.map`) : null);
  return cache.get(file);
}

/** Follows maps from a generated position through as many maps as exist (the bench bundle, then the package dist). */
export function originalPosition(file, line, column, depth = 3) {
  const map = mapFor(file);
  if (!map || depth === 0) return { source: file, line, column, name: undefined };
  const position = map.lookup(line, column);
  if (!position) return { source: file, line, column, name: undefined };
  const deeper = originalPosition(position.source, position.line, position.column, depth - 1);
  return { ...deeper, name: deeper.name ?? position.name };
}
