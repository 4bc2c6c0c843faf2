// The page: the world on a canvas, the palette, files opened, dropped and saved, and the HUD
// line, around the desktop window's game (the C API's sf_game: tools, strokes, undo steps, the
// hotbar and the keymap), which the page drives with the mouse, pen, finger and keys.
//
// [SECTION] Start
// [SECTION] State
// [SECTION] Palette and bar
// [SECTION] Frame loop and drawing
// [SECTION] Painting with the mouse, pen or finger
// [SECTION] Files
// [SECTION] Keys
import {Engine, Game, LEGEND_ROWS, SandfallError} from './engine.js';
import {Sharing} from './share.js';
import {buildScenePicker, firstWorld, slowWarning} from './start.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

//-----------------------------------------------------------------------------
// [SECTION] Start
//-----------------------------------------------------------------------------

const engine = await Engine.load(window.createSandfall);
// Whether the worlds the page makes have rigid bodies: ?bodies=1 or 0, else the engine's
// default; the bodies button sets it too.
let bodies = params.has('bodies') ? params.get('bodies') !== '0' : engine.defaultWorldDef().bodies;
let table = engine.defaultMaterials;  // for the worlds the page makes; a world keeps its own
let game = null;   // the game, over the world it has now
let world = null;  // game.world, as of the last change of world (worldChanged)

const canvas = $('world');
const ctx = canvas.getContext('2d');
let image = null;
// The overlay: brush outline and tool previews at screen resolution, over the world's pixels.
const overlay = document.createElement('canvas');
overlay.id = 'overlay';
overlay.style.cssText = 'position:absolute;pointer-events:none;image-rendering:auto';
$('stage').append(overlay);
const octx = overlay.getContext('2d');

//-----------------------------------------------------------------------------
// [SECTION] State
//-----------------------------------------------------------------------------

// What the page shows and how: the game itself is in `game`.
const ui = {
  rate: 60,      // steps a second; 0: as fast as it goes
  view: 0,       // 0: materials, 1: heat, 3: air, 4: electric (the C API's SF_VIEW_*)
  zoom: 1, panX: 0, panY: 0,
  replayEnd: -1,  // the end of the replay being played, or -1
  messages: 0,    // the game's messages shown so far
};

const PALETTE_KINDS = ['powder', 'liquid', 'gas', 'fire', 'static'];

/** Whether `material` is a fan, which blows the way it was painted to. */
function paintsFan(material) {
  return world.materials.list[material].behavior === 'fan';
}

let messageTimer = 0;
/** A line in the footer: confirmations fade, errors stay until the next message. */
function say(text, error = false) {
  const m = $('message');
  m.textContent = text;
  m.className = error ? 'error' : '';
  clearTimeout(messageTimer);
  if (!error) messageTimer = setTimeout(() => { m.textContent = ''; }, 6000);
}

function fail(e) {
  if (e instanceof SandfallError) say(`sandfall: ${e.message}`, true);
  else { say(`sandfall: ${e.message || e}`, true); console.error(e); }
}

/** Puts `next` (which the game takes) in the place of the world, as an undo step. */
function setWorld(next, name = '') {
  game.openWorld(next, name);
  ui.replayEnd = -1;
  worldChanged();
}

/** What follows the world the game has: the canvas, the palette, the fit. */
function worldChanged() {
  world = game.world;
  canvas.width = world.width;
  canvas.height = world.height;
  image = ctx.createImageData(world.width, world.height);
  $('bodies').classList.toggle('on', world.bodies);
  buildPalette();
  fit();
  draw();
}

/** The page's controls as the game has them, after anything may have changed them, and the
 *  game's new message. */
function sync() {
  if (game.worldChanged) worldChanged();
  for (const b of document.querySelectorAll('[data-tool]'))
    b.classList.toggle('on', b.dataset.tool === game.tool);
  $('size').value = game.radius;
  $('size-out').textContent = game.radius;
  $('density').value = game.density;
  $('density-out').textContent = `${Math.round(game.density * 100)}%`;
  $('shape').textContent = game.square ? 'square' : 'round';
  $('pause').textContent = game.paused ? 'go on' : 'pause';
  $('pause').classList.toggle('on', game.paused);
  $('fan').value = game.fanDirection;
  $('fan-group').hidden = !paintsFan(game.material);
  showHotbar();
  if (game.messages !== ui.messages) {
    ui.messages = game.messages;
    say(game.message);
  }
  drawOverlay();
}

