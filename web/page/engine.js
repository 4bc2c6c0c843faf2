// The engine for JavaScript: the C API (capi/include/sandfall/sandfall.h) of the WebAssembly
// module wrapped in classes, with C strings, bytes and errors taken care of. Used by the page
// and by the tests under node.

const OK = 0;

/** A refusal from the engine: one line naming the file and what is wrong. */
export class SandfallError extends Error {
  constructor(message, status) {
    super(message);
    this.name = 'SandfallError';
    this.status = status;  // 1: the system failed; 2: bad input
  }
}

/** Views of the module's memory; remade after the memory grows. */
function heap(m) {
  return {u8: m.HEAPU8, i32: m.HEAP32, f32: m.HEAPF32, u32: m.HEAPU32, u64: m.HEAPU64};
}

// sf_world_def's fields, in bytes: int width, int height, uint64_t seed, int bodies, int
// internal_value (24 bytes with wasm32's alignment).
const DEF_WIDTH = 0, DEF_HEIGHT = 4, DEF_SEED = 8, DEF_BODIES = 16, DEF_SIZE = 24;

/** The loaded module and its built-in materials. */
/** Rows of a view's legend strip (SF_LEGEND_ROWS). */
export const LEGEND_ROWS = 13;

export class Engine {
  /** createSandfall: the module factory that sandfall.js defines. */
  static async load(createSandfall, options = {}) {
    const m = await createSandfall(options);
    return new Engine(m);
  }

  constructor(m) {
    this.m = m;
    this.defaultMaterials = new Materials(this, m._sf_materials_default(), true);
    this._brush = m._malloc(20);
    this._out = m._malloc(16);
    this._def = m._malloc(DEF_SIZE);
  }

  version() { return this.m.UTF8ToString(this.m._sf_version()); }

  /** What a world is made with, as sf_default_world_def gives it: {width, height, seed (a
   *  BigInt), bodies}. */
  defaultWorldDef() {
    const h = heap(this.m);
    const d = this.worldDef({});
    return {width: h.i32[(d + DEF_WIDTH) >> 2], height: h.i32[(d + DEF_HEIGHT) >> 2],
            seed: h.u64[(d + DEF_SEED) >> 3], bodies: h.i32[(d + DEF_BODIES) >> 2] !== 0};
  }

  /** An sf_world_def in the module's memory: the defaults, with what `def` says instead. */
  worldDef(def) {
    // A struct returned by value comes back through a pointer passed first (wasm32's C ABI).
    this.m._sf_default_world_def(this._def);
    const h = heap(this.m);
    if (def.width !== undefined) h.i32[(this._def + DEF_WIDTH) >> 2] = def.width;
    if (def.height !== undefined) h.i32[(this._def + DEF_HEIGHT) >> 2] = def.height;
    if (def.seed !== undefined) h.u64[(this._def + DEF_SEED) >> 3] = BigInt(def.seed);
    if (def.bodies !== undefined) h.i32[(this._def + DEF_BODIES) >> 2] = def.bodies ? 1 : 0;
    return this._def;
  }

  /** Runs `body(pointer)` with `text` as a zero-ended C string in the module's memory. */
  withString(text, body) {
    const size = this.m.lengthBytesUTF8(text) + 1;
    const p = this.m._malloc(size);
    try {
      this.m.stringToUTF8(text, p, size);
      return body(p, size - 1);
    } finally {
      this.m._free(p);
    }
  }

  /** Runs `body(pointer, size)` with a copy of `bytes` in the module's memory. */
  withBytes(bytes, body) {
    const p = this.m._malloc(Math.max(1, bytes.length));
    try {
      heap(this.m).u8.set(bytes, p);
      return body(p, bytes.length);
    } finally {
      this.m._free(p);
    }
  }

  /** The heat (1) or air (3) view's legend: RGBA of a strip `width` x LEGEND_ROWS pixels. */
  legend(view, width) {
    const n = width * LEGEND_ROWS * 4, p = this.m._malloc(n);
    try {
      this.check(this.m._sf_render_legend(view, width, p));
      return this.m.HEAPU8.slice(p, p + n);
    } finally {
      this.m._free(p);
    }
  }

