// Browser tests of errand studio: the real page in headless Chromium, driven like a person
// would (clicks on the map, typing in the panels), against a running `errand serve`.
// Started by tests/e2e/run.sh, which provides STUDIO_URL and a throw-away copy of the world.
import assert from 'node:assert/strict';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { clickAt, launchBrowser, root, screenOf } from './browser.mjs';

const url = process.env.STUDIO_URL;
const profile = process.env.STUDIO_PROFILE ?? resolve(root, 'build/e2e-profile');
const screenshot = process.env.STUDIO_SCREENSHOT ? resolve(root, process.env.STUDIO_SCREENSHOT) : '';
const evaluationShot = process.env.STUDIO_EVALUATION_SCREENSHOT ? resolve(root, process.env.STUDIO_EVALUATION_SCREENSHOT) : '';
const replayShot = process.env.STUDIO_REPLAY_SCREENSHOT ? resolve(root, process.env.STUDIO_REPLAY_SCREENSHOT) : '';
if (!url) {
  console.error('studio e2e: set STUDIO_URL (tests/e2e/run.sh does)');
  process.exit(2);
}

const context = await launchBrowser(profile, { width: 1600, height: 980 });

const consoleErrors = [];

async function openStudio() {
  const page = await context.newPage();
  page.on('pageerror', (error) => consoleErrors.push(`${error.message}`));
  page.on('console', (message) => { if (message.type() === 'error') consoleErrors.push(message.text()); });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  return page;
}

// A free square of the map frame beside the rooms, where a new room overlaps nothing.
async function emptySpot(page, side) {
  return page.evaluate((size) => {
    const { layers } = window.studio.editor;
    const xs = layers.rooms.flatMap((r) => r.outline.map((p) => p.x));
    const ys = layers.rooms.flatMap((r) => r.outline.map((p) => p.y));
    const minY = ys.length ? Math.min(...ys) : 0;
    const maxX = xs.length ? Math.max(...xs) : 0;
    return { x: maxX + 0.5, y: minY, size };
  }, side);
}

async function drawRoom(page, corners) {
  await page.click('[data-tool="room"]');
  for (const corner of corners) await clickAt(page, corner);
  await clickAt(page, corners[0]);  // closing on the first corner finishes it
  await page.waitForSelector('#inspector input[name="name"]');
}

async function worldFromServer(page) {
  return page.evaluate(async () => (await fetch('/api/world')).json());
}

const tests = [];
const test = (name, body) => tests.push({ name, body });

// First, on the world as shipped: its picture is the README's screenshot.
test('runs a command and watches the robot finish it', async () => {
  const page = await openStudio();
  if (await page.isDisabled('#run-command')) throw new Error('commands are not available in this build');
  const command = await page.evaluate(() => {
    const { layers } = window.studio.editor;
    const location = layers.locations.find((l) => l.placeable && layers.objects.some((o) => o.placement.location === l.id));
    const object = location && layers.objects.find((o) => o.placement.location === location.id);
    if (object) return `go to the ${location.name}, take the ${object.name} and bring it to me`;
    return `go to the ${layers.rooms[layers.rooms.length - 1].name}`;
  });
  await page.fill('#command-text', command);
  await page.click('#parse-command');
  await page.waitForSelector('#frames .frame-list li');
  await page.click('#run-command');
  await page.waitForSelector('#plan li', { timeout: 20000 });
  await page.waitForFunction(() => window.studio.commands.robot !== null, null, { timeout: 30000 });
  await page.waitForFunction(() => ['finished', 'failed', 'cancelled'].includes(document.body.dataset.run), null, { timeout: 120000 });
  assert.equal(await page.evaluate(() => document.body.dataset.run), 'finished', await page.textContent('#run-status'));
  assert.ok(await page.locator('#event-log li').count() > 2, 'events were shown');
  assert.ok(await page.locator('#plan li[data-state="done"]').count() > 0, 'steps were marked done');
  if (screenshot) {
    mkdirSync(dirname(screenshot), { recursive: true });
    await page.evaluate(() => { window.studio.editor.select(null); window.studio.view.fit(window.studio.editor.layers); });
    await page.waitForTimeout(200);
    await page.screenshot({ path: screenshot });
    console.log(`studio e2e: wrote ${screenshot}`);
  }
  await page.close();
});

