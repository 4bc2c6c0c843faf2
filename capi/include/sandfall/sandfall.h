/* sandfall C API: the engine for C callers and the web page (through WebAssembly).
 *
 * Worlds, materials tables, replays and byte buffers are opaque handles; every function that
 * can fail returns an sf_status and leaves one line saying what went wrong in
 * sf_last_error(). Nothing here throws, aborts or exits, on bad input or when memory runs out
 * (SF_ERROR_SYSTEM, or -1, NULL or "", with "out of memory"); a NULL handle is refused
 * (SF_ERROR_INPUT, or 0, -1, NULL or "" from a function that gives a value). The desktop
 * app and the command line use the C++ API (sandfall/engine.h, sandfall/io.h) instead; both give
 * the same worlds, to the hash.
 *
 * Units as in the engine: lengths in cells, time in steps (60 steps = 1 s of game time),
 * chances in [0, 1]. Row 0 is the top.
 *
 * [SECTION] Errors
 * [SECTION] Materials
 * [SECTION] Worlds
 * [SECTION] Painting and history
 * [SECTION] Pixels and figures
 * [SECTION] Save files
 * [SECTION] Replays
 * [SECTION] Games
 */
#ifndef SANDFALL_SANDFALL_H_
#define SANDFALL_SANDFALL_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/*-----------------------------------------------------------------------------
 * [SECTION] Errors
 *---------------------------------------------------------------------------*/

/** What a call came to; the numbers are the command line's exit codes. */
typedef enum sf_status {
  SF_OK = 0,
  SF_ERROR_SYSTEM = 1, /**< the system failed (memory, a missing feature of this build) */
  SF_ERROR_INPUT = 2,  /**< bad input: a broken file, a bad size, an unknown material */
} sf_status;

/** One line on the last failure in this thread: "scene.png: colour #123456 at ...". */
const char* sf_last_error(void);
/** The engine's version, "0.1.0". */
const char* sf_version(void);

typedef struct sf_materials sf_materials;
typedef struct sf_world sf_world;
typedef struct sf_buffer sf_buffer;
typedef struct sf_replay sf_replay;
typedef struct sf_game sf_game;

/*-----------------------------------------------------------------------------
 * [SECTION] Materials
 *---------------------------------------------------------------------------*/

/** The built-in materials (data/materials.toml). Free with sf_materials_free. */
sf_materials* sf_materials_default(void);
/** Parses a materials file's text (`size` bytes); `name` is used in messages. */
sf_status sf_materials_parse(const char* text, size_t size, const char* name, sf_materials** out);
void sf_materials_free(sf_materials* materials);
/** Number of materials; ids are 0 (empty) .. count - 1. */
int sf_materials_count(const sf_materials* materials);
/** A material's id by name, or -1. */
int sf_materials_find(const sf_materials* materials, const char* name);
/** A material's name, "" for a bad id. Valid as long as the table. */
const char* sf_materials_name(const sf_materials* materials, int id);
/** Its one-line description. */
const char* sf_materials_description(const sf_materials* materials, int id);
/** Its kind as the materials file spells it: "empty", "static", "powder", "liquid", "gas",
 *  "fire"; "" for a bad id. */
const char* sf_materials_kind(const sf_materials* materials, int id);
/** Its scene colour, 0xRRGGBB. */
uint32_t sf_materials_color(const sf_materials* materials, int id);
/** Its behaviour in code as the materials file names it ("fan", "battery", ...; "" for none or
 *  a bad id). A fan blows the way sf_brush::direction says. */
const char* sf_materials_behavior(const sf_materials* materials, int id);

/*-----------------------------------------------------------------------------
 * [SECTION] Worlds
 *---------------------------------------------------------------------------*/

/** What a world is made with. Begin from sf_default_world_def() and change what you need:
 *      sf_world_def def = sf_default_world_def();
 *      def.width = 300, def.height = 200, def.bodies = 0;
 *  so that options added later keep their defaults in old callers. Every function here that
 *  makes a world takes one, and reads what the world does not get from elsewhere (a scene's
 *  size, a save's seed); a NULL def, or one not begun from sf_default_world_def, is refused
 *  (SF_ERROR_INPUT). */
