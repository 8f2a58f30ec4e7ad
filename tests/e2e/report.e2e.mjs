// Browser tests of errand's evaluation reports: each HTML file errand wrote, opened from disk in
// headless Chromium as a person would double-click it. Started by tests/e2e/report.sh, which
// writes the reports into REPORT_DIR.
import assert from 'node:assert/strict';
import { existsSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchBrowser } from './browser.mjs';
const dir = process.env.REPORT_DIR;
if (!dir) {
  console.error('report e2e: set REPORT_DIR (tests/e2e/report.sh does)');
  process.exit(2);
}
const profile = process.env.REPORT_PROFILE ?? resolve(dir, 'profile');
const context = await launchBrowser(profile, { width: 1400, height: 1000 });

const problems = [];
async function open(name) {
  const page = await context.newPage();
  page.on('pageerror', (error) => problems.push(`${name}: ${error.message}`));
  page.on('console', (message) => { if (message.type() === 'error') problems.push(`${name}: ${message.text()}`); });
  // A report loads nothing: every request but the file itself is a failure.
  page.on('request', (request) => {
    if (!request.url().startsWith('file:') && !request.url().startsWith('data:')) problems.push(`${name}: fetched ${request.url()}`);
  });
  const started = Date.now();
  await page.goto(pathToFileURL(resolve(dir, name)).href);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  return { page, ms: Date.now() - started };
}

// How many pixels each chart of the page has painted (a blank canvas has none).
async function chartPixels(page) {
  return page.$$eval('.chart canvas', (canvases) => canvases.map((canvas) => {
    const { width, height } = canvas;
    const data = canvas.getContext('2d').getImageData(0, 0, width, height).data;
    let painted = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) painted += 1;
    return { chart: canvas.parentElement.dataset.chart, painted };
  }));
}

async function assertChartsDrawn(page, names) {
  const charts = await chartPixels(page);
  for (const name of names) {
    const chart = charts.find((c) => c.chart === name);
    assert.ok(chart, `no chart ${name} (charts: ${charts.map((c) => c.chart).join(', ')})`);
    assert.ok(chart.painted > 500, `chart ${name} is blank (${chart.painted} pixels)`);
  }
}

const model = (page) => page.evaluate(() => JSON.parse(document.getElementById('errand-report-data').textContent));

const tests = [];
const test = (name, body) => tests.push({ name, body });

test('an eval run report draws its charts and lists every failing command with its reason', async () => {
  const { page } = await open('run.html');
  const data = await model(page);
  assert.equal(data.kind, 'eval run');
  await assertChartsDrawn(page, ['by-type', 'sim-time', ...(data.failures.length ? ['reasons'] : [])]);
  assert.ok(data.failures.length > 0, 'the run with faults has failing commands');
  assert.ok((await page.locator('#failures h2').innerText()).includes(`(${data.failures.length})`));
  assert.equal(await page.locator('#failures details.failure').count(), Math.min(200, data.failures.length));
  // A reason links to its failing commands: only those stay listed.
  const reason = data.reasons[0];
  await page.locator(`#reasons a[data-reason="${reason.reason.replace(/"/g, '\\"')}"]`).click();
  assert.equal(await page.locator('#failures details.failure').count(), Math.min(200, reason.count));
  const ids = await page.locator('#failures details.failure').evaluateAll((nodes) => nodes.map((n) => n.dataset.id));
  assert.deepEqual(ids, reason.failures.slice(0, 200).map((index) => data.failures[index].id));
  // Opening a failing command shows its command text and what the referee said.
  const first = page.locator('#failures details.failure').first();
  await first.locator('summary').click();
  const text = await first.innerText();
  const failure = data.failures[reason.failures[0]];
  assert.ok(text.includes(failure.id), text);
  assert.ok(text.includes(failure.reason || failure.class), text);
  if (process.env.REPORT_SCREENSHOTS) {
    await page.evaluate(() => window.scrollTo(0, 0));
    const height = await page.evaluate(() => document.body.scrollHeight);
    await page.screenshot({ path: resolve(root, 'docs/images/report.png'), fullPage: true,
      clip: { x: 0, y: 0, width: 1400, height: Math.min(height, 2600) } });
  }
  await page.close();
});

