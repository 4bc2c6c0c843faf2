// The page as a player uses it, in Debian's chromium: a stroke of sand painted with the mouse
// falls to the bottom under it, undo takes it back, a finger paints too, a dropped scene
// opens, a save made with ctrl+s and a creation shared each open again (and in the desktop
// program), a bad file shows an error and keeps the world, the body brush drops one rigid body,
// and replays (with bodies on and off) give the desktop program's hashes. Screenshots go to
// $SANDFALL_SHOTS (default: a temporary folder).
// Usage: SANDFALL_SITE=build/web/site SANDFALL_BINARY=.../sandfall node --test page_test.mjs
import assert from 'node:assert/strict';
import {execFileSync} from 'node:child_process';
import {existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync} from 'node:fs';
import {tmpdir} from 'node:os';
import {join} from 'node:path';
import {after, before, describe, test} from 'node:test';

import {canvasPixels, cellToScreen, open, serve} from './browser.mjs';

const site = process.env.SANDFALL_SITE;
const desktop = process.env.SANDFALL_BINARY;
assert.ok(site && existsSync(join(site, 'sandfall.wasm')), 'SANDFALL_SITE: the built site');
const shots = process.env.SANDFALL_SHOTS || mkdtempSync(join(tmpdir(), 'sandfall-shots-'));
mkdirSync(shots, {recursive: true});

const W = 300, H = 200;
let server, tmp;
before(async () => {
  server = await serve(site);
  tmp = mkdtempSync(join(tmpdir(), 'sandfall-page-'));
});
after(() => {
  server.stop();
  rmSync(tmp, {recursive: true, force: true});
});

const hudStep = (page) => page.$eval('#hud', (e) => Number(/step (\d+)/.exec(e.textContent)[1]));
const message = (page) => page.$eval('#message', (e) => ({text: e.textContent,
                                                          error: e.classList.contains('error')}));

/** Waits until the HUD shows at least `steps` steps taken. */
async function waitForStep(page, steps) {
  await page.waitForFunction((n) => {
    const m = /step (\d+)/.exec(document.getElementById('hud').textContent);
    return m && Number(m[1]) >= n;
  }, {timeout: 60000, polling: 50}, steps);
}

/** The sand swatch's colour in the palette, [r, g, b]. */
async function sandColour(page) {
  const css = await page.$eval('#palette button[data-material] .swatch', (s) =>
    getComputedStyle(s).backgroundColor);
  return css.match(/\d+/g).slice(0, 3).map(Number);
}

/** Whether pixel (x, y) is drawn as sand (its colour varied by the particle's shade). */
function isSand(px, x, y, sand) {
  const i = (y * px.width + x) * 4;
  return sand.every((c, k) => Math.abs(px.data[i + k] - c) <= 48);
}

function isDark(px, x, y) {
  const i = (y * px.width + x) * 4;
  return px.data[i] + px.data[i + 1] + px.data[i + 2] < 60;
}

/** Drags the mouse across row `y` of the world from x0 to x1 with `button`. */
async function drag(page, x0, x1, y, button = 'left') {
  const a = await cellToScreen(page, x0, y);
  const b = await cellToScreen(page, x1, y);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down({button});
  for (let i = 1; i <= 20; ++i) await page.mouse.move(a.x + (b.x - a.x) * i / 20, a.y);
  await page.mouse.up({button});
}