typedef struct sf_world_def {
  int width;          /**< cells, 1..8192 (600): an empty world's, or an RGBA scene's */
  int height;         /**< cells, 1..8192 (600) */
  uint64_t seed;      /**< 1 (any): the same seed, scene and step count give the same world */
  int bodies;         /**< 1: loose pieces of rigid solids fall, tumble and float as rigid bodies
                           (docs/bodies.md); 0: they stay where they are. The engine's default
                           (WorldDef::bodies) */
  int internal_value; /**< set by sf_default_world_def, to tell a def begun from it */
} sf_world_def;

/** The defaults of a world (as WorldDef in the C++ API). */
sf_world_def sf_default_world_def(void);

/** An empty world of def->width x def->height cells. The world keeps its own reference to the
 *  table: the caller may free `materials` at once. Free with sf_world_free. */
sf_status sf_world_create(const sf_materials* materials, const sf_world_def* def, sf_world** out);
/** A world from a scene PNG held in memory (each pixel a material's exact scene colour), of the
 *  picture's size. */
sf_status sf_world_from_png(const sf_materials* materials, const uint8_t* png, size_t size,
                            const char* name, const sf_world_def* def, sf_world** out);
/** A world from a scene already decoded to RGBA (def->width * def->height * 4 bytes, rows from
 *  the top): the web page decodes PNGs with the browser. */
sf_status sf_world_from_rgba(const sf_materials* materials, const uint8_t* rgba, const char* name,
                             const sf_world_def* def, sf_world** out);
/** The same world under another materials table (a reloaded materials file): materials are
 *  matched by name, and cells of those the new table lacks become empty; `dropped` (if not
 *  NULL) counts them. A rigid body a cell of which is no longer of a rigid material is given
 *  up: its cells stay as they are. Size, seed, steps and every other cell go on exactly. */
sf_status sf_world_with_materials(const sf_world* world, const sf_materials* materials,
                                  int64_t* dropped, sf_world** out);
void sf_world_free(sf_world* world);
/** Whether this world has rigid bodies (sf_world_def::bodies): 1 on, 0 off (or no world). */
int sf_world_bodies(const sf_world* world);
/** Its rigid bodies now; 0 without them, -1 if memory runs out. */
int sf_world_body_count(const sf_world* world);
/** The world's materials table, valid as long as the world: the world owns it, so it must not be
 *  passed to sf_materials_free (sf_world_free frees it with the world). */
const sf_materials* sf_world_materials(const sf_world* world);
int sf_world_width(const sf_world* world);  /**< cells */
int sf_world_height(const sf_world* world); /**< cells */
uint64_t sf_world_seed(const sf_world* world);
uint64_t sf_world_steps(const sf_world* world); /**< steps taken since the world began */
/** Advances the world by `steps` steps, doing first any replay events due before each.
 *  SF_ERROR_SYSTEM if memory runs out: the world is then as far as it got, and is best freed. */
sf_status sf_world_step(sf_world* world, int steps);
/** What the player should be told of the last sf_world_step, or "": the pieces of a body brush's
 *  stroke it left where they were painted, static, and why (a body is at most 8192 cells and 1024
 *  a side; a world holds at most 64 bodies). Valid until the next call on this world. */
const char* sf_world_step_note(sf_world* world);

/*-----------------------------------------------------------------------------
 * [SECTION] Painting and history
 *---------------------------------------------------------------------------*/

/** How painting lays a material down. */
typedef struct sf_brush {
  int radius;    /**< cells, 0..1024; 0 paints a single cell */
  int square;    /**< non-zero: a square of side 2 * radius + 1 instead of a disc */
  float density; /**< 0..1: share of the cells painted (powders and liquids pour) */
  int only_over; /**< paint only over this material (0: only over empty); -1 over anything */
  int direction; /**< a fan's: the way it blows, eighths of a turn clockwise from up (0..7); a fan
                      painted over a fan turns it */
} sf_brush;

/** Every edit below takes coordinates from -100000 to 100000 cells, as a replay does (the part
 *  outside the world is not painted); others are refused (SF_ERROR_INPUT). */

/** Starts one undoable stroke: the lines up to the next edit are undone together. */
void sf_world_begin_stroke(sf_world* world);
/** Paints the brush swept from (x0, y0) to (x1, y1) with `material` (0 erases); cells outside
 *  are ignored. SF_ERROR_INPUT for a bad material or brush. */
sf_status sf_world_line(sf_world* world, int x0, int y0, int x1, int y1, int material,
                        const sf_brush* brush);
/** Fills the rectangle between two corners (inclusive) at the brush's density and filter;
 *  one undo step. */
