// The page: the world on a canvas, the palette, the tools and keys of the desktop window
// (README "Playing"), files opened, dropped and saved, and the HUD line.
//
// [SECTION] Start
// [SECTION] State
// [SECTION] Palette and bar
// [SECTION] Frame loop and drawing
// [SECTION] Painting with the mouse, pen or finger
// [SECTION] Files
// [SECTION] Keys
import {Engine, LEGEND_ROWS, SandfallError} from './engine.js';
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
let table = engine.defaultMaterials;  // for new worlds; a world keeps its own
let world = null;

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

const game = {
  material: 0,
  tool: 'brush',
  radius: 4,
  square: false,
  density: 0.6,  // for powders, liquids and gases; solids are painted whole
  over: -1,      // paint only over this material (0: empty); -1: anything
  fanDirection: 0,  // the way a fan painted blows: eighths of a turn clockwise from up
  paused: false,
  rate: 60,      // steps a second; 0: as fast as it goes
  singleSteps: 0,
  view: 0,       // 0: materials, 1: heat, 3: air, 4: electric (the C API's SF_VIEW_*)
  zoom: 1, panX: 0, panY: 0,
  replayEnd: -1,  // the end of the replay being played, or -1
};

const SPRINKLED = new Set(['powder', 'liquid', 'gas']);
const PALETTE_KINDS = ['powder', 'liquid', 'gas', 'fire', 'static'];

/** The brush for a stroke of `material`, as the window makes it. */
function strokeBrush(material) {
  const kind = world.materials.list[material].kind;
  const sprinkled = material !== 0 && SPRINKLED.has(kind);
  return {radius: game.radius, square: game.square, density: sprinkled ? game.density : 1,
          onlyOver: game.over, direction: paintsFan(material) ? game.fanDirection : 0};
}

const DIRECTIONS = ['up', 'up-right', 'right', 'down-right', 'down', 'down-left', 'left', 'up-left'];
/** Whether `material` is a fan, which blows the way it was painted to. */
function paintsFan(material) {
  return world.materials.list[material].behavior === 'fan';
}

