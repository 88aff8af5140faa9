// Proves that a share link gives back the exact LabState it was made from (unicode, CRLF, empty sources), that its
// format is what the module says (checked with Node's own zlib and base64url, not the module's code), that broken,
// cut, changed, other-version and ill-typed links are refused with one sentence, and that garbage never crashes the
// decoder. It measures the link of three full programs. It does not open the link in a browser.
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { deflateSync, inflateSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_LAB_SCENE,
  DEFAULT_LAB_STATE,
} from '../../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../../packages/shading-viewports/src/lab/state/LabState';
import { LabLinkError } from '../../../packages/shading-viewports/src/lab/handIn/share/LabLinkError';
import { decodeLabState, encodeLabState } from '../../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { resolveProps } from '../../../packages/shading-viewports/src/props/resolveProps';
import { seededRandom } from '../../oracles/seededRandom';

const FIXTURES = resolve(import.meta.dirname, '../../fixtures/submissions');
const fixture = (name: string) => readFileSync(join(FIXTURES, 'own-es300', name), 'utf8');
const CONFIG = JSON.parse(readFileSync(join(FIXTURES, 'grading.config.json'), 'utf8')) as {
  bindings: LabState['bindings'];
};

/** The state of a student who has written all three programs of the own-es300 fixture, with the course's bindings. */
function fullState(): LabState {
  const sources = Object.fromEntries(
    (['flat', 'gouraud', 'phong'] as const).map((m) => [
      m,
      { vertexShader: fixture(`${m}.vert.glsl`), fragmentShader: fixture(`${m}.frag.glsl`) },
    ]),
  );
  return {
    version: 1,
    models: ['flat', 'gouraud', 'phong'],
    sources,
    bindings: CONFIG.bindings,
    convention: 'course',
    scene: {
      mesh: 'teapot',
      light: { position: [-4, 1, 3], color: '#ff8040' },
      material: { ambient: '#1a1a1a', diffuse: 'rgb(60, 120, 200)', specular: '#cccccc', shininess: 24 },
      zoom: 1.3,
      rotation: [0.2, 0.3, 0, 0.93],
      width: 301,
      height: 257,
    },
    tab: 'phong.fragment',
    configUrl: 'https://course.example/grading.config.json',
    sceneIndex: 2,
  };
}

/** A link made by hand from any JSON value: zlib (Node's), base64url (Node's Buffer), the version prefix. */
const handLink = (value: unknown, version = 1) =>
  `${version}.${deflateSync(Buffer.from(JSON.stringify(value))).toString('base64url')}`;

/** The sentence a refused link gets, or a failure when it is not a LabLinkError. */
async function refusal(text: string): Promise<string> {
  try {
    await decodeLabState(text);
  } catch (error) {
    expect(error, text.slice(0, 80)).toBeInstanceOf(LabLinkError);
    return (error as Error).message;
  }
  throw new Error(`the link ${text.slice(0, 40)}… was not refused`);
}

/** One sentence: starts with "This share link", ends with a full stop, no second sentence, says what to do. */
function expectSentence(message: string): void {
  expect(message).toMatch(/^This share link .*\.$/s);
  expect(message).not.toMatch(/[.!?]\s+[A-Z]/);
  expect(message).not.toContain('\n');
  expect(message).toMatch(/copy the whole link again|ask (whoever sent it )?for a new link|open it in the lab/);
}