sf_status sf_world_rect(sf_world* world, int x0, int y0, int x1, int y1, int material,
                        const sf_brush* brush);
/** Flood fill from (x, y): the 4-connected region of its material becomes `material`; one
 *  undo step. */
sf_status sf_world_fill(sf_world* world, int x, int y, int material);
/** Empties the world; one undo step. */
void sf_world_clear(sf_world* world);
/** The wind brush: blows a wind of (wind_x, wind_y) cells per step (rightward, downward; each
 *  -16..16) into the air within `radius` cells (0..1024) of the stroke from (x0, y0) to
 *  (x1, y1); part of the stroke sf_world_begin_stroke began. SF_ERROR_INPUT for a bad wind or
 *  radius. */
sf_status sf_world_blow(sf_world* world, int x0, int y0, int x1, int y1, float wind_x, float wind_y,
                        int radius);
/** The spark brush: sparks the conductors under the brush (its radius and shape) along the
 *  stroke from (x0, y0) to (x1, y1) that are ready for a pulse; part of the stroke
 *  sf_world_begin_stroke began. */
sf_status sf_world_spark(sf_world* world, int x0, int y0, int x1, int y1, const sf_brush* brush);
/** The body brush: paints as sf_world_line does, but whole (at any density), and what this
 *  paints until the next step (in any number of calls) is one loose rigid body of each
 *  4-connected part, not joined to what it touches; part of the stroke sf_world_begin_stroke
 *  began. A part too big for a body, or past the bodies a world holds, stays static
 *  (sf_world_step_note says so). With a material that is not rigid, or in a world without
 *  bodies, it paints as sf_world_line. */
sf_status sf_world_body(sf_world* world, int x0, int y0, int x1, int y1, int material,
                        const sf_brush* brush);
/** Puts the world back as it was before the last edit; 0 if there was none. */
int sf_world_undo(sf_world* world);
/** Does again what was undone; 0 if there is nothing to redo. */
int sf_world_redo(sf_world* world);
int sf_world_undo_steps(const sf_world* world); /**< edits that can be undone */
int sf_world_redo_steps(const sf_world* world); /**< edits that can be redone */

/*-----------------------------------------------------------------------------
 * [SECTION] Pixels and figures
 *---------------------------------------------------------------------------*/

/** What sf_world_render draws. */
typedef enum sf_view {
  SF_VIEW_MATERIALS = 0, /**< the world as it looks: shades, flames, glow */
  SF_VIEW_HEAT = 1,      /**< every cell's temperature as a colour */
  SF_VIEW_SCENE = 2,     /**< every cell in its material's exact scene colour */
  SF_VIEW_AIR = 3,       /**< the air: pressure as colour, the wind as short lines */
  SF_VIEW_ELECTRIC = 4,  /**< the pulses running along conductors */
} sf_view;

/** Draws the world as RGBA (width * height * 4 bytes, rows from the top) into a buffer the
 *  world owns, valid until the next call on this world; NULL for a bad view or if memory runs
 *  out. */
const uint8_t* sf_world_render(sf_world* world, int view);
/** Rows of a view's legend strip (sf_render_legend). */
#define SF_LEGEND_ROWS 13
/** Draws the heat or air view's legend, to be shown beside the world (sf_world_render draws no
 *  legend over it): a strip `width` pixels wide (16..8192) and SF_LEGEND_ROWS tall, RGBA, into
 *  `out` (width * SF_LEGEND_ROWS * 4 bytes). SF_ERROR_INPUT for another view or width. */
sf_status sf_render_legend(int view, int width, uint8_t* out);
/** The material id at (x, y), or -1 outside the world. */
int sf_world_material_at(const sf_world* world, int x, int y);
/** The temperature one cell is at as a thermometer reads it, degrees C (0 outside): inside the
 * latent band of a change of phase, the change's own (World::SensedTemperature). */
float sf_world_temperature_at(const sf_world* world, int x, int y);
/** The air's pressure over a cell, air units (0 the open air; 0 outside). */
float sf_world_pressure_at(const sf_world* world, int x, int y);
/** The wind over a cell, cells per step: rightward for `axis` 0, downward for 1 (0 outside). */
float sf_world_wind_at(const sf_world* world, int x, int y, int axis);
/** A cell's electric charge: 1 a pulse, 2 resting after one, 0 none, -1 outside the world. */
int sf_world_charge_at(const sf_world* world, int x, int y);
/** Cells of material `id`; 0 for a bad id, -1 if memory runs out. */
int64_t sf_world_count(const sf_world* world, int id);
/** Cells that are not empty. */
int64_t sf_world_particles(const sf_world* world);
/** 64-bit hash of every cell and the world size, as `sandfall run --stats` prints it. */
uint64_t sf_world_hash(const sf_world* world);
/** The same as 16 hex digits, valid until the next call on this world ("" if memory runs out,
 *  as for every string a world hands out). */