describe('the page', () => {
  let b;
  before(async () => { b = await open(`${server.url}?size=${W}x${H}`); });
  after(async () => { await b.close(); });

  test('a stroke of sand painted with the mouse falls to the bottom under it', async (t) => {
    const {page} = b;
    // For the record, not a check: how soon the page showed its world, and what it loaded.
    const first = await page.evaluate(() => document.documentElement.dataset.firstFrameMs);
    t.diagnostic(`first frame ${first} ms after navigation; sandfall.wasm ` +
                 `${statSync(join(site, 'sandfall.wasm')).size} bytes`);
    await page.keyboard.press('Space');  // pause, to see the stroke where it was drawn
    await page.keyboard.press('1');      // sand, the palette's first
    const sand = await sandColour(page);
    const y = Math.round(H * 0.3);
    await drag(page, 90, 210, y);
    let px = await canvasPixels(page);
    assert.equal(px.width, W);
    let onStroke = 0;
    for (let x = 90; x <= 210; ++x) onStroke += isSand(px, x, y, sand);
    assert.ok(onStroke > 40, `sand on the stroke's row: ${onStroke}`);
    await page.screenshot({path: join(shots, 'web-stroke.png')});

    const from = await hudStep(page);
    await page.keyboard.press('Space');  // let it fall
    await waitForStep(page, from + 360);
    await page.keyboard.press('Space');
    px = await canvasPixels(page);
    await page.screenshot({path: join(shots, 'web-fallen.png')});
    let row = 0;
    for (let x = 90; x <= 210; ++x) row += isSand(px, x, y, sand);
    assert.equal(row, 0, 'no sand is left where the stroke was');
    for (let x = 100; x <= 200; x += 5)
      assert.ok(isSand(px, x, H - 1, sand), `sand on the floor at x = ${x}`);
    for (const x of [5, W - 6]) assert.ok(isDark(px, x, H - 1), `nothing on the floor at x = ${x}`);
    assert.deepEqual(b.errors, []);
  });

  test('ctrl+z takes the stroke back and ctrl+y puts it back', async () => {
    const {page} = b;
    const fallen = await canvasPixels(page);
    await page.keyboard.down('Control');
    await page.keyboard.press('z');
    await page.keyboard.up('Control');
    const undone = await canvasPixels(page);
    for (let x = 0; x < W; x += 3) assert.ok(isDark(undone, x, H - 1), `undone at x = ${x}`);
    await page.keyboard.down('Control');
    await page.keyboard.press('y');
    await page.keyboard.up('Control');
    const redone = await canvasPixels(page);
    // The flicker of nothing: sand is drawn the same when the world is the same.
    assert.deepEqual(redone.data, fallen.data);
  });

  /** Lets the page download into a new folder `name` of the temporary one; returns its path. */
  async function downloadsTo(page, name) {
    const folder = join(tmp, name);
    mkdirSync(folder);
    const cdp = await page.createCDPSession();
    await cdp.send('Browser.setDownloadBehavior', {behavior: 'allow', downloadPath: folder});
    return folder;
  }

  /** Waits for the page to say `said` and for `file` to be downloaded. */
  async function downloaded(page, said, file) {
    await page.waitForFunction((re) => new RegExp(re).test(
      document.getElementById('message').textContent), {}, said);
    for (let i = 0; i < 100 && !existsSync(file); ++i) await new Promise((r) => setTimeout(r, 50));
    assert.ok(existsSync(file), `${file} was downloaded`);
  }

  /** Clears the world, opens `file` in the page and expects it drawn as `shown` and, in the
   *  desktop program, of the hash the page's HUD shows. */
  async function opensAsShown(page, file, name, shown) {
    await page.keyboard.press('c');  // clear
    const cleared = await canvasPixels(page);
    assert.ok(isDark(cleared, 150, H - 1));
    await (await page.$('#file')).uploadFile(file);
    await page.waitForFunction((n) => document.getElementById('message').textContent.includes(
      `opened ${n}`), {}, name);
    assert.deepEqual((await canvasPixels(page)).data, shown.data);
    if (!desktop) return;
    const stats = JSON.parse(execFileSync(desktop, ['run', file, '--steps', '0', '--stats']));
    // The HUD is redrawn every 200 ms: wait for the line drawn after the file was opened.
    const hashOf = () => page.$eval('#hud', (e) => /hash ([0-9a-f]{16})/.exec(e.textContent)[1]);
    await page.waitForFunction((h) => document.getElementById('hud').textContent.includes(h),
                               {timeout: 2000}, stats.hash).catch(() => {});
    assert.equal(await hashOf(), stats.hash);
  }

  test('a save made with ctrl+s opens again, in the page and in the desktop program', async () => {
    const {page} = b;
    const downloads = await downloadsTo(page, 'downloads');
    const saved = await canvasPixels(page);
    await page.keyboard.down('Control');
    await page.keyboard.press('s');
    await page.keyboard.up('Control');
    const file = join(downloads, 'world.sand');
    await downloaded(page, 'saved world\\.sand', file);
    await opensAsShown(page, file, 'world.sand', saved);
  });

  test('share downloads a creation that opens as the world, in the page and the desktop program',
       async () => {
    const {page} = b;
    const downloads = await downloadsTo(page, 'shares');
    const shown = await canvasPixels(page);
    await page.click('#share');
    await page.click('#share-picture');
    const file = join(downloads, 'creation.png');
    await downloaded(page, 'shared creation\\.png', file);
    await opensAsShown(page, file, 'creation.png', shown);
  });

  test('a bad file shows an error and keeps the world', async () => {
    const {page} = b;
    const before = await canvasPixels(page);
    const step = await hudStep(page);
    const bad = join(tmp, 'broken.sand');
    writeFileSync(bad, Buffer.concat([Buffer.from('SANDFALL'), Buffer.alloc(40, 7)]));
    await (await page.$('#file')).uploadFile(bad);
    await page.waitForFunction(() => document.getElementById('message').classList.contains('error'));
    const m = await message(page);
    assert.match(m.text, /^sandfall: broken\.sand: /);
    await page.screenshot({path: join(shots, 'web-error.png')});
    assert.deepEqual((await canvasPixels(page)).data, before.data);
    assert.equal(await hudStep(page), step);

    const junk = join(tmp, 'notes.txt');
    writeFileSync(junk, 'hello');
    await (await page.$('#file')).uploadFile(junk);
    await page.waitForFunction(() => /notes\.txt/.test(document.getElementById('message').textContent));
    assert.match((await message(page)).text,
                 /^sandfall: notes\.txt: neither a scene PNG, a \.sand save, a replay nor a materials file$/);
    const png = join(tmp, 'odd.png');
    writeFileSync(png, Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 1, 2, 3]));
    await (await page.$('#file')).uploadFile(png);
    await page.waitForFunction(() => /odd\.png/.test(document.getElementById('message').textContent));
    assert.match((await message(page)).text, /^sandfall: odd\.png: not a PNG image/);
    assert.deepEqual((await canvasPixels(page)).data, before.data);
  });
});