//-----------------------------------------------------------------------------
// [SECTION] Palette and bar
//-----------------------------------------------------------------------------

function hex(rgb) { return '#' + rgb.toString(16).padStart(6, '0'); }

/** The materials in palette order: by kind, then as in the file; empty is the eraser. */
function paletteOrder() {
  const list = world.materials.list;
  return PALETTE_KINDS.flatMap((k) => list.filter((d) => d.id > 0 && d.kind === k));
}

function buildPalette() {
  const nav = $('palette');
  nav.replaceChildren($('search'));
  const order = paletteOrder();
  let kind = '';
  const button = (d, name) => {
    const b = document.createElement('button');
    b.dataset.material = d.id;
    b.title = d.description;
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = d.id === 0 ? 'transparent' : hex(d.color);
    const k = document.createElement('span');
    k.className = 'key';
    b.append(sw, name, k);
    b.addEventListener('click', () => { game.material = d.id; sync(); });
    return b;
  };
  for (const d of order) {
    if (d.kind !== kind) {
      kind = d.kind;
      const h = document.createElement('h3');
      h.textContent = kind;
      nav.append(h);
    }
    nav.append(button(d, d.name));
  }
  // Empty, the eraser: what a finger, which has no right button, erases with.
  const h = document.createElement('h3');
  h.textContent = 'eraser';
  nav.append(h, button(world.materials.list[0], 'empty'));
  // "Paint over" lists the materials too.
  const over = $('over');
  over.replaceChildren(new Option('anything', -1), new Option('empty', 0),
                       ...order.map((d) => new Option(d.name, d.id)));
  over.value = game.over;
  filterPalette();
  sync();
}

/** The palette's buttons: the one selected, and the hotbar's keys 1 .. 9 beside theirs. */
function showHotbar() {
  const keys = new Map();
  for (let slot = 0; slot < 9; ++slot) keys.set(game.hotbar(slot), slot + 1);
  for (const b of $('palette').querySelectorAll('button')) {
    const id = Number(b.dataset.material);
    b.classList.toggle('on', id === game.material);
    b.querySelector('.key').textContent = keys.get(id) || '';
  }
}

/** The palette narrowed to the materials whose names hold the search. */
function filterPalette() {
  const text = $('search').value.trim().toLowerCase();
  for (const b of $('palette').querySelectorAll('button'))
    b.hidden = text !== '' && !b.textContent.toLowerCase().includes(text);
}

function setTool(tool) {
  game.tool = tool;
  sync();
}

function setRadius(r) {
  game.radius = Math.max(0, Math.min(64, r));
  sync();
}

/** A view's key or button: that view, or back to the materials if it is the one shown. */
function toggleView(v) {
  ui.view = ui.view === v ? 0 : v;
  for (const b of document.querySelectorAll('[data-view]'))
    b.classList.toggle('on', Number(b.dataset.view) === ui.view);
  showLegend();
  draw();
}

/** The heat and air views' legend, in the footer under the world, never over it. */
function showLegend() {
  const c = $('legend');
  c.hidden = ui.view !== 1 && ui.view !== 3;
  if (c.hidden) return;
  const width = 400;
  c.width = width;
  c.height = LEGEND_ROWS;
  const px = new ImageData(width, LEGEND_ROWS);
  px.data.set(engine.legend(ui.view, width));
  c.getContext('2d').putImageData(px, 0, 0);
}

/** Rigid bodies on or off: the world goes on as it is, now with them or without (its undo
 *  steps are let go). */
function toggleBodies() {
  bodies = !world.bodies;
  game.setBodies(bodies);
  $('bodies').classList.toggle('on', world.bodies);
  sync();
}

function undo() { game.undo(); sync(); draw(); }
function redo() { game.redo(); sync(); draw(); }
function clearWorld() { game.clear(); sync(); draw(); }

/** A new empty world of the size of this one (ctrl+n), as an undo step. */
function newWorld() {
  try {
    game.newWorld(world.width, world.height);
    ui.replayEnd = -1;
    sync();
    say(`${game.message}; ?size=WxH in the address makes another size`);
  } catch (e) { fail(e); }
}

