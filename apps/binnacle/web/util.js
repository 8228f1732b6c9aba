// Binnacle workbench: shared helpers — the API client, the navigator's notation, small DOM helpers.
// Plain ES module, no dependencies. Every number shown to a user goes through the formatters here.

/** An error answered by the server's JSON API ({ok: false, error, exit}). */
export class ApiError extends Error {
  constructor(message, status, exit) {
    super(message);
    this.name = 'ApiError';
    this.status = status;
    this.exit = exit;
  }
}

async function readJson(response, what) {
  let body;
  try {
    body = await response.json();
  } catch {
    throw new ApiError(`${what}: the server answered ${response.status} without JSON`, response.status);
  }
  if (!response.ok || !body || body.ok === false) {
    const msg = (body && body.error) || `${what}: HTTP ${response.status}`;
    throw new ApiError(cleanMessage(msg), response.status, body && body.exit);
  }
  return body;
}

/** The CLI's one-line messages start with "binnacle: "; the page shows the rest. */
export function cleanMessage(msg) {
  return String(msg).replace(/^binnacle:\s*/, '');
}

/** Drops undefined, null, '' and false values: the API omits a flag given as false anyway. */
export function compact(options) {
  const out = {};
  for (const [k, v] of Object.entries(options)) {
    if (v === undefined || v === null || v === '' || v === false) continue;
    if (typeof v === 'number' && !Number.isFinite(v)) continue;
    out[k] = v;
  }
  return out;
}

/**
 * The commands and options the server offers (/api/info, read from the CLI's own option table): set once
 * by app.js. A page that names an option the command does not have fails here, with a message naming
 * it, before anything is sent: the pages cannot drift from the CLI unnoticed (the browser test walks them).
 */
let offered = null;
export function setOffered(info) {
  offered = new Map((info.commands || []).map((c) => [c.path, new Set([...(c.options || []), ...(c.stdin_options || [])])]));
}
/** True when the server offers the command (and the option, when named): for controls that depend on it. */
export function offers(command, option) {
  if (!offered) return false;
  const known = offered.get(command);
  return Boolean(known) && (option === undefined || known.has(option));
}
function checkOptions(command, options) {
  if (!offered) return;
  const known = offered.get(command);
  if (!known) throw new ApiError(`the page asks for /api/${command}, which the server does not offer`, 0);
  for (const k of Object.keys(options)) {
    if (k === 'stdin' || known.has(k.replace(/_/g, '-'))) continue;
    throw new ApiError(`the page gives option '${k}', which binnacle ${command.replace('/', ' ')} does not have`, 0);
  }
}

/** POST /api/<command> with a JSON body; resolves to {result, messages}. */
export async function apiPost(command, options = {}) {
  checkOptions(command, compact(options));
  const response = await fetch(`/api/${command}`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Accept: 'application/json' },
    body: JSON.stringify(compact(options)),
  });
  const body = await readJson(response, command);
  return { result: body.result, messages: body.messages || [] };
}

/** GET /api/<command>?… (read-only commands); resolves to {result, messages}. */
export async function apiGet(command, params = {}) {
  checkOptions(command, compact(params));
  const response = await fetch(`/api/${command}${query(params)}`, { headers: { Accept: 'application/json' } });
  const body = await readJson(response, command);
  return { result: body.result, messages: body.messages || [] };
}

export function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(compact(params))) q.set(k, v === true ? 'true' : String(v));
  const s = q.toString();
  return s ? `?${s}` : '';
}

/**
 * A picture from /api/plot/…: POST (with stdin) or GET. Resolves to an object URL of the SVG, shown in an
 * <img> so that nothing in it can run. Only an answer of our own server with type image/svg+xml and an
 * <svg> root is accepted.
 */
export async function apiSvg(command, options = {}, method = 'GET') {
  checkOptions(command, compact(options));
  const init = method === 'POST'
    ? { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(compact(options)) }
    : {};
  const url = method === 'POST' ? `/api/${command}` : `/api/${command}${query(options)}`;
  const response = await fetch(url, init);
  const type = response.headers.get('Content-Type') || '';
  if (!response.ok || !type.startsWith('image/svg+xml')) {
    if (type.includes('json')) await readJson(response, command);
    throw new ApiError(`${command}: HTTP ${response.status} (${type || 'no type'})`, response.status);
  }
  const text = await response.text();
  if (!/^\s*(<\?xml[^>]*\?>\s*)?(<!--[\s\S]*?-->\s*)*(<!DOCTYPE[^>]*>\s*)?<svg[\s>]/i.test(text)) {
    throw new ApiError(`${command}: the answer is not an SVG picture`, response.status);
  }
  return URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
}