test('a comparison shows both runs per type and what got better and worse, command by command', async () => {
  const { page } = await open('compare.html');
  const data = await model(page);
  assert.equal(data.kind, 'compare');
  await assertChartsDrawn(page, ['by-type']);
  assert.equal(await page.locator('#worse-table tbody tr').count(), data.worse.length);
  assert.equal(await page.locator('#better-table tbody tr').count(), data.better.length);
  assert.ok(data.worse.length + data.better.length > 0, 'the two runs differ somewhere');
  if (data.worse.length > 0) {
    assert.ok((await page.locator('#worse-table').innerText()).includes(data.worse[0].id));
  }
  if (process.env.REPORT_SCREENSHOTS) {
    const height = await page.evaluate(() => document.body.scrollHeight);
    await page.screenshot({ path: resolve(root, 'docs/images/report-compare.png'), fullPage: true,
      clip: { x: 0, y: 0, width: 1400, height: Math.min(height, 2200) } });
  }
  await page.close();
});

test('an eval gpsr report draws the score distribution, the items per test and where points were lost', async () => {
  for (const file of ['gpsr.html', 'gpsr-direct.html']) {
    const { page } = await open(file);
    await assertChartsDrawn(page, ['distribution', 'items', 'lost']);
    assert.equal(await page.locator('#tests tbody tr').count(), 30);
    const header = await page.locator('#tests thead').innerText();
    for (const item of ['understand', 'plan', 'solve', 'bypass']) assert.ok(header.includes(item), header);
    const rows = await page.locator('#tests tbody').innerText();
    assert.ok(rows.includes('speech recognition bypassed'), 'each test says why it lost points');
    assert.ok(rows.includes('interleaved: 1.1 '), 'the interleaved order is shown');
    assert.ok(!rows.includes('{"id"'), 'commands are shown as their texts');
    const lost = await page.locator('#lost-table').innerText();
    assert.ok(lost.includes('interleave') && lost.includes('bypass'), lost);
    await page.close();
  }
});

test('an eval listen report draws WER and frame accuracy per voice and noise level', async () => {
  const { page } = await open('listen.html');
  await assertChartsDrawn(page, ['voices']);
  const voices = await page.locator('#voices').innerText();
  assert.ok(voices.includes('-45 dB'));
  assert.ok(voices.includes('3 of 4'), voices);
  assert.ok(voices.includes('frames right of those to serve') && voices.includes('62.5'), voices);
  assert.ok(await page.locator('#failures details.failure').count() > 0);
  // A failing command shows how sure the recogniser was of each word and how the shapes fitted.
  const failure = page.locator('#failures details.failure').first();
  await failure.locator('summary').click();
  const details = await failure.innerText();
  assert.ok(details.includes('jane 0.42'), details);
  assert.ok(details.includes('shapes misfit 16.4 per frame'), details);
  await page.close();
});

test('a run cut short says so and shows the commands before the cut', async () => {
  const { page } = await open('cut.html');
  const notes = await page.locator('#notes').innerText();
  assert.ok(notes.includes('cut short'), notes);
  assert.ok(notes.includes('no summary line'), notes);
  await assertChartsDrawn(page, ['by-type']);
  await page.close();
});

if (existsSync(resolve(dir, 'big.html'))) {
  test('figures: a report of 10 000 commands', async () => {
    const times = [];
    const ready = [];
    const draws = [];
    for (let i = 0; i < 5; i += 1) {
      const { page, ms } = await open('big.html');
      times.push(ms);
      ready.push(Number(await page.evaluate(() => document.body.dataset.readyAt)));
      draws.push(Number(await page.evaluate(() => document.body.dataset.drawMs)));
      await page.close();
    }
    const median = (list) => [...list].sort((a, b) => a - b)[2];
    const megabytes = statSync(resolve(dir, 'big.html')).size / 1e6;
    console.log(`report of 10 000 commands: ${megabytes.toFixed(2)} MB; drawn ${median(ready)} ms after navigation starts `
      + `(median of 5: ${ready.join(', ')} ms; drawing ${median(draws)} ms of it); ${median(times)} ms with opening the tab `
      + `(${times.join(', ')} ms)`);
  });
}

let passed = 0;
let failed = 0;
for (const { name, body } of tests) {
  try {
    await body();
    passed += 1;
    console.log(`ok   ${name}`);
  } catch (error) {
    failed += 1;
    console.log(`FAIL ${name}\n     ${error.stack ?? error}`);
  }
}
if (problems.length > 0) {
  failed += 1;
  console.log(`FAIL the pages had errors or fetched something:\n     ${problems.join('\n     ')}`);
}
await context.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