for (const b of document.querySelectorAll('[data-tool]'))
  b.addEventListener('click', () => setTool(b.dataset.tool));
$('size').addEventListener('input', (e) => setRadius(Number(e.target.value)));
$('density').addEventListener('input', (e) => { game.density = Number(e.target.value); sync(); });
$('shape').addEventListener('click', () => { game.square = !game.square; sync(); });
$('over').addEventListener('change', (e) => { game.over = Number(e.target.value); e.target.blur(); });
$('fan').addEventListener('change', (e) => {
  game.fanDirection = Number(e.target.value);
  e.target.blur();
  sync();
});
$('pause').addEventListener('click', () => { game.paused = !game.paused; sync(); });
$('step').addEventListener('click', () => { singleSteps++; });
$('rate').addEventListener('change', (e) => { ui.rate = Number(e.target.value); e.target.blur(); });
$('search').addEventListener('input', filterPalette);
$('search').addEventListener('keydown', (e) => {
  if (e.key === 'Enter' || e.key === 'Escape') {
    if (e.key === 'Enter') {
      const id = game.search($('search').value.trim());
      if (id > 0) game.material = id;
      else say(`no material's name holds "${$('search').value.trim()}"`);
    }
    $('search').value = '';
    filterPalette();
    $('search').blur();
    sync();
    e.preventDefault();
  }
});
$('undo').addEventListener('click', undo);
$('redo').addEventListener('click', redo);
$('clear').addEventListener('click', clearWorld);
$('open').addEventListener('click', () => $('file').click());
$('file').addEventListener('change', (e) => {
  openFiles([...e.target.files]);
  e.target.value = '';
});
$('save').addEventListener('click', saveWorld);
$('save-png').addEventListener('click', saveScenePng);
$('shot').addEventListener('click', screenshot);
const sharing = new Sharing({engine, world: () => world, table: () => table, bodies: () => bodies,
                             setWorld, openFiles, say, fail, sharePicture: shareCreation,
                             pause: () => { game.paused = true; sync(); }});
$('share').addEventListener('click', () => sharing.show());
$('demo').addEventListener('click', () => openUrl('scenes/demo.png'));
// On a phone the bar shows the tools alone until unfolded.
$('fold').addEventListener('click', () => {
  const open = $('bar').classList.toggle('open');
  $('fold').setAttribute('aria-expanded', open);
  $('fold').textContent = open ? 'fewer' : 'more';
});
for (const b of document.querySelectorAll('[data-view]'))
  b.addEventListener('click', () => toggleView(Number(b.dataset.view)));
$('help').addEventListener('click', () => $('keys').showModal());
$('bodies').addEventListener('click', toggleBodies);

// The keys, as the keymap both front ends read lists them.
for (const {label, words} of Game.keymap(engine)) $('keys-table').insertRow().append(
  Object.assign(document.createElement('td'), {textContent: label}),
  Object.assign(document.createElement('td'), {textContent: words}));

//-----------------------------------------------------------------------------
// [SECTION] Frame loop and drawing
//-----------------------------------------------------------------------------

/** Scales the world to fit the stage (whole screen pixels per cell when it is larger), times
 *  the zoom, and places the canvas and its overlay at the same spot: centred, then panned. */
function fit() {
  const stage = $('stage');
  const sw = stage.clientWidth, sh = stage.clientHeight;
  let base = Math.min(sw / world.width, sh / world.height);
  if (base >= 1) base = Math.floor(base);
  const scale = base * ui.zoom;
  const w = Math.max(1, Math.round(world.width * scale));
  const h = Math.max(1, Math.round(world.height * scale));
  for (const c of [canvas, overlay]) {
    c.style.position = 'absolute';
    c.style.width = `${w}px`;
    c.style.height = `${h}px`;
    c.style.left = `${Math.round((sw - w) / 2 + ui.panX)}px`;
    c.style.top = `${Math.round((sh - h) / 2 + ui.panY)}px`;
    c.style.transform = '';
  }
  const dpr = window.devicePixelRatio || 1;
  overlay.width = Math.round(w * dpr);
  overlay.height = Math.round(h * dpr);
}