const char* sf_world_hash_hex(sf_world* world);
/** `sandfall run --stats`'s JSON object, valid until the next call on this world. */
const char* sf_world_stats_json(sf_world* world);

/*-----------------------------------------------------------------------------
 * [SECTION] Save files
 *---------------------------------------------------------------------------*/

/** Bytes made by the library (a save). Free with sf_buffer_free. */
const uint8_t* sf_buffer_data(const sf_buffer* buffer);
size_t sf_buffer_size(const sf_buffer* buffer);
void sf_buffer_free(sf_buffer* buffer);

/** The world as a .sand save (docs/save-format.md): loading it gives the same world. */
sf_status sf_world_save(const sf_world* world, sf_buffer** out);
/** A world from a .sand save's bytes, under `materials`, of the save's size and seed (and
 *  def->bodies); the whole save is checked first. */
sf_status sf_world_load(const sf_materials* materials, const uint8_t* bytes, size_t size,
                        const char* name, const sf_world_def* def, sf_world** out);
/** Whether bytes begin as a .sand save does (to tell a dropped save from a PNG). */
int sf_is_save(const uint8_t* bytes, size_t size);

/** The world as a creation to share: a PNG that any viewer shows as the world drawn, with its
 *  whole save and `title` (NULL: none; at most 200 bytes) inside (docs/save-format.md).
 *  `picture` is the PNG to put the world in (`size` bytes; the web page encodes
 *  sf_world_render's pixels itself); NULL draws and encodes the world here, in a build with a
 *  PNG encoder (not the web's). */
sf_status sf_world_creation(const sf_world* world, const uint8_t* picture, size_t size,
                            const char* title, sf_buffer** out);
/** The world a creation holds, under `materials` (matched by name, as a save's), or if it is
 *  NULL under the materials file the creation carries (else the built-in ones); the whole of
 *  it is checked first. Its size and seed are the save's; `def` gives the rest (bodies), as for
 *  sf_world_load. A PNG with no world in it (a scene, or a creation a host re-encoded) is
 *  refused with a message that says so. */
sf_status sf_world_from_creation(const sf_materials* materials, const uint8_t* png, size_t size,
                                 const char* name, const sf_world_def* def, sf_world** out);
/** Whether PNG bytes are a creation's, sound or damaged (to tell one from a scene PNG): a
 *  damaged one is then refused by sf_world_from_creation with its reason. */
int sf_is_creation(const uint8_t* bytes, size_t size);

/** The world as a link's text for the page's URL (`PAGE#w=TEXT`): its save packed as one zstd
 *  frame, in base64url (docs/save-format.md); its buffer holds the text, not zero-ended. A
 *  world of a few thousand particles fits a URL of 8 KB; check the URL's length. */
sf_status sf_world_link(const sf_world* world, sf_buffer** out);
/** The world of a link's text (`size` characters, at most 16384), under `materials`, checked
 *  as a save is; a text cut short, changed, or of a newer layout is refused with one line that
 *  says which. Its size and seed are the save's; `def` gives the rest (bodies). */
sf_status sf_world_from_link(const sf_materials* materials, const char* text, size_t size,
                             const char* name, const sf_world_def* def, sf_world** out);

/*-----------------------------------------------------------------------------
 * [SECTION] Replays
 *---------------------------------------------------------------------------*/

/** Parses a replay's text (docs/replay-format.md); material names are looked up in
 *  `materials`. Free with sf_replay_free. */
sf_status sf_replay_parse(const sf_materials* materials, const char* text, size_t size,
                          const char* name, sf_replay** out);