  /** Throws the engine's message unless `status` is OK; returns the out pointer's value. */
  check(status) {
    if (status !== OK) throw new SandfallError(this.m.UTF8ToString(this.m._sf_last_error()), status);
    return heap(this.m).u32[this._out >> 2];
  }

  brush(b) {
    const h = heap(this.m);
    const i = this._brush >> 2;
    h.i32[i] = b.radius;
    h.i32[i + 1] = b.square ? 1 : 0;
    h.f32[i + 2] = b.density;
    h.i32[i + 3] = b.onlyOver;
    h.i32[i + 4] = b.direction || 0;  // a fan's: eighths of a turn clockwise from up
    return this._brush;
  }

  /** A materials table from a materials file's text. */
  parseMaterials(text, name) {
    const bytes = new TextEncoder().encode(text);
    const p = this.withBytes(bytes, (t, n) => this.withString(name, (s) =>
      this.check(this.m._sf_materials_parse(t, n, s, this._out))));
    return new Materials(this, p, true);
  }

  /** An empty world; `def` as defaultWorldDef gives it, any field left out taking its default. */
  createWorld(materials, def = {}) {
    return new World(this, this.check(this.m._sf_world_create(materials.p, this.worldDef(def),
                                                               this._out)));
  }

  /** A world from scene pixels (RGBA, rows from the top, def.width x def.height), as the browser
   *  decoded them. */
  worldFromRgba(materials, rgba, name, def) {
    return new World(this, this.withBytes(rgba, (p) => this.withString(name, (s) =>
      this.check(this.m._sf_world_from_rgba(materials.p, p, s, this.worldDef(def), this._out)))));
  }

  /** A world from a .sand save's bytes, of its size and seed; `def` gives the rest (bodies). */
  loadWorld(materials, bytes, name, def = {}) {
    return new World(this, this.withBytes(bytes, (p, n) => this.withString(name, (s) =>
      this.check(this.m._sf_world_load(materials.p, p, n, s, this.worldDef(def), this._out)))));
  }

  isSave(bytes) {
    return this.withBytes(bytes.subarray(0, 16), (p, n) => this.m._sf_is_save(p, n) !== 0);
  }

  /** Whether PNG bytes are a creation's (a picture with a world inside), sound or damaged. */
  isCreation(bytes) {
    return this.withBytes(bytes, (p, n) => this.m._sf_is_creation(p, n) !== 0);
  }

  /** The world a creation holds, of its save's size and seed; `def` gives the rest (bodies). */
  worldFromCreation(materials, bytes, name, def = {}) {
    return new World(this, this.withBytes(bytes, (p, n) => this.withString(name, (s) =>
      this.check(this.m._sf_world_from_creation(materials.p, p, n, s, this.worldDef(def),
                                                this._out)))));
  }

  /** The world of a link's text (what follows `#w=` in its URL), of its save's size and seed;
   *  `def` gives the rest (bodies). */
  worldFromLink(materials, text, name, def = {}) {
    const bytes = new TextEncoder().encode(text);
    return new World(this, this.withBytes(bytes, (p, n) => this.withString(name, (s) =>
      this.check(this.m._sf_world_from_link(materials.p, p, n, s, this.worldDef(def), this._out)))));
  }

  /** A parsed replay: its scene, size, seed and end. */
  parseReplay(materials, text, name) {
    const bytes = new TextEncoder().encode(text);
    const p = this.withBytes(bytes, (t, n) => this.withString(name, (s) =>
      this.check(this.m._sf_replay_parse(materials.p, t, n, s, this._out))));
    const m = this.m;
    const replay = {
      p,
      scene: m.UTF8ToString(m._sf_replay_scene(p)),
      width: m._sf_replay_width(p),
      height: m._sf_replay_height(p),
      seed: m._sf_replay_seed(p),
      end: Number(m._sf_replay_end(p)),
      free: () => m._sf_replay_free(p),
    };
    return replay;
  }

  /** The world a replay begins from (`scene`: its scene's world, made with its seed), set to
   *  play the replay as it steps; `def.bodies` where the replay does not say. */
  startReplay(replay, scene = null, def = {}) {
    return new World(this, this.check(this.m._sf_replay_start(replay.p, scene ? scene.p : 0,
                                                              this.worldDef(def), this._out)));
  }
}

