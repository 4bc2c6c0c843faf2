// Sharing from the page: the share dialog (a link whose URL fragment holds the world, which no
// server sees, or the creation PNG when the world is too large for a URL), the gallery of the
// site's creations, and opening what the page's address brings: a link's world (#w=TEXT) or a
// creation, scene or save of the same site (?open=PATH).
import {SandfallError} from './engine.js';

/** The longest URL a link is made to fit (io::kLinkUrlChars). */
export const LINK_URL_CHARS = 8192;
/** The most bytes ?open= and the gallery fetch: a creation's world of 1200x1200 fits. */
const OPEN_BYTES = 64 << 20;
const LINK_PREFIX = '#w=';
const GALLERY = 'gallery/';

const $ = (id) => document.getElementById(id);

/** `url` resolved against the page, if it is of the page's own site (else an error). */
function sameSite(path) {
  let url;
  try {
    url = new URL(path, location.href);
  } catch {
    throw new SandfallError(`${path}: not an address`, 2);
  }
  if (url.origin !== location.origin)
    throw new SandfallError(`${path}: the page opens files of its own site only`, 2);
  return url;
}

/** The bytes at `path` (of this site), at most OPEN_BYTES of them. */
async function fetchBounded(path) {
  const r = await fetch(sameSite(path));
  if (!r.ok) throw new SandfallError(`${path}: ${r.status} ${r.statusText}`, 2);
  const tooLarge = () => new SandfallError(
    `${path}: larger than the page opens from an address (${OPEN_BYTES >> 20} MiB)`, 2);
  if (Number(r.headers.get('content-length')) > OPEN_BYTES) throw tooLarge();
  const parts = [];
  let size = 0;
  for (const reader = r.body.getReader(); ;) {
    const {done, value} = await reader.read();
    if (done) break;
    size += value.length;
    if (size > OPEN_BYTES) {
      reader.cancel();
      throw tooLarge();
    }
    parts.push(value);
  }
  return new Blob(parts);
}

/** The share dialog, the gallery and the page's address, on the page's own calls:
 *  {engine, world(), table(), bodies(), setWorld(w, name), openFiles([File]), say(text), fail(e),
 *  sharePicture(), pause()}. A world shared opens paused, as it was when it was shared. */
export class Sharing {
  constructor(page) {
    this.page = page;
    $('share-copy').addEventListener('click', () => this.copy());
    $('share-picture').addEventListener('click', () => {
      $('share-dialog').close();
      page.sharePicture();
    });
    $('gallery').addEventListener('click', () => this.showGallery());
    addEventListener('hashchange', () => this.openFromLocation(false));
  }

  /** The world's link, or why there is none: {url} or {why}. */
  link() {
    const world = this.page.world();
    const base = location.origin + location.pathname + (world.bodies ? '' : '?bodies=0');
    const url = base + LINK_PREFIX + world.link();
    if (url.length > LINK_URL_CHARS)
      return {why: `this world's link would be ${url.length} characters, more than a URL of ` +
                   `${LINK_URL_CHARS} holds: share the picture, which holds any world`};
    return {url};
  }

  /** Opens the share dialog: the link to copy (or why there is none) and the picture. */
  show() {
    let made;
    try {
      made = this.link();
    } catch (e) {
      this.page.fail(e);
      return;
    }
    $('share-link').value = made.url || '';
    $('share-link').hidden = !made.url;
    $('share-copy').hidden = !made.url;
    $('share-why').textContent = made.why ||
      `a link of ${made.url.length} characters: the world is in it, after the #, which no server sees`;
    $('share-dialog').showModal();
    if (made.url) $('share-link').select();
  }

  async copy() {
    const text = $('share-link').value;
    try {
      await navigator.clipboard.writeText(text);
      this.page.say('the link is copied: whoever opens it gets this world');
    } catch {
      $('share-link').select();
      this.page.say('select the link and copy it (the browser keeps the clipboard from the page)');
    }
  }

  /** The world of the address's fragment (#w=TEXT), or the file of ?open=PATH (at start only);
   *  what is wrong with either is said in the footer and the world stays as it was. */
  async openFromLocation(starting = true) {
    const p = this.page;
    if (location.hash.startsWith(LINK_PREFIX)) {
      try {
        const text = decodeURIComponent(location.hash.slice(LINK_PREFIX.length));
        const world = p.engine.worldFromLink(p.table(), text, 'link', {bodies: p.bodies()});
        p.pause();
        p.setWorld(world, 'link');
        p.say(`opened the link's world at step ${p.world().steps}`);
      } catch (e) {
        p.fail(e instanceof URIError ? new SandfallError('link: the link is damaged', 2) : e);
      }
      return;
    }
    const open = new URLSearchParams(location.search).get('open');
    if (starting && open) await this.openPath(open);
  }

  /** Opens the file at `path` of this site as if it were dropped on the page, paused. */
  async openPath(path) {
    try {
      const name = decodeURIComponent(new URL(path, location.href).pathname.split('/').pop());
      const file = new File([await fetchBounded(path)], name);
      this.page.pause();
      await this.page.openFiles([file]);
    } catch (e) {
      this.page.fail(e);
    }
  }

  /** The site's gallery (gallery/gallery.json, made by sandfall gallery) as a list to open. */
  async showGallery() {
    const list = $('gallery-list');
    try {
      const r = await fetch(GALLERY + 'gallery.json');
      if (!r.ok) throw new SandfallError(`${GALLERY}gallery.json: ${r.status} ${r.statusText}: no gallery on this site`, 2);
      const {creations} = await r.json();
      list.replaceChildren(...creations.map((c) => this.galleryEntry(c)));
      $('gallery-dialog').showModal();
    } catch (e) {
      this.page.fail(e instanceof SyntaxError ? new SandfallError(`${GALLERY}gallery.json: not a gallery list`, 2) : e);
    }
  }

  galleryEntry(c) {
    const b = document.createElement('button');
    b.dataset.file = c.file;
    const img = Object.assign(document.createElement('img'), {src: GALLERY + c.thumb, alt: ''});
    const title = Object.assign(document.createElement('span'), {textContent: c.title});
    b.append(img, title);
    b.addEventListener('click', () => {
      $('gallery-dialog').close();
      this.openPath(GALLERY + encodeURIComponent(c.file));
    });
    return b;
  }
}
