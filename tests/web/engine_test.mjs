// The web module under node, through the page's engine.js, against the desktop program: the
// same replay gives the same hash, and .sand saves and creations cross between them both ways
// and go on to the same world. Usage: SANDFALL_SITE=build/web/site SANDFALL_BINARY=.../sandfall node --test
import assert from 'node:assert/strict';
import {execFileSync} from 'node:child_process';
import {existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync} from 'node:fs';
import {createRequire} from 'node:module';
import {tmpdir} from 'node:os';
import {join} from 'node:path';
import {after, before, test} from 'node:test';

const site = process.env.SANDFALL_SITE;
const desktop = process.env.SANDFALL_BINARY;
assert.ok(site && existsSync(join(site, 'sandfall.js')), 'SANDFALL_SITE: the built site');
assert.ok(desktop && existsSync(desktop), 'SANDFALL_BINARY: the desktop sandfall');

const {Engine, SandfallError} = await import(join(site, 'engine.js'));
const createSandfall = createRequire(import.meta.url)(join(site, 'sandfall.js'));
const engine = await Engine.load(createSandfall);
const materials = engine.defaultMaterials;
const run = (...args) => JSON.parse(execFileSync(desktop, ['run', ...args, '--stats']));

let tmp;
before(() => { tmp = mkdtempSync(join(tmpdir(), 'sandfall-engine-')); });
after(() => rmSync(tmp, {recursive: true, force: true}));

const REPLAY = ['sandfall-replay 1', 'size 160 120', 'seed 11', '0 begin',
                '0 line sand 20 10 140 10 4 round 0.6 any', '40 rect wall 10 100 150 104 1 any',
                '41 begin', '41 line water 80 20 80 20 8 round 1 any',
                '90 begin', '90 line lava 30 60 50 60 3 round 1 any', 'end 300', ''].join('\n');

test('a replay gives the hash of sandfall run --replay', () => {
  const file = join(tmp, 'r.replay');
  writeFileSync(file, REPLAY);
  const replay = engine.parseReplay(materials, REPLAY, 'r.replay');
  const world = engine.startReplay(replay);
  replay.free();
  assert.equal(world.finishReplay(), 300);
  const stats = run('--replay', file);
  assert.deepEqual(world.stats(), stats);
  world.free();
});

// Rigid bodies (docs/bodies.md): both builds compile Box2D 2.4.1 from Debian's source package,
// with the engine's own sinf, cosf and atan2f. Bodies dropped with the body brush tip off a pillar,
// tumble, float on water and sink; with `bodies off`, the same strokes hang where they were.
const bodiesReplay = (on) => ['sandfall-replay 1', 'size 200 150', 'seed 3', `bodies ${on}`,
  '0 rect wall 0 140 199 149 1 any', '0 rect wall 60 100 70 139 1 any',
  '0 rect wall 110 100 113 139 1 any', '0 rect water 114 100 199 139 1 any',
  '0 begin', '0 body wood 30 60 90 60 3 round 1 any', '0 body wood 90 60 90 75 3 round 1 any',
  '0 begin', '0 body ice 140 40 165 52 4 square 1 any',
  '0 begin', '0 body concrete 20 20 28 28 5 round 1 any',
  '200 begin', '200 body glass 150 10 170 14 2 round 1 any', 'end 900', ''].join('\n');

for (const on of ['on', 'off']) {
  test(`bodies ${on}: a replay with body strokes gives the hash of sandfall run --replay`, () => {
    const text = bodiesReplay(on);
    const file = join(tmp, `bodies-${on}.replay`);
    writeFileSync(file, text);
    const replay = engine.parseReplay(materials, text, file);
    const world = engine.startReplay(replay);
    replay.free();
    assert.equal(world.bodies, on === 'on');
    world.step(100);
    if (on === 'on') assert.equal(world.bodyCount, 3, 'three strokes, three bodies');
    else assert.equal(world.bodyCount, 0);
    assert.equal(world.finishReplay(), 800);
    assert.deepEqual(world.stats(), run('--replay', file));
    world.free();
  });
}

