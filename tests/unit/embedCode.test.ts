// Proves the three forms of embedCode() carry the figure's current state: the iframe's URL parameters and the JSX
// (compiled by TypeScript and evaluated) read back as the same props, with the store's panel changes and each
// viewport's rotation; a File, an object or student shaders are said in a comment; text is escaped. It does not
// render: tests/visual/share.spec.ts pastes the HTML into a page and compares the pictures.
import ts from 'typescript';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { embedCode } from '../../packages/shading-viewports/src/export/embedCode';
import { attributesToProps } from '../../packages/shading-viewports/src/props/attributes';
import {
  PROP_NAMES,
  sameValue,
  STORE_PROP_NAMES,
  type ResolvedProps,
} from '../../packages/shading-viewports/src/props/propTable';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';
import { createShadingStore } from '../../packages/shading-viewports/src/store/createShadingStore';

/** An instance's props resolved, its store set from them, then changed as the panel and a drag would. */
function changedFigure(props: Record<string, unknown>) {
  const { resolved, errors } = resolveProps(props);
  expect(errors).toEqual([]);
  const store = createShadingStore();
  store.change(Object.fromEntries(STORE_PROP_NAMES.map((name) => [name, resolved[name]])));
  // The panel: a shininess typed in makes the material custom.
  store.change({ material: { ...store.getState().material, shininess: 30, name: 'custom' } });
  // A drag in the second viewport: a quarter turn about the vertical axis.
  const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 2);
  store.rotate(1, turn);
  return { resolved, state: store.getState(), turn };
}

/** Every prop the code should give back: the resolved props with the store's state over them. */
function expectSameProps(
  back: ResolvedProps,
  resolved: ResolvedProps,
  state: ReturnType<typeof changedFigure>['state'],
  turn: Quaternion,
) {
  for (const name of PROP_NAMES) {
    if (name === 'shaders' || name === 'rotation') continue;
    const want = (STORE_PROP_NAMES as string[]).includes(name) ? state[name as keyof typeof state] : resolved[name];
    expect(
      sameValue(name, back[name], want),
      `${name}: ${JSON.stringify(back[name])} should be ${JSON.stringify(want)}`,
    ).toBe(true);
  }
  const model = state.models[1]!;
  const q = back.rotation[model]!;
  expect(Math.abs(q[0] * turn.x + q[1] * turn.y + q[2] * turn.z + q[3] * turn.w)).toBeCloseTo(1, 12);
  for (const other of state.models.filter((m) => m !== model)) expect(back.rotation[other]).toEqual([0, 0, 0, 1]);
}

const PROPS = {
  mesh: 'meshes/bunny & friends.obj',
  models: ['phong', 'gouraud'],
  light: { position: [-2, 3.5, 4], color: '#ffe0c0' },
  material: 'jade',
  zoom: 1.3,
  scale: [1.2, 0.8, 1],
  background: '#203040',
  debug: { phong: { wireframe: true, light: true } },
  mode: 'lines',
  normalMatrix: 'model-view',
  controls: false,
  antialias: false,
  pixelRatio: 1,
  creaseAngle: 30,
};

describe('embedCode', () => {
  it('gives an iframe whose URL parameters read back as the current props', () => {
    const { resolved, state, turn } = changedFigure(PROPS);
    const code = embedCode(
      { resolved, state, size: { width: 900, height: 450 } },
      { embedPage: 'https://course.example/static/embed.html' },
    );
    const src = /src="([^"]*)"/.exec(code.iframe)![1]!.replace(/&amp;/g, '&');
    const url = new URL(src);
    expect(url.origin + url.pathname).toBe('https://course.example/static/embed.html');
    const { props, problems } = attributesToProps((name) => url.searchParams.get(name));
    expect(problems).toEqual([]);
    const back = resolveProps(props);
    expect(back.errors).toEqual([]);
    expectSameProps(back.resolved, resolved, state, turn);
    expect(code.iframe).toContain('sandbox="allow-scripts allow-same-origin"');
    expect(code.iframe).toContain('aspect-ratio:900 / 450');
  });

  it('gives JSX that, compiled and evaluated, has the current props', () => {
    const { resolved, state, turn } = changedFigure(PROPS);
    const { jsx } = embedCode({ resolved, state });
    const js = ts.transpileModule(`const element = ${jsx};`, {
      compilerOptions: { jsx: ts.JsxEmit.React, jsxFactory: 'h', target: ts.ScriptTarget.ES2022 },
    }).outputText;
    const props = new Function('h', 'ShadingViewports', `${js}; return element;`)(
      (_type: unknown, p: Record<string, unknown>) => p,
      'ShadingViewports',
    );
    const back = resolveProps(props);
    expect(back.errors).toEqual([]);
    expectSameProps(back.resolved, resolved, state, turn);
  });

  it('gives an HTML tag with its attributes escaped, and the attributes as a list', () => {
    const { resolved, state } = changedFigure({ mesh: 'a"b<c>&d.obj' });
    const code = embedCode({ resolved, state });
    expect(code.html.startsWith('<shading-viewports mesh="a&quot;b&lt;c&gt;&amp;d.obj" ')).toBe(true);
    expect(code.attributes[0]).toEqual(['mesh', 'a"b<c>&d.obj']);
    expect(code.attributes.map(([name]) => name)).toEqual(['mesh', 'shininess', 'rotation']);
  });

  it('says so when the mesh is a File or an object, or when there are student shaders', () => {
    const file = new File(['{}'], 'bunny.obj');
    const withFile = changedFigure({ mesh: file });
    const fileCode = embedCode(withFile);
    expect(fileCode.html).toMatch(
      /^<!-- shading-viewports: the mesh was the local file "bunny.obj"[^\n]* -->\n<shading-viewports mesh="bunny.obj"/,
    );
    expect(fileCode.iframe).toContain('?mesh=bunny.obj&amp;');
    expect(fileCode.jsx).toMatch(/^\{\/\* shading-viewports: the mesh was the local file "bunny.obj"/);

    const withObject = changedFigure({ mesh: { vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2] } });
    const objectCode = embedCode(withObject);
    expect(objectCode.html).toContain('the mesh was a course-JSON object from JavaScript');
    expect(objectCode.html).toContain('mesh="YOUR-MESH-URL"');

    const shaders = { phong: { vertexShader: 'void main() {}', fragmentShader: 'void main() {}' } };
    const withShaders = changedFigure({ mesh: 'teapot', shaders });
    expect(embedCode(withShaders).html).toContain('the student shaders (phong) are JavaScript only');
  });

  it('writes only the mesh for an unchanged figure', () => {
    const { resolved } = resolveProps({ mesh: 'teapot' });
    const state = createShadingStore().getState();
    const code = embedCode({ resolved, state }, { embedPage: 'embed.html?theme=dark' });
    expect(code.html).toBe('<shading-viewports mesh="teapot"></shading-viewports>');
    expect(code.jsx).toBe('<ShadingViewports mesh="teapot" />');
    expect(code.iframe).toContain('src="embed.html?theme=dark&amp;mesh=teapot"');
  });
});