void sf_replay_free(sf_replay* replay);
/** The scene file the replay began from (relative to the replay), or "" for an empty world. */
const char* sf_replay_scene(const sf_replay* replay);
int sf_replay_width(const sf_replay* replay);  /**< of its empty world */
int sf_replay_height(const sf_replay* replay); /**< of its empty world */
uint64_t sf_replay_seed(const sf_replay* replay);
uint64_t sf_replay_end(const sf_replay* replay); /**< the step count it was recorded to */
/** The world a replay begins from, set to play the replay as it steps: an empty world of the
 *  replay's size or, for a replay that names a scene, a copy of `scene`: a world the caller
 *  made from that scene file (a PNG with the replay's seed, or a save loaded), not stepped
 *  since; a replay that names a seed other than the scene's is refused (a save goes on with
 *  its own seed), as the command line refuses it. Either is under the
 *  materials the replay was parsed with (a scene's cells matched to them by name). Its world
 *  has rigid bodies as the replay says (`bodies on` or `off`), or as def->bodies where it does
 *  not say; its size and seed are the replay's. A replay that asks for more work than the
 *  command line allows is refused, naming its line. */
sf_status sf_replay_start(const sf_replay* replay, const sf_world* scene, const sf_world_def* def,
                          sf_world** out);
/** Whether the world plays a replay that has reached its end (or plays none). */
int sf_world_replay_done(const sf_world* world);
/** Steps the world to the end of its replay and does the events due there, as
 *  `sandfall run --replay FILE` does; returns the steps taken (fewer if memory runs out). */
uint64_t sf_world_replay_finish(sf_world* world);

/*-----------------------------------------------------------------------------
 * [SECTION] Games
 *
 * The game the desktop window plays, for a front end of its own (the web page): tools, brush,
 * the hotbar, strokes made of pointer events, undo steps (a stroke, a clear, a new world, a
 * world opened), keys as the window's keymap binds them, and the messages a player is shown.
 * The same input gives the same world as in the window, to the hash. Pointer positions are
 * cells of the world (any number: off the world is not painted); times are seconds, from any
 * origin, as the pointer events were made.
 *---------------------------------------------------------------------------*/

/** A game over `world`, which the game takes over: the handle is freed by this call whatever it
 *  returns (a world playing a replay, from sf_replay_start, goes on playing it in the game).
 *  Free with sf_game_free. */
sf_status sf_game_create(sf_world* world, sf_game** out);
void sf_game_free(sf_game* game);
/** The game's world, to draw and read (sf_world_render, sf_world_hash, ...; edit it through the
 *  game): valid as long as the game, and always the world the game has now, whose size changes
 *  with a new world or one opened. It goes with the game (sf_world_free does nothing to it). */
sf_world* sf_game_world(sf_game* game);
/** Counts the worlds put in the place of the game's (new, opened, or back with undo): the
 *  world's size and materials may have changed when it grows. */
uint64_t sf_game_worlds(const sf_game* game);
/** Puts `world` (opened by the caller: a scene, a save, a creation, a replay's start) in the
 *  place of the game's, as one undo step; `name` (its file) is used in messages. The game takes
 *  `world` over, as sf_game_create does. */
sf_status sf_game_open_world(sf_game* game, sf_world* world, const char* name);
/** A new empty world of width x height cells (1..8192 each) in the place of the game's, as one
 *  undo step; SF_ERROR_INPUT for a bad size (the world stays). */
sf_status sf_game_new_world(sf_game* game, int width, int height);
/** The world as the player sees it (after an undo, at the step shown) as a .sand save. */
sf_status sf_game_save(const sf_game* game, sf_buffer** out);
/** Rigid bodies on or off for the world as it is (its undo steps are let go). */
void sf_game_set_bodies(sf_game* game, int on);

/** The tool: "brush", "line", "rect", "fill", "wind", "spark" or "body"; SF_ERROR_INPUT for
 *  another name. */
sf_status sf_game_set_tool(sf_game* game, const char* tool);
const char* sf_game_tool(const sf_game* game);
/** Selects a material to paint (and puts it on the hotbar); 0 selects empty, the eraser. */
void sf_game_set_material(sf_game* game, int id);
int sf_game_material(const sf_game* game);
/** The material on hotbar key `slot` + 1 (slot 0..8: the last nine used), 0 for none. */
int sf_game_hotbar(const sf_game* game, int slot);
/** Selects the material under cell (x, y), as the eyedropper does (a message says what). */
void sf_game_pick(sf_game* game, int x, int y);
/** The first material in palette order whose name holds `text` (any case), or 0. */
int sf_game_search(const sf_game* game, const char* text);
/** The brush: radius 0..64 cells, round or square (non-zero). */
void sf_game_set_brush(sf_game* game, int radius, int square);
int sf_game_brush_radius(const sf_game* game);
int sf_game_brush_square(const sf_game* game);
/** The share of cells a stroke of a powder, liquid or gas paints, 0..1 (0.6). */
void sf_game_set_density(sf_game* game, float density);
float sf_game_density(const sf_game* game);
/** Paint only over this material (0: only over empty); -1 over anything. */
void sf_game_set_over(sf_game* game, int only_over);
int sf_game_over(const sf_game* game);
/** The way fans painted blow: eighths of a turn clockwise from up, 0..7. */
void sf_game_set_fan_direction(sf_game* game, int direction);
int sf_game_fan_direction(const sf_game* game);

