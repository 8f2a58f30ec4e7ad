// What errand's browser tests share: headless Chromium through playwright-core (the flags the
// developers' guide gives), in a fresh profile, and the map's coordinates on the page.
import { mkdirSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const { chromium } = createRequire(resolve(root, 'web/package.json'))('playwright-core');

// A persistent context in `profile`, emptied first; `viewport` as {width, height}.
export async function launchBrowser(profile, viewport) {
  rmSync(profile, { recursive: true, force: true });
  mkdirSync(profile, { recursive: true });
  return chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
    viewport,
    deviceScaleFactor: 1,
  });
}

// The screen position (page pixels) of a point of the studio's map frame.
export async function screenOf(page, point) {
  const box = await page.locator('#map').boundingBox();
  const at = await page.evaluate((p) => window.studio.view.toScreen(p), point);
  return { x: box.x + at.x, y: box.y + at.y };
}

export async function clickAt(page, point) {
  const s = await screenOf(page, point);
  await page.mouse.click(s.x, s.y);
}