/** Zooms by whole steps about the middle of the stage: the cell there stays there. */
function zoomTo(zoom) {
  const next = Math.max(1, Math.min(8, zoom));
  ui.panX *= next / ui.zoom;
  ui.panY *= next / ui.zoom;
  ui.zoom = next;
  if (ui.zoom === 1) ui.panX = ui.panY = 0;
  fit();
  drawOverlay();
}
new ResizeObserver(() => { if (world) fit(); }).observe($('stage'));

let firstFrame = true;
function draw() {
  image.data.set(world.render(ui.view));
  ctx.putImageData(image, 0, 0);
  drawOverlay();
  if (firstFrame) {
    firstFrame = false;
    const ms = Math.round(performance.now());
    document.documentElement.dataset.firstFrameMs = ms;
    console.log(`sandfall: first frame ${ms} ms after the page began loading`);
  }
}

let hover = null;  // the cell under the pointer
let drag = null;   // the stroke or shape being drawn

function drawOverlay() {
  octx.clearRect(0, 0, overlay.width, overlay.height);
  const s = overlay.width / world.width;
  const centre = (c) => [(c.x + 0.5) * s, (c.y + 0.5) * s];
  octx.lineWidth = Math.max(1, window.devicePixelRatio || 1);
  octx.strokeStyle = 'rgba(255, 255, 255, 0.6)';
  if (drag && drag.tool === 'line') {
    octx.beginPath();
    octx.moveTo(...centre(drag.start));
    octx.lineTo(...centre(drag.last));
    octx.stroke();
  } else if (drag && drag.tool === 'rect') {
    const x0 = Math.min(drag.start.x, drag.last.x), y0 = Math.min(drag.start.y, drag.last.y);
    const x1 = Math.max(drag.start.x, drag.last.x), y1 = Math.max(drag.start.y, drag.last.y);
    octx.strokeRect(x0 * s, y0 * s, (x1 - x0 + 1) * s, (y1 - y0 + 1) * s);
  }
  if (drag && drag.tool === 'body') {
    // The piece being drawn, in its material's colour: it is painted when the stroke ends.
    octx.save();
    octx.globalAlpha = 0.65;
    octx.strokeStyle = octx.fillStyle = hex(world.materials.list[drag.material].color);
    octx.lineWidth = (2 * game.radius + 1) * s;
    octx.lineCap = octx.lineJoin = game.square ? 'square' : 'round';
    octx.beginPath();
    octx.moveTo(...centre(drag.points[0]));
    for (const p of drag.points) octx.lineTo(...centre(p));
    if (drag.points.length === 1) octx.lineTo(...centre(drag.points[0]));
    octx.stroke();
    octx.restore();
  }
  if (hover && ['brush', 'line', 'rect'].includes(game.tool) && paintsFan(game.material)) {
    // The way the fans painted here will blow: an arrow from the middle of the brush.
    const a = game.fanDirection * Math.PI / 4, dx = Math.sin(a), dy = -Math.cos(a);
    const [cx, cy] = centre(hover);
    const len = Math.max((game.radius + 0.5) * s, 6) + 12, tx = cx + dx * len, ty = cy + dy * len;
    octx.save();
    octx.lineWidth = 2 * Math.max(1, window.devicePixelRatio || 1);
    octx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
    octx.beginPath();
    octx.moveTo(cx, cy);
    octx.lineTo(tx, ty);
    octx.lineTo(tx - dx * 7 - dy * 5, ty - dy * 7 + dx * 5);
    octx.moveTo(tx, ty);
    octx.lineTo(tx - dx * 7 + dy * 5, ty - dy * 7 - dx * 5);
    octx.stroke();
    octx.restore();
  }
  if (hover && game.tool !== 'fill' && game.tool !== 'rect') {
    const [cx, cy] = centre(hover);
    const r = (game.radius + 0.5) * s;
    octx.beginPath();
    if (game.square) octx.rect(cx - r, cy - r, 2 * r, 2 * r);
    else octx.arc(cx, cy, r, 0, 2 * Math.PI);
    octx.stroke();
  }
}

let last = performance.now(), owed = 0, singleSteps = 0;
let frames = 0, stepsThisSecond = 0, fps = 0, stepsPerS = 0, hudAt = 0, secondAt = last;

