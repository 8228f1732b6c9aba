// Adjust: Airy's method guided heading by heading. Stateless on the server: the page keeps the readings
// (and in localStorage, so a reload resumes) and posts them all each time, one "step" each (--step).
import { $, fill, fmtText, h, apiPost, say, textOf, numberOf, fmtCourse, fmtDev, fmtCoef, fmtDeg, fmtNum } from './util.js';

const KEY = 'binnacle.adjust.session';
const COEFS = ['A', 'B', 'C', 'D', 'E'];
let lines = [];
let settings = null; // fixed at the first reading
let steps = [];
let report = null;

export function init() {
  $('#adj-reading-form').addEventListener('submit', (e) => { e.preventDefault(); take(); });
  $('#adj-settings').addEventListener('submit', (e) => { e.preventDefault(); $('#adj-reading').focus(); });
  $('#adj-undo').addEventListener('click', undo);
  $('#adj-finish').addEventListener('click', finish);
  $('#adj-new').addEventListener('click', () => {
    if (lines.length && !confirm('Start a new session? The readings of this one are dropped from the page.')) return;
    lines = []; settings = null; steps = []; report = null;
    persist(); render();
  });
  restore();
}

export function show() {
  render();
}

function readSettings() {
  return {
    lambda: numberOf($('#adj-lambda')), sigma: numberOf($('#adj-sigma')), prior: textOf($('#adj-prior')),
    limit: numberOf($('#adj-limit')), tolerance: numberOf($('#adj-tolerance')), plan: textOf($('#adj-plan')),
    spheres: $('#adj-spheres').value || undefined, south: $('#adj-south').checked,
  };
}

function writeSettings(s) {
  const put = (id, v) => { $(id).value = v === undefined || v === null ? '' : String(v); };
  put('#adj-lambda', s.lambda); put('#adj-sigma', s.sigma); put('#adj-prior', s.prior);
  put('#adj-limit', s.limit); put('#adj-tolerance', s.tolerance); put('#adj-plan', s.plan);
  $('#adj-spheres').value = s.spheres || ''; $('#adj-south').checked = Boolean(s.south);
}

function persist() {
  try {
    localStorage.setItem(KEY, JSON.stringify({ lines, settings }));
  } catch { /* ignore */ }
}

async function restore() {
  let saved = null;
  try {
    saved = JSON.parse(localStorage.getItem(KEY) || 'null');
  } catch { /* ignore */ }
  if (saved && Array.isArray(saved.lines) && saved.lines.length && saved.settings) {
    lines = saved.lines;
    settings = saved.settings;
    writeSettings(settings);
    try {
      await run(lines);
    } catch (e) {
      say($('#adj-error'), `The saved session could not be replayed: ${e.message}`);
    }
  }
  render();
}

/** Posts the readings; resolves to {steps, report}. */
async function run(all, finishIt = false) {
  const s = settings || readSettings();
  // Each reading is one --step (repeatable): the session lives in the page, not in a file on the server.
  const { result } = await apiPost('adjust', { ...s, step: all, finish: finishIt });
  const items = Array.isArray(result) ? result : [result];
  const st = items.filter((x) => x && x.type === 'step');
  const rep = items.find((x) => x && x.type === 'report') || null;
  steps = st;
  return { steps: st, report: rep };
}

async function take() {
  const input = $('#adj-reading');
  const line = input.value.trim();
  const err = $('#adj-error');
  if (!line) { say(err, 'Type the heading and the reading, e.g. N 356.5.'); input.focus(); return; }
  say(err, '');
  const s = settings || readSettings();
  const wasNew = !settings;
  settings = s;
  try {
    await run([...lines, line]);
    lines.push(line);
    report = null;
    input.value = '';
    persist();
  } catch (e) {
    if (wasNew) settings = null;
    const all = [...lines, line];
    say(err, e.message.replace(/^--step:(\d+):\s*/, (m, n) => `reading ${n} ("${all[Number(n) - 1] || ''}"): `));
  }
  render();
  input.focus();
}

async function undo() {
  if (!lines.length) return;
  const dropped = lines.pop();
  report = null;
  try {
    if (lines.length) await run(lines); else { steps = []; settings = null; }
  } catch (e) {
    say($('#adj-error'), e.message);
  }
  $('#adj-reading').value = dropped;
  persist();
  render();
  $('#adj-reading').focus();
}

async function finish() {
  const err = $('#adj-error');
  say(err, '');
  if (!settings) settings = readSettings();
  try {
    const out = await run(lines, true);
    report = out.report;
    if (!report) say(err, 'The server gave no report.');
  } catch (e) {
    say(err, e.message);
  }
  render();
  if (report) $('#adj-report').focus();
}

function estimateOf() {
  if (report) return report.estimate;
  return steps.length ? steps[steps.length - 1].estimate : null;
}