// The demo of bodies for as long as its clip: the bridge burns, breaks and tumbles into the lava
// and the ice rises and floats, thousands of Box2D rotations later still bit for bit the
// desktop's (the web has no PNG decoder under node: the scene comes as a save of its step 0).
test('scenes/bodies.png with bodies burns and tumbles for 1500 steps to the hash of sandfall run', () => {
  const scene = new URL('../../scenes/bodies.png', import.meta.url).pathname;
  const file = join(tmp, 'bodies-scene.sand');
  run(scene, '--bodies', '--steps', '0', '--save', file);
  const world = engine.loadWorld(materials, readFileSync(file), 'bodies-scene.sand', {bodies: true});
  world.step(700);
  assert.ok(world.bodyCount > 0, 'the bridge has broken into bodies');
  world.step(800);
  assert.deepEqual(world.stats(), run(scene, '--bodies', '--steps', '1500'));
  world.free();
});

test('a world with bodies saved in the web goes on in the desktop program to the same world', () => {
  const replay = engine.parseReplay(materials, bodiesReplay('on'), 'b.replay');
  const world = engine.startReplay(replay);
  replay.free();
  world.step(300);  // the glass is still falling, the others at rest
  const file = join(tmp, 'bodies.sand');
  writeFileSync(file, world.save());
  // A save keeps its bodies only in a world that has them.
  const loaded = engine.loadWorld(materials, readFileSync(file), 'bodies.sand', {bodies: true});
  assert.equal(loaded.bodies, true);
  assert.equal(loaded.bodyCount, world.bodyCount);
  loaded.step(200);
  assert.equal(run(file, '--bodies', '--steps', '200').hash, loaded.hash);
  loaded.free();
  world.free();
});

test('a save from the web goes on in the desktop program to the same world', () => {
  const replay = engine.parseReplay(materials, REPLAY, 'r.replay');
  const world = engine.startReplay(replay);
  replay.free();
  world.step(120);
  const file = join(tmp, 'web.sand');
  writeFileSync(file, world.save());
  world.step(150);
  assert.equal(run(file, '--steps', '150').hash, world.hash);
  world.free();
});

test('a save from the desktop program loads in the web and goes on to the same world', () => {
  const file = join(tmp, 'desktop.sand');
  const scene = new URL('../../scenes/campfire.png', import.meta.url).pathname;
  const saved = run(scene, '--steps', '90', '--seed', '4', '--save', file);
  const world = engine.loadWorld(materials, readFileSync(file), 'desktop.sand');
  assert.equal(world.hash, saved.hash);
  assert.equal(world.steps, 90);
  world.step(60);
  assert.equal(run(file, '--steps', '60').hash, world.hash);
  world.free();
});

test('a creation made in the web opens in the desktop program as the world, and back', () => {
  const replay = engine.parseReplay(materials, REPLAY, 'r.replay');
  const world = engine.startReplay(replay);
  replay.free();
  world.step(120);
  // The page gives the PNG the browser encoded of the world's pixels; any PNG will do here.
  const picture = readFileSync(new URL('../../scenes/campfire.png', import.meta.url).pathname);
  const file = join(tmp, 'web-creation.png');
  writeFileSync(file, world.creation(picture, 'from the web'));
  assert.equal(run(file, '--steps', '0').hash, world.hash);
  const desktop = join(tmp, 'desktop-creation.png');
  run(file, '--steps', '30', '--out-creation', desktop);
  const bytes = readFileSync(desktop);
  assert.ok(engine.isCreation(bytes));
  const opened = engine.worldFromCreation(materials, bytes, 'desktop-creation.png');
  world.step(30);
  assert.equal(opened.hash, world.hash);
  opened.free();
  world.free();
});

test('a PNG with no world is no creation, and a stripped one says so', () => {
  const scene = readFileSync(new URL('../../scenes/campfire.png', import.meta.url).pathname);
  assert.ok(!engine.isCreation(scene));
  assert.throws(() => engine.worldFromCreation(materials, scene, 'campfire.png'),
                (e) => e instanceof SandfallError &&
                       e.message.startsWith('campfire.png: a picture with no sandfall world'));
});

test('a broken materials file is refused with its name and line', () => {
  assert.throws(() => engine.parseMaterials('[[material]]\nname = 3\n', 'mine.toml'),
                (e) => e instanceof SandfallError && e.status === 2 && /^mine\.toml:2:/.test(e.message));
});