/** The way fans are painted to blow: 0 up, 2 right, ... 7 up-left. */
function setFanDirection(d) {
  game.fanDirection = ((d % 8) + 8) % 8;
  $('fan').value = game.fanDirection;
  drawOverlay();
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

/** Puts `next` in the place of the world, which is freed. */
function setWorld(next) {
  if (world) world.free();
  world = next;
  canvas.width = world.width;
  canvas.height = world.height;
  image = ctx.createImageData(world.width, world.height);
  game.replayEnd = -1;
  $('bodies').classList.toggle('on', world.bodies);
  buildPalette();
  fit();
  draw();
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
  nav.replaceChildren();
  const order = paletteOrder();
  if (!order.some((d) => d.id === game.material)) {
    const sand = world.materials.find('sand');
    game.material = sand > 0 ? sand : (order[0] ? order[0].id : 0);
  }
  let kind = '';
  order.forEach((d, n) => {
    if (d.kind !== kind) {
      kind = d.kind;
      const h = document.createElement('h3');
      h.textContent = kind;
      nav.append(h);
    }
    const b = document.createElement('button');
    b.dataset.material = d.id;
    b.title = d.description;
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = hex(d.color);
    b.append(sw, d.name);
    if (n < 9) {
      const k = document.createElement('span');
      k.className = 'key';
      k.textContent = n + 1;
      b.append(k);
    }
    b.addEventListener('click', () => select(d.id));
    nav.append(b);
  });
  // "Paint over" lists the materials too.
  const over = $('over');
  over.replaceChildren(new Option('anything', -1), new Option('empty', 0),
                       ...order.map((d) => new Option(d.name, d.id)));
  if (game.over >= world.materials.list.length) game.over = -1;
  over.value = game.over;
  select(game.material);
}

function select(id) {
  game.material = id;
  $('fan-group').hidden = !paintsFan(id);
  for (const b of $('palette').querySelectorAll('button'))
    b.classList.toggle('on', Number(b.dataset.material) === id);
}

function setTool(tool) {
  game.tool = tool;
  for (const b of document.querySelectorAll('[data-tool]'))
    b.classList.toggle('on', b.dataset.tool === tool);
}

function setRadius(r) {
  game.radius = Math.max(0, Math.min(64, r));
  $('size').value = game.radius;
  $('size-out').textContent = game.radius;
}

function setPaused(p) {
  game.paused = p;
  $('pause').textContent = p ? 'go on' : 'pause';
  $('pause').classList.toggle('on', p);
}

function setSquare(s) {
  game.square = s;
  $('shape').textContent = s ? 'square' : 'round';
}

/** A view's key or button: that view, or back to the materials if it is the one shown. */
function toggleView(v) {
  game.view = game.view === v ? 0 : v;
  for (const b of document.querySelectorAll('[data-view]'))
    b.classList.toggle('on', Number(b.dataset.view) === game.view);
  showLegend();
  draw();
}

/** The heat and air views' legend, in the footer under the world, never over it. */
function showLegend() {
  const c = $('legend');
  c.hidden = game.view !== 1 && game.view !== 3;
  if (c.hidden) return;
  const width = 400;
  c.width = width;
  c.height = LEGEND_ROWS;
  const px = new ImageData(width, LEGEND_ROWS);
  px.data.set(engine.legend(game.view, width));
  c.getContext('2d').putImageData(px, 0, 0);
}

/** Rigid bodies on or off: the world goes on as it is, now with them or without (its undo
 *  steps are let go). */
function toggleBodies() {
  bodies = !world.bodies;
  try {
    setWorld(engine.loadWorld(table, world.save(), 'world.sand', {bodies}));
    say(bodies ? 'rigid bodies on: loose pieces of rigid solids fall (the body brush, d, drops one)'
                      : 'rigid bodies off: rigid solids stay where they are');
  } catch (e) { fail(e); }
}

function undo() { if (world.undo()) draw(); else say('nothing to undo'); }
function redo() { if (world.redo()) draw(); else say('nothing to redo'); }
function clearWorld() { world.clear(); draw(); }

for (const b of document.querySelectorAll('[data-tool]'))
  b.addEventListener('click', () => setTool(b.dataset.tool));
$('size').addEventListener('input', (e) => setRadius(Number(e.target.value)));
$('shape').addEventListener('click', () => setSquare(!game.square));
$('over').addEventListener('change', (e) => { game.over = Number(e.target.value); e.target.blur(); });
$('fan').addEventListener('change', (e) => { setFanDirection(Number(e.target.value)); e.target.blur(); });
$('pause').addEventListener('click', () => setPaused(!game.paused));
$('step').addEventListener('click', () => { game.singleSteps++; });
$('rate').addEventListener('change', (e) => { game.rate = Number(e.target.value); e.target.blur(); });
// A button clicked with the mouse gives the keyboard back to the world, so that space pauses
// rather than pressing the button again.
document.addEventListener('click', (e) => {
  const b = e.target.closest('button');
  if (b && e.detail > 0) b.blur();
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
                             pause: () => setPaused(true)});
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

const KEYS = [
  ['left drag', 'paint the selected material'], ['right drag', 'erase'],
  ['shift + drag', 'a straight line'], ['B / L / R / F', 'brush, line, rectangle, flood fill'],
  ['W', 'wind brush: drag to blow the air the way and as fast as you drag; held still, it keeps blowing that wind'],
  ['S', 'spark brush: click or drag to spark the conductors under it; held still, it sparks them again as soon as they are ready'],
  ['t / shift+t', 'turn the way a fan painted blows (an arrow at the cursor); painting fans over fans turns them'],
  ['D', 'body brush: what one stroke paints of a rigid solid falls as one loose piece (bodies on)'],
  ['wheel, [ ]', 'brush size (0 to 64)'], ['tab', 'round or square brush'],
  ['1 .. 9', 'select the n-th material of the palette'], ['space', 'pause or go on'],
  ['.', 'one step'], ['c', 'clear the world'], ['ctrl+z / ctrl+y', 'undo / redo'],
  ['ctrl+s', 'save the world (.sand)'],
  ['ctrl+o, or drop', 'open a scene PNG, a .sand save, a replay or a materials file'],
  ['h / v / e', 'heat view / air view (pressure, wind) / electric view (pulses)'],
  ['F12', 'screenshot PNG'], ['+ / - / 0, middle drag', 'zoom, reset, pan'],
  ['F1 or ?', 'these keys'],
];
for (const [k, what] of KEYS) $('keys-table').insertRow().append(
  Object.assign(document.createElement('td'), {textContent: k}),
  Object.assign(document.createElement('td'), {textContent: what}));

//-----------------------------------------------------------------------------
// [SECTION] Frame loop and drawing
//-----------------------------------------------------------------------------

/** Scales the world to fit the stage: whole screen pixels per cell when it is larger. */
function fit() {
  const stage = $('stage');
  const sw = stage.clientWidth, sh = stage.clientHeight;
  let base = Math.min(sw / world.width, sh / world.height);
  if (base >= 1) base = Math.floor(base);
  const scale = base * game.zoom;
  const w = Math.max(1, Math.round(world.width * scale));
  const h = Math.max(1, Math.round(world.height * scale));
  for (const c of [canvas, overlay]) {
    c.style.width = `${w}px`;
    c.style.height = `${h}px`;
    c.style.transform = `translate(${game.panX}px, ${game.panY}px)`;
  }
  const dpr = window.devicePixelRatio || 1;
  overlay.width = Math.round(w * dpr);
  overlay.height = Math.round(h * dpr);
  // The overlay sits exactly over the canvas (both centred in the stage's grid).
  overlay.style.left = `${(sw - w) / 2}px`;
  overlay.style.top = `${(sh - h) / 2}px`;
}
new ResizeObserver(() => { if (world) fit(); }).observe($('stage'));

let firstFrame = true;
function draw() {
  image.data.set(world.render(game.view));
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

/** The spark or wind brush held still: once the world has stepped since it last acted, it
 *  sparks again (what is ready takes a pulse) or blows the stroke's last wind again. */
function holdBrush() {
  if (!drag || drag.actedAt === world.steps) return;
  const c = drag.last;
  if (drag.tool === 'spark') {
    paint(() => world.spark(c.x, c.y, c.x, c.y, {radius: game.radius, square: game.square,
                                                 density: 1, onlyOver: -1}));
  } else if (drag.tool === 'wind' && drag.wind) {
    paint(() => world.blow(c.x, c.y, c.x, c.y, drag.wind[0], drag.wind[1], game.radius));
  } else {
    return;
  }
  drag.actedAt = world.steps;
}

let last = performance.now(), owed = 0;
let frames = 0, stepsThisSecond = 0, fps = 0, stepsPerS = 0, hudAt = 0, secondAt = last;

/** Steps the world may take before a replay's end: a replay stops exactly there. */
function stepsAllowed(n) {
  if (game.replayEnd < 0) return n;
  return Math.max(0, Math.min(n, game.replayEnd - world.steps));
}

/** Steps the world `k` steps, and says what the step has to tell (a body stroke left static). */
function stepWorld(k) {
  world.step(k);
  const note = world.stepNote;
  if (note) say(note);
}

function frame(now) {
  const dt = Math.min(now - last, 250);
  last = now;
  let n = 0;
  if (!game.paused) {
    if (game.rate === 0) {
      // As fast as it goes: steps for most of a frame at 60 Hz.
      const until = performance.now() + 12;
      do { const k = stepsAllowed(1); if (k === 0) break; stepWorld(k); n += k; }
      while (performance.now() < until);
    } else {
      owed += dt * game.rate / 1000;
      let k = Math.floor(owed);
      owed -= k;
      // Behind by more than a few frames (a busy world): drop the debt rather than stall.
      if (k > Math.max(8, game.rate / 15)) { k = Math.ceil(game.rate / 60); owed = 0; }
      k = stepsAllowed(k);
      if (k > 0) stepWorld(k);
      n += k;
    }
  }
  if (game.singleSteps > 0) {
    const k = stepsAllowed(game.singleSteps);
    game.singleSteps = 0;
    if (k > 0) stepWorld(k);
    n += k;
  }
  if (n > 0) holdBrush();
  if (game.replayEnd >= 0 && world.steps >= game.replayEnd) replayFinished();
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
      if (game.view === 3) {
        const [wx, wy] = world.windAt(hover.x, hover.y);
        const p = world.pressureAt(hover.x, hover.y);
        under += `, pressure ${p >= 0 ? '+' : ''}${p.toFixed(1)}, wind ${Math.hypot(wx, wy).toFixed(2)}`;
      }
      parts.push(under);
    }
  }
  if (game.replayEnd >= 0) parts.push(`replay to step ${game.replayEnd}`);
  $('hud').textContent = parts.join(' · ');
  $('undo').disabled = world.undoSteps === 0;
  $('redo').disabled = world.redoSteps === 0;
}