/** Steps the world may take before a replay's end: a replay stops exactly there. */
function stepsAllowed(n) {
  if (ui.replayEnd < 0) return n;
  return Math.max(0, Math.min(n, ui.replayEnd - world.steps));
}

/** Steps the game `k` steps (the brush held still acts again each), and says what the step has
 *  to tell (a body stroke left static). */
function stepWorld(k) {
  paint(() => game.step(k));
  const note = world.stepNote;
  if (note) say(note);
}

function frame(now) {
  const dt = Math.min(now - last, 250);
  last = now;
  let n = 0;
  if (drag) paint(() => game.pointerFrame(now / 1000));  // the wind brush blows
  if (!game.paused) {
    if (ui.rate === 0) {
      // As fast as it goes: steps for most of a frame at 60 Hz.
      const until = performance.now() + 12;
      do { const k = stepsAllowed(1); if (k === 0) break; stepWorld(k); n += k; }
      while (performance.now() < until);
    } else {
      owed += dt * ui.rate / 1000;
      let k = Math.floor(owed);
      owed -= k;
      // Behind by more than a few frames (a busy world): drop the debt rather than stall.
      if (k > Math.max(8, ui.rate / 15)) { k = Math.ceil(ui.rate / 60); owed = 0; }
      k = stepsAllowed(k);
      if (k > 0) stepWorld(k);
      n += k;
    }
  }
  singleSteps += game.takeSingleSteps();
  if (singleSteps > 0) {
    const k = stepsAllowed(singleSteps);
    singleSteps = 0;
    if (k > 0) stepWorld(k);
    n += k;
  }
  if (ui.replayEnd >= 0 && world.steps >= ui.replayEnd) replayFinished();
  if (game.messages !== ui.messages) sync();
  // A paused world is drawn again only when it changes (painting draws at once).
  if (n > 0) draw();
  frames++;  // the frames the page runs, drawn anew or not: a paused world is still 60 fps
  stepsThisSecond += n;
  if (now - secondAt >= 1000) {
    fps = Math.round(frames * 1000 / (now - secondAt));
    stepsPerS = Math.round(stepsThisSecond * 1000 / (now - secondAt));
    frames = 0; stepsThisSecond = 0; secondAt = now;
  }
  if (now - hudAt > 200) { hudAt = now; hud(); }
  requestAnimationFrame(frame);
}

function hud() {
  const parts = [`${fps} fps`, `${stepsPerS} steps/s`, `${world.particles} particles`,
                 `step ${world.steps}`];
  if (world.bodies) {
    const n = world.bodyCount;
    parts.splice(3, 0, `${n} ${n === 1 ? 'body' : 'bodies'}`);
  }
  if (game.paused) parts.push(`paused · hash ${world.hash}`);
  if (hover) {
    const id = world.materialAt(hover.x, hover.y);
    if (id >= 0) {
      const t = world.temperatureAt(hover.x, hover.y);
      let under = `${world.materials.list[id].name} at (${hover.x}, ${hover.y}), ${Math.round(t)} °C`;
      const charge = world.chargeAt(hover.x, hover.y);
      if (charge > 0) under += charge === 1 ? ', pulse' : ', resting';
      if (ui.view === 3) {
        const [wx, wy] = world.windAt(hover.x, hover.y);
        const p = world.pressureAt(hover.x, hover.y);
        under += `, pressure ${p >= 0 ? '+' : ''}${p.toFixed(1)}, wind ${Math.hypot(wx, wy).toFixed(2)}`;
      }
      parts.push(under);
    }
  }
  if (ui.replayEnd >= 0) parts.push(`replay to step ${ui.replayEnd}`);
  $('hud').textContent = parts.join(' · ');
  $('undo').disabled = game.undoSteps === 0;
  $('redo').disabled = game.redoSteps === 0;
}

function replayFinished() {
  ui.replayEnd = -1;
  game.paused = true;
  sync();
  say(`replay done at step ${world.steps}: hash ${world.hash}`);
}

//-----------------------------------------------------------------------------
// [SECTION] Painting with the mouse, pen or finger
//-----------------------------------------------------------------------------

