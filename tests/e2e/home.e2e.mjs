// Browser test of a new home in errand studio, the way docs/your-own-home.md walks it: a world
// made from a recorded map (rooms proposed by the segmentation) with the arena's rooms, furniture
// and objects waiting unplaced. In the page: split and merge a proposal, drag the arena's kitchen
// onto its room, accept the rest, drag a table and a cup onto the map, paint a wall, save; notice
// an edit made outside; then `errand run "bring me the cup from the table"` on the saved folder.
// Started by tests/e2e/home.sh (through run.sh), which provides STUDIO_URL, STUDIO_WORLD_DIR and ERRAND.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { clickAt, launchBrowser, root, screenOf } from './browser.mjs';

const url = process.env.STUDIO_URL;
const worldDir = process.env.STUDIO_WORLD_DIR;
const errand = process.env.ERRAND;
const profile = process.env.STUDIO_PROFILE ?? resolve(root, 'build/e2e-home-profile');
const shots = process.env.HOME_SCREENSHOTS ? resolve(root, process.env.HOME_SCREENSHOTS) : '';
if (!url || !worldDir || !errand) {
  console.error('home e2e: set STUDIO_URL, STUDIO_WORLD_DIR and ERRAND (tests/e2e/home.sh does)');
  process.exit(2);
}

const context = await launchBrowser(profile, { width: 1600, height: 980 });
const consoleErrors = [];

// Drags an entry of the unplaced list onto a point of the map (HTML5 drag and drop).
async function dragUnplaced(page, id, point) {
  const box = await page.locator('#map').boundingBox();
  const s = await screenOf(page, point);
  await page.dragAndDrop(`#unplaced-list li[data-id="${id}"]`, '#map', { targetPosition: { x: s.x - box.x, y: s.y - box.y } });
}

const layers = (page) => page.evaluate(() => window.studio.editor.layers);
const rooms = async (page) => (await layers(page)).rooms;

async function shot(page, name) {
  if (!shots) return;
  mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: join(shots, name) });
  console.log(`home e2e: wrote ${join(shots, name)}`);
}

let passed = 0, failed = 0;
async function step(name, body) {
  try {
    await body();
    passed++;
    console.log(`ok - ${name}`);
  } catch (error) {
    failed++;
    console.log(`not ok - ${name}\n  ${String(error?.stack ?? error).split('\n').join('\n  ')}`);
    throw error;
  }
}

const started = Date.now();
const page = await context.newPage();
page.on('pageerror', (error) => consoleErrors.push(`${error.message}`));
page.on('console', (message) => { if (message.type() === 'error') consoleErrors.push(message.text()); });

