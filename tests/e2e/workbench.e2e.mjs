// End-to-end test of the Binnacle workbench: the real `binnacle serve` on a temporary record, driven in
// Debian's chromium (headless) through playwright-core. The Poisson simulator is the referee: the pages
// must show the coefficients of the simulated ship, and the B and C of the same ship after its permanent
// magnetism has been changed.
//
//   node tests/e2e/workbench.e2e.mjs [BINNACLE_EXE] [OUT_DIR]      (defaults build/ci/binnacle, build/e2e)
//
// Environment: CHROMIUM (default /usr/bin/chromium); BINNACLE_E2E_SERVER=dev runs tests/e2e/dev-server.mjs
// instead of `binnacle serve` (for working on the pages without the C++ server).
// After every step the page's visible text (document.body.innerText) must hold none of the words null,
// undefined and NaN, and no raw bidirectional control; the session is walked on every page, then again
// with record text that is long (200 characters), bidirectional (U+202E, stored raw past the record's
// check) or looks like HTML: shown as text, never as markup, and without a page wider than the window.
// Exit 0 on success; 1 with a message naming the failed step otherwise. The server and the browser are
// always stopped.
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const exe = path.resolve(process.argv[2] || path.join(root, 'build/ci/binnacle'));
const outDir = path.resolve(process.argv[3] || path.join(root, 'build/e2e'));
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
// The inputs are noise-free simulator values typed to 4 decimals of a degree (±0.00005°) and H_k/H to 5
// (±0.000005), and the pages' data-value attributes carry the server's full value, not the 2-decimal text.
// The swing's coefficients then differ from the ship's by about 1e-4° at most, the single-course B and C
// (δ to 1e-4°, and H_k/H to 5e-6, which is 5e-6/λ rad ≈ 3e-4°) by about 6e-4°: 1e-3° holds them all and
// still catches a coefficient computed the wrong way or shown from a rounded value.
const TOL = 1e-3; // degrees
const STEP_TIMEOUT = 20000;

let server = null;
let context = null;
let work = null;
const consoleErrors = [];
const failedRequests = [];
const badResponses = [];

function fail(message) {
  throw new Error(message);
}

function cli(args, input) {
  try {
    return execFileSync(exe, args, { input, encoding: 'utf8', stdio: ['pipe', 'pipe', 'pipe'] });
  } catch (e) {
    fail(`binnacle ${args.join(' ')} failed (exit ${e.status}): ${String(e.stderr || e.message).trim()}`);
  }
  return '';
}

let watched = null; // the page whose visible text every step checks, once the browser is open

/** The page's visible text holds no null, undefined or NaN (a JSON value shown as text), and no raw
 * bidirectional control (U+061C, U+200E, U+200F, U+202A–U+202E, U+2066–U+2069). */
async function expectCleanText(page, where) {
  const text = await page.evaluate(() => document.body.innerText);
  const m = /\b(null|undefined|NaN)\b/.exec(text);
  if (m) {
    const at = Math.max(0, m.index - 60);
    fail(`${where}: the page shows "${m[1]}": …${text.slice(at, m.index + 40).replace(/\s+/g, ' ')}…`);
  }
  const b = /[\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]/.exec(text);
  if (b) fail(`${where}: the page shows a raw U+${b[0].charCodeAt(0).toString(16).toUpperCase()}`);
}

async function step(name, fn) {
  const t0 = Date.now();
  try {
    const r = await fn();
    if (watched) await expectCleanText(watched, 'after the step');
    console.log(`ok   ${name} (${Date.now() - t0} ms)`);
    return r;
  } catch (e) {
    throw new Error(`${name}: ${e.message.split('\n')[0]}`);
  }
}

function near(what, shown, truth, tol = TOL) {
  const v = Number(shown);
  if (!Number.isFinite(v)) fail(`${what}: the page shows no number (${shown})`);
  if (Math.abs(v - truth) > tol) fail(`${what}: the page shows ${v.toFixed(4)}, the simulator says ${truth.toFixed(4)} (tolerance ${tol})`);
}