test('judges a run with the referee and shows its verdict', async () => {
  const page = await openStudio();
  if (await page.isDisabled('#run-command')) throw new Error('commands are not available in this build');
  const room = await page.evaluate(() => { const { rooms } = window.studio.editor.layers; return rooms[rooms.length - 1].name; });
  await page.fill('#command-text', `go to the ${room}`);
  await page.check('#judge-run');
  await page.selectOption('#run-faults', 'none');
  await page.click('#run-command');
  await page.waitForFunction(() => ['finished', 'failed', 'cancelled'].includes(document.body.dataset.run), null, { timeout: 120000 });
  assert.equal(await page.evaluate(() => document.body.dataset.run), 'finished', await page.textContent('#run-status'));
  await page.waitForSelector('#verdict:not([hidden])');
  assert.equal(await page.evaluate(() => document.body.dataset.verdict), 'solved', await page.textContent('#verdict'));
  const verdict = await page.textContent('#verdict');
  assert.ok(verdict.includes('Referee: solved') && verdict.includes('navigate') && verdict.includes('done'), verdict);
  assert.ok(verdict.includes("robot's own parse"), verdict);
  // An unjudged run claims no verdict.
  await page.uncheck('#judge-run');
  await page.click('#run-command');
  await page.waitForFunction(() => document.body.dataset.run === 'running' || document.body.dataset.run === 'finished', null, { timeout: 20000 });
  await page.waitForFunction(() => ['finished', 'failed', 'cancelled'].includes(document.body.dataset.run), null, { timeout: 120000 });
  assert.ok(await page.isHidden('#verdict'), 'no verdict without the referee');
  await page.close();
});

test('opens an evaluation run and replays a failed command on the map', async () => {
  const page = await openStudio();
  if (await page.isDisabled('#run-command')) throw new Error('commands are not available in this build');
  const room = await page.evaluate(() => { const { rooms } = window.studio.editor.layers; return rooms[rooms.length - 1].name; });
  const run = resolve(profile, 'run.jsonl');
  writeFileSync(run, [
    JSON.stringify({ id: 'dev-1', type: 'goToLoc', text: `go to the ${room}`, ok: false, reason: 'reported done, but the robot is not there' }),
    JSON.stringify({ id: 'dev-2', ok: true, reason: '' }),
    JSON.stringify({ id: 'dev-3', ok: false, reason: 'not understood' }),
    JSON.stringify({ id: 'dev-5', ok: false, trivial: true, reason: 'trivial: nothing to do' }),
    JSON.stringify({ summary: true, total: 3, ok: 1 }),
    '{"id": "dev-4", "ok": fa',
  ].join('\n'));
  await page.setInputFiles('#results-file', run);
  await page.waitForSelector('#results-list li');
  assert.equal(await page.locator('#results-list li').count(), 2);
  const summary = await page.textContent('#results-summary');
  assert.ok(summary.includes('2 of 3 commands failed') && summary.includes('line 6'), summary);
  assert.ok(await page.isDisabled('#results-list li[data-id="dev-3"] button'), 'a command without its text cannot be replayed');
  await page.click('#results-list li[data-id="dev-1"] button');
  assert.equal(await page.inputValue('#command-text'), `go to the ${room}`);
  await page.waitForFunction(() => window.studio.commands.robot !== null, null, { timeout: 30000 });
  await page.waitForFunction(() => ['finished', 'failed', 'cancelled'].includes(document.body.dataset.run), null, { timeout: 120000 });
  assert.equal(await page.evaluate(() => document.body.dataset.run), 'finished', await page.textContent('#run-status'));
  const trail = await page.evaluate(() => window.studio.commands.robot.trail.length);
  assert.ok(trail > 1, `the robot's path is drawn (${trail} points)`);
  await page.close();
});

