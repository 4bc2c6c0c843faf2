// The web module under node, through the page's engine.js, against the desktop program: the
// same replay gives the same hash, and .sand saves cross between them both ways and go on to
// the same world. Usage: SANDFALL_SITE=build/web/site SANDFALL_BINARY=.../sandfall node --test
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
// The web build has no Box2D, so no rigid bodies (docs/bodies.md): its worlds are the desktop's
// without them.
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

test('a broken materials file is refused with its name and line', () => {
  assert.throws(() => engine.parseMaterials('[[material]]\nname = 3\n', 'mine.toml'),
                (e) => e instanceof SandfallError && e.status === 2 && /^mine\.toml:2:/.test(e.message));
});