try {
  await step('opens a world made from a map: proposed rooms, and the arena\'s entities unplaced', async () => {
    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
    const proposed = (await rooms(page)).filter((r) => r.proposed);
    assert.ok(proposed.length >= 3 && proposed.length <= 10, `3 to 10 proposed rooms, got ${proposed.length}`);
    await page.waitForSelector('#home-panel:not([hidden])');
    assert.ok(await page.isVisible('#unplaced-list li[data-id="kitchen"]'), 'the arena\'s kitchen waits in the list');
    assert.ok(await page.isVisible('#accept-all'));
    await shot(page, 'home-proposed.png');
  });

  // room_1 is the big wing in the middle of the small house (x from -2.4 to 4.8 m).
  const kitchenSpot = { x: 1.0, y: 0.0 };
  const tableSpot = { x: 1.0, y: 1.5 };  // free floor in the middle wing, clear of the room's label

  await step('splits a proposed room along a line and merges it back', async () => {
    const before = await layers(page);
    const area = (outline) => Math.abs(outline.reduce((sum, p, i) => {
      const q = outline[(i + 1) % outline.length];
      return sum + p.x * q.y - q.x * p.y;
    }, 0)) / 2;
    const room1Area = area(before.rooms.find((r) => r.id === 'room_1').outline);
    await clickAt(page, kitchenSpot);
    await page.waitForFunction(() => window.studio.editor.selection?.id === 'room_1');
    await page.click('#inspector [data-action="split"]');
    await clickAt(page, { x: 1.5, y: -1 });
    await clickAt(page, { x: 1.5, y: 1 });
    await page.waitForFunction((n) => window.studio.editor.layers.rooms.length === n + 1, before.rooms.length);
    const split = await layers(page);
    const fresh = split.rooms.find((r) => !before.rooms.some((b) => b.id === r.id));
    assert.ok(fresh, 'a new room for the other part');
    const parts = area(fresh.outline) + area(split.rooms.find((r) => r.id === 'room_1').outline);
    assert.ok(Math.abs(parts - room1Area) < 0.05, `the parts cover the room: ${parts} m2 of ${room1Area} m2`);
    assert.ok(split.doors.some((d) => [d.room_a, d.room_b].includes(fresh.id) && [d.room_a, d.room_b].includes('room_1')),
      'an open door where the cut was');
    // The doors to the other wings went with the part on their side.
    for (const door of before.doors) {
      const now = split.doors.find((d) => d.id === door.id);
      assert.ok(now && [now.room_a, now.room_b].every((r) => split.rooms.some((room) => room.id === r)), `${door.id} joins rooms that exist`);
    }
    // Merge the new part back from its own panel: the larger of two proposals keeps its identity.
    await page.selectOption('#inspector select[name="merge-with"]', 'room_1');
    await page.click('#inspector [data-action="merge"]');
    await page.waitForFunction((n) => window.studio.editor.layers.rooms.length === n, before.rooms.length);
    const merged = await layers(page);
    assert.deepEqual(merged.rooms.map((r) => r.id).sort(), before.rooms.map((r) => r.id).sort(), 'room_1 is back, the new id gone');
    assert.ok(Math.abs(area(merged.rooms.find((r) => r.id === 'room_1').outline) - room1Area) < 0.05, 'with its whole area');
    assert.deepEqual(merged.doors.map((d) => [d.id, d.room_a, d.room_b]), before.doors.map((d) => [d.id, d.room_a, d.room_b]),
      'the doors as they were, the cut\'s door gone');
  });

  await step('drags the arena\'s kitchen onto its room, and accepts the other proposals', async () => {
    await dragUnplaced(page, 'kitchen', kitchenSpot);
    await page.waitForFunction(() => window.studio.editor.layers.rooms.some((r) => r.id === 'kitchen'));
    const kitchen = (await rooms(page)).find((r) => r.id === 'kitchen');
    assert.equal(kitchen.category, 'kitchen');
    assert.ok(!kitchen.proposed, 'naming it accepted it');
    assert.ok(!(await rooms(page)).some((r) => r.id === 'room_1'), 'room_1 became the kitchen');
    assert.ok((await layers(page)).doors.every((d) => d.room_a !== 'room_1' && d.room_b !== 'room_1'), 'its doors follow');
    // A room already named is not renamed by a drop.
    await dragUnplaced(page, 'bedroom', kitchenSpot);
    assert.ok(!(await rooms(page)).some((r) => r.id === 'bedroom'), 'the kitchen stays the kitchen');
    assert.match(await page.textContent('#coordinates'), /named already/);
    assert.ok(!(await page.isVisible('#unplaced-list li[data-id="kitchen"]')), 'placed, so no longer listed');
    await page.click('#accept-all');
    assert.ok((await rooms(page)).every((r) => !r.proposed));
  });

  await step('furniture placed in a room suggests what kind of room it is', async () => {
    await dragUnplaced(page, 'sofa', { x: -6, y: -3 });
    await page.waitForFunction(() => window.studio.editor.layers.locations.some((l) => l.id === 'sofa'));
    assert.equal((await layers(page)).locations.find((l) => l.id === 'sofa').room, 'room_2');
    await clickAt(page, { x: -4, y: 1.5 });
    await page.waitForFunction(() => window.studio.editor.selection?.id === 'room_2');
    await page.waitForSelector('#inspector [data-action="use-suggestion"]', { timeout: 5000 });
    assert.match(await page.textContent('#inspector .suggestion'), /sofa.*living room/);
    await shot(page, 'home-suggestion.png');
    await page.click('#inspector [data-action="use-suggestion"]');
    assert.equal((await rooms(page)).find((r) => r.id === 'room_2').category, 'living_room');
  });

  await step('drags a table and a cup onto the map', async () => {
    await dragUnplaced(page, 'dinner_table', tableSpot);
    await page.waitForFunction(() => window.studio.editor.layers.locations.some((l) => l.id === 'dinner_table'));
    // People will say "the table": the name says so.
    await page.fill('#inspector input[name="name"]', 'table');
    await page.press('#inspector input[name="name"]', 'Enter');
    await dragUnplaced(page, 'cup', tableSpot);
    await page.waitForFunction(() => window.studio.editor.layers.objects.some((o) => o.id === 'cup'));
    const now = await layers(page);
    const table = now.locations.find((l) => l.id === 'dinner_table');
    assert.equal(table.room, 'kitchen', 'the table stands in the kitchen');
    assert.equal(table.name, 'table');
    assert.equal(now.objects.find((o) => o.id === 'cup').placement.location, 'dinner_table', 'the cup is on the table');
    // The picture: the kitchen up close, the cup selected, the panel from its top.
    await page.evaluate(() => {
      const { view, editor } = window.studio;
      view.scale = 110;
      view.center = { x: 1.5, y: 0.0 };
      editor.select({ kind: 'object', id: 'cup' });
      document.querySelector('.sidebar').scrollTop = 0;
    });
    await shot(page, 'home-placed.png');
  });

  let mapBefore = '';
  await step('paints a wall on the occupancy grid', async () => {
    mapBefore = readFileSync(join(worldDir, 'map.pgm'), 'latin1');
    await page.click('[data-tool="paint-wall"]');
    const from = await screenOf(page, { x: 3.0, y: -2.0 });
    const to = await screenOf(page, { x: 3.0, y: -1.0 });
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(from.x, from.y + ((to.y - from.y) * i) / 10);
    await page.mouse.up();
    const edits = (await layers(page)).grid_edits;
    assert.equal(edits.length, 1);
    assert.ok(edits[0].cells.length / 2 >= 20, `a stroke of cells, got ${edits[0].cells.length / 2}`);
    await shot(page, 'home-paint.png');
    await page.click('[data-tool="select"]');
  });

  await step('saves: the folder holds the kitchen, the table, the cup and the painted wall', async () => {
    await page.waitForFunction(() => !document.querySelector('#save').disabled);
    const revision = await page.evaluate(() => window.studio.editor.revision);
    await page.click('#save');
    await page.waitForFunction((r) => window.studio.editor.revision === r + 1 || document.querySelector('#banner').dataset.kind === 'error', revision);
    assert.equal(await page.evaluate(() => window.studio.editor.revision), revision + 1,
      `saved: ${await page.textContent('#banner')} ${JSON.stringify(await page.evaluate(() => window.studio.editor.diagnostics.filter((d) => d.severity === 'error')))}`);
    const semantic = readFileSync(join(worldDir, 'semantic.yaml'), 'utf8');
    assert.match(semantic, /id: kitchen\n\s+name: kitchen\n\s+category: kitchen\n\s+outline/);
    assert.match(semantic, /id: cup[\s\S]*on: dinner_table/);
    assert.notEqual(readFileSync(join(worldDir, 'map.pgm'), 'latin1'), mapBefore, 'the wall is in the map image');
  });

  await step('an edit made outside the studio is noticed and offered for reload', async () => {
    const file = join(worldDir, 'semantic.yaml');
    writeFileSync(file, readFileSync(file, 'utf8').replace('name: room 2', 'name: bedroom wing'));
    await page.waitForSelector('#banner[data-kind="warning"]:has-text("changed outside")', { timeout: 8000 });
    await shot(page, 'home-outside-edit.png');
    await page.click('#banner button:has-text("Reload")');
    await page.waitForFunction(() => window.studio.editor.layers.rooms.some((r) => r.name === 'bedroom wing'));
  });

  await step('errand run carries out "bring me the cup from the table" on the saved world', async () => {
    const out = execFileSync(errand, ['run', '--world', worldDir, 'bring me the cup from the table'], { encoding: 'utf8' });
    assert.match(out, /I did everything you asked/);
    console.log(`home e2e: from the map to the first command in ${((Date.now() - started) / 1000).toFixed(1)} s`);
  });

  await step('the page raised no script errors', async () => {
    assert.deepEqual(consoleErrors.filter((e) => !/status of 40[49]|status of 422/.test(e)), []);
  });
} catch {
  // Reported by step(); the rest depends on it.
}
await context.close();
rmSync(profile, { recursive: true, force: true });
console.log(`home e2e: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