test('evaluates a corpus with its progress shown, lists the failures and saves the run', async () => {
  const page = await openStudio();
  if (await page.isDisabled('#eval-start')) throw new Error('evaluations are not available in this build');
  const { rooms, last } = await page.evaluate(() => {
    const layer = window.studio.editor.layers.rooms;
    return { rooms: layer.map((r) => r.name), last: layer[layer.length - 1].name };
  });
  const other = rooms.find((r) => r !== last);
  // A search meant for another thing than the one said: the referee puts the meant one in the room.
  const search = await page.evaluate(() => {
    const { objects, locations, rooms: all } = window.studio.editor.layers;
    for (const said of objects) {
      const place = locations.find((l) => l.id === said.placement.location);
      const room = place && all.find((r) => r.id === place.room);
      const meant = objects.find((o) => o.name !== said.name && o.category !== said.category);
      if (room && meant) return { said: said.name, meant: meant.name, room: room.name };
    }
    return null;
  });
  assert.ok(search, 'the world has an object on a location in a room');
  const corpus = resolve(profile, 'mine.jsonl');
  writeFileSync(corpus, [
    JSON.stringify({ id: 'mine-1', type: 'goToLoc', text: `go to the ${last}`, expected: [{ task: 'navigate', to: last }] }),
    '',
    JSON.stringify({ id: 'mine-2', type: 'goToLoc', text: `go to the ${other}`, expected: [{ task: 'navigate', to: last }] }),
    JSON.stringify({ id: 'mine-3', type: 'refusal', text: 'cook dinner', ok: false }),
    JSON.stringify({ id: 'mine-4', text: 'fly to the moon' }),
    JSON.stringify({ id: 'mine-5', type: 'findObjInRoom', text: `find the ${search.said} in the ${search.room}`,
      expected: [{ task: 'find_object', object: search.meant, at: search.room }] }),
  ].join('\n'));
  await page.setInputFiles('#eval-corpus', corpus);
  await page.selectOption('#eval-faults', 'none');
  await page.click('#eval-start');
  await page.waitForFunction(() => ['finished', 'failed', 'cancelled'].includes(document.body.dataset.evaluation), null, { timeout: 120000 });
  const status = await page.textContent('#eval-status');
  assert.equal(await page.evaluate(() => document.body.dataset.evaluation), 'finished', status);
  assert.ok(status.includes('Evaluated mine.jsonl: 5 of 5 commands, 2 of 5 solved'), status);
  assert.equal(await page.evaluate(() => document.getElementById('eval-progress').value), 5);
  // The two failures are listed, each replayable; the solved line and the refusal asked back are not.
  const failed = await page.locator('#results-list li').evaluateAll((items) => items.map((i) => i.dataset.id));
  assert.deepEqual(failed.sort(), ['mine-2', 'mine-4', 'mine-5']);
  assert.ok((await page.textContent('#results-summary')).includes('3 of 5 commands failed'));
  // Saved as JSON lines that errand eval report reads: four records, then the summary.
  assert.ok(await page.isVisible('#eval-download'));
  const saved = await page.evaluate(async () => (await fetch(document.getElementById('eval-download').href)).text());
  const lines = saved.trim().split('\n').map((l) => JSON.parse(l));
  assert.equal(lines.length, 6);
  assert.equal(lines[5].summary, true);
  assert.equal(lines[5].ok, 2);
  assert.equal(lines[0].id, 'mine-1');
  assert.equal(lines[0].ok, true);

  // The failed search replayed in the scene its evaluation set: the same verdict, and the map
  // shows where the meant thing really was and where the robot looked.
  await page.click('#results-list li[data-id="mine-5"] button');
  await page.waitForFunction(() => document.body.dataset.run === 'running' || document.body.dataset.run === 'finished', null, { timeout: 20000 });
  await page.waitForFunction(() => ['finished', 'failed', 'cancelled'].includes(document.body.dataset.run), null, { timeout: 120000 });
  assert.equal(await page.evaluate(() => document.body.dataset.verdict), 'failed', await page.textContent('#verdict'));
  const verdict = await page.textContent('#verdict');
  assert.ok(verdict.includes(`(${lines[4].cause})`), `${verdict} (the evaluation said ${lines[4].cause})`);
  assert.ok(verdict.includes('the expected frames'), verdict);
  const shown = await page.evaluate(() => window.studio.commands.refereeScene);
  assert.ok(shown.truth.some((t) => t.name === search.meant && t.before), JSON.stringify(shown.truth));
  assert.ok(shown.looked.length > 0 && shown.looked.every((l) => l.task === 'find_object'), JSON.stringify(shown.looked));
  if (replayShot) await page.screenshot({ path: replayShot });

  // A long corpus shows its progress as it goes and stops when told, keeping what it did.
  const dev = resolve(root, 'data/corpora/gpsr-incheon2026-dev.jsonl');
  await page.setInputFiles('#eval-corpus', dev);
  await page.selectOption('#eval-faults', 'rough');  // failures come early: something to list
  await page.click('#eval-start');
  await page.waitForFunction(() => /Evaluating gpsr-incheon2026-dev\.jsonl: [1-9]\d*\/1964 .* ETA /.test(document.getElementById('eval-status').textContent),
    null, { timeout: 60000 });
  assert.ok(await page.evaluate(() => document.getElementById('eval-progress').value > 0));
  if (evaluationShot) {
    await page.waitForFunction(() => document.querySelectorAll('#results-list li').length >= 3, null, { timeout: 60000 });
    await page.locator('#results-panel').screenshot({ path: evaluationShot });
  }
  await page.click('#eval-stop');
  await page.waitForFunction(() => document.body.dataset.evaluation === 'cancelled', null, { timeout: 60000 });
  const stopped = await page.textContent('#eval-status');
  const done = Number(/: (\d+) of 1964 commands/.exec(stopped)?.[1]);
  assert.ok(done > 0 && done < 1964, stopped);
  await page.close();
});