function cellOf(e) {
  const r = canvas.getBoundingClientRect();
  return {x: Math.floor((e.clientX - r.left) / r.width * world.width),
          y: Math.floor((e.clientY - r.top) / r.height * world.height)};
}

function paint(action) {
  try { action(); } catch (e) { fail(e); }
}

canvas.addEventListener('pointerdown', (e) => {
  if (drag) return;  // one finger paints; the others are ignored
  e.preventDefault();
  canvas.focus();
  canvas.setPointerCapture(e.pointerId);
  const c = cellOf(e);
  hover = c;
  if (e.button === 1) {
    drag = {id: e.pointerId, tool: 'pan', x: e.clientX, y: e.clientY};
    return;
  }
  // What the game paints is its own; the page keeps the drag to draw its previews.
  const erase = e.button === 2;
  let tool = e.shiftKey ? 'line' : game.tool;
  if (erase && (tool === 'wind' || tool === 'spark' || tool === 'body')) tool = 'brush';
  drag = {id: e.pointerId, tool, material: erase ? 0 : game.material, start: c, last: c,
          points: [c]};
  paint(() => game.pointerDown(c.x, c.y, erase, e.shiftKey, e.timeStamp / 1000));
  if (tool === 'fill') drag = null;
  sync();
  draw();
});

canvas.addEventListener('pointermove', (e) => {
  const c = cellOf(e);
  hover = c;
  if (drag && drag.id === e.pointerId && drag.tool === 'pan') {
    ui.panX += e.clientX - drag.x;
    ui.panY += e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    fit();
  } else if (!drag || drag.id === e.pointerId) {
    paint(() => game.pointerMove(c.x, c.y, e.timeStamp / 1000));
    if (drag && (c.x !== drag.last.x || c.y !== drag.last.y)) {
      if (drag.tool === 'body') drag.points.push(c);
      drag.last = c;
      if (drag.tool === 'brush' || drag.tool === 'spark') draw();
    }
  }
  drawOverlay();
});

function endDrag(e) {
  if (!drag || drag.id !== e.pointerId) return;
  const d = drag;
  drag = null;
  if (d.tool !== 'pan') {
    const c = e.type === 'pointercancel' ? d.last : cellOf(e);
    paint(() => game.pointerUp(c.x, c.y, e.timeStamp / 1000));
  }
  if (e.pointerType !== 'mouse') hover = null;
  sync();
  draw();
}
canvas.addEventListener('pointerup', endDrag);
canvas.addEventListener('pointercancel', endDrag);
canvas.addEventListener('pointerleave', () => { if (!drag) { hover = null; drawOverlay(); } });
canvas.addEventListener('contextmenu', (e) => e.preventDefault());
// The middle button pans the world, not the page.
canvas.addEventListener('mousedown', (e) => { if (e.button === 1) e.preventDefault(); });
canvas.addEventListener('wheel', (e) => {
  e.preventDefault();
  setRadius(game.radius + (e.deltaY < 0 ? 1 : -1));
}, {passive: false});

//-----------------------------------------------------------------------------
// [SECTION] Files
//-----------------------------------------------------------------------------

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
const isPng = (b) => PNG_SIGNATURE.every((v, i) => b[i] === v);
const baseName = (path) => path.split(/[\\/]/).pop();

/** A PNG's exact pixels, decoded by the browser: no colour management, no premultiplying. */
async function decodePng(bytes, name) {
  let bitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes], {type: 'image/png'}),
                                     {premultiplyAlpha: 'none', colorSpaceConversion: 'none'});
  } catch {
    throw new SandfallError(`${name}: not a PNG image the browser can read`, 2);
  }
  if (bitmap.width > 8192 || bitmap.height > 8192)
    throw new SandfallError(`${name}: ${bitmap.width}x${bitmap.height} is larger than a scene can be (8192x8192)`, 2);
  const c = new OffscreenCanvas(bitmap.width, bitmap.height);
  const g = c.getContext('2d', {willReadFrequently: true});
  g.drawImage(bitmap, 0, 0);
  return {rgba: g.getImageData(0, 0, bitmap.width, bitmap.height).data,
          width: bitmap.width, height: bitmap.height};
}

