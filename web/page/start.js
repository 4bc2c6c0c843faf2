// The page's first world from its address (?size=WxH, ?seed=S), checked as the command line
// checks them, the warning before a world too large to play, and the scene picker.

/** Largest width or height of a world, cells (the engine's kMaxWorldSide). */
const MAX_SIDE = 8192;
/**
 * Cells above which the page runs at about a frame a second or less: one thread steps and draws
 * every cell each frame, and 4096x4096 (16.8 M) is there; 2048x2048 (4.2 M) still plays.
 */
export const SLOW_CELLS = 8 * 1024 * 1024;

/** `text` as a world size "WxH" within the engine's bounds: [w, h], or an error in words. */
export function parseSize(text) {
  const m = /^(\d{1,5})x(\d{1,5})$/.exec(text);
  const w = m ? Number(m[1]) : 0, h = m ? Number(m[2]) : 0;
  if (w >= 1 && h >= 1 && w <= MAX_SIDE && h <= MAX_SIDE) return {size: [w, h]};
  return {error: `?size=${text}: a world's size is WIDTHxHEIGHT, each 1 to ${MAX_SIDE} cells ` +
                 '(e.g. ?size=800x600)'};
}

/** `text` as a seed: a whole number 0 to 2^64-1, as `sandfall run --seed` takes it. */
export function parseSeed(text) {
  if (/^\d{1,20}$/.test(text) && BigInt(text) < 2n ** 64n) return {seed: BigInt(text)};
  return {error: `?seed=${text}: a seed is a whole number from 0 to 18446744073709551615`};
}

/** What ?size and ?seed ask for: {width, height, seed, errors} (the defaults where refused). */
export function firstWorld(params) {
  const errors = [];
  let width = 600, height = 600, seed = 1n;
  if (params.has('size')) {
    const r = parseSize(params.get('size'));
    if (r.error) errors.push(r.error);
    else [width, height] = r.size;
  }
  if (params.has('seed')) {
    const r = parseSeed(params.get('seed'));
    if (r.error) errors.push(r.error);
    else seed = r.seed;
  }
  return {width, height, seed, errors};
}

/** The words that say a world of w x h runs slowly, or '' if it plays at speed. */
export function slowWarning(w, h) {
  if (w * h <= SLOW_CELLS) return '';
  const millions = (w * h / 1e6).toFixed(1);
  return `${w}x${h} is ${millions} million cells: the page steps and draws every one each frame ` +
         'on one thread, and runs it at about a frame a second or less. Make it anyway?';
}

/**
 * Fills `select` with the scenes the site ships (scenes/index.json, written by the build) and
 * opens the one picked with `open(url)`; the scene given in the address is shown as picked.
 */
export async function buildScenePicker(select, open, current) {
  let names = [];
  try {
    const r = await fetch('scenes/index.json');
    if (r.ok) names = await r.json();
  } catch {
    return;  // no list: the picker stays empty, and ?scene= still opens any URL
  }
  select.replaceChildren(new Option('scene…', ''), ...names.map((n) => new Option(n.replace(/\.png$/, ''), `scenes/${n}`)));
  if (current && names.includes(current.replace(/^scenes\//, ''))) select.value = current;
  select.addEventListener('change', () => {
    if (select.value) open(select.value);
    select.blur();  // the keys go to the game again
  });
}
