// For the page's tests: the built site served on 127.0.0.1 and Debian's chromium, headless,
// driven by puppeteer-core (no browser of its own), in a fresh profile that reaches no network.
import {spawn} from 'node:child_process';
import {mkdtempSync, rmSync} from 'node:fs';
import {createRequire} from 'node:module';
import {tmpdir} from 'node:os';
import {join} from 'node:path';

const here = new URL('.', import.meta.url).pathname;
const repo = join(here, '..', '..');
const puppeteer = createRequire(join(repo, 'web', 'package.json'))('puppeteer-core');

/** Serves `site` on a free port; resolves to {url, stop}. */
export function serve(site) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [join(repo, 'web', 'tools', 'serve.mjs'), site, '0'],
                        {stdio: ['ignore', 'pipe', 'inherit']});
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/at (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve({url: m[1], stop: () => child.kill()});
    });
    child.on('exit', (code) => reject(new Error(`the server stopped (${code}): ${out}`)));
  });
}

/** Chromium with a page open on `url`; `close()` ends both and removes the profile. */
/** `onDialog(dialog)` answers the page's alert and confirm boxes (puppeteer's Dialog). */
export async function open(url, {width = 1200, height = 800, touch = false, onDialog = null} = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'sandfall-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           `--user-data-dir=${profile}`],
  });
  const page = await browser.newPage();
  await page.setViewport({width, height, hasTouch: touch, isMobile: touch});
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  if (onDialog) page.on('dialog', onDialog);
  await page.goto(url, {waitUntil: 'load'});
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true',
                             {timeout: 30000});
  return {
    browser, page, errors,
    close: async () => {
      await browser.close();
      rmSync(profile, {recursive: true, force: true});
    },
  };
}

/** The world canvas's pixels as the page drew them: {width, height, data (RGBA)}. */
export async function canvasPixels(page) {
  const {width, height, data} = await page.evaluate(() => {
    const c = document.getElementById('world');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    return {width: c.width, height: c.height, data: Array.from(d)};
  });
  return {width, height, data: Uint8Array.from(data)};
}

/** The screen point at the centre of cell (x, y) of the world. */
export async function cellToScreen(page, x, y) {
  return page.evaluate((x, y) => {
    const c = document.getElementById('world');
    const r = c.getBoundingClientRect();
    return {x: r.left + (x + 0.5) * r.width / c.width, y: r.top + (y + 0.5) * r.height / c.height};
  }, x, y);
}
