// Proves the course-platform recipes of docs/embedding.md build and show their figures as written: each recipe's blocks,
// read from the doc, go into a fresh site; the real generator builds it at the root and under /course/ (a GitHub Pages
// project site); Chromium opens each page and every figure reaches data-ready="true", its fallback note gone and its
// description the recipe's sentence, with no console error (hydration errors included) and no second three.js. A
// generator that is not installed is skipped with a line saying so (npm's are installed into a cache folder,
// SV_PLATFORMS_CACHE, on first use). It does not check pixels beyond "something was drawn", nor Quarto or Jupyter Book
// (not installable here), nor Next.js (npm run test:nextjs).
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { expect, expectShaded, pixelsOf, test } from '../visual/support';
import { readRecipes } from './readRecipes';
import { serveSite } from './serveSite';

const repo = fileURLToPath(new URL('../../', import.meta.url));
const packageDir = join(repo, 'packages/shading-viewports');
const dist = join(packageDir, 'dist');
const BUNDLE = 'shading-viewports.standalone.js';
const cache = process.env.SV_PLATFORMS_CACHE ?? '/tmp/sv-platforms-cache';
const recipes = readRecipes(join(repo, 'docs/embedding.md'));

/** The generators installed from npm into the cache, pinned to the versions the doc names. */
const NPM_GENERATORS: Record<string, string[]> = {
  docusaurus: [
    '@docusaurus/core@~3.10.0',
    '@docusaurus/preset-classic@~3.10.0',
    'react@~19.2.0',
    'react-dom@~19.2.0',
    '@mdx-js/react@^3',
    'three@~0.187.0',
    '@react-three/fiber@^9.8.0',
    'leva@^0.10.1',
    'zustand@^5',
  ],
  vitepress: ['vitepress@~1.6.0', 'reveal.js@^6'],
};