/** The game the desktop window plays (tools, strokes, undo steps, keys, the hotbar) over a
 *  world it takes over; its `world` is the one it has now, to draw and read. */
export class Game {
  /** A game over `world` (which it takes: the World object must not be used or freed after). */
  constructor(engine, world) {
    this.engine = engine;
    this.m = engine.m;
    const p = world.p;
    world.p = 0;
    this.p = engine.check(this.m._sf_game_create(p, engine._out));
    this._world = null;
    this._worlds = -1;
  }

  free() { this.m._sf_game_free(this.p); this.p = 0; }

  /** The world the game has now (a new World object only when the game's world is another). */
  get world() {
    const worlds = Number(this.m._sf_game_worlds(this.p));
    if (!this._world || worlds !== this._worlds) {
      this._world = new World(this.engine, this.m._sf_game_world(this.p));
      this._world.free = () => {};  // the game's own
      this._worlds = worlds;
    }
    return this._world;
  }

  /** Whether the world is another than when `world` was last asked for. */
  get worldChanged() { return Number(this.m._sf_game_worlds(this.p)) !== this._worlds; }

  /** Puts `world` (which it takes) in the place of the game's, as one undo step. */
  openWorld(world, name) {
    const p = world.p;
    world.p = 0;
    this.engine.withString(name, (s) => this.engine.check(this.m._sf_game_open_world(this.p, p, s)));
  }
  newWorld(width, height) { this.engine.check(this.m._sf_game_new_world(this.p, width, height)); }
  /** The world as the player sees it, as .sand bytes. */
  save() {
    return this.world.bytesOf(this.engine.check(this.m._sf_game_save(this.p, this.engine._out)));
  }
  setBodies(on) { this.m._sf_game_set_bodies(this.p, on ? 1 : 0); }

  get tool() { return this.m.UTF8ToString(this.m._sf_game_tool(this.p)); }
  set tool(name) { this.engine.withString(name, (s) => this.engine.check(this.m._sf_game_set_tool(this.p, s))); }
  get material() { return this.m._sf_game_material(this.p); }
  set material(id) { this.m._sf_game_set_material(this.p, id); }
  hotbar(slot) { return this.m._sf_game_hotbar(this.p, slot); }
  pick(x, y) { this.m._sf_game_pick(this.p, x, y); }
  search(text) { return this.engine.withString(text, (s) => this.m._sf_game_search(this.p, s)); }
  get radius() { return this.m._sf_game_brush_radius(this.p); }
  set radius(r) { this.m._sf_game_set_brush(this.p, r, this.square ? 1 : 0); }
  get square() { return this.m._sf_game_brush_square(this.p) !== 0; }
  set square(s) { this.m._sf_game_set_brush(this.p, this.radius, s ? 1 : 0); }
  get density() { return this.m._sf_game_density(this.p); }
  set density(d) { this.m._sf_game_set_density(this.p, d); }
  /** Paint only over this material (0: empty); -1: anything. */
  get over() { return this.m._sf_game_over(this.p); }
  set over(id) { this.m._sf_game_set_over(this.p, id); }
  get fanDirection() { return this.m._sf_game_fan_direction(this.p); }
  set fanDirection(d) { this.m._sf_game_set_fan_direction(this.p, d); }
  get paused() { return this.m._sf_game_paused(this.p) !== 0; }
  set paused(p) { this.m._sf_game_set_paused(this.p, p ? 1 : 0); }
  get muted() { return this.m._sf_game_muted(this.p) !== 0; }
  get shownStep() { return Number(this.m._sf_game_shown_step(this.p)); }
  get replayDone() { return this.m._sf_game_replay_done(this.p) !== 0; }
  takeSingleSteps() { return this.m._sf_game_take_single_steps(this.p); }

  /** The pointer, in cells and seconds: pressed (erase: the right button; shift: a line),
   *  moved, let go; `frame` once a frame while pressed (the wind brush blows then). */
  pointerDown(x, y, erase, shift, seconds) {
    this.engine.check(this.m._sf_game_pointer_down(this.p, x, y, erase ? 1 : 0, shift ? 1 : 0, seconds));
  }
  pointerMove(x, y, seconds) { this.engine.check(this.m._sf_game_pointer_move(this.p, x, y, seconds)); }
  pointerUp(x, y, seconds) { this.engine.check(this.m._sf_game_pointer_up(this.p, x, y, seconds)); }
  pointerFrame(seconds) { this.engine.check(this.m._sf_game_pointer_frame(this.p, seconds)); }
  /** Steps as the game does: replay events due, the brush held still acting each step. */
  step(n = 1) { this.engine.check(this.m._sf_game_step(this.p, n)); }