function replayFinished() {
  game.replayEnd = -1;
  setPaused(true);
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
  const erase = e.button === 2;
  const material = erase ? 0 : game.material;
  let tool = e.shiftKey && game.tool === 'brush' ? 'line' : game.tool;
  // The right button erases with the brush.
  if (erase && (tool === 'wind' || tool === 'spark' || tool === 'body')) tool = 'brush';
  drag = {id: e.pointerId, tool, material, start: c, last: c, at: e.timeStamp, points: [c],
          actedAt: world.steps, wind: null};
  if (tool === 'wind') {
    paint(() => world.beginStroke());  // it blows once the pointer moves
  } else if (tool === 'spark') {
    paint(() => {
      world.beginStroke();
      world.spark(c.x, c.y, c.x, c.y, {radius: game.radius, square: game.square, density: 1,
                                       onlyOver: -1});
    });
  } else if (tool === 'brush') {
    paint(() => {
      world.beginStroke();
      world.line(c.x, c.y, c.x, c.y, material, strokeBrush(material));
    });
  } else if (tool === 'fill') {
    paint(() => world.fill(c.x, c.y, material));
    drag = null;
  }
  draw();
});

canvas.addEventListener('pointermove', (e) => {
  const c = cellOf(e);
  hover = c;
  if (drag && drag.id === e.pointerId) {
    if (drag.tool === 'pan') {
      game.panX += e.clientX - drag.x;
      game.panY += e.clientY - drag.y;
      drag.x = e.clientX;
      drag.y = e.clientY;
      fit();
    } else if (drag.tool === 'wind' && (c.x !== drag.last.x || c.y !== drag.last.y)) {
      // As the window's: half a cell a step of wind for each cell a step of the drag (60 steps
      // a second, at least one step's time), at most 4.
      const from = drag.last;
      const steps = Math.max((e.timeStamp - drag.at) * 60 / 1000, 1);
      let wx = (c.x - from.x) / steps * 0.5, wy = (c.y - from.y) / steps * 0.5;
      const speed = Math.hypot(wx, wy);
      if (speed > 4) { wx *= 4 / speed; wy *= 4 / speed; }
      paint(() => world.blow(from.x, from.y, c.x, c.y, wx, wy, game.radius));
      drag.wind = [wx, wy];
      drag.actedAt = world.steps;
      drag.last = c;
      drag.at = e.timeStamp;
      draw();
    } else if (drag.tool === 'spark' && (c.x !== drag.last.x || c.y !== drag.last.y)) {
      const from = drag.last;
      paint(() => world.spark(from.x, from.y, c.x, c.y, {radius: game.radius, square: game.square,
                                                         density: 1, onlyOver: -1}));
      drag.actedAt = world.steps;
      drag.last = c;
      draw();
    } else if (drag.tool === 'body') {
      if (c.x !== drag.last.x || c.y !== drag.last.y) drag.points.push(c);
      drag.last = c;
    } else if (drag.tool === 'brush') {
      const from = drag.last;
      paint(() => world.line(from.x, from.y, c.x, c.y, drag.material, strokeBrush(drag.material)));
      drag.last = c;
      draw();
    } else {
      drag.last = c;
    }
  }
  drawOverlay();
});