const run = (command: string, args: string[], cwd: string) =>
  execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const installed = (command: string) => {
  try {
    execFileSync('sh', ['-c', `command -v ${command}`], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
};

/** The cache folder of an npm generator, installed on first use, with this build of the package copied into it. */
function npmFolder(name: string): string {
  const folder = join(cache, name);
  const wanted = NPM_GENERATORS[name]!;
  const stamp = join(folder, 'installed.txt');
  if (!existsSync(stamp) || readFileSync(stamp, 'utf8') !== wanted.join(' ')) {
    mkdirSync(folder, { recursive: true });
    writeFileSync(
      join(folder, 'package.json'),
      JSON.stringify({ name: `platform-${name}`, private: true, type: 'module' }),
    );
    run('npm', ['install', '--no-audit', '--no-fund', ...wanted], folder);
    writeFileSync(stamp, wanted.join(' '));
  }
  // The package as npm installs it: its package.json and dist, nothing else (so it resolves its peers from the site).
  const target = join(folder, 'node_modules/shading-viewports');
  rmSync(target, { recursive: true, force: true });
  mkdirSync(target, { recursive: true });
  cpSync(join(packageDir, 'package.json'), join(target, 'package.json'));
  cpSync(dist, join(target, 'dist'), { recursive: true });
  return folder;
}

/** Writes the recipe blocks of `name` into `site`; `edit` changes a block's text (the base path), and must apply. */
function writeRecipes(
  name: string,
  site: string,
  edit: (path: string, text: string) => string = (_path, text) => text,
) {
  const files = recipes[name];
  if (!files) throw new Error(`docs/embedding.md has no <!-- recipe: ${name}/… --> blocks`);
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(dirname(join(site, path)), { recursive: true });
    writeFileSync(join(site, path), edit(path, text));
  }
}

/** The text with `from` replaced by `to`; throws when the recipe no longer holds `from`. */
function replaced(text: string, from: string, to: string): string {
  if (!text.includes(from)) throw new Error(`the recipe no longer holds ${JSON.stringify(from)}`);
  return text.replace(from, to);
}

/** A fresh, empty folder. */
function fresh(folder: string): string {
  rmSync(folder, { recursive: true, force: true });
  mkdirSync(folder, { recursive: true });
  return folder;
}

interface Platform {
  /** The command on PATH it needs (Debian's generators); npm's are installed into the cache by `npmFolder`. */
  needs?: string;
  /** Builds the site for `prefix` into a folder, and gives that folder. */
  build(prefix: string): string;
  /** Page paths below the prefix, each with how many figures it shows (elements and components). */
  pages: [string, number][];
  /** A check of its own after the pages' checks. */
  extra?(page: Page, url: string): Promise<void>;
}

const work = join(cache, 'sites');
const copyBundle = (folder: string) => {
  mkdirSync(folder, { recursive: true });
  cpSync(join(dist, BUNDLE), join(folder, BUNDLE));
};

function mkdocs(name: 'mkdocs' | 'mkdocs-material'): Platform {
  return {
    needs: 'mkdocs',
    build() {
      const site = fresh(join(work, name));
      // The plain theme's override and page serve Material too: its recipe is the mkdocs.yml alone.
      writeRecipes('mkdocs', site);
      if (name === 'mkdocs-material') writeRecipes('mkdocs-material', site);
      writeFileSync(join(site, 'docs/index.md'), '# Course\n\n[Lecture 12](lecture-12.md)\n');
      copyBundle(join(site, 'docs/js'));
      run('mkdocs', ['build', '--quiet', '-f', join(site, 'mkdocs.yml'), '-d', join(site, 'out')], site);
      return join(site, 'out');
    },
    pages: [['lecture-12/', 1]],
    async extra(page, url) {
      if (name !== 'mkdocs-material') return;
      // Instant navigation: from the index to the lecture without reloading the page (the marker survives).
      await page.goto(url);
      await page.evaluate(() => ((window as unknown as { marker: number }).marker = 1));
      await page.getByRole('link', { name: 'Lecture 12' }).first().click();
      await expect(page.locator('shading-viewports [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
      expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBe(1);
    },
  };
}

const PLATFORMS: Record<string, Platform> = {
  mkdocs: mkdocs('mkdocs'),
  'mkdocs-material': mkdocs('mkdocs-material'),
  docusaurus: {
    build(prefix) {
      const folder = npmFolder('docusaurus');
      const site = fresh(join(folder, 'site'));
      // A Docusaurus site's own package.json: CommonJS by default (webpack reads its .js files as modules of either kind).
      writeFileSync(join(site, 'package.json'), JSON.stringify({ name: 'course', private: true }));
      writeRecipes('docusaurus', site, (path, text) =>
        path === 'docusaurus.config.js' ? replaced(text, "baseUrl: '/',", `baseUrl: '${prefix}',`) : text,
      );
      // Its home page, which the navbar's title links to.
      writeFileSync(join(site, 'docs/index.md'), '# Course\n');
      run(join(folder, 'node_modules/.bin/docusaurus'), ['build', site, '--out-dir', join(site, 'out')], folder);
      return join(site, 'out');
    },
    pages: [
      ['lecture-12', 1],
      ['component', 2],
    ],
  },
  vitepress: {
    build(prefix) {
      const folder = npmFolder('vitepress');
      const site = fresh(join(folder, 'site'));
      writeRecipes('vitepress', site, (path, text) =>
        path === '.vitepress/config.mjs' ? replaced(text, "base: '/',", `base: '${prefix}',`) : text,
      );
      run(join(folder, 'node_modules/.bin/vitepress'), ['build', site, '--outDir', join(site, 'out')], folder);
      return join(site, 'out');
    },
    pages: [['lecture-12.html', 1]],
  },
  jekyll: {
    needs: 'jekyll',
    build(prefix) {
      const site = fresh(join(work, 'jekyll'));
      writeRecipes('jekyll', site);
      writeFileSync(join(site, '_config.yml'), 'title: Course\n');
      copyBundle(join(site, 'js'));
      run(
        'jekyll',
        ['build', '--quiet', '-s', site, '-d', join(site, '_site'), '--baseurl', prefix.replace(/\/$/, '')],
        site,
      );
      return join(site, '_site');
    },
    pages: [['lecture-12.html', 1]],
  },
  hugo: {
    needs: 'hugo',
    build(prefix) {
      const site = fresh(join(work, 'hugo'));
      writeRecipes('hugo', site);
      // A site with no theme needs a page layout of its own; a themed site has one.
      writeFileSync(
        join(site, 'config.toml'),
        'title = "Course"\ndisableKinds = ["taxonomy", "term", "RSS", "sitemap"]\n',
      );
      mkdirSync(join(site, 'layouts/_default'), { recursive: true });
      const layout =
        '<!doctype html><html><head><meta charset="utf-8"><title>{{ .Title }}</title></head><body>{{ .Content }}</body></html>\n';
      writeFileSync(join(site, 'layouts/_default/single.html'), layout);
      writeFileSync(join(site, 'layouts/_default/list.html'), layout);
      copyBundle(join(site, 'static/js'));
      run(
        'hugo',
        ['--quiet', '-s', site, '-d', join(site, 'public'), '--baseURL', `http://course.example${prefix}`],
        site,
      );
      return join(site, 'public');
    },
    pages: [['lecture-12/', 1]],
  },
  revealjs: {
    build() {
      const folder = npmFolder('vitepress');
      const site = fresh(join(work, 'revealjs'));
      const slides = recipes.revealjs;
      if (!slides) throw new Error('docs/embedding.md has no revealjs recipes');
      cpSync(join(folder, 'node_modules/reveal.js/dist'), join(site, 'dist'), { recursive: true });
      copyBundle(site);
      cpSync(join(dist, 'embed.html'), join(site, 'embed.html'));
      // reveal.js' own page (its README's), the recipe's head line and slides in it.
      writeFileSync(
        join(site, 'index.html'),
        '<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Lecture 12</title>' +
          '<link rel="stylesheet" href="dist/reveal.css"><link rel="stylesheet" href="dist/theme/white.css">' +
          `${slides['head.html']}</head><body><div class="reveal"><div class="slides">` +
          `${slides['slide-element.html']}${slides['slide-iframe.html']}</div></div>` +
          '<script src="dist/reveal.js"></script><script>Reveal.initialize({ hash: true });</script></body></html>\n',
      );
      return site;
    },
    pages: [['', 1]],
    async extra(page) {
      // The next slide: its frame loads (data-preload), and its two viewports are squares.
      await page.keyboard.press('ArrowRight');
      const frame = page.frameLocator('iframe');
      await expect(frame.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
      const sizes = await frame
        .locator('[data-shading] canvas')
        .evaluateAll((canvases) =>
          canvases.map((c) => [(c as HTMLElement).offsetWidth, (c as HTMLElement).offsetHeight]),
        );
      expect(sizes).toHaveLength(2);
      for (const [width = 0, height = 0] of sizes)
        expect(Math.abs(width - height), `a ${width} × ${height} viewport`).toBeLessThanOrEqual(2);
    },
  },
};

const ran: string[] = [];
const skipped: string[] = [];
test.afterAll(() => {
  console.log(`platforms run: ${ran.join(', ') || 'none'}${skipped.length ? `; skipped: ${skipped.join('; ')}` : ''}`);
});

for (const [name, platform] of Object.entries(PLATFORMS)) {
  for (const prefix of ['/', '/course/']) {
    test(`${name} at ${prefix}: the recipe builds and its figures show`, async ({ page }) => {
      const missing =
        platform.needs && !installed(platform.needs)
          ? `${platform.needs} is not installed (apt-get install ${name})`
          : '';
      if (missing) skipped.push(`${name} at ${prefix}: ${missing}`);
      test.skip(missing !== '', missing);
      const out = platform.build(prefix);
      const server = await serveSite(out, prefix);
      // This machine reaches no CDN: the themes' own files from one (fonts, highlight.js) are answered empty, highlight.js
      // with a stand-in that does nothing (the default MkDocs theme calls it). The figure's files are all local.
      const HLJS = 'window.hljs = new Proxy({}, { get: () => () => {} });';
      await page.route(
        (url) => url.hostname !== '127.0.0.1',
        (route) =>
          route.fulfill({
            status: 200,
            body: /highlight(\.min)?\.js$/.test(new URL(route.request().url()).pathname) ? HLJS : '',
          }),
      );
      const warnings: string[] = [];
      page.on('console', (message) => {
        if (/Multiple instances of Three\.js/.test(message.text())) warnings.push(message.text());
      });
      try {
        for (const [path, count] of platform.pages) {
          await page.goto(server.url + path);
          // The figures' roots: the elements' and the component's.
          const roots = page.locator('[data-shading-viewports]');
          await expect(roots, `${path}: the built page shows its figures`).toHaveCount(count);
          for (let i = 0; i < count; i++) await expect(roots.nth(i)).toHaveAttribute('data-ready', 'true');
          // In the elements (reveal.js repeats a slide's text in a hidden live region for screen readers, as it loaded).
          const elements = page.locator('shading-viewports');
          await expect(elements.filter({ hasText: 'If this note stays' })).toHaveCount(0);
          // The recipes' sentence inside the tag describes the figure; their no-script note does not.
          for (let i = 0; i < (await elements.count()); i++)
            await expect(elements.nth(i).getByRole('figure')).toHaveAccessibleDescription(
              /^Flat, Gouraud and Phong shading of a (gold teapot|jade sphere)(, side by side)?\.$/,
            );
          expectShaded(await pixelsOf(roots.first().locator('[data-shading="phong"] canvas')), `${name} ${path}`);
        }
        await platform.extra?.(page, server.url);
        expect(warnings, 'one three.js on the page').toEqual([]);
        ran.push(`${name} at ${prefix}`);
      } finally {
        await server.close();
      }
    });
  }
}
