// Proves that bad input never breaks the page: a broken or unreachable mesh and a bad prop each show a message in the
// instance's own alert box and reach onError, while the other instances on the page keep rendering.
// The message texts of every mesh error code are checked by the unit tests, not here.
import {
  canvasOf,
  expect,
  expectShaded,
  harnessEvents,
  openHarness,
  pixelsOf,
  renderInstances,
  test,
  waitReady,
} from './support';

const good = (id: string) => ({
  id,
  geometry: 'sphere' as const,
  width: 900,
  props: { controls: false, antialias: false },
});

test('a broken mesh shows its message and fires onError; the good instances keep rendering', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    good('good1'),
    { id: 'bad', width: 900, props: { mesh: '/broken/truncated.json', controls: false } },
    good('good2'),
  ]);
  await waitReady(page, 'good1');
  await waitReady(page, 'good2');
  const alert = page.locator('#bad [role="alert"]');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText(/JSON|truncated|parse/i);
  await expect(page.locator('#bad [data-shading-viewports]')).toHaveAttribute('data-ready', 'false');
  const events = (await harnessEvents(page)).filter((e) => e.id === 'bad');
  expect(events.map((e) => e.type)).toEqual(['error']);
  expect(events[0]!.code).toBe('MESH_PARSE');
  await expect(alert).toHaveText(events[0]!.message!);
  for (const id of ['good1', 'good2'])
    for (const m of ['flat', 'gouraud', 'phong']) expectShaded(await pixelsOf(canvasOf(page, id, m)), `${id} ${m}`);
  await expect(page.locator('#good1 [role="alert"]')).toHaveCount(0);
});

test('an index out of range names the index and the vertex count', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'bad', width: 900, props: { mesh: '/broken/index-out-of-range.json' } }]);
  await expect(page.locator('#bad [role="alert"]')).toContainText('indices[2] = 7 but the mesh has 3 vertices');
  const [event] = await harnessEvents(page);
  expect(event?.code).toBe('MESH_INDEX_RANGE');
});

test('an unreachable mesh URL says so', async ({ page, allowConsoleErrors }) => {
  allowConsoleErrors(/Failed to load resource.*404/);
  await openHarness(page);
  await renderInstances(page, [{ id: 'bad', width: 900, props: { mesh: '/no/such/mesh.json' } }]);
  await expect(page.locator('#bad [role="alert"]')).toContainText('/no/such/mesh.json');
  expect((await harnessEvents(page))[0]?.code).toBe('MESH_FETCH');
});

test('bad props show a message and the valid viewports still render', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    { ...good('a'), props: { controls: false, models: ['flat', 'toon', 'phong'], material: 'unobtainium' } },
  ]);
  await waitReady(page, 'a');
  const alert = page.locator('#a [role="alert"]');
  await expect(alert).toContainText('unknown shading model "toon"');
  await expect(alert).toContainText('material "unobtainium" is not a preset');
  await expect(page.locator('#a [data-shading]')).toHaveCount(2);
  for (const m of ['flat', 'phong']) expectShaded(await pixelsOf(canvasOf(page, 'a', m)), m);
  const [event] = (await harnessEvents(page)).filter((e) => e.type === 'error');
  expect(event?.code).toBe('PROP_INVALID');

  // Fixing the prop clears the message.
  await renderInstances(page, [
    { ...good('a'), props: { controls: false, models: ['flat', 'phong'], material: 'gold' } },
  ]);
  await expect(alert).toHaveCount(0);
});