async function sceneWorld(bytes, name, seed) {
  const png = await decodePng(bytes, name);
  return engine.worldFromRgba(table, png.rgba, name,
                              {width: png.width, height: png.height, seed, bodies});
}

/** What a file is, by its bytes (and, for a materials file, its name). */
function kindOf(file) {
  if (engine.isSave(file.bytes)) return 'save';
  if (isPng(file.bytes)) return engine.isCreation(file.bytes) ? 'creation' : 'png';
  const head = new TextDecoder().decode(file.bytes.subarray(0, 64));
  if (head.startsWith('sandfall-replay')) return 'replay';
  if (/\.toml$/i.test(file.name)) return 'materials';
  return 'unknown';
}

/** Opens what the player picked or dropped; on any error the world stays as it was. */
async function openFiles(list) {
  try {
    const files = await Promise.all(list.map(async (f) =>
      ({name: f.name, bytes: new Uint8Array(await f.arrayBuffer())})));
    for (const f of files) f.kind = kindOf(f);
    const replay = files.find((f) => f.kind === 'replay');
    if (replay) return await openReplay(replay, files);
    if (files.length !== 1)
      throw new SandfallError('open one file at a time (or a replay with its scene)', 2);
    await openFile(files[0]);
  } catch (e) {
    fail(e);
  }
}

async function openFile(f) {
  switch (f.kind) {
    case 'save':
      setWorld(engine.loadWorld(table, f.bytes, f.name, {bodies}), f.name);
      break;
    case 'png':
      setWorld(await sceneWorld(f.bytes, f.name, world.seed), f.name);
      break;
    case 'creation':
      setWorld(engine.worldFromCreation(table, f.bytes, f.name, {bodies}), f.name);
      break;
    case 'materials': {
      const next = engine.parseMaterials(new TextDecoder().decode(f.bytes), f.name);
      let moved, dropped;
      try {
        [moved, dropped] = world.withMaterials(next);
      } catch (e) {
        next.free();
        throw e;
      }
      if (table !== engine.defaultMaterials) table.free();
      table = next;
      setWorld(moved, f.name);
      say(`${f.name}: ${table.list.length} materials` +
          (dropped ? `; emptied ${dropped} cells of materials it lacks` : ''));
      return;
    }
    default:
      throw new SandfallError(
        `${f.name}: neither a scene PNG, a .sand save, a replay nor a materials file`, 2);
  }
  sync();  // the game says it opened, and how to have the last world back
}

async function openReplay(f, files) {
  const replay = engine.parseReplay(table, new TextDecoder().decode(f.bytes), f.name);
  try {
    let scene = null;
    if (replay.scene) {
      const want = baseName(replay.scene);
      const s = files.find((g) => g !== f && g.name === want);
      if (!s)
        throw new SandfallError(`${f.name}: the replay begins from the scene ${replay.scene}: ` +
                                `open the replay and ${want} together`, 2);
      scene = s.kind === 'save' ? engine.loadWorld(table, s.bytes, s.name, {bodies})
                                : await sceneWorld(s.bytes, s.name, replay.seed);
    }
    let started;
    try {
      started = engine.startReplay(replay, scene, {bodies});
    } finally {
      if (scene) scene.free();
    }
    setWorld(started, f.name);
    ui.replayEnd = replay.end;
    game.paused = false;
    sync();
    say(`playing ${f.name} to step ${replay.end}`);
  } finally {
    replay.free();
  }
}

async function openUrl(url) {
  try {
    const r = await fetch(url);
    if (!r.ok) throw new SandfallError(`${url}: ${r.status} ${r.statusText}`, 2);
    await openFiles([new File([await r.arrayBuffer()], baseName(url))]);
  } catch (e) {
    fail(e);
  }
}

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function saveWorld() {
  try {
    download(new Blob([game.save()], {type: 'application/octet-stream'}), 'world.sand');
    say(`saved world.sand at step ${game.shownStep}`);
  } catch (e) {
    fail(e);
  }
}

function saveScenePng() {
  const c = new OffscreenCanvas(world.width, world.height);
  const g = c.getContext('2d');
  const px = new ImageData(world.width, world.height);
  px.data.set(world.render(2));
  g.putImageData(px, 0, 0);
  c.convertToBlob({type: 'image/png'}).then((b) => download(b, 'scene.png'), fail);
}

