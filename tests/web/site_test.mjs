// The site as a player reaches it, in Debian's chromium: every scene ships and the picker opens
// each; the address's ?size and ?seed are checked and a refused one is said; a world too large
// to play is said before it is made; the fps counts the page's frames; the heat and air views'
// legend is under the world; on a phone (320 px wide, 390x844) the world comes first, the tools
// wrap in a bar that folds, every control is 40 px.
// Usage: SANDFALL_SITE=build/web/site node --test site_test.mjs (screenshots to $SANDFALL_SHOTS)
import assert from 'node:assert/strict';
import {existsSync, mkdirSync, mkdtempSync, readdirSync} from 'node:fs';
import {tmpdir} from 'node:os';
import {join} from 'node:path';
import {after, before, describe, test} from 'node:test';

import {open, serve} from './browser.mjs';

const site = process.env.SANDFALL_SITE;
assert.ok(site && existsSync(join(site, 'sandfall.wasm')), 'SANDFALL_SITE: the built site');
const shots = process.env.SANDFALL_SHOTS || mkdtempSync(join(tmpdir(), 'sandfall-shots-'));
mkdirSync(shots, {recursive: true});
const scenes = join(new URL('.', import.meta.url).pathname, '..', '..', 'scenes');

let server;
before(async () => { server = await serve(site); });
after(() => server.stop());

const worldSize = (page) => page.$eval('#world', (c) => [c.width, c.height]);
const message = (page) => page.$eval('#message', (e) => ({text: e.textContent,
                                                          error: e.classList.contains('error')}));
/** The PNG's width and height, from its header. */
async function pngSize(path) {
  const {readFileSync} = await import('node:fs');
  const b = readFileSync(path);
  return [b.readUInt32BE(16), b.readUInt32BE(20)];
}