test('draws a room, names it, saves, and a reload shows it', async () => {
  const page = await openStudio();
  const before = await page.evaluate(() => window.studio.editor.revision);
  const spot = await emptySpot(page, 2);
  // Zoom out so the new room's spot is on screen.
  await page.click('#zoom-out');
  await page.click('#zoom-out');
  await page.evaluate((s) => { window.studio.view.center = { x: s.x + 1, y: s.y + 1 }; }, spot);
  const corners = [{ x: spot.x, y: spot.y }, { x: spot.x + 2, y: spot.y }, { x: spot.x + 2, y: spot.y + 1.5 }, { x: spot.x, y: spot.y + 1.5 }];
  await drawRoom(page, corners);
  await page.fill('#inspector input[name="name"]', 'e2e studio');
  await page.press('#inspector input[name="name"]', 'Enter');
  await page.selectOption('#inspector select[name="category"]', 'office');
  await page.waitForFunction(() => document.body.dataset.dirty === 'true');
  await page.click('#save');
  await page.waitForFunction((r) => window.studio.editor.revision === r + 1 && !window.studio.editor.dirty, before);

  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  const room = await page.evaluate(() => window.studio.editor.layers.rooms.find((r) => r.name === 'e2e studio'));
  assert.ok(room, 'the saved room is there after a reload');
  assert.equal(room.category, 'office');
  assert.equal(room.outline.length, 4);
  for (let i = 0; i < 4; i++) {
    assert.ok(Math.abs(room.outline[i].x - corners[i].x) < 0.15 && Math.abs(room.outline[i].y - corners[i].y) < 0.15,
      `corner ${i} is where it was clicked`);
  }
  const saved = await worldFromServer(page);
  assert.equal(saved.revision, before + 1);
  assert.ok(saved.rooms.some((r) => r.name === 'e2e studio'));
  // Selecting it on the map shows it in the inspector.
  await clickAt(page, { x: spot.x + 1, y: spot.y + 0.75 });
  await page.waitForFunction(() => window.studio.editor.selection?.kind === 'room');
  assert.equal(await page.inputValue('#inspector input[name="name"]'), 'e2e studio');
  await page.close();
});

test('validation messages appear on the entity they concern, and undo takes the edit back', async () => {
  const page = await openStudio();
  const rooms = await page.evaluate(() => window.studio.editor.layers.rooms.length);
  // A room drawn across existing rooms overlaps them.
  const across = await page.evaluate(() => {
    const room = window.studio.editor.layers.rooms[0];
    const xs = room.outline.map((p) => p.x), ys = room.outline.map((p) => p.y);
    const cx = (Math.min(...xs) + Math.max(...xs)) / 2, cy = (Math.min(...ys) + Math.max(...ys)) / 2;
    return [{ x: cx - 0.4, y: cy - 0.4 }, { x: cx + 0.4, y: cy - 0.4 }, { x: cx + 0.4, y: cy + 0.4 }, { x: cx - 0.4, y: cy + 0.4 }];
  });
  await drawRoom(page, across);
  const id = await page.evaluate(() => window.studio.editor.selection.id);
  await page.waitForSelector('#inspector .diagnostics li.error', { timeout: 10000 });
  const message = await page.textContent('#inspector .diagnostics');
  assert.match(message, /overlap/i);
  assert.ok(await page.locator('#problems li', { hasText: id }).count() > 0, 'the problems list names the room');
  // Saving is refused and says why.
  await page.click('#save');
  await page.waitForSelector('#banner[data-kind="error"]');
  assert.match(await page.textContent('#banner'), /not saved/i);
  await page.click('#undo');
  assert.equal(await page.evaluate(() => window.studio.editor.layers.rooms.length), rooms);
  await page.waitForFunction(() => !document.querySelector('#inspector .diagnostics li.error'));
  await page.close();
});

