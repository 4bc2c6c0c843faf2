// Takes the README's pictures of the page in Debian's chromium: the demo scene with a stroke
// of water poured on it, on a desktop screen and on a phone. Usage, after the web build:
// node web/tools/screenshots.mjs [OUT_DIR] (docs/images).
import {join} from 'node:path';

import {cellToScreen, open, serve} from '../../tests/web/browser.mjs';

const repo = new URL('../..', import.meta.url).pathname;
const out = process.argv[2] || join(repo, 'docs', 'images');
const server = await serve(join(repo, 'build', 'web', 'site'));

async function waitForStep(page, n) {
  await page.waitForFunction((n) => {
    const m = /step (\d+)/.exec(document.getElementById('hud').textContent);
    return m && Number(m[1]) >= n;
  }, {timeout: 120000, polling: 50}, n);
}

async function shoot(file, viewport, stroke) {
  const b = await open(`${server.url}?scene=scenes/demo.png`, viewport);
  try {
    const {page} = b;
    await waitForStep(page, 240);
    await page.$$eval('#palette button', (bs) => bs.find((x) => x.textContent.startsWith('water')).click());
    const a = await cellToScreen(page, stroke[0], stroke[2]);
    const z = await cellToScreen(page, stroke[1], stroke[2]);
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    for (let i = 1; i <= 30; ++i) await page.mouse.move(a.x + (z.x - a.x) * i / 30, a.y);
    await page.mouse.up();
    await waitForStep(page, 300);
    await page.mouse.move(z.x, z.y + 40);
    await new Promise((r) => setTimeout(r, 300));  // the HUD's figures of the last second
    await page.screenshot({path: join(out, file)});
    console.log(`sandfall: ${join(out, file)}`);
  } finally {
    await b.close();
  }
}

await shoot('web.png', {width: 1280, height: 800}, [200, 400, 60]);
await shoot('web-phone.png', {width: 412, height: 860, touch: true}, [200, 400, 60]);
server.stop();
