// A stand-in for `binnacle serve`, for working on the pages before (or without) the C++ server: it serves
// apps/binnacle/web/ and answers the same JSON API by running the CLI. Development only — the e2e test
// runs the real `binnacle serve`.
//
//   node tests/e2e/dev-server.mjs BINNACLE_EXE DB_FILE [PORT]
import http from 'node:http';
import { spawn } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const webDir = path.resolve(here, '../../apps/binnacle/web');
const [exe, db, port = '0'] = process.argv.slice(2);
if (!exe || !db) {
  console.error('usage: node tests/e2e/dev-server.mjs BINNACLE_EXE DB_FILE [PORT]');
  process.exit(2);
}

const RECORD = new Set(['vessel/list', 'vessel/show', 'vessel/add', 'compass/list', 'compass/add', 'swing/record',
  'history', 'status', 'actualize', 'plot/history', 'card']);
const READ_ONLY = new Set(['vessel/list', 'vessel/show', 'compass/list', 'history', 'status', 'table', 'accuracy',
  'plot/curve', 'plot/napier', 'plot/accuracy', 'plot/history', 'card']);
const FILE_KEYS = new Set(['db', 'output', 'o', 'input', 'session', 'data-dir', 'simulate', 'record', 'plot', 'append',
  'correctors-file', 'observation', 'truth', 'update']);
const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml', '.png': 'image/png', '.json': 'application/json' };

function send(res, status, body, type = 'application/json') {
  res.writeHead(status, { 'Content-Type': type, 'Cache-Control': 'no-store' });
  res.end(typeof body === 'string' || Buffer.isBuffer(body) ? body : JSON.stringify(body));
}

function run(args, stdin) {
  return new Promise((resolve) => {
    const child = spawn(exe, args, { stdio: ['pipe', 'pipe', 'pipe'] });
    const out = [];
    const err = [];
    child.stdout.on('data', (d) => out.push(d));
    child.stderr.on('data', (d) => err.push(d));
    child.on('close', (code) => resolve({ code, stdout: Buffer.concat(out), stderr: Buffer.concat(err).toString() }));
    child.stdin.end(stdin || '');
  });
}

async function api(req, res, command, url) {
  let options = {};
  if (req.method === 'POST') {
    const chunks = [];
    for await (const c of req) chunks.push(c);
    try {
      options = JSON.parse(Buffer.concat(chunks).toString() || '{}');
    } catch {
      return send(res, 400, { ok: false, error: 'the body is not JSON', exit: 2 });
    }
  } else if (req.method === 'GET') {
    if (!READ_ONLY.has(command)) return send(res, 405, { ok: false, error: `${command}: use POST`, exit: 2 });
    for (const [k, v] of url.searchParams) options[k] = v === 'true' ? true : v;
  } else {
    return send(res, 405, { ok: false, error: 'method not allowed', exit: 2 });
  }
  const words = command.split('/');
  const args = [...words];
  let stdin = '';
  for (const [k, v] of Object.entries(options)) {
    if (k === 'stdin') { stdin = String(v); continue; }
    if (FILE_KEYS.has(k)) return send(res, 400, { ok: false, error: `option --${k} names a file on the server: refused`, exit: 2 });
    if (v === false || v === null) continue;
    if (command === 'vessel/show' && k === 'vessel') continue;
    for (const x of Array.isArray(v) ? v : [v]) args.push(x === true ? `--${k}` : `--${k}=${x}`);
  }
  if (command === 'analyze' || command === 'swing/record') args.push('-');
  const plot = command.startsWith('plot/') || command === 'card';
  if (!plot) args.push('--json');
  if (RECORD.has(command)) args.push(`--db=${db}`);
  if (command === 'vessel/show') args.push('--', String(options.vessel));
  const r = await run(args, stdin);
  const messages = r.stderr.split('\n').filter(Boolean);
  if (r.code !== 0) {
    const error = messages.length ? messages[messages.length - 1] : `exit ${r.code}`;
    return send(res, r.code === 2 ? 400 : 500, { ok: false, error, exit: r.code });
  }
  if (plot) {
    const format = options.format || 'svg';
    const type = { pdf: 'application/pdf', png: 'image/png', svg: 'image/svg+xml' }[format] || 'image/svg+xml';
    return send(res, 200, r.stdout, type);
  }
  const text = r.stdout.toString();
  let result;
  try {
    result = JSON.parse(text);
  } catch {
    result = text.split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
  }
  return send(res, 200, { ok: true, result, messages });
}

const server = http.createServer(async (req, res) => {
  const url = new URL(req.url, 'http://localhost');
  try {
    if (url.pathname === '/api/info') return send(res, 200, { name: 'binnacle', version: 'dev-server', db });
    if (url.pathname.startsWith('/api/')) return await api(req, res, url.pathname.slice(5), url);
    const name = url.pathname === '/' ? 'index.html' : url.pathname.slice(1);
    if (name.includes('/') || name.startsWith('.')) return send(res, 404, { ok: false, error: 'not found', exit: 2 });
    const data = await readFile(path.join(webDir, name)).catch(() => null);
    if (!data) return send(res, 404, { ok: false, error: 'not found', exit: 2 });
    return send(res, 200, data, TYPES[path.extname(name)] || 'application/octet-stream');
  } catch (e) {
    return send(res, 500, { ok: false, error: String(e), exit: 1 });
  }
});
server.listen(Number(port), '127.0.0.1', () => {
  console.error(`binnacle serve: listening on http://127.0.0.1:${server.address().port}/`);
});