test('adds, moves and deletes a location, an object and a person', async () => {
  const page = await openStudio();
  const spot = await page.evaluate(() => {
    const room = window.studio.editor.layers.rooms[0];
    const xs = room.outline.map((p) => p.x), ys = room.outline.map((p) => p.y);
    return { x: (Math.min(...xs) + Math.max(...xs)) / 2, y: (Math.min(...ys) + Math.max(...ys)) / 2 };
  });
  await page.evaluate((s) => { window.studio.view.center = s; window.studio.view.scale = 80; }, spot);
  const count = () => page.evaluate(() => {
    const l = window.studio.editor.layers;
    return { locations: l.locations.length, objects: l.objects.length, people: l.people.length };
  });
  const start = await count();
  await page.click('[data-tool="location"]');
  await clickAt(page, spot);
  await page.fill('#inspector input[name="name"]', 'e2e shelf');
  await page.press('#inspector input[name="name"]', 'Enter');
  await page.click('[data-tool="object"]');
  await clickAt(page, spot);
  const object = await page.evaluate(() => window.studio.editor.layers.objects.at(-1));
  assert.ok(object.placement.location.startsWith('location_'), 'an object added on a location stands on it');
  await page.click('[data-tool="person"]');
  await clickAt(page, { x: spot.x + 1.2, y: spot.y });
  const person = await page.evaluate(() => window.studio.editor.layers.people.at(-1).id);
  assert.deepEqual(await count(), { locations: start.locations + 1, objects: start.objects + 1, people: start.people + 1 });

  // Drag the person half a metre to the right.
  const from = await screenOf(page, { x: spot.x + 1.2, y: spot.y });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 20, from.y, { steps: 4 });
  await page.mouse.move(from.x + 40, from.y, { steps: 4 });
  await page.mouse.up();
  const moved = await page.evaluate((id) => window.studio.editor.layers.people.find((p) => p.id === id).position, person);
  assert.ok(Math.abs(moved.x - (spot.x + 1.7)) < 0.05, `the person moved to x=${moved.x}`);

  await page.click('#inspector [data-action="delete"]');
  assert.equal((await count()).people, start.people);
  await page.click('#undo');
  assert.equal((await count()).people, start.people + 1);
  await page.close();
});

test('two tabs: a stale save is refused with a clear message and loses nothing', async () => {
  const first = await openStudio();
  const second = await openStudio();
  const rename = async (page, name) => {
    await page.evaluate(() => window.studio.interaction.focus({ kind: 'room', id: window.studio.editor.layers.rooms[0].id }));
    await page.fill('#inspector input[name="name"]', name);
    await page.press('#inspector input[name="name"]', 'Enter');
  };
  await rename(first, 'first tab name');
  await first.click('#save');
  await first.waitForFunction(() => !window.studio.editor.dirty);
  await rename(second, 'second tab name');
  await second.click('#save');
  await second.waitForSelector('#banner[data-kind="warning"]');
  const banner = await second.textContent('#banner');
  assert.match(banner, /saved by someone else/);
  assert.match(banner, /reload/i);
  assert.equal(await second.evaluate(() => window.studio.editor.dirty), true, 'the refused edit is still in the tab');
  const saved = await worldFromServer(second);
  assert.equal(saved.rooms[0].name, 'first tab name');
  await second.click('#banner button');
  await second.waitForFunction(() => !window.studio.editor.dirty);
  assert.equal(await second.evaluate(() => window.studio.editor.layers.rooms[0].name), 'first tab name');
  await first.close();
  await second.close();
});

test('the page raised no script errors', async () => {
  assert.deepEqual(consoleErrors.filter((e) => !/status of 40[49]|status of 422/.test(e)), []);
});

let passed = 0, failed = 0;
for (const { name, body } of tests) {
  try {
    await body();
    passed++;
    console.log(`ok - ${name}`);
  } catch (error) {
    failed++;
    console.log(`not ok - ${name}\n  ${String(error?.stack ?? error).split('\n').join('\n  ')}`);
  }
}
await context.close();
rmSync(profile, { recursive: true, force: true });
console.log(`e2e: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
