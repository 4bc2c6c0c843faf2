// A small static server for the built page, on 127.0.0.1 only, with the headers that make the
// page cross-origin isolated (COOP and COEP). Usage: node serve.mjs DIR [PORT]; PORT 0 picks a
// free one. Prints "sandfall: serving DIR at URL" once it listens.
import {createServer} from 'node:http';
import {readFile, stat} from 'node:fs/promises';
import {extname, join, normalize, resolve, sep} from 'node:path';

const root = resolve(process.argv[2] || '.');
const port = Number(process.argv[3] ?? 8080);
const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.png': 'image/png', '.json': 'application/json',
  '.sand': 'application/octet-stream', '.replay': 'text/plain; charset=utf-8',
  '.toml': 'text/plain; charset=utf-8', '.txt': 'text/plain; charset=utf-8',
};

const server = createServer(async (req, res) => {
  const headers = {
    'Cross-Origin-Opener-Policy': 'same-origin',
    'Cross-Origin-Embedder-Policy': 'require-corp',
    'Cross-Origin-Resource-Policy': 'same-origin',
    'Cache-Control': 'no-cache',
  };
  try {
    if (req.method !== 'GET' && req.method !== 'HEAD') throw Object.assign(new Error(), {code: 405});
    let path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    path = normalize(join(root, path));
    // Nothing outside the folder served, whatever the request says.
    if (path !== root && !path.startsWith(root + sep)) throw Object.assign(new Error(), {code: 403});
    if ((await stat(path)).isDirectory()) path = join(path, 'index.html');
    const body = await readFile(path);
    headers['Content-Type'] = TYPES[extname(path).toLowerCase()] || 'application/octet-stream';
    res.writeHead(200, headers);
    res.end(req.method === 'HEAD' ? undefined : body);
  } catch (e) {
    const code = e.code === 'ENOENT' || e.code === 'ENOTDIR' ? 404 : typeof e.code === 'number' ? e.code : 500;
    res.writeHead(code, {...headers, 'Content-Type': 'text/plain'});
    res.end(`${code}\n`);
  }
});
server.listen(port, '127.0.0.1', () => {
  console.log(`sandfall: serving ${root} at http://127.0.0.1:${server.address().port}/`);
});