/** Shows a picture URL in an <img>, revoking the URL it replaces. */
export function showPicture(img, url, alt) {
  const old = img.dataset.objectUrl;
  img.src = url;
  img.dataset.objectUrl = url;
  if (alt) img.alt = alt;
  img.hidden = false;
  if (old && old !== url) URL.revokeObjectURL(old);
}

// ---------------------------------------------------------------------------------------------------
// The navigator's notation (docs/conventions.md): courses with three digits, corrections with E/W.

function fixed(x, digits) {
  let s = Math.abs(x).toFixed(digits);
  if (Number(s) === 0) s = (0).toFixed(digits);
  return s;
}

/** 45 → "045.0°" (digits = 1), "045°" (digits = 0). */
export function fmtCourse(x, digits = 1) {
  if (x === null || x === undefined || !Number.isFinite(Number(x))) return '—';
  let v = ((Number(x) % 360) + 360) % 360;
  let s = v.toFixed(digits);
  if (Number(s) >= 360) s = (0).toFixed(digits);
  const [int, frac] = s.split('.');
  return `${int.padStart(3, '0')}${frac !== undefined ? `.${frac}` : ''}°`;
}

/** A deviation or correction: 1.5 → "1.5°E", -0.4 → "0.4°W", 0 → "0.0°" (never "-0.0"). */
export function fmtDev(x, digits = 1) {
  if (x === null || x === undefined || !Number.isFinite(Number(x))) return '—';
  const s = fixed(Number(x), digits);
  if (Number(s) === 0) return `${s}°`;
  return `${s}°${Number(x) > 0 ? 'E' : 'W'}`;
}

/** A coefficient in degrees, signed: "+1.02°", "−1.13°". */
export function fmtCoef(x, digits = 2) {
  if (x === null || x === undefined || !Number.isFinite(Number(x))) return '—';
  const s = fixed(Number(x), digits);
  if (Number(s) === 0) return `${s}°`;
  return `${Number(x) > 0 ? '+' : '−'}${s}°`;
}

/** A plain angle or error, unsigned: "0.82°". */
export function fmtDeg(x, digits = 2) {
  if (x === null || x === undefined || !Number.isFinite(Number(x))) return '—';
  return `${fixed(Number(x), digits)}°`;
}

/** A signed number without unit (ratios, t values). */
export function fmtNum(x, digits = 4) {
  if (x === null || x === undefined || !Number.isFinite(Number(x))) return '—';
  const s = fixed(Number(x), digits);
  if (Number(s) === 0) return s;
  return Number(x) < 0 ? `−${s}` : s;
}

export function fmtPercent(x, digits = 1) {
  if (x === null || x === undefined || !Number.isFinite(Number(x))) return '—';
  return `${(Number(x) * 100).toFixed(digits)} %`;
}

/** Today as YYYY-MM-DD (local date). */
export function today() {
  const d = new Date();
  const p = (n) => String(n).padStart(2, '0');
  return `${d.getFullYear()}-${p(d.getMonth() + 1)}-${p(d.getDate())}`;
}

// ---------------------------------------------------------------------------------------------------
// DOM helpers

export const $ = (sel, root = document) => root.querySelector(sel);
export const $$ = (sel, root = document) => Array.from(root.querySelectorAll(sel));

// ---------------------------------------------------------------------------------------------------
// Text from the record or the server, shown safely

/**
 * A possibly-null text value as shown on a page: null, undefined and NaN become the fallback ('—'), never
 * the words "null", "undefined" or "NaN"; a string is shown with every control character and
 * bidirectional control as a visible escape, as the CLI shows it (binnacle/core/text.hpp quote_input):
 * "\x1b", "\u0085", "\u202e"; a lone UTF-16 surrogate (no character at all) as "\ud800". Everything
 * else, "Ø", "°" and Cyrillic included, is shown as it is. Text is always put in the page as text
 * (textContent, text nodes), never as markup.
 */