/** The pointer pressed on cell (x, y): `erase` non-zero for the erasing button (the right),
 *  `shift` for a straight line. Starts the tool's stroke. */
sf_status sf_game_pointer_down(sf_game* game, int x, int y, int erase, int shift, double seconds);
/** The pointer moved to (x, y), pressed or not (the eyedropper's cell): extends the stroke. */
sf_status sf_game_pointer_move(sf_game* game, int x, int y, double seconds);
/** The pointer let go at (x, y): ends the stroke (a line, rectangle or body is painted now). */
sf_status sf_game_pointer_up(sf_game* game, int x, int y, double seconds);
/** Once a frame: the wind brush blows the way the pointer went since it last blew, as fast as
 *  it went. */
sf_status sf_game_pointer_frame(sf_game* game, double seconds);
/** The wind a drag of (dx, dy) cells in `seconds` blows, cells per step, as the wind brush
 *  blows it. */
void sf_game_wind_of_drag(float dx, float dy, double seconds, float* wind_x, float* wind_y);

/** Advances the world `steps` steps as the game does: a replay's events due, and the brush held
 *  still acting again each step (pouring, sparking, blowing). */
sf_status sf_game_step(sf_game* game, int steps);
/** Whether the game is paused (space); set by the caller's own button too. */
int sf_game_paused(const sf_game* game);
void sf_game_set_paused(sf_game* game, int paused);
/** Steps asked for one at a time (.) since the last call, which takes them. */
int sf_game_take_single_steps(sf_game* game);
/** Whether the sound is off (m). */
int sf_game_muted(const sf_game* game);
/** The step counter the player sees: undo and redo take it back with the world. */
uint64_t sf_game_shown_step(const sf_game* game);
/** Whether the world plays a replay that has reached its end (or plays none). */
int sf_game_replay_done(const sf_game* game);

/** A key pressed: `key` as the keymap names it (the character a printable key types unshifted,
 *  or "space", "tab", "escape", "f1".."f12"; a browser's KeyboardEvent.key does), `mods` the
 *  SF_KEY_* held. The game does what is its own (tools, brush, time, undo, the hotbar, the
 *  eyedropper, sound) and returns the action's name for the caller to do the rest ("heat",
 *  "zoom-in", "save", "open", "new", "search", "help", ...), or "" for an unbound key. Valid
 *  until the next call on this game. */
const char* sf_game_key(sf_game* game, const char* key, int mods);
enum { SF_KEY_CTRL = 1, SF_KEY_SHIFT = 2 };
/** Undoes the last undo step (a stroke, a clear, a new or opened world); 0 if there is none. */
int sf_game_undo(sf_game* game);
int sf_game_redo(sf_game* game);
int sf_game_undo_steps(const sf_game* game); /**< steps that can be undone */
int sf_game_redo_steps(const sf_game* game); /**< steps that can be redone */
void sf_game_clear(sf_game* game);           /**< empties the world; one undo step */

/** The last message for the player ("picked sand", "nothing to undo", ...), or "". */
const char* sf_game_message(const sf_game* game);
/** How many messages have been said: a new one when it grows. */
uint64_t sf_game_messages(const sf_game* game);

/** The keymap the window and sf_game_key read: `count` bindings, each with the keys the help
 *  writes ("ctrl+z", "1 .. 9", "left drag"), its words, and its action ("" for a gesture);
 *  bindings with no words are left out of the help. "" for a bad index. */
int sf_keymap_count(void);
const char* sf_keymap_label(int index);
const char* sf_keymap_words(int index);
const char* sf_keymap_action(int index);

#ifdef __cplusplus
}
#endif

#endif /* SANDFALL_SANDFALL_H_ */