function render() {
  const locked = Boolean(settings && lines.length);
  for (const el of $('#adj-settings').querySelectorAll('input, select')) el.disabled = locked;
  $('#adj-undo').disabled = !lines.length;
  const last = steps[steps.length - 1];
  const planFirst = (textOf($('#adj-plan')) || 'N').split(',')[0].trim();
  $('#adj-next-heading').textContent = last ? (last.next || 'any heading (plan done: read one again for a second round, or finish)') : planFirst;

  const box = $('#adj-instruction');
  if (last) {
    box.hidden = false;
    // A vertical force instrument step carries vfi_target_ratio and no heading, reading or removal.
    const isVfi = last.vfi_target_ratio !== undefined && last.vfi_target_ratio !== null;
    const has = (v) => v !== undefined && v !== null;
    fill(box,
      h('h2', {}, `Step ${last.step} · ${last.heading ? `${last.heading}${has(last.magnetic_heading) ? ` (${fmtCourse(last.magnetic_heading, 0)} magnetic)` : ''}` : fmtText(last.input)}`),
      isVfi ? null : h('p', {}, `Compass ${fmtCourse(last.compass_reading)} · deviation ${fmtDev(last.deviation, 1)}`),
      h('p', { class: 'big', dataset: { testid: 'adj-do' } },
        isVfi ? `${last.corrector}: bring the instrument to ${fmtNum(last.vfi_target_ratio, 3)} × the shore value (now ${fmtNum(last.vfi_ratio, 3)})`
          : last.corrector ? `${last.corrector}: remove ${fmtText(last.removal, '')} (${fmtDev(last.remove, 1)})` : 'nothing to move (a check reading)',
        has(last.bring_compass_to) ? ` — bring the compass to ${fmtCourse(last.bring_compass_to)}` : ''),
      last.direction ? h('p', { dataset: { testid: 'adj-direction' } }, last.direction) : null,
      has(last.coefficient_change) && last.corrector
        ? h('p', { class: 'muted' }, `this moves the coefficient by ${fmtCoef(last.coefficient_change)}; ${fmtDev(last.target_deviation, 1)} is left on this heading`) : null,
      last.next ? h('p', {}, `Next: ${last.next}`) : h('p', {}, 'The plan is done: read any heading again for a second round, or Finish.'),
      ...(last.warnings || []).map((w) => h('p', { class: 'warn' }, w)));
  } else {
    box.hidden = true;
  }

  const est = estimateOf();
  fill($('#adj-estimate-rows'), ...COEFS.map((k) => h('tr', {},
    h('th', { scope: 'row' }, k),
    h('td', { class: 'num', dataset: { testid: `adj-est-${k}` } }, est ? `${fmtCoef(est.coefficients[k])} ± ${fmtDeg(est.std_error[k])}` : '—'),
    h('td', {}, est ? (est.determined[k] ? 'yes' : 'no — from the prior') : '—'))));
  $('#adj-estimate-note').textContent = est
    ? `λ ${fmtNum(est.lambda, 3)}; ${fmtText(est.readings)} reading${est.readings === 1 ? '' : 's'}; largest residual ${fmtDev(est.largest.deviation, 1)} ± ${fmtDeg(est.largest.std_error, 1)} near ${fmtCourse(est.largest.compass_course, 0)}`
    : 'No reading yet.';

  fill($('#adj-steps'), ...steps.map((s) => h('tr', {},
    h('td', { class: 'num' }, String(s.step)), h('td', {}, s.input), h('td', {}, s.heading || ''),
    h('td', { class: 'num' }, s.deviation !== undefined && s.deviation !== null ? fmtDev(s.deviation, 1) : ''),
    h('td', {}, s.corrector || '—'), h('td', {}, s.removal || ''),
    h('td', { class: 'num' }, s.bring_compass_to !== undefined && s.bring_compass_to !== null ? fmtCourse(s.bring_compass_to) : ''))));

  const rep = $('#adj-report');
  if (report) {
    rep.hidden = false;
    rep.tabIndex = -1;
    const e = report.estimate;
    fill(rep, 
      h('h2', {}, 'End of the adjustment'),
      h('p', { class: `big ${report.check_swing_needed ? 'bad-text' : 'ok-text'}`, dataset: { testid: 'adj-check-swing' } },
        `Check swing needed: ${report.check_swing_needed ? 'yes' : 'no'}`),
      h('ul', {}, (report.reasons || []).map((r) => h('li', {}, r))),
      h('h3', {}, 'Advice'), h('ul', {}, (report.advice || []).map((r) => h('li', {}, r))),
      h('p', {}, `Done: B ${report.done.B ? 'yes' : 'no'}, C ${report.done.C ? 'yes' : 'no'}, D ${report.done.D ? 'yes' : 'no'}, heeling magnet ${report.done.heeling_magnet ? 'yes' : 'no'}.`),
      h('p', {}, `Predicted residual deviation on the headings (magnetic): ${(e.on_headings || []).map((x) => `${x.heading} ${fmtDev(x.deviation, 1)}`).join(' · ')}`),
      h('p', {}, `Largest residual: ${fmtDev(e.largest.deviation, 1)} ± ${fmtDeg(e.largest.std_error, 1)} near compass course ${fmtCourse(e.largest.compass_course, 0)}`));
  } else {
    rep.hidden = true;
  }
}