describe('the scenes', () => {
  test('every scene ships, ?scene= opens one and the picker opens each', async () => {
    const b = await open(`${server.url}?scene=scenes/electric.png&paused`);
    try {
      const {page} = b;
      await page.waitForFunction(() => document.getElementById('world').width !== 600);
      assert.deepEqual(await worldSize(page), await pngSize(join(scenes, 'electric.png')));
      assert.equal((await message(page)).error, false, (await message(page)).text);
      const listed = await page.$$eval('#scene option', (os) => os.map((o) => o.value).filter(Boolean));
      let want = readdirSync(scenes).filter((n) => n.endsWith('.png')).map((n) => `scenes/${n}`);
      if (existsSync(join(scenes, 'creations')))
        want = want.concat(readdirSync(join(scenes, 'creations'))
          .filter((n) => n.endsWith('.png')).map((n) => `scenes/creations/${n}`));
      assert.deepEqual([...listed].sort(), want.sort());
      assert.equal(await page.$eval('#scene', (s) => s.value), 'scenes/electric.png');
      for (const url of listed) {
        const size = await pngSize(join(scenes, url.replace(/^scenes\//, '')));
        await page.select('#scene', url);
        await page.waitForFunction((w, h) => {
          const c = document.getElementById('world');
          return c.width === w && c.height === h;
        }, {timeout: 20000}, ...size);
        const m = await message(page);
        assert.equal(m.error, false, `${url}: ${m.text}`);
      }
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });
});

describe('the address', () => {
  for (const [query, words] of [
    ['size=abc', '?size=abc: a world\'s size is WIDTHxHEIGHT, each 1 to 8192 cells'],
    ['size=0x10', '?size=0x10: a world\'s size is WIDTHxHEIGHT'],
    ['size=9000x10', '?size=9000x10: a world\'s size is WIDTHxHEIGHT'],
    ['seed=-5', '?seed=-5: a seed is a whole number from 0 to 18446744073709551615'],
    ['seed=1.5', '?seed=1.5: a seed is a whole number'],
  ]) {
    test(`?${query} is refused in words, and the default world made`, async () => {
      const b = await open(`${server.url}?${query}&paused`);
      try {
        const m = await message(b.page);
        assert.equal(m.error, true);
        assert.ok(m.text.includes(words), m.text);
        assert.deepEqual(await worldSize(b.page), [600, 600]);
      } finally {
        await b.close();
      }
    });
  }

  test('a good ?size and ?seed are taken without a word', async () => {
    const b = await open(`${server.url}?size=320x200&seed=18446744073709551615&paused`);
    try {
      assert.deepEqual(await worldSize(b.page), [320, 200]);
      assert.equal((await message(b.page)).text, '');
    } finally {
      await b.close();
    }
  });

  test('4096x4096 and 8192x8192 are said to run at a frame a second or less before they are made',
       async () => {
    for (const side of [4096, 8192]) {
      const asked = [];
      const b = await open(`${server.url}?size=${side}x${side}&paused`, {
        onDialog: async (d) => { asked.push({type: d.type(), text: d.message()}); await d.dismiss(); },
      });
      try {
        assert.equal(asked.length, 1);
        assert.equal(asked[0].type, 'confirm');
        assert.ok(asked[0].text.includes(`${side}x${side}`) &&
                  asked[0].text.includes('a frame a second or less'), asked[0].text);
        // Declined: the default world, and the footer says so.
        assert.deepEqual(await worldSize(b.page), [600, 600]);
        assert.ok((await message(b.page)).text.includes(`${side}x${side} not made`));
      } finally {
        await b.close();
      }
    }
    const asked = [];
    const b = await open(`${server.url}?size=2048x2048&paused`, {onDialog: (d) => { asked.push(d); d.dismiss(); }});
    try {
      assert.equal(asked.length, 0, '2048x2048 plays: no question');
      assert.deepEqual(await worldSize(b.page), [2048, 2048]);
    } finally {
      await b.close();
    }
  });

  test('the fps counts the frames the page runs, paused or not', async () => {
    const b = await open(`${server.url}?size=200x150&paused`);
    try {
      // Paused, the world is not drawn again, but the page goes on running its frames.
      await b.page.waitForFunction(() => {
        const m = /(\d+) fps/.exec(document.getElementById('hud').textContent);
        return m && Number(m[1]) >= 20;
      }, {timeout: 20000, polling: 100});
      const steps = await b.page.$eval('#hud', (e) => Number(/(\d+) steps\/s/.exec(e.textContent)[1]));
      assert.equal(steps, 0, 'paused: no steps');
    } finally {
      await b.close();
    }
  });
});

describe('the heat and air views', () => {
  test('their legend is under the world, never over it', async () => {
    const b = await open(`${server.url}?size=200x150&paused`);
    try {
      const {page} = b;
      assert.equal(await page.$eval('#legend', (c) => c.hidden), true, 'no legend in the materials view');
      for (const [key, left] of [['h', 'blue'], ['v', 'blue']]) {
        await page.keyboard.press(key);
        const r = await page.evaluate(() => {
          const box = (id) => document.getElementById(id).getBoundingClientRect();
          const l = document.getElementById('legend');
          const p = l.getContext('2d').getImageData(3, l.height - 3, 1, 1).data;
          // The world's own bottom row: an empty world at room temperature is dark there.
          const w = document.getElementById('world');
          const q = w.getContext('2d').getImageData(0, w.height - 3, w.width, 1).data;
          let bright = 0;
          for (let i = 0; i < q.length; i += 4) bright = Math.max(bright, q[i], q[i + 1], q[i + 2]);
          return {hidden: l.hidden, top: box('legend').top, worldBottom: box('world').bottom,
                  rgb: [p[0], p[1], p[2]], bright};
        });
        assert.equal(r.hidden, false, `${key}: a legend`);
        assert.ok(r.top >= r.worldBottom, `${key}: the legend (${r.top}) under the world (${r.worldBottom})`);
        assert.ok(left === 'blue' && r.rgb[2] > r.rgb[0], `${key}: its left end is blue: ${r.rgb}`);
        assert.ok(r.bright < 100, `${key}: nothing bright along the world's bottom (${r.bright})`);
        await page.screenshot({path: join(shots, `web-legend-${key}.png`)});
        await page.keyboard.press(key);
      }
      assert.equal(await page.$eval('#legend', (c) => c.hidden), true);
      assert.deepEqual(b.errors, []);
    } finally {
      await b.close();
    }
  });
});

/** Each visible control of the bar and the palette: its box on the screen and its label. */
function controls(page) {
  return page.$$eval('#bar button, #bar select, #bar input, #palette button', (es) => es
    .filter((e) => e.offsetParent !== null && e.type !== 'file')
    .map((e) => {
      const r = e.getBoundingClientRect();
      return {what: e.id || e.textContent.trim() || e.tagName, strip: !!e.closest('#palette'),
              left: r.left, right: r.right,
              top: r.top, w: r.width, h: r.height};
    }));
}

describe('on a phone', () => {
  for (const [width, height] of [[320, 640], [390, 844]]) {
    test(`at ${width}x${height} the world comes first, the tools wrap and fold, controls are 40 px`,
         async () => {
      const b = await open(`${server.url}?size=600x600&paused`, {width, height, touch: true});
      try {
        const {page} = b;
        const box = (sel) => page.$eval(sel, (e) => {
          const r = e.getBoundingClientRect();
          return {top: r.top, bottom: r.bottom, w: r.width, h: r.height};
        });
        for (const open of [false, true]) {
          if (open) await page.tap('#fold');
          await page.waitForFunction((o) => document.getElementById('bar').classList.contains('open') === o,
                                     {}, open);
          await new Promise((r) => setTimeout(r, 200));  // the world refitted to the stage
          const world = await box('#world'), bar = await box('#bar');
          assert.ok(world.bottom <= bar.top + 1, `the world (to ${world.bottom}) above the bar (${bar.top})`);
          assert.ok(world.w * world.h >= (open ? 0.2 : 0.35) * width * height,
                    `the world is ${world.w}x${world.h} of ${width}x${height}`);
          for (const c of await controls(page)) {
            assert.ok(c.w >= 40 && c.h >= 40, `${c.what} is ${c.w}x${c.h}`);
            if (!c.strip) assert.ok(c.right <= width + 0.5, `${c.what} reaches ${c.right} of ${width}`);
          }
          const scroll = await page.evaluate(() => document.documentElement.scrollWidth);
          assert.ok(scroll <= width, `the page is ${scroll} px wide`);
          await page.screenshot({path: join(shots, `web-phone-${width}x${height}${open ? '-more' : ''}.png`)});
        }
        const all = await page.$$eval('#bar button, #bar select', (es) =>
          es.filter((e) => e.offsetParent === null && !e.hidden && e.closest('[hidden]') === null).map((e) => e.id || e.textContent));
        assert.deepEqual(all, [], 'unfolded, every tool is shown');
        assert.equal(await page.$eval('#fan-group', (g) => g.offsetParent), null,
                     'the fans\' way only with a fan');
        assert.deepEqual(b.errors, []);
      } finally {
        await b.close();
      }
    });
  }
});