  /** A key by KeyboardEvent.key: the game does its own, and the action's name comes back. */
  key(key, ctrl, shift) {
    return this.engine.withString(key, (s) => this.m.UTF8ToString(
      this.m._sf_game_key(this.p, s, (ctrl ? 1 : 0) | (shift ? 2 : 0))));
  }
  undo() { return this.m._sf_game_undo(this.p) !== 0; }
  redo() { return this.m._sf_game_redo(this.p) !== 0; }
  get undoSteps() { return this.m._sf_game_undo_steps(this.p); }
  get redoSteps() { return this.m._sf_game_redo_steps(this.p); }
  clear() { this.m._sf_game_clear(this.p); }
  get message() { return this.m.UTF8ToString(this.m._sf_game_message(this.p)); }
  get messages() { return Number(this.m._sf_game_messages(this.p)); }

  /** The keymap both front ends read: [{label, words, action}], those the help lists. */
  static keymap(engine) {
    const m = engine.m, list = [];
    for (let i = 0; i < m._sf_keymap_count(); ++i) {
      const words = m.UTF8ToString(m._sf_keymap_words(i));
      if (words) list.push({label: m.UTF8ToString(m._sf_keymap_label(i)), words,
                            action: m.UTF8ToString(m._sf_keymap_action(i))});
    }
    return list;
  }
}

/** A materials table: names, kinds and colours for the palette. */
export class Materials {
  constructor(engine, p, owned) {
    this.engine = engine;
    this.p = p;
    this.owned = owned;
    const m = engine.m;
    this.list = [];
    for (let id = 0; id < m._sf_materials_count(p); ++id) {
      this.list.push({
        id,
        name: m.UTF8ToString(m._sf_materials_name(p, id)),
        description: m.UTF8ToString(m._sf_materials_description(p, id)),
        kind: m.UTF8ToString(m._sf_materials_kind(p, id)),
        color: m._sf_materials_color(p, id) >>> 0,
        behavior: m.UTF8ToString(m._sf_materials_behavior(p, id)),
      });
    }
  }

  find(name) { return this.list.findIndex((d) => d.name === name); }
  free() { if (this.owned) this.engine.m._sf_materials_free(this.p); }
}

/** A world: stepped, painted, drawn, saved. */
export class World {
  constructor(engine, p) {
    this.engine = engine;
    this.m = engine.m;
    this.p = p;
    this.width = this.m._sf_world_width(p);
    this.height = this.m._sf_world_height(p);
    this.materials = new Materials(engine, this.m._sf_world_materials(p), false);
  }

  free() { this.m._sf_world_free(this.p); this.p = 0; }
  get seed() { return this.m._sf_world_seed(this.p); }
  get steps() { return Number(this.m._sf_world_steps(this.p)); }
  get particles() { return Number(this.m._sf_world_particles(this.p)); }
  get hash() { return this.m.UTF8ToString(this.m._sf_world_hash_hex(this.p)); }
  get undoSteps() { return this.m._sf_world_undo_steps(this.p); }
  get redoSteps() { return this.m._sf_world_redo_steps(this.p); }
  /** Whether this world has rigid bodies, and how many there are now. */
  get bodies() { return this.m._sf_world_bodies(this.p) !== 0; }
  get bodyCount() { return this.m._sf_world_body_count(this.p); }
  get replayDone() { return this.m._sf_world_replay_done(this.p) !== 0; }
  stats() { return JSON.parse(this.m.UTF8ToString(this.m._sf_world_stats_json(this.p))); }
  count(id) { return Number(this.m._sf_world_count(this.p, id)); }

  step(n = 1) { this.engine.check(this.m._sf_world_step(this.p, n)); }
  /** What the player should be told of the last step(), or '' (a body stroke left static). */
  get stepNote() { return this.m.UTF8ToString(this.m._sf_world_step_note(this.p)); }
  finishReplay() { return Number(this.m._sf_world_replay_finish(this.p)); }