/** Starts the server; resolves to its base URL from the line "binnacle serve: listening on URL". */
function startServer(db) {
  const args = process.env.BINNACLE_E2E_SERVER === 'dev'
    ? [process.execPath, [path.join(here, 'dev-server.mjs'), exe, db, '0']]
    : [exe, ['serve', '--port', '0', '--db', db]];
  server = spawn(args[0], args[1], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the server did not say it was listening within 30 s; stderr: ${stderr.trim() || '(empty)'}`)), 30000);
    server.stderr.on('data', (d) => {
      stderr += d.toString();
      const m = /binnacle serve: listening on (http:\/\/\S+?)\/?(\s|$)/.exec(stderr);
      if (m) {
        clearTimeout(timer);
        resolve(`${m[1]}/`);
      }
    });
    server.stdout.on('data', () => {});
    server.on('exit', (code, signal) => {
      clearTimeout(timer);
      reject(new Error(`the server exited (${code ?? signal}) before listening; stderr: ${stderr.trim() || '(empty)'}`));
    });
  });
}

async function stopServer() {
  if (!server || server.exitCode !== null || server.signalCode !== null) return;
  const exited = new Promise((r) => server.once('exit', r));
  server.kill('SIGTERM');
  const t = setTimeout(() => server.kill('SIGKILL'), 3000);
  await exited;
  clearTimeout(t);
}

async function main() {
  if (!existsSync(exe)) fail(`no binnacle executable at ${exe} (give its path as the first argument)`);
  if (!existsSync(chromiumPath)) fail(`no chromium at ${chromiumPath} (apt-get install chromium, or set CHROMIUM)`);
  mkdirSync(outDir, { recursive: true });
  work = mkdtempSync(path.join(tmpdir(), 'binnacle-e2e-'));
  const db = path.join(work, 'record.db');

  // ---- The referee: the example ship, and the same ship with B and C changed. -------------------------
  const shipFile = path.join(root, 'examples/ship.json');
  const ship = JSON.parse(readFileSync(shipFile, 'utf8'));
  const swing = JSON.parse(cli(['simulate', '--ship', shipFile, '--step', '45', '--json']));
  const truth = swing.coefficients;
  const lambdaTruth = swing.lambda;
  // B = (P + cZ)/(λH) exactly (radians): a change ΔB needs ΔP = λH·ΔB. The simulator says what comes out.
  const dBwanted = 2.5;
  const dCwanted = -1.8;
  const rad = Math.PI / 180;
  const drifted = { ...ship, name: `${ship.name} (B and C drifted)`,
    P: ship.P + lambdaTruth * ship.H * dBwanted * rad, Q: ship.Q + lambdaTruth * ship.H * dCwanted * rad };
  const driftedFile = path.join(work, 'ship_drifted.json');
  writeFileSync(driftedFile, JSON.stringify(drifted, null, 2));
  const course = 60;
  const obs = JSON.parse(cli(['simulate', '--ship', driftedFile, '--courses', String(course), '--json']));
  const truthDrifted = obs.coefficients;
  const delta = obs.observations[0].deviation;
  const hk = obs.observations[0].hk_ratio;
  if (Math.abs(truthDrifted.B - truth.B - dBwanted) > 0.2 || Math.abs(truthDrifted.C - truth.C - dCwanted) > 0.2) {
    fail(`the drifted ship's B, C (${truthDrifted.B}, ${truthDrifted.C}) are not the wanted change of (${truth.B}, ${truth.C})`);
  }
  console.log(`referee: ship A ${truth.A.toFixed(3)} B ${truth.B.toFixed(3)} C ${truth.C.toFixed(3)} D ${truth.D.toFixed(3)} E ${truth.E.toFixed(3)} λ ${lambdaTruth}; `
    + `drifted B ${truthDrifted.B.toFixed(3)} C ${truthDrifted.C.toFixed(3)}; on ${course}°: δ ${delta.toFixed(4)}, H_k/H ${hk.toFixed(5)}`);

  // ---- The record and the server. -----------------------------------------------------------------------
  await step('temporary record', () => {
    cli(['vessel', 'add', '--name', 'E2E Example', '--imo', '9074729', '--call-sign', 'SQXY', '--db', db]);
    cli(['compass', 'add', '--vessel', '9074729', '--role', 'standard', '--make', 'C. Plath', '--position', 'monkey island', '--db', db]);
  });
  const base = await step('binnacle serve --port 0', () => startServer(db));
  console.log(`     server at ${base}`);

  // ---- The browser. --------------------------------------------------------------------------------------
  const profile = path.join(work, 'chromium-profile');
  context = await step('chromium headless', () => chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
    viewport: { width: 1280, height: 900 },
    acceptDownloads: false,
    offline: false,
  }));
  const page = context.pages()[0] || await context.newPage();
  page.setDefaultTimeout(STEP_TIMEOUT);
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`${m.text()} (${m.location().url || 'page'})`); });
  page.on('pageerror', (e) => consoleErrors.push(`uncaught: ${e.message}`));
  // The one dialog a page opens on purpose is Adjust's "Start a new session?"; any other (an alert() run
  // from a name shown as markup) is an error.
  page.on('dialog', (d) => {
    if (d.type() === 'confirm' && /^Start a new session\?/.test(d.message())) { d.accept().catch(() => {}); return; }
    consoleErrors.push(`a dialog opened (markup ran?): ${d.message()}`);
    d.dismiss().catch(() => {});
  });
  watched = page;
  page.on('requestfailed', (r) => failedRequests.push(`${r.method()} ${r.url()}: ${r.failure() && r.failure().errorText}`));
  page.on('response', (r) => { if (r.status() >= 400) badResponses.push(`${r.request().method()} ${r.url()}: HTTP ${r.status()}`); });
  // Nothing may come from anywhere but our server.
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith(base) || url.startsWith('data:') || url.startsWith('blob:')) return route.continue();
    failedRequests.push(`request to the outside: ${url}`);
    return route.abort();
  });

  await step('open the workbench', async () => {
    await page.goto(base);
    await page.waitForSelector('body[data-ready="true"]');
    const version = await page.textContent('#server-version');
    if (!version) fail('the header shows no server version (GET /api/info)');
  });

  await step('Vessels: select the vessel and its compass', async () => {
    await page.click('#nav-vessels');
    await page.waitForSelector('[data-testid="vessel-1"]');
    await page.check('[data-testid="vessel-1"] input');
    await page.waitForSelector('[data-testid="compass-1"] input:checked');
    const state = await page.textContent('[data-testid="compass-state-1"]');
    if (!/no table/.test(state)) fail(`the new compass's state is "${state}", expected "no table"`);
    const sel = await page.textContent('#selection');
    if (!sel.includes('E2E Example') || !sel.includes('standard')) fail(`the header shows "${sel}"`);
  });

  await step('Vessels: add a vessel from the form', async () => {
    await page.fill('#vessel-name', 'Second, "quoted" ship');
    await page.fill('#vessel-call-sign', 'ZZ99');
    await page.press('#vessel-call-sign', 'Enter');
    await page.waitForSelector('#vessel-add-msg[data-kind="ok"]');
    await page.waitForSelector('#vessel-list label:has-text("Second, \\"quoted\\" ship")');
    // back to the first vessel: its standard compass is selected again
    await page.check('[data-testid="vessel-1"] input');
    await page.waitForSelector('[data-testid="compass-1"] input:checked');
    const sel = await page.textContent('#selection');
    if (!sel.includes('E2E Example')) fail(`the header shows "${sel}" after selecting the first vessel again`);
  });

  await step('Swing: enter the 8 simulated headings', async () => {
    await page.click('#nav-swing');
    await page.waitForSelector('#swing-dev-8');
    for (let i = 0; i < swing.observations.length; i++) {
      const o = swing.observations[i];
      const prefilled = await page.inputValue(`#swing-course-${i + 1}`);
      if (Number(prefilled) !== o.compass_course) fail(`row ${i + 1} is prefilled with ${prefilled}, the simulator swung ${o.compass_course}`);
      // the navigator's notation: east/west letters
      const d = Math.abs(o.deviation).toFixed(4) + (o.deviation >= 0 ? 'E' : 'W');
      await page.fill(`#swing-dev-${i + 1}`, d);
      await page.fill(`#swing-hk-${i + 1}`, o.hk_ratio.toFixed(5));
    }
    await page.fill('#swing-source-1', 'leading line, front mark');
    // Enter moves to the next row's deviation
    await page.focus('#swing-dev-1');
    await page.keyboard.press('Enter');
    const focused = await page.evaluate(() => document.activeElement && document.activeElement.id);
    if (focused !== 'swing-dev-2') fail(`Enter in row 1's deviation moved the focus to "${focused}", expected row 2`);
  });

  await step('Swing: the coefficients shown are the ship\'s', async () => {
    await page.waitForFunction(() => {
      const r = document.querySelector('#swing-results');
      return r && !r.hidden && document.querySelector('#swing-A').dataset.value !== undefined
        && document.querySelector('#swing-status').textContent.includes('8 observations');
    });
    for (const k of ['A', 'B', 'C', 'D', 'E']) {
      near(`coefficient ${k}`, await page.getAttribute(`#swing-${k}`, 'data-value'), truth[k]);
      const text = await page.textContent(`#swing-${k}`);
      if (!/°$/.test(text)) fail(`coefficient ${k} is shown as "${text}", without its unit`);
    }
    near('λ', await page.getAttribute('#swing-lambda', 'data-value'), lambdaTruth, 0.001);
    const rows = await page.$$eval('#swing-table-rows tr', (t) => t.length);
    if (rows !== 24) fail(`the deviation table has ${rows} rows, expected 24 (every 15°)`);
    const first = await page.textContent('#swing-table-rows tr:first-child td:first-child');
    if (first.trim() !== '000°') fail(`the table's first course is "${first}", expected 000°`);
    const err = await page.isVisible('#swing-error');
    if (err) fail(`an error is shown: ${await page.textContent('#swing-error')}`);
  });

  await step('Swing: deviation curve and Napier diagram', async () => {
    for (const id of ['#swing-curve', '#swing-napier']) {
      await page.waitForFunction((sel) => {
        const img = document.querySelector(sel);
        return img && !img.hidden && img.complete && img.naturalWidth > 0;
      }, id);
    }
  });

  const markResponses = badResponses.length;
  const markConsole = consoleErrors.length;
  await step('Swing: an error names the row', async () => {
    await page.fill('#swing-dev-3', '0.7X');
    await page.waitForSelector('#swing-error:not([hidden])');
    const msg = await page.textContent('#swing-error');
    if (!/Row 3\b/.test(msg)) fail(`the error "${msg}" does not name row 3`);
    await page.waitForSelector('#swing-rows tr[data-row="3"].bad');
    const o = swing.observations[2];
    await page.fill('#swing-dev-3', Math.abs(o.deviation).toFixed(4) + (o.deviation >= 0 ? 'E' : 'W'));
    await page.waitForSelector('#swing-error', { state: 'hidden' });
    await page.waitForFunction((v) => Math.abs(Number(document.querySelector('#swing-B').dataset.value) - v) < 0.05, truth.B);
  });
  // the deliberate bad input above answers 400 once: that one is expected
  badResponses.push(...badResponses.splice(markResponses).filter((r) => !/\/api\/analyze: HTTP 400$/.test(r)));
  consoleErrors.push(...consoleErrors.splice(markConsole).filter((m) => !/status of 400/.test(m)));

  await step('Swing: screenshot', async () => {
    await page.fill('#swing-place', 'Szczecin swinging ground');
    await page.fill('#swing-adjuster', 'J. Kowalski');
    await page.fill('#swing-date', '2026-11-28');
    await page.screenshot({ path: path.join(outDir, 'workbench-swing.png'), fullPage: true });
  });

  await step('Swing: save to the record', async () => {
    await page.click('#swing-save');
    await page.waitForSelector('#swing-save-msg[data-kind="ok"]');
    const msg = await page.textContent('#swing-save-msg');
    if (!/full adjustment #\d+/.test(msg)) fail(`the save says "${msg}"`);
  });

  await step('Actualize: 1 · the table from the record', async () => {
    await page.click('#nav-actualize');
    await page.waitForFunction(() => /Full adjustment of 2026-11-28/.test(document.querySelector('#act-record-table').textContent));
    await page.click('#act-next-1');
    await page.waitForSelector('#act-step-2:not([hidden])');
  });

  await step('Actualize: 2 · δ from the gyro (observe gyro)', async () => {
    await page.fill('#act-course', String(course).padStart(3, '0'));
    await page.selectOption('#act-source', 'gyro');
    // variation 0 and a gyro without error: the true heading is the magnetic course KK + δ
    await page.fill('#obs-g-gyro-heading', (course + delta).toFixed(4));
    await page.fill('#obs-g-gyro-error', '0');
    await page.fill('#obs-g-variation', '0');
    await page.click('#act-observe');
    await page.waitForFunction(() => document.querySelector('#act-deviation').value !== '');
    near('δ from observe gyro', await page.inputValue('#act-deviation'), delta, 0.001);
    await page.click('#act-next-2');
    await page.waitForSelector('#act-step-3:not([hidden])');
  });

  await step('Actualize: 3 · H_k/H and the error levels', async () => {
    await page.fill('#act-hk-ratio', hk.toFixed(5));
    await page.fill('#act-m-delta', '0.5');
    await page.fill('#act-m-hk', '1');
    await page.fill('#act-m-h', '1');
    await page.fill('#act-m-lambda', '1');
    await page.press('#act-m-lambda', 'Enter'); // Enter submits the step
    await page.waitForSelector('#act-step-4:not([hidden])');
  });

  await step('Actualize: 4 · B and C are the drifted ship\'s', async () => {
    near('B restored', await page.getAttribute('#act-B', 'data-value'), truthDrifted.B);
    near('C restored', await page.getAttribute('#act-C', 'data-value'), truthDrifted.C);
    near('ΔB', await page.getAttribute('#act-dB', 'data-value'), truth.B - truthDrifted.B);
    near('ΔC', await page.getAttribute('#act-dC', 'data-value'), truth.C - truthDrifted.C);
    const n = await page.$$eval('#act-correctors li', (l) => l.length);
    if (n < 2) fail(`${n} corrector instructions shown, expected the B and the C magnets`);
    const target = await page.textContent('#act-target');
    if (!/\d{3}\.\d°/.test(target)) fail(`the target reading is shown as "${target}"`);
    const m = Number(await page.getAttribute('#act-m-dB', 'data-value'));
    if (!(m > 0.3 && m < 1.5)) fail(`m_dB ${m} is not a plausible accuracy for the seed's error levels`);
    await page.screenshot({ path: path.join(outDir, 'workbench-actualize.png'), fullPage: true });
  });

  await step('Actualize: 5 · save to the record', async () => {
    await page.click('#act-next-4');
    await page.fill('#act-observer', '2/O');
    await page.fill('#act-corrector-moves', 'B magnets: one red forward raised; C magnets: red starboard added');
    await page.click('#act-save');
    await page.waitForSelector('#act-save-msg[data-kind="ok"]');
  });

  await step('History: the actualization is there', async () => {
    await page.click('#nav-history');
    await page.waitForSelector('[data-testid="history-actualization"]');
    await page.waitForSelector('[data-testid="history-adjustment"]');
    near('B in the history', await page.getAttribute('[data-testid="history-actualization"] [data-testid="history-B"]', 'data-value'), truthDrifted.B);
    near('C in the history', await page.getAttribute('[data-testid="history-actualization"] [data-testid="history-C"]', 'data-value'), truthDrifted.C);
    const state = await page.textContent('[data-testid="history-state"]');
    if (state.trim() !== 'prolonged' && state.trim() !== 'valid') fail(`the status is "${state}"`);
    await page.waitForFunction(() => {
      const img = document.querySelector('#history-plot');
      return img && !img.hidden && img.complete && img.naturalWidth > 0;
    });
    await page.screenshot({ path: path.join(outDir, 'workbench-history.png'), fullPage: true });
  });

  await step('History: the deviation card is a PDF', async () => {
    const href = await page.getAttribute('#card-pdf', 'href');
    if (!href || !href.includes('/api/card')) fail(`the PDF button links to "${href}"`);
    const head = await page.evaluate(async (url) => {
      const r = await fetch(url);
      const b = new Uint8Array(await r.arrayBuffer());
      return { status: r.status, type: r.headers.get('Content-Type'), magic: String.fromCharCode(...b.slice(0, 5)), size: b.length };
    }, href);
    if (head.status !== 200) fail(`GET ${href}: HTTP ${head.status}`);
    if (!head.magic.startsWith('%PDF')) fail(`GET ${href} starts with "${head.magic}", not %PDF (type ${head.type})`);
    for (const f of ['svg', 'png']) {
      const h = await page.getAttribute(`#card-${f}`, 'href');
      if (!h || !h.includes(`format=${f}`)) fail(`the ${f.toUpperCase()} button links to "${h}"`);
    }
  });

  await step('Adjust: a reading gives the instruction, Finish the report', async () => {
    await page.click('#nav-adjust');
    await page.fill('#adj-lambda', '0.9');
    for (const [reading, corrector] of [['N 008.9', 'C magnets'], ['E 073.8', 'B magnets']]) {
      await page.fill('#adj-reading', reading);
      await page.press('#adj-reading', 'Enter');
      await page.waitForFunction((r) => Array.from(document.querySelectorAll('#adj-steps tr td:nth-child(2)')).some((td) => td.textContent === r), reading);
      const text = await page.textContent('[data-testid="adj-do"]');
      if (!text.includes(corrector)) fail(`after "${reading}" the instruction is "${text}", expected the ${corrector}`);
      await expectCleanText(page, `after "${reading}"`);
    }
    const next = await page.textContent('#adj-next-heading');
    if (next.trim() !== 'S') fail(`the next heading is "${next}", expected S`);
    await page.click('#adj-finish');
    await page.waitForSelector('#adj-report:not([hidden])');
    const verdict = await page.textContent('[data-testid="adj-check-swing"]');
    if (!/yes/.test(verdict)) fail(`after two headings the report says "${verdict}"; a check swing is needed`);
  });

  await step('Adjust: the whole simulated session to the end (every heading, the vfi), Finish', async () => {
    // The readings of `binnacle adjust --simulate examples/ship_unadjusted.json --vfi` (its "> " lines).
    const played = cli(['adjust', '--simulate', path.join(root, 'examples/ship_unadjusted.json'), '--vfi'])
      .split('\n').filter((l) => l.startsWith('> ')).map((l) => l.slice(2).trim());
    if (played.length < 7) fail(`the simulated session has ${played.length} readings, expected the plan's six and a vfi`);
    await page.click('#adj-new');
    await page.waitForFunction(() => document.querySelectorAll('#adj-steps tr').length === 0);
    await page.fill('#adj-lambda', '0.9');
    for (const reading of played) {
      await page.fill('#adj-reading', reading);
      await page.press('#adj-reading', 'Enter');
      await page.waitForFunction((r) => Array.from(document.querySelectorAll('#adj-steps tr td:nth-child(2)')).some((td) => td.textContent === r), reading);
      const error = await page.isVisible('#adj-error');
      if (error) fail(`"${reading}" was refused: ${await page.textContent('#adj-error')}`);
      await expectCleanText(page, `after "${reading}"`);
    }
    const vfi = await page.textContent('[data-testid="adj-do"]');
    if (!/heeling magnet: bring the instrument to \d\.\d{3} × the shore value/.test(vfi)) fail(`the vfi step says "${vfi}"`);
    await page.click('#adj-finish');
    await page.waitForSelector('#adj-report:not([hidden])');
    const done = await page.textContent('#adj-report');
    if (!/Done: B yes, C yes, D yes, heeling magnet yes\./.test(done)) fail(`the report of the whole session says "${done.replace(/\s+/g, ' ').slice(0, 200)}"`);
    await page.screenshot({ path: path.join(outDir, 'workbench-adjust.png'), fullPage: true });
  });

  await step('Accuracy: Fig. 1 for the selected compass', async () => {
    await page.click('#nav-accuracy');
    await page.waitForFunction(() => document.querySelectorAll('#acc-rows tr').length >= 24);
    const best = await page.textContent('#acc-best');
    if (!/090°/.test(best)) fail(`the best courses "${best}" do not name 090° for B`);
    await page.waitForFunction(() => {
      const img = document.querySelector('#acc-plot');
      return img && !img.hidden && img.complete && img.naturalWidth > 0;
    });
    await page.screenshot({ path: path.join(outDir, 'workbench-accuracy.png'), fullPage: true });
  });

  await step('Night theme', async () => {
    await page.click('#theme-toggle');
    const theme = await page.getAttribute('html', 'data-theme');
    if (theme !== 'night') fail(`the theme is "${theme}"`);
    await page.click('#nav-swing');
    await page.screenshot({ path: path.join(outDir, 'workbench-night.png') });
    await page.click('#theme-toggle');
  });

  await step('Swing: open examples/swing.csv from the disk', async () => {
    const sample = path.join(root, 'examples/swing.csv');
    const expected = JSON.parse(cli(['analyze', sample, '--json'])).coefficients;
    await page.click('#nav-swing');
    const before = await page.$$eval('#swing-curve, #swing-napier', (imgs) => imgs.map((i) => i.src));
    await page.setInputFiles('#swing-open', sample);
    await page.waitForFunction((b) => Math.abs(Number(document.querySelector('#swing-B').dataset.value) - b) < 1e-6, expected.B);
    for (const k of ['A', 'B', 'C', 'D', 'E']) near(`sample's ${k}`, await page.getAttribute(`#swing-${k}`, 'data-value'), expected[k], 1e-6);
    const t = await page.textContent('#swing-rows tr[data-row="8"] .r-t');
    if (!/\d/.test(t)) fail(`row 8's t is "${t}" for a swing with scatter`);
    // the sample's pictures replace the simulated swing's
    for (const [k, id] of ['#swing-curve', '#swing-napier'].entries()) {
      await page.waitForFunction(([sel, old]) => {
        const img = document.querySelector(sel);
        return img && !img.hidden && img.src !== old && img.complete && img.naturalWidth > 0;
      }, [id, before[k]]);
    }
    await page.screenshot({ path: path.join(outDir, 'workbench-swing-sample.png'), fullPage: true });
  });

  // ---- The GNSS swing (no gyro): examples/gnss_legs.csv, made from 6 kn through the water in a current of
  // 0.8 kn setting 070° (east 0.752, north 0.274 kn) with 0.02 kn of noise in each velocity.
  await step('Swing, GNSS mode: the legs CSV opened, the velocity circle drawn', async () => {
    await page.click('#nav-swing');
    await page.check('#swing-mode-gnss');
    await page.waitForSelector('#swing-gnss-mode:not([hidden])');
    if (await page.isVisible('#swing-gyro-mode')) fail('the gyro swing is still shown in GNSS mode');
    await page.fill('#gnss-variation', '4.5E');
    await page.setInputFiles('#gnss-open', path.join(root, 'examples/gnss_legs.csv'));
    await page.waitForFunction(() => {
      const img = document.querySelector('#gnss-circle');
      return img && !img.hidden && img.complete && img.naturalWidth > 0;
    });
    const rows = await page.$$eval('#gnss-rows tr', (t) => t.length);
    if (rows !== 8) fail(`the legs table has ${rows} rows, expected 8`);
    // The picture the page asked for, fetched again as the page does (the page's CSP keeps its blob: URL to <img>).
    const legsCsv = readFileSync(path.join(root, 'examples/gnss_legs.csv'), 'utf8');
    const circle = await page.evaluate(async (csv) => {
      const r = await fetch('/api/plot/gnss', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ stdin: csv, variation: '4.5E' }) });
      const svg = await r.text();
      const doc = new DOMParser().parseFromString(svg, 'image/svg+xml');
      const c = doc.querySelector('circle.velocity-circle');
      return { east: c.getAttribute('data-east-kn'), north: c.getAttribute('data-north-kn'), radius: c.getAttribute('data-radius-kn'), legs: doc.querySelectorAll('circle.leg-velocity').length };
    }, legsCsv);
    near('the circle\'s centre, east', circle.east, 0.752, 0.05);
    near('the circle\'s centre, north', circle.north, 0.274, 0.05);
    near('the circle\'s radius', circle.radius, 6.0, 0.05);
    if (circle.legs !== 8) fail(`the picture shows ${circle.legs} legs, expected 8`);
    const logShown = await page.isVisible('#gnss-log-label');
    const offersLog = await page.evaluate(async () => {
      const info = await (await fetch('/api/info')).json();
      const c = (info.commands || []).find((x) => x.path === 'swing/gnss');
      return Boolean(c && (c.stdin_options || []).includes('log'));
    });
    if (logShown !== offersLog) fail(`the log upload is ${logShown ? 'shown' : 'hidden'} but swing gnss --log is ${offersLog ? '' : 'not '}offered`);
    await page.screenshot({ path: path.join(outDir, 'workbench-swing-gnss.png'), fullPage: true });
  });

  // The page's numbers are `binnacle swing gnss --json`'s, and the log upload is offered (--log exists).
  await step('Swing, GNSS mode: the numbers of swing gnss --json (GNSS_SWING_NUMBERS)', async () => {
    const offered = await page.evaluate(async () => {
      const info = await (await fetch('/api/info')).json();
      return (info.commands || []).some((x) => x.path === 'swing/gnss');
    });
    if (!offered) fail('the server does not offer swing/gnss');
    if (await page.isHidden('#gnss-log-label')) fail('the NMEA log upload is hidden although swing gnss has --log');
    const expected = JSON.parse(cli(['swing', 'gnss', path.join(root, 'examples/gnss_legs.csv'), '--variation', '4.5E', '--json']));
    await page.waitForFunction((b) => Math.abs(Number(document.querySelector('#gnss-B').dataset.value) - b) < 1e-6, expected.coefficients.B);
    for (const k of ['A', 'B', 'C', 'D', 'E']) near(`GNSS ${k}`, await page.getAttribute(`#gnss-${k}`, 'data-value'), expected.coefficients[k], 1e-6);
    near('the current\'s drift', await page.getAttribute('#gnss-current', 'data-drift'), 0.8, 0.05);
    near('the speed through the water', await page.getAttribute('#gnss-speed', 'data-value'), 6.0, 0.05);
    const dev = await page.getAttribute('#gnss-rows tr[data-row="3"] .r-deviation', 'data-value');
    near('leg 3\'s deviation', dev, expected.legs[2].deviation, 1e-6);
  });

  await step('Swing, GNSS mode: an error names the leg; back to the gyro mode', async () => {
    const mark = badResponses.length;
    const markC = consoleErrors.length;
    const good = await page.inputValue('#gnss-cog-4');
    await page.fill('#gnss-cog-4', '13x');
    await page.waitForSelector('#gnss-error:not([hidden])');
    const msg = await page.textContent('#gnss-error');
    if (!/Leg 4\b/.test(msg)) fail(`the error "${msg}" does not name leg 4`);
    await page.fill('#gnss-cog-4', good);
    await page.waitForSelector('#gnss-error', { state: 'hidden' });
    badResponses.push(...badResponses.splice(mark).filter((r) => !/\/api\/(plot\/gnss|swing\/gnss): HTTP 400$/.test(r)));
    consoleErrors.push(...consoleErrors.splice(markC).filter((m) => !/status of 400/.test(m)));
    await page.check('#swing-mode-gyro');
    await page.waitForSelector('#swing-gyro-mode:not([hidden])');
  });

  // ---- Record text that is long, bidirectional or looks like HTML. -------------------------------------
  const longName = `Long ${'x'.repeat(195)}`; // 200 characters, the record's limit, one unbreakable word
  const htmlNames = ['<b>x</b>', '<img src=x onerror=alert(1)>'];
  await step('Record text: names that look like HTML and a 200-character name, added from the form', async () => {
    await page.click('#nav-vessels');
    for (const name of [...htmlNames, longName]) {
      await page.fill('#vessel-name', name);
      await page.fill('#vessel-call-sign', '');
      await page.press('#vessel-name', 'Enter');
      await page.waitForSelector('#vessel-add-msg[data-kind="ok"]');
      await page.waitForFunction((n) => Array.from(document.querySelectorAll('#vessel-list .choice-main')).some((e) => e.textContent === n), name);
    }
    const markup = await page.$$eval('#vessel-list b, #vessel-list img, #selection b, #selection img', (e) => e.length);
    if (markup) fail(`${markup} element(s) made from a vessel's name: shown as markup, not as text`);
  });

  const markRefusal = [badResponses.length, consoleErrors.length];
  await step('Record text: a bidirectional control is refused by the form, the refusal shown escaped', async () => {
    await page.fill('#vessel-name', 'Exa\u202emple');
    await page.press('#vessel-name', 'Enter');
    await page.waitForFunction(() => /bidirectional/.test(document.querySelector('#vessel-add-msg').textContent));
    const msg = await page.textContent('#vessel-add-msg');
    if (!msg.includes('\\u202e') || msg.includes('\u202e')) fail(`the refusal reads "${msg}"`);
    await page.fill('#vessel-name', '');
  });
  // the deliberate refusal answers 400 once: that one is expected
  badResponses.push(...badResponses.splice(markRefusal[0]).filter((r) => !/\/api\/vessel\/add: HTTP 400$/.test(r)));
  consoleErrors.push(...consoleErrors.splice(markRefusal[1]).filter((m) => !/status of 400/.test(m)));

  await step('Record text: a raw U+202E stored past the check (by another program) is shown escaped', async () => {
    cli(['vessel', 'add', '--name', 'Bidi placeholder', '--db', db]);
    cli(['compass', 'add', '--vessel', 'Bidi placeholder', '--make', 'Plath \u00d8 \u00b0 \u041a\u043e\u043c\u043f\u0430\u0441', '--db', db]);
    execFileSync('sqlite3', [db, `UPDATE vessel SET name = 'Exa' || char(0x202e) || 'mple' WHERE name = 'Bidi placeholder';`]);
    await page.click('#nav-swing');
    await page.click('#nav-vessels');
    await page.waitForFunction(() => Array.from(document.querySelectorAll('#vessel-list .choice-main')).some((e) => e.textContent === 'Exa\\u202emple'));
    const id = await page.$$eval('#vessel-list .choice', (labels) => {
      const l = labels.find((e) => e.querySelector('.choice-main').textContent === 'Exa\\u202emple');
      return l && l.dataset.testid;
    });
    await page.check(`[data-testid="${id}"] input`);
    await page.waitForFunction(() => /Exa\\u202emple/.test(document.querySelector('#selection').textContent));
    // valid UTF-8 (Ø, °, Cyrillic) is shown as it is
    await page.waitForFunction(() => document.querySelector('#compass-list').textContent.includes('Plath \u00d8 \u00b0 \u041a\u043e\u043c\u043f\u0430\u0441'));
  });

  await step('Record text: every page with the odd vessel selected, no page wider than the window', async () => {
    for (const [nav, ready] of [['#nav-vessels', '#vessel-list'], ['#nav-swing', '#swing-rows'], ['#nav-actualize', '#act-record-table'],
      ['#nav-adjust', '#adj-reading'], ['#nav-accuracy', '#acc-rows'], ['#nav-history', '#history-status, #history-rows, main']]) {
      await page.click(nav);
      await page.waitForSelector(ready, { state: 'attached' });
      await page.waitForTimeout(150); // the page's requests answer
      await expectCleanText(page, nav.slice(5));
      const wide = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      if (wide > 1) fail(`${nav.slice(5)}: the page is ${wide} px wider than the window`);
    }
    // and the long name selected, in the header and on Vessels
    await page.click('#nav-vessels');
    const id = await page.$$eval('#vessel-list .choice', (labels, n) => {
      const l = labels.find((e) => e.querySelector('.choice-main').textContent === n);
      return l && l.dataset.testid;
    }, longName);
    await page.check(`[data-testid="${id}"] input`);
    await page.waitForFunction((n) => document.querySelector('#selection').textContent.includes(n), longName);
    const wide = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    if (wide > 1) fail(`with the 200-character name the page is ${wide} px wider than the window`);
    await page.screenshot({ path: path.join(outDir, 'workbench-odd-names.png'), fullPage: true });
  });

  await step('no failed request, no console error', async () => {
    const problems = [...failedRequests.map((r) => `failed request: ${r}`), ...badResponses.map((r) => `error response: ${r}`),
      ...consoleErrors.map((m) => `console error: ${m}`)];
    if (problems.length) fail(`\n  ${problems.join('\n  ')}`);
  });
}

let status = 0;
const watchdog = setTimeout(() => {
  console.error('FAIL workbench e2e: took more than 5 minutes');
  process.exitCode = 1;
  cleanup().finally(() => process.exit(1));
}, 300000);

async function cleanup() {
  try { if (context) await context.close(); } catch { /* already gone */ }
  context = null;
  try { await stopServer(); } catch { /* already gone */ }
  if (work) rmSync(work, { recursive: true, force: true });
  work = null;
}

try {
  await main();
  console.log(`PASS workbench e2e; screenshots in ${outDir}`);
} catch (e) {
  status = 1;
  console.error(`FAIL workbench e2e: ${e.message}`);
  if (failedRequests.length || consoleErrors.length || badResponses.length) {
    console.error([...failedRequests.map((r) => `  failed request: ${r}`), ...badResponses.map((r) => `  error response: ${r}`),
      ...consoleErrors.map((m) => `  console error: ${m}`)].join('\n'));
  }
} finally {
  await cleanup();
  clearTimeout(watchdog);
}
process.exit(status);