describe('sharing: links and the gallery', () => {
  const hudHash = (page) => page.$eval('#hud', (e) => /hash ([0-9a-f]{16})/.exec(e.textContent)[1]);
  /** Waits for the footer to say what `said` matches, then for the HUD to show `hash`. */
  async function opened(page, said, hash) {
    await page.waitForFunction((re) => new RegExp(re).test(
      document.getElementById('message').textContent), {timeout: 30000}, said);
    await page.waitForFunction((h) => document.getElementById('hud').textContent.includes(h),
                               {timeout: 2000}, hash).catch(() => {});
    assert.equal(await hudHash(page), hash);
  }

  test('a creation made by sandfall run opens from its PNG and from its link with its save\'s hash',
       async () => {
    assert.ok(desktop && existsSync(desktop), 'SANDFALL_BINARY: the desktop sandfall');
    const replay = new URL('../../scenes/experiments/switch_on_and_off.replay', import.meta.url).pathname;
    const creation = join(tmp, 'switch.png'), save = join(tmp, 'switch.sand');
    const link = join(tmp, 'switch.link');
    const ran = JSON.parse(execFileSync(desktop, ['run', '--replay', replay, '--steps', '150',
      '--save', save, '--out-creation', creation, '--out-link', link, '--stats']));
    const saved = JSON.parse(execFileSync(desktop, ['run', save, '--steps', '0', '--stats']));
    assert.equal(saved.hash, ran.hash);

    const b = await open(`${server.url}?paused`);
    try {
      await (await b.page.$('#file')).uploadFile(creation);
      await opened(b.page, 'opened switch\\.png', ran.hash);
      await b.page.click('#share');
      const url = await b.page.$eval('#share-link', (e) => e.value);
      assert.match(url, /#w=[A-Za-z0-9_-]+$/);
      assert.ok(url.length <= 8192, `a link of ${url.length} characters`);
      await b.page.goto(url);  // the same page, at the link: the hash changes, not the page
      await opened(b.page, "opened the link's world", ran.hash);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
    // The desktop's link text, after the page's address.
    const c = await open(`${server.url}?paused#w=${readFileSync(link, 'utf8').trim()}`);
    try {
      await opened(c.page, "opened the link's world", ran.hash);
      await c.page.screenshot({path: join(shots, 'web-link.png')});
      assert.deepEqual(c.errors, []);
    } finally {
      await c.close();
    }
  });

  test('a world too large for a link offers the picture and says why', async () => {
    const b = await open(`${server.url}?scene=scenes/demo.png&paused`);
    try {
      await b.page.click('#share');
      assert.equal(await b.page.$eval('#share-link', (e) => e.hidden), true);
      assert.match(await b.page.$eval('#share-why', (e) => e.textContent),
                   /link would be \d+ characters, more than a URL of 8192 holds: share the picture/);
      assert.equal(await b.page.$eval('#share-picture', (e) => e.hidden), false);
    } finally {
      await b.close();
    }
  });

  test('a broken or newer link says so in the footer and the page goes on', async () => {
    const b = await open(`${server.url}?size=${W}x${H}&paused`);
    try {
      // Each link opened in the same tab: the page reads the address's new fragment.
      for (const [fragment, said] of [
        ['AQYMAAAAKLUv_WA', /^sandfall: link: the link is cut short or damaged/],
        ['AQY$$$', /^sandfall: link: the link is damaged \(it is not base64url/],
        ['AgYAAAAA', /^sandfall: link: a link of layout 2, newer than this sandfall reads/]]) {
        await b.page.goto(`${server.url}?size=${W}x${H}&paused#w=${fragment}`);
        await b.page.waitForFunction((re) => new RegExp(re).test(
          document.getElementById('message').textContent), {timeout: 10000}, said.source);
        const m = await message(b.page);
        assert.ok(m.error, fragment);
        assert.equal(m.text.split('\n').length, 1);
        assert.equal((await canvasPixels(b.page)).width, W, 'the page goes on with its own world');
      }
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('a gallery entry opens from the gallery index, and the menu lists the gallery', async () => {
    assert.ok(existsSync(join(site, 'gallery', 'gallery.json')), 'the web build made the gallery');
    const {creations} = JSON.parse(readFileSync(join(site, 'gallery', 'gallery.json'), 'utf8'));
    assert.ok(creations.length >= 12, `${creations.length} creations`);
    const b = await open(`${server.url}?paused`);
    try {
      const {page} = b;
      await page.click('#gallery');
      await page.waitForFunction((n) => document.querySelectorAll('#gallery-list button').length === n,
                                 {timeout: 10000}, creations.length);
      await page.screenshot({path: join(shots, 'web-gallery-menu.png')});
      await page.goto(`${server.url}gallery/index.html`);
      await page.screenshot({path: join(shots, 'web-gallery.png')});
      const entry = creations.find((c) => c.file === 'switch.png');
      assert.ok(entry, 'the starter gallery has the switch');
      const stats = JSON.parse(execFileSync(desktop, ['run', join(site, 'gallery', entry.file),
                                                      '--steps', '0', '--stats']));
      await Promise.all([page.waitForNavigation(), page.click(`a[href$="open=gallery/${entry.file}"]`)]);
      await page.waitForFunction(() => document.documentElement.dataset.ready === 'true',
                                 {timeout: 30000});
      await opened(page, `opened ${entry.file.replace('.', '\\.')}`, stats.hash);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('?open= takes files of the page\'s own site only, and says what is wrong', async () => {
    const b = await open(`${server.url}?paused&open=${encodeURIComponent('http://example.com/x.png')}`);
    try {
      assert.match((await message(b.page)).text, /^sandfall: http:\/\/example\.com\/x\.png: the page opens files of its own site only$/);
      await b.page.goto(`${server.url}?paused&open=gallery/none.png`);
      await b.page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
      assert.match((await message(b.page)).text, /^sandfall: gallery\/none\.png: 404/);
    } finally {
      await b.close();
    }
  });
});

describe('dropping files', () => {
  /** Drops `files` ({name, url}: fetched from the site) on the page as a player would. */
  async function drop(page, files) {
    await page.evaluate(async (files) => {
      const dt = new DataTransfer();
      for (const f of files) dt.items.add(new File([await (await fetch(f.url)).blob()], f.name));
      const stage = document.getElementById('stage');
      stage.dispatchEvent(new DragEvent('dragover', {bubbles: true, dataTransfer: dt}));
      stage.dispatchEvent(new DragEvent('drop', {bubbles: true, dataTransfer: dt}));
    }, files);
  }

  test('a scene PNG dropped on the page becomes the world', async () => {
    const b = await open(`${server.url}?size=${W}x${H}&paused`);
    try {
      const {page} = b;
      await drop(page, [{name: 'demo.png', url: 'scenes/demo.png'}]);
      await page.waitForFunction(() => /opened demo\.png/.test(
        document.getElementById('message').textContent));
      const px = await canvasPixels(page);
      assert.equal(px.width, 600);
      assert.equal(px.height, 600);
      const particles = await page.$eval('#hud', (e) => Number(/(\d+) particles/.exec(e.textContent)[1]));
      assert.ok(particles > 10000, `particles: ${particles}`);
      assert.equal(await page.$eval('#drop', (d) => d.hidden), true);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });
});

describe('on a phone', () => {
  test('a finger paints sand', async () => {
    const b = await open(`${server.url}?size=120x160&paused`, {width: 412, height: 840, touch: true});
    try {
      const {page} = b;
      const sand = await sandColour(b.page);
      const a = await cellToScreen(page, 20, 40);
      const z = await cellToScreen(page, 100, 40);
      await page.touchscreen.touchStart(a.x, a.y);
      for (let i = 1; i <= 10; ++i) await page.touchscreen.touchMove(a.x + (z.x - a.x) * i / 10, a.y);
      await page.touchscreen.touchEnd();
      const px = await canvasPixels(page);
      let n = 0;
      for (let x = 20; x <= 100; ++x) n += isSand(px, x, 40, sand);
      assert.ok(n > 20, `sand along the finger's path: ${n}`);
      await page.screenshot({path: join(shots, 'web-phone.png')});
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });
});

describe('the air and the electricity', () => {
  test('the spark brush sends a pulse along a wire (e shows it) and the wind brush blows (v)',
       async () => {
    const b = await open(`${server.url}?size=120x60&paused`);
    try {
      const {page} = b;
      await page.$$eval('#palette button', (bs) =>
        bs.find((x) => /copper/.test(x.textContent)).click());
      await page.keyboard.press('r');
      const a = await cellToScreen(page, 5, 30), z = await cellToScreen(page, 115, 30);
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      await page.mouse.move(z.x, z.y, {steps: 5});
      await page.mouse.up();
      await page.keyboard.press('s');
      for (let i = 0; i < 5; ++i) await page.keyboard.press('[');  // size 0
      await page.keyboard.press('e');
      const s = await cellToScreen(page, 5, 30);
      await page.mouse.click(s.x, s.y);
      const from = await hudStep(page);
      for (let i = 0; i < 30; ++i) await page.keyboard.press('.');
      await waitForStep(page, from + 30);
      let px = await canvasPixels(page);
      const yellow = [];
      for (let x = 0; x < 120; ++x) {
        const i = (30 * 120 + x) * 4;
        if (px.data[i] > 240 && px.data[i + 1] > 220 && px.data[i + 2] < 120) yellow.push(x);
      }
      assert.ok(yellow.length > 0 && yellow[0] >= 30 && yellow[0] <= 40,
                `the pulse 30 cells along the wire: yellow at ${yellow}`);
      await page.screenshot({path: join(shots, 'web-electric.png')});
      const p = await cellToScreen(page, yellow[yellow.length - 1], 30);
      await page.mouse.move(p.x, p.y);
      await page.waitForFunction(() => /copper at .*, pulse/.test(
        document.getElementById('hud').textContent), {timeout: 10000});

      await page.keyboard.press('v');
      await page.keyboard.press('w');
      for (let i = 0; i < 8; ++i) await page.keyboard.press(']');  // size 8
      const bright = (p) => {
        let n = 0;
        for (let y = 0; y < 20; ++y)
          for (let x = 0; x < 120; ++x) n += p.data[(y * 120 + x) * 4 + 1] > 120;
        return n;
      };
      assert.equal(bright(await canvasPixels(page)), 0, 'still air: no wind lines');
      await drag(page, 10, 110, 10);
      px = await canvasPixels(page);
      assert.ok(bright(px) > 20, `wind lines along the drag: ${bright(px)} pixels`);
      const q = await cellToScreen(page, 60, 10);
      await page.mouse.move(q.x, q.y);
      await page.waitForFunction(() => /pressure [-+][0-9.]+, wind [1-9]/.test(
        document.getElementById('hud').textContent), {timeout: 10000});
      await page.screenshot({path: join(shots, 'web-air.png')});
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('a fan blows the way it is painted: t turns it, and its wind goes that way', async () => {
    const b = await open(`${server.url}?size=160x60&paused`);
    try {
      const {page} = b;
      await page.$$eval('#palette button', (bs) =>
        bs.find((x) => /^\s*fan/.test(x.textContent)).click());
      assert.equal(await page.$eval('#fan-group', (e) => e.hidden), false, 'the fan control shows');
      await page.keyboard.press('l');
      const line = async (x) => {
        const a = await cellToScreen(page, x, 22), z = await cellToScreen(page, x, 38);
        await page.mouse.move(a.x, a.y);
        await page.mouse.down();
        await page.mouse.move(z.x, z.y, {steps: 5});
        await page.mouse.up();
      };
      await line(110);  // a column of fans blowing up, as painted at first
      await page.keyboard.press('t');
      await page.keyboard.press('t');
      assert.equal(await page.$eval('#fan', (e) => e.value), '2', 'two eighths clockwise: right');
      await line(20);  // and one blowing right
      await page.keyboard.press('v');
      const from = await hudStep(page);
      for (let i = 0; i < 90; ++i) await page.keyboard.press('.');
      await waitForStep(page, from + 90);
      const windAt = async (x) => {
        const q = await cellToScreen(page, x, 30);
        await page.mouse.move(q.x, q.y);
        await page.waitForFunction((x) => new RegExp(`at \\(${x}, 30\\).*wind`).test(
          document.getElementById('hud').textContent), {timeout: 10000}, x);
        return page.$eval('#hud', (e) => Number(/wind ([0-9.]+)/.exec(e.textContent)[1]));
      };
      // Sixteen cells right of each column: in the jet of the one blowing right, beside the
      // other's.
      const right = await windAt(36), up = await windAt(126);
      assert.ok(right > 0.3 && right > 2 * up,
                `wind 16 cells right of the fans blowing right ${right}, of those blowing up ${up}`);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });
});

describe('rigid bodies', () => {
  test('the bodies button turns bodies on and off for the world as it is', async () => {
    const b = await open(`${server.url}?size=80x60&bodies=0&paused`);
    try {
      const {page} = b;
      const on = () => page.$eval('#bodies', (e) => e.classList.contains('on'));
      assert.equal(await on(), false);
      await page.$$eval('#palette button', (bs) =>
        bs.find((x) => /^\s*sand/.test(x.textContent)).click());
      await drag(page, 10, 70, 20);
      const before = await canvasPixels(page);
      let drawn = 0;
      for (let y = 0; y < 60; ++y) for (let x = 0; x < 80; ++x) drawn += !isDark(before, x, y);
      assert.ok(drawn > 100, `the sand is there: ${drawn} px`);
      await page.click('#bodies');
      assert.equal(await on(), true);
      await page.waitForFunction(() => /0 bodies/.test(document.getElementById('hud').textContent),
                                 {timeout: 10000});
      assert.match((await message(page)).text, /rigid bodies on/);
      const after = await canvasPixels(page);
      assert.ok(Buffer.from(after.data).equals(Buffer.from(before.data)), 'the same world goes on');
      await page.click('#bodies');
      assert.equal(await on(), false);
      await page.waitForFunction(() => !/bodies/.test(document.getElementById('hud').textContent),
                                 {timeout: 10000});
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('the body brush (d) drops what one stroke paints as one body, which falls', async () => {
    // Paused while it is drawn, so that the body is seen where it was painted.
    const b = await open(`${server.url}?size=120x80&bodies=1&paused`);
    try {
      const {page} = b;
      await page.$$eval('#palette button', (bs) =>
        bs.find((x) => /^\s*wood/.test(x.textContent)).click());
      await page.keyboard.press('d');
      for (let i = 0; i < 2; ++i) await page.keyboard.press('[');  // size 2
      await page.waitForFunction(() => /0 bodies/.test(document.getElementById('hud').textContent),
                                 {timeout: 10000});
      const wood = (px, y0, y1) => {
        let n = 0;
        for (let y = y0; y <= y1; ++y)
          for (let x = 0; x < 120; ++x) {
            const i = (y * 120 + x) * 4;
            n += Math.abs(px.data[i] - 0x8a) < 40 && Math.abs(px.data[i + 1] - 0x5a) < 40 &&
                 Math.abs(px.data[i + 2] - 0x2b) < 40;
          }
        return n;
      };
      const a = await cellToScreen(page, 20, 15), z = await cellToScreen(page, 100, 15);
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      for (let i = 1; i <= 20; ++i) await page.mouse.move(a.x + (z.x - a.x) * i / 20, a.y);
      assert.equal(wood(await canvasPixels(page), 0, 79), 0, 'drawn, not painted, until let go');
      await page.mouse.up();
      assert.ok(wood(await canvasPixels(page), 10, 20) > 300, 'painted when let go');
      await page.keyboard.press('Space');  // let it fall
      await page.waitForFunction(() => / 1 body /.test(document.getElementById('hud').textContent),
                                 {timeout: 10000});
      await waitForStep(page, (await hudStep(page)) + 120);
      const px = await canvasPixels(page);
      assert.ok(wood(px, 70, 79) > 300, `it lies at the bottom: ${wood(px, 70, 79)} px`);
      assert.equal(wood(px, 0, 60), 0, 'nothing of it is left up high');
      await page.screenshot({path: join(shots, 'web-bodies.png')});
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });
});

describe('the same world as the desktop', () => {
  const replay = (scene) => [
    'sandfall-replay 1', scene ? `scene ${scene}` : 'size 240 160', 'seed 7',
    '0 begin', '0 line sand 40 20 200 20 5 round 0.6 any',
    '30 line sand 200 20 200 60 5 round 0.6 any',
    '60 rect wall 20 130 220 134 1 any', '90 fill water 120 100',
    '120 begin', '120 line oil 60 40 180 40 4 square 0.6 any',
    '150 begin', '150 line fire 100 120 140 120 3 round 1 any',
    '170 begin', '170 blow 40 60 200 50 1.25 -0.3333333 12',
    '180 rect copper 10 150 230 150 1 any', '190 begin', '190 spark 10 150 10 150 1 round',
    '200 undo', '201 redo', '260 clear', '261 undo', 'end 420', ''].join('\n');

  async function playInPage(files) {
    const b = await open(`${server.url}?size=60x40`);
    try {
      await b.page.select('#rate', '0');  // as fast as it goes
      await (await b.page.$('#file')).uploadFile(...files);
      await b.page.waitForFunction(() => /replay done/.test(
        document.getElementById('message').textContent), {timeout: 120000});
      const m = await message(b.page);
      assert.deepEqual(b.errors, []);
      return /replay done at step (\d+): hash ([0-9a-f]{16})/.exec(m.text).slice(1);
    } finally {
      await b.close();
    }
  }

  test('a replay run in the page gives the hash of sandfall run --replay', async () => {
    assert.ok(desktop && existsSync(desktop), 'SANDFALL_BINARY: the desktop sandfall');
    const file = join(tmp, 'strokes.replay');
    writeFileSync(file, replay(null));
    const stats = JSON.parse(execFileSync(desktop, ['run', '--replay', file, '--stats']));
    const [steps, hash] = await playInPage([file]);
    assert.equal(Number(steps), stats.steps);
    assert.equal(hash, stats.hash);
  });

  for (const on of ['on', 'off']) {
    test(`a replay of body strokes with bodies ${on} gives the desktop hash in the page`, async () => {
      const file = join(tmp, `bodies-${on}.replay`);
      writeFileSync(file, ['sandfall-replay 1', 'size 160 100', 'seed 5', `bodies ${on}`,
                           '0 rect wall 50 70 56 99 1 any', '0 begin',
                           '0 body wood 20 40 70 40 3 round 1 any', '0 begin',
                           '0 body ice 110 20 130 30 3 square 1 any', 'end 400', ''].join('\n'));
      const stats = JSON.parse(execFileSync(desktop, ['run', '--replay', file, '--stats']));
      const [, hash] = await playInPage([file]);
      assert.equal(hash, stats.hash);
    });
  }

  test('a replay of a scene PNG, decoded by the browser, gives the desktop hash too', async () => {
    const dir = join(tmp, 'scene');
    mkdirSync(dir);
    const scene = join(dir, 'sand_and_water.png');
    writeFileSync(scene, readFileSync(new URL('../../scenes/sand_and_water.png', import.meta.url)));
    const file = join(dir, 'scene.replay');
    writeFileSync(file, replay('sand_and_water.png'));
    const stats = JSON.parse(execFileSync(desktop, ['run', '--replay', file, '--stats']));
    const [, hash] = await playInPage([file, scene]);
    assert.equal(hash, stats.hash);
  });
});

describe('the one game in the page', () => {
  const particles = (page) => page.$eval('#hud', (e) => Number(/(\d+) particles/.exec(e.textContent)[1]));
  /** Waits until the HUD's particle count makes `ok` true. */
  const untilParticles = (page, ok) => page.waitForFunction(
    (f) => new Function('n', `return ${f}`)(
      Number(/(\d+) particles/.exec(document.getElementById('hud').textContent)[1])),
    {timeout: 30000, polling: 50}, ok);
  async function ctrl(page, key) {
    await page.keyboard.down('Control');
    await page.keyboard.press(key);
    await page.keyboard.up('Control');
  }

  test('the mouse held still keeps pouring, and undo mid-drag makes the rest a step of its own',
       async () => {
    const b = await open(`${server.url}?size=200x150`);
    try {
      const {page} = b;
      await page.keyboard.press('1');  // sand
      const a = await cellToScreen(page, 100, 20);
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      const first = await particles(page);
      await waitForStep(page, (await hudStep(page)) + 90);
      await untilParticles(page, `n > ${10 * Math.max(1, first)}`);
      const held = await particles(page);
      await ctrl(page, 'z');  // mid-drag: the pour so far goes (and the held brush pours on)
      await untilParticles(page, `n < ${held / 2}`);
      const z = await cellToScreen(page, 150, 20);
      for (let i = 1; i <= 10; ++i) await page.mouse.move(a.x + (z.x - a.x) * i / 10, a.y);
      await page.mouse.up();
      await page.keyboard.press('Space');
      await untilParticles(page, 'n > 0');  // the rest of the drag poured
      await ctrl(page, 'z');
      await untilParticles(page, 'n === 0');  // one undo takes the rest of the drag
      await ctrl(page, 'z');
      assert.match((await message(page)).text, /nothing to undo/);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('ctrl+n makes a new world and ctrl+z brings the last one back', async () => {
    const b = await open(`${server.url}?size=120x80&paused`);
    try {
      const {page} = b;
      await page.keyboard.press('3');  // wall
      await drag(page, 10, 100, 40);
      await untilParticles(page, 'n > 100');
      // The canvas is drawn as each event is handled; the HUD's count lags it by up to 200 ms.
      const painted = await canvasPixels(page);
      await ctrl(page, 'n');
      assert.match((await message(page)).text, /new world, 120x80/);
      await untilParticles(page, 'n === 0');
      await ctrl(page, 'z');
      assert.deepEqual((await canvasPixels(page)).data, painted.data, 'the painted world is back');
      await ctrl(page, 'y');
      await untilParticles(page, 'n === 0');
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('/ searches the palette without running tool keys, i picks, 1-9 are the hotbar',
       async () => {
    const b = await open(`${server.url}?size=120x80&paused`);
    try {
      const {page} = b;
      const selected = () => page.$eval('#palette button.on', (e) => e.textContent.replace(/\d+$/, ''));
      const tool = () => page.$eval('[data-tool].on', (e) => e.dataset.tool);
      await page.keyboard.press('/');
      await page.keyboard.type('oil');  // o, i, l: none of them a tool here
      await page.keyboard.press('Enter');
      assert.equal(await selected(), 'oil');
      assert.equal(await tool(), 'brush');
      await page.keyboard.press('3');  // wall, on the hotbar from the start
      await drag(page, 10, 100, 40);
      await page.keyboard.press('5');
      const c = await cellToScreen(page, 50, 40);
      await page.mouse.move(c.x, c.y);
      await page.keyboard.press('i');
      assert.equal(await selected(), 'wall');
      assert.match((await message(page)).text, /picked wall/);
      await page.keyboard.press('m');
      assert.match((await message(page)).text, /no sound/);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('zoomed in, the brush ring and previews lie over the canvas, zoomed about the middle',
       async () => {
    const b = await open(`${server.url}?size=200x150&paused`);
    try {
      const {page} = b;
      const rects = () => page.evaluate(() => ['world', 'overlay'].map((id) => {
        const r = document.getElementById(id).getBoundingClientRect();
        return [r.left, r.top, r.width, r.height].map(Math.round);
      }));
      const middle = await cellToScreen(page, 100, 75);
      await page.keyboard.press('+');
      await page.keyboard.press('+');
      const [world, overlay] = await rects();
      assert.deepEqual(overlay, world, 'the overlay is where the canvas is');
      const after = await cellToScreen(page, 100, 75);
      assert.ok(Math.abs(after.x - middle.x) < 8 && Math.abs(after.y - middle.y) < 8,
                `the middle cell stays in the middle (${middle.x},${middle.y} -> ${after.x},${after.y})`);
      // What is painted lands under the ring: a dab at the middle is at the middle cell.
      await page.keyboard.press('3');
      await page.mouse.click(after.x, after.y);
      const px = await canvasPixels(page);
      assert.ok(!isDark(px, 100, 75), 'painted under the pointer');
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('on a phone, empty in the palette erases with a finger', async () => {
    const b = await open(`${server.url}?size=120x160&paused`, {width: 412, height: 840, touch: true});
    try {
      const {page} = b;
      await page.keyboard.press('3');
      await page.keyboard.press('f');
      const c = await cellToScreen(page, 60, 80);
      await page.touchscreen.tap(c.x, c.y);  // the world filled with wall
      await untilParticles(page, `n === ${120 * 160}`);
      await page.click('#palette button[data-material="0"]');
      await page.keyboard.press('b');
      const a = await cellToScreen(page, 20, 80);
      await page.touchscreen.touchStart(a.x, a.y);
      for (let i = 1; i <= 10; ++i) await page.touchscreen.touchMove(a.x + (c.x - a.x) * i / 10, a.y);
      await page.touchscreen.touchEnd();
      const px = await canvasPixels(page);
      assert.ok(isDark(px, 40, 80), 'erased along the finger');
      await untilParticles(page, `n < ${120 * 160}`);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });

  test('a replay without its scene, or a broken one, says so in the footer', async () => {
    const b = await open(`${server.url}?size=60x40&paused`);
    try {
      const {page} = b;
      const lonely = join(tmp, 'lonely.replay');
      writeFileSync(lonely, 'sandfall-replay 1\nscene gone.png\nend 10\n');
      await (await page.$('#file')).uploadFile(lonely);
      await page.waitForFunction(() => /lonely\.replay/.test(document.getElementById('message').textContent));
      let m = await message(page);
      assert.ok(m.error);
      assert.match(m.text, /^sandfall: lonely\.replay: the replay begins from the scene gone\.png/);
      const broken = join(tmp, 'broken.replay');
      writeFileSync(broken, 'sandfall-replay 1\nsize 60 40\n0 sprinkle sand\nend 10\n');
      await (await page.$('#file')).uploadFile(broken);
      await page.waitForFunction(() => /broken\.replay/.test(document.getElementById('message').textContent));
      m = await message(page);
      assert.ok(m.error);
      assert.match(m.text, /^sandfall: broken\.replay/);
      assert.deepEqual(b.errors, [], 'nothing thrown uncaught');
    } finally {
      await b.close();
    }
  });
});