describe('share links', () => {
  it('give back the exact state: three full programs, a custom material, a config', async () => {
    const state = fullState();
    const link = await encodeLabState(state);
    expect(await decodeLabState(link)).toStrictEqual(state);
  });

  it('keep unicode comments, CRLF line ends, lone surrogates, empty sources and an empty bindings table', async () => {
    const state: LabState = {
      ...structuredClone(DEFAULT_LAB_STATE),
      models: ['phong', 'blinn-phong'],
      sources: {
        phong: { vertexShader: '// Schattierung — 陰影 🎨\r\nvoid main() {}\r\n', fragmentShader: '' },
        'blinn-phong': { vertexShader: '', fragmentShader: 'a\u{d800}b\u0000c\t\r\r\n' },
      },
      bindings: { uniforms: {} },
      convention: 'three',
      scene: { ...structuredClone(DEFAULT_LAB_SCENE), material: 'ruby', mesh: 'https://example.org/bunny.obj?v=2&x=é' },
      tab: 'blinn-phong.fragment',
    };
    const back = await decodeLabState(await encodeLabState(state));
    expect(back).toStrictEqual(state);
    expect(back.sources.phong?.vertexShader).toBe('// Schattierung — 陰影 🎨\r\nvoid main() {}\r\n');
  });

  it('are URL-safe text: the version prefix, then zlib-deflated JSON in base64url (read back with Node zlib)', async () => {
    const state = fullState();
    const link = await encodeLabState(state);
    expect(link).toMatch(/^1\.[A-Za-z0-9_-]+$/);
    expect(encodeURIComponent(link)).toBe(link);
    const json = JSON.parse(inflateSync(Buffer.from(link.slice(2), 'base64url')).toString('utf8'));
    const { version: _version, ...rest } = state;
    expect(json).toStrictEqual(rest);
  });

  it('are short: three full programs of own-es300 make a link far under the ~32 000 characters of an address', async () => {
    const state = fullState();
    const link = await encodeLabState(state);
    const json = JSON.stringify(state).length;
    console.log(
      `share link of three programs (own-es300, ${json} characters of JSON): ${link.length} characters, lab.html#s=… ${link.length + 11}`,
    );
    expect(link.length).toBeLessThan(4000);
  });

  it('read a whole pasted address, and a link made by another deflate (Node zlib)', async () => {
    const state = fullState();
    const { version: _version, ...rest } = state;
    const link = handLink(rest);
    expect(await decodeLabState(link)).toStrictEqual(state);
    expect(await decodeLabState(`  https://course.example/lab.html?x=1#s=${link}  `)).toStrictEqual(state);
    expect(await decodeLabState(`lab.html#tab=2&s=${link}&other=3`)).toStrictEqual(state);
  });

  it("fill missing parts with the defaults: the component's own (light [3, 4, 5] white, gold, zoom 1, no turn), teapot, 300 × 300", async () => {
    const sources = { flat: { vertexShader: 'v', fragmentShader: 'f' } };
    const state = await decodeLabState(handLink({ sources, scene: { zoom: 2, light: { position: [1, 2, 3] } } }));
    expect(state).toStrictEqual({
      version: 1,
      models: ['flat', 'gouraud', 'phong'],
      sources,
      bindings: {},
      convention: 'course',
      scene: {
        mesh: 'teapot',
        light: { position: [1, 2, 3], color: '#ffffff' },
        material: 'gold',
        zoom: 2,
        rotation: [0, 0, 0, 1],
        width: 300,
        height: 300,
      },
      tab: 'flat.vertex',
      configUrl: null,
      sceneIndex: 0,
    });
    expect(await decodeLabState(handLink({}))).toStrictEqual(DEFAULT_LAB_STATE);
    // The lab's defaults are the component's: they resolve to what the prop table gives when the props are left out.
    const scene = DEFAULT_LAB_SCENE;
    const given = resolveProps({
      light: scene.light,
      material: scene.material,
      zoom: scene.zoom,
      rotation: scene.rotation,
    });
    const left = resolveProps({});
    expect(given.errors).toEqual([]);
    for (const key of ['light', 'material', 'zoom', 'rotation'] as const)
      expect(given.resolved[key], key).toStrictEqual(left.resolved[key]);
  });

  it('refuse a cut, a changed or a broken link with one sentence', async () => {
    const link = await encodeLabState(fullState());
    const cuts = [link.slice(0, -1), link.slice(0, -7), link.slice(0, link.length >> 1), '1.', '1', ''];
    for (const cut of cuts) expectSentence(await refusal(cut));
    // One character changed anywhere after the prefix: the Adler-32 (or the deflate data) says so.
    const random = seededRandom(19);
    const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
    for (let i = 0; i < 60; i++) {
      const at = 2 + Math.floor(random() * (link.length - 2));
      let other = link[at] as string;
      while (other === link[at]) other = alphabet[Math.floor(random() * 64)] as string;
      const changed = link.slice(0, at) + other + link.slice(at + 1);
      // The last character's low bits may lie beyond the bytes (base64 padding bits); a change there keeps the bytes.
      if (Buffer.from(changed.slice(2), 'base64url').equals(Buffer.from(link.slice(2), 'base64url'))) continue;
      expectSentence(await refusal(changed));
    }
    expect(await refusal(link.slice(0, 100))).toBe(
      'This share link is broken or cut short; copy the whole link again, up to its last character.',
    );
    expectSentence(await refusal(`1.${link.slice(2)}%20`));
    expectSentence(await refusal(`1.${Buffer.from('not deflate at all').toString('base64url')}`));
    expectSentence(await refusal(`1.${deflateSync(Buffer.from('{"sources": ')).toString('base64url')}`));
    expectSentence(await refusal(`1.${deflateSync(Buffer.from([0xff, 0xfe, 0x7b, 0x7d])).toString('base64url')}`));
  });

  it('refuse a link of another version, saying which', async () => {
    const message = await refusal(handLink({}, 2));
    expectSentence(message);
    expect(message).toContain('a newer version of the shader lab (format 2');
    expect(await refusal(handLink({}, 0))).toContain('an older version');
  });

  it('refuse a state the lab does not write: unknown models, non-string sources, bad scene parts and bindings', async () => {
    const cases: [unknown, string][] = [
      [[1, 2], 'content must be an object'],
      [{ models: ['flat', 'toon'] }, 'models[1] must be one of'],
      [{ models: [] }, 'models must be a non-empty list'],
      [{ models: ['flat', 'flat'] }, 'models[1] must be a model not listed before it'],
      [{ sources: { toon: { vertexShader: '', fragmentShader: '' } } }, 'a model of sources must be one of'],
      [
        JSON.parse('{ "sources": { "__proto__": { "vertexShader": "", "fragmentShader": "" } } }'),
        'a model of sources must be one of',
      ],
      [
        { sources: { phong: { vertexShader: 1, fragmentShader: '' } } },
        'sources.phong.vertexShader must be a string of GLSL, got 1',
      ],
      [{ sources: { phong: { vertexShader: '' } } }, 'sources.phong.fragmentShader must be a string'],
      [{ sources: { phong: 'void main(){}' } }, 'sources.phong must be { vertexShader, fragmentShader }'],
      [{ convention: 'webgl' }, "convention must be 'course' or 'three'"],
      [{ tab: 3 }, 'tab must be a string'],
      [{ configUrl: 3 }, 'configUrl must be a URL or null'],
      [{ sceneIndex: 1.5 }, 'sceneIndex must be a whole number'],
      [{ scene: { zoom: -1 } }, 'scene.zoom must be a positive number, got -1'],
      [{ scene: { width: 0 } }, 'scene.width must be a positive number'],
      [{ scene: { mesh: '' } }, 'scene.mesh must be a built-in mesh name or a URL'],
      [{ scene: { rotation: [0, 0, 0] } }, 'scene.rotation must be a quaternion'],
      [
        { scene: { rotation: [0, 0, 0, 0] } },
        'scene.rotation must be a quaternion [x, y, z, w] of four finite numbers, not all zero',
      ],
      [{ scene: { light: { position: [1, 2, 3], color: 'not a colour' } } }, 'scene.light'],
      [{ scene: { material: 'wood' } }, 'scene.material "wood" is not a preset'],
      [
        { scene: { material: { ambient: [0, 0, 0], diffuse: '#fff', specular: '#fff', shininess: 2 } } },
        'scene.material must be a preset name or',
      ],
      [{ bindings: { uniforms: { uM: 'modelMatrixx' } } }, 'bindings.uniforms.uM is "modelMatrixx"; use'],
      [{ bindings: { textures: {} } }, 'bindings: unknown key "textures"; only attributes and uniforms are read'],
    ];
    for (const [value, part] of cases) {
      const message = await refusal(handLink(value));
      expectSentence(message);
      expect(message, JSON.stringify(value)).toContain(`This share link cannot be opened: its ${part}`);
    }
  });

  it('refuse a link that unpacks to megabytes (a zip bomb in an address)', async () => {
    const bomb = `1.${deflateSync(Buffer.from(JSON.stringify({ tab: ' '.repeat(3 << 20) }))).toString('base64url')}`;
    expect(bomb.length).toBeLessThan(8000);
    const message = await refusal(bomb);
    expectSentence(message);
    expect(message).toContain('more than 2 MB');
  });

  it('never crash on garbage: random text, random bytes behind the prefix, random JSON values', async () => {
    const random = seededRandom(1919);
    const pick = (s: string) => s[Math.floor(random() * s.length)] as string;
    const values: unknown[] = [
      null,
      0,
      'x',
      [],
      { scene: null },
      { scene: [] },
      { models: 'flat' },
      { sources: [] },
      { bindings: 5 },
      { scene: { light: 5 } },
      { scene: { material: 5 } },
    ];
    for (let i = 0; i < 200; i++) {
      const length = Math.floor(random() * 80);
      const text = Array.from({ length }, () => pick('1.0A-_zZ9#s=&%é ')).join('');
      const bytes = Buffer.from(Array.from({ length }, () => Math.floor(random() * 256)));
      for (const candidate of [
        text,
        `1.${bytes.toString('base64url')}`,
        `1.${deflateSync(bytes).toString('base64url')}`,
      ]) {
        await decodeLabState(candidate).then(
          (state) => expect(state.version).toBe(1),
          (error) => expect(error, candidate).toBeInstanceOf(LabLinkError),
        );
      }
    }
    for (const value of values) expectSentence(await refusal(handLink(value)));
  });
});