function endDrag(e) {
  if (!drag || drag.id !== e.pointerId) return;
  const d = drag;
  drag = null;
  if (d.tool === 'line') {
    paint(() => {
      world.beginStroke();
      world.line(d.start.x, d.start.y, d.last.x, d.last.y, d.material, strokeBrush(d.material));
    });
  } else if (d.tool === 'rect') {
    paint(() => world.rect(d.start.x, d.start.y, d.last.x, d.last.y, d.material,
                           strokeBrush(d.material)));
  } else if (d.tool === 'body') {
    // The whole stroke at once, before the next step: one piece, as in the window.
    paint(() => {
      world.beginStroke();
      const b = strokeBrush(d.material);
      world.body(d.start.x, d.start.y, d.start.x, d.start.y, d.material, b);
      for (let i = 1; i < d.points.length; ++i)
        world.body(d.points[i - 1].x, d.points[i - 1].y, d.points[i].x, d.points[i].y, d.material, b);
    });
    if (!world.bodies) say('rigid bodies are off, so this stays put: the bodies button turns them on');
  }
  if (e.pointerType !== 'mouse') hover = null;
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
  drawOverlay();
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
    if (replay) return openReplay(replay, files);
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
      setWorld(engine.loadWorld(table, f.bytes, f.name, {bodies}));
      break;
    case 'png':
      setWorld(await sceneWorld(f.bytes, f.name, world.seed));
      break;
    case 'creation':
      setWorld(engine.worldFromCreation(table, f.bytes, f.name, {bodies}));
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
      setWorld(moved);
      say(`${f.name}: ${table.list.length} materials` +
          (dropped ? `; emptied ${dropped} cells of materials it lacks` : ''));
      return;
    }
    default:
      throw new SandfallError(
        `${f.name}: neither a scene PNG, a .sand save, a replay nor a materials file`, 2);
  }
  say(`opened ${f.name}`);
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
    setWorld(started);
    game.replayEnd = replay.end;
    setPaused(false);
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
    download(new Blob([world.save()], {type: 'application/octet-stream'}), 'world.sand');
    say(`saved world.sand at step ${world.steps}`);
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