/** Downloads the world as a creation: its picture, with the whole world inside. */
function shareCreation() {
  const c = new OffscreenCanvas(world.width, world.height);
  const px = new ImageData(world.width, world.height);
  px.data.set(world.render(0));
  c.getContext('2d').putImageData(px, 0, 0);
  c.convertToBlob({type: 'image/png'}).then(async (b) => {
    const bytes = world.creation(new Uint8Array(await b.arrayBuffer()), 'a sandfall world');
    download(new Blob([bytes], {type: 'image/png'}), 'creation.png');
    say(`shared creation.png at step ${world.steps}: a picture that opens as this world`);
  }).catch(fail);
}

function screenshot() {
  canvas.toBlob((b) => download(b, 'sandfall.png'), 'image/png');
}

addEventListener('dragover', (e) => { e.preventDefault(); $('drop').hidden = false; });
addEventListener('dragleave', (e) => { if (!e.relatedTarget) $('drop').hidden = true; });
addEventListener('drop', (e) => {
  e.preventDefault();
  $('drop').hidden = true;
  openFiles([...e.dataTransfer.files]);
});

//-----------------------------------------------------------------------------
// [SECTION] Keys
//-----------------------------------------------------------------------------

/** What the page does of the keymap's actions that are not the game's own. */
const PAGE_ACTIONS = {
  'heat': () => toggleView(1),
  'air': () => toggleView(3),
  'electric': () => toggleView(4),
  'zoom-in': () => zoomTo(ui.zoom + 1),
  'zoom-out': () => zoomTo(ui.zoom - 1),
  'fit': () => { ui.panX = ui.panY = 0; zoomTo(1); },
  'save': saveWorld,
  'open': () => $('file').click(),
  'share': shareCreation,
  'new': newWorld,
  'screenshot': screenshot,
  'search': () => $('search').focus(),
  'help': () => ($('keys').open ? $('keys').close() : $('keys').showModal()),
  'clip': () => say('GIF clips are made by the desktop window (F9) and sandfall run --gif'),
  'reload': () => say('open a materials file (or drop one) to use it in the page'),
  'mute': () => say('the page makes no sound (the desktop window does; m mutes it there)'),
  'undo': draw, 'redo': draw, 'clear': draw, 'pick': () => {},
};

addEventListener('keydown', (e) => {
  // Typing in a field (the search, after /) is typing, never the game's keys.
  if (e.target.matches('input:not([type=range]), select, textarea')) return;
  if ($('keys').open && e.key !== 'F1' && e.key !== '?' && e.key !== 'Escape') return;
  if (e.key === 'Escape') return;  // the browser closes the keys with it
  const ctrl = e.ctrlKey || e.metaKey;
  let action = '';
  paint(() => { action = game.key(e.key, ctrl, e.shiftKey); });
  if (!action) return;
  e.preventDefault();
  sync();  // what the game did, and said
  if (PAGE_ACTIONS[action]) PAGE_ACTIONS[action]();
});

// The first world: ?scene=URL, ?size=WxH and ?seed=S as on the command line; 600x600 empty. A
// size or seed that is refused is said, and the default is made; a size too large to play is
// said before it is made.
{
  const start = firstWorld(params);
  const slow = slowWarning(start.width, start.height);
  if (slow && !confirm(slow)) {
    start.errors.push(`${start.width}x${start.height} not made: 600x600 instead`);
    start.width = start.height = 600;
  }
  try {
    game = new Game(engine, engine.createWorld(table, {width: start.width, height: start.height,
                                                       seed: start.seed, bodies}));
  } catch (e) {
    start.errors.push(e.message);
    game = new Game(engine, engine.createWorld(table, {bodies}));
  }
  game.radius = 4;
  worldChanged();
  if (start.errors.length) say(`sandfall: ${start.errors.join('; ')}`, true);
  if (params.get('scene')) await openUrl(params.get('scene'));
  buildScenePicker($('scene'), openUrl, params.get('scene'));
  await sharing.openFromLocation();
  if (params.get('paused') !== null) game.paused = true;
  sync();
  requestAnimationFrame(frame);
  document.documentElement.dataset.ready = 'true';
}