  beginStroke() { this.m._sf_world_begin_stroke(this.p); }
  line(x0, y0, x1, y1, material, brush) {
    this.engine.check(this.m._sf_world_line(this.p, x0, y0, x1, y1, material,
                                            this.engine.brush(brush)));
  }
  rect(x0, y0, x1, y1, material, brush) {
    this.engine.check(this.m._sf_world_rect(this.p, x0, y0, x1, y1, material,
                                            this.engine.brush(brush)));
  }
  fill(x, y, material) { this.engine.check(this.m._sf_world_fill(this.p, x, y, material)); }
  /** The wind brush: (windX, windY) cells per step blown along a stroke, as far as `radius`. */
  blow(x0, y0, x1, y1, windX, windY, radius) {
    this.engine.check(this.m._sf_world_blow(this.p, x0, y0, x1, y1, windX, windY, radius));
  }
  /** The body brush: what this paints before the next step is one loose rigid body. */
  body(x0, y0, x1, y1, material, brush) {
    this.engine.check(this.m._sf_world_body(this.p, x0, y0, x1, y1, material,
                                            this.engine.brush(brush)));
  }
  /** The spark brush: sparks the conductors under the brush along a stroke. */
  spark(x0, y0, x1, y1, brush) {
    this.engine.check(this.m._sf_world_spark(this.p, x0, y0, x1, y1, this.engine.brush(brush)));
  }
  clear() { this.m._sf_world_clear(this.p); }
  undo() { return this.m._sf_world_undo(this.p) !== 0; }
  redo() { return this.m._sf_world_redo(this.p) !== 0; }

  materialAt(x, y) { return this.m._sf_world_material_at(this.p, x, y); }
  temperatureAt(x, y) { return this.m._sf_world_temperature_at(this.p, x, y); }
  pressureAt(x, y) { return this.m._sf_world_pressure_at(this.p, x, y); }
  /** The wind over a cell, [rightward, downward] cells per step. */
  windAt(x, y) { return [this.m._sf_world_wind_at(this.p, x, y, 0), this.m._sf_world_wind_at(this.p, x, y, 1)]; }
  /** 1: a pulse, 2: resting after one, 0: none, -1: outside. */
  chargeAt(x, y) { return this.m._sf_world_charge_at(this.p, x, y); }

  /** The world drawn as RGBA, a view into the module's memory valid until the next call. */
  render(view = 0) {
    const p = this.m._sf_world_render(this.p, view);
    if (!p) this.engine.check(1);
    return this.m.HEAPU8.subarray(p, p + this.width * this.height * 4);
  }

  /** The world as .sand bytes. */
  save() {
    return this.bytesOf(this.engine.check(this.m._sf_world_save(this.p, this.engine._out)));
  }

  /** The world as a creation: `picture` (PNG bytes of it drawn) with the world inside. */
  creation(picture, title) {
    return this.bytesOf(this.engine.withBytes(picture, (p, n) =>
      this.engine.withString(title, (t) =>
        this.engine.check(this.m._sf_world_creation(this.p, p, n, t, this.engine._out)))));
  }

  /** The world as a link's text, for the fragment of the page's URL (`#w=TEXT`). */
  link() {
    const b = this.engine.check(this.m._sf_world_link(this.p, this.engine._out));
    return new TextDecoder().decode(this.bytesOf(b));
  }

  /** A copy of a buffer's bytes; frees the buffer. */
  bytesOf(b) {
    try {
      const p = this.m._sf_buffer_data(b);
      return this.m.HEAPU8.slice(p, p + this.m._sf_buffer_size(b));
    } finally {
      this.m._sf_buffer_free(b);
    }
  }

  /** The same world under another table; returns [world, cells dropped]. */
  withMaterials(materials) {
    const dropped = this.m._malloc(8);
    try {
      const w = this.engine.check(this.m._sf_world_with_materials(this.p, materials.p, dropped,
                                                                  this.engine._out));
      return [new World(this.engine, w), Number(this.m.HEAP64[dropped >> 3])];
    } finally {
      this.m._free(dropped);
    }
  }
}