addEventListener('keydown', (e) => {
  if (e.target.matches('input:not([type=range]), select, textarea')) return;
  if ($('keys').open && e.key !== 'F1' && e.key !== '?') return;
  const ctrl = e.ctrlKey || e.metaKey;
  const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  let handled = true;
  if (ctrl) {
    if (key === 'z') e.shiftKey ? redo() : undo();
    else if (key === 'y') redo();
    else if (key === 's') saveWorld();
    else if (key === 'o') $('file').click();
    else handled = false;
  } else if (key === ' ') setPaused(!game.paused);
  else if (key === '.') game.singleSteps++;
  else if (key === 'c') clearWorld();
  else if (key === 'F1' || key === '?') $('keys').open ? $('keys').close() : $('keys').showModal();
  else if (key === 'F12') screenshot();
  else if (key === 'F9') say('GIF clips are made by the desktop window (F9) and sandfall run --gif');
  else if (key === 'h') toggleView(1);
  else if (key === 'v') toggleView(3);
  else if (key === 'e') toggleView(4);
  else if (key === 'w') setTool('wind');
  else if (key === 's') setTool('spark');
  else if (key === 'd') setTool('body');
  else if (key === '[') setRadius(game.radius - 1);
  else if (key === ']') setRadius(game.radius + 1);
  else if (key === '+' || key === '=') { game.zoom = Math.min(8, game.zoom + 1); fit(); }
  else if (key === '-') { game.zoom = Math.max(1, game.zoom - 1); fit(); }
  else if (key === '0') { game.zoom = 1; game.panX = game.panY = 0; fit(); }
  else if (key === 'b') setTool('brush');
  else if (key === 'l') setTool('line');
  else if (key === 'r') setTool('rect');
  else if (key === 't' || key === 'T') {
    setFanDirection(game.fanDirection + (e.shiftKey ? -1 : 1));
    say(`fans painted blow ${DIRECTIONS[game.fanDirection]} (painted over a fan, a fan turns it)`);
  }
  else if (key === 'f') setTool('fill');
  else if (key === 'Tab') setSquare(!game.square);
  else if (key >= '1' && key <= '9') {
    const d = paletteOrder()[Number(key) - 1];
    if (d) select(d.id);
  } else handled = false;
  if (handled) {
    e.preventDefault();
    drawOverlay();
  }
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
    setWorld(engine.createWorld(table, {width: start.width, height: start.height,
                                        seed: start.seed, bodies}));
  } catch (e) {
    start.errors.push(e.message);
    setWorld(engine.createWorld(table, {bodies}));
  }
  if (start.errors.length) say(`sandfall: ${start.errors.join('; ')}`, true);
  setRadius(game.radius);
  if (params.get('scene')) await openUrl(params.get('scene'));
  buildScenePicker($('scene'), openUrl, params.get('scene'));
  await sharing.openFromLocation();
  if (params.get('paused') !== null) setPaused(true);
  requestAnimationFrame(frame);
  document.documentElement.dataset.ready = 'true';
}