export function fmtText(value, fallback = '—') {
  if (value === null || value === undefined) return fallback;
  if (typeof value === 'number' && !Number.isFinite(value)) return fallback;
  return String(value).replace(
    /[\u0000-\u001f\u007f-\u009f\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]|[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g,
    (c) => {
      const n = c.charCodeAt(0);
      if (c === '\t') return '\\t';
      if (c === '\n') return '\\n';
      if (c === '\r') return '\\r';
      if (n < 0x20 || n === 0x7f) return `\\x${n.toString(16).padStart(2, '0')}`;
      return `\\u${n.toString(16).padStart(4, '0')}`;
    });
}

/** The children h() and fill() put in an element: null, undefined and false are left out (never shown
 * as "null"), a Node as it is, anything else as a text node of fmtText(). */
function childNodes(children) {
  const out = [];
  for (const c of children.flat()) {
    if (c === undefined || c === null || c === false) continue;
    out.push(c instanceof Node ? c : document.createTextNode(fmtText(c)));
  }
  return out;
}

/** Replaces the children of el, with h()'s rules for each child (replaceChildren would show a null as "null"). */
export function fill(el, ...children) {
  el.replaceChildren(...childNodes(children));
  return el;
}

/** Sets the text of el (e.g. a record name) through fmtText. */
export function setText(el, value, fallback = '—') {
  if (el) el.textContent = fmtText(value, fallback);
}

/** Creates an element: h('td', {class: 'num', dataset: {testid: 'x'}}, 'text', child…). Text children go
 * through fmtText; null, undefined and false children are left out. */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') el.className = v;
    else if (k === 'dataset') Object.assign(el.dataset, v);
    else if (k === 'text') el.textContent = v;
    else if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
    else if (v === true) el.setAttribute(k, '');
    else el.setAttribute(k, String(v));
  }
  el.append(...childNodes(children));
  return el;
}

/** Shows a message in an alert area (role="alert" or "status"); empty text hides it. */
export function say(el, text, kind = 'error') {
  if (!el) return;
  el.textContent = text ? fmtText(text) : '';
  el.hidden = !text;
  el.dataset.kind = kind;
}

/** Calls fn after ms of quiet. */
export function debounce(fn, ms = 300) {
  let timer = 0;
  const wrapped = (...args) => {
    clearTimeout(timer);
    timer = setTimeout(() => fn(...args), ms);
  };
  wrapped.cancel = () => clearTimeout(timer);
  wrapped.now = (...args) => {
    clearTimeout(timer);
    return fn(...args);
  };
  return wrapped;
}

/** A list of warnings as <li>s into ul; hides it when empty. */
export function showWarnings(ul, warnings) {
  fill(ul, (warnings || []).map((w) => h('li', {}, w)));
  ul.hidden = !(warnings && warnings.length);
}

/** A quoted CSV field when needed (commas, quotes, line ends). */
export function csvField(value) {
  const s = String(value ?? '').trim();
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** Number from an input, or undefined if blank; a relative error from a percentage input. */
export function numberOf(input) {
  const s = String(input.value).trim().replace(',', '.');
  if (s === '') return undefined;
  const v = Number(s);
  return Number.isFinite(v) ? v : s; // the CLI refuses a bad number with a message naming it
}

export function percentOf(input) {
  const v = numberOf(input);
  if (typeof v !== 'number') return v;
  return Number((v / 100).toPrecision(12));
}

export function textOf(input) {
  const s = String(input.value).trim();
  return s === '' ? undefined : s;
}

/** A record date (YYYY-MM-DD) as shown: unchanged, ISO dates are unambiguous on any bridge. */
export function fmtDate(s) {
  return s ? String(s) : '—';
}

/** One CSV line into fields (double quotes may hold commas; "" is a quote). */
export function csvSplit(line) {
  const out = [];
  let cur = '';
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const ch = line[i];
    if (quoted) {
      if (ch === '"' && line[i + 1] === '"') { cur += '"'; i++; } else if (ch === '"') quoted = false; else cur += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ',') { out.push(cur); cur = ''; } else cur += ch;
  }
  out.push(cur);
  return out.map((f) => f.trim());
}

/**
 * Numbers a table's rows 1, 2, … after one was removed: the first cell, the row's data-row, each input's id
 * (`${prefix}-NAME-i`, also its data-testid) and aria-label (ending "`word` i"), the cells' data-testid.
 */
export function renumberRows(rows, prefix, word) {
  const idPattern = new RegExp(`^${prefix}-([a-z]+)-\\d+$`);
  const labelPattern = new RegExp(`${word} \\d+$`);
  rows.forEach((tr, k) => {
    const i = k + 1;
    tr.dataset.row = String(i);
    tr.cells[0].textContent = String(i);
    for (const el of tr.querySelectorAll('input')) {
      const name = el.id.replace(idPattern, '$1');
      el.id = `${prefix}-${name}-${i}`;
      el.dataset.testid = el.id;
      el.setAttribute('aria-label', el.getAttribute('aria-label').replace(labelPattern, `${word} ${i}`));
    }
    for (const td of tr.querySelectorAll('td[data-testid]')) td.dataset.testid = td.dataset.testid.replace(/\d+$/, String(i));
  });
}
