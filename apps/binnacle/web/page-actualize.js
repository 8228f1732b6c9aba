// Actualize: the single-course method as a wizard — (1) the table kept, (2) δ on the present course,
// (3) H_k/H and the error levels, (4) the result (a dry run), (5) save to the record.
import {
  $, fill, fmtText, $$, h, apiPost, say, textOf, numberOf, percentOf, today, showWarnings,
  fmtCourse, fmtDev, fmtCoef, fmtDeg, fmtNum,
} from './util.js';

let ctx;
let step = 1;
let latest = null; // the latest full adjustment of the selected compass
let lastResult = null;
let lastOptions = null;

export function init(c) {
  ctx = c;
  for (const b of $$('#act-steps button')) b.addEventListener('click', () => goto(Number(b.dataset.step)));
  for (const b of $$('#page-actualize [data-back]')) b.addEventListener('click', () => goto(Number(b.dataset.back)));
  for (const r of $$('input[name="act-table"]')) r.addEventListener('change', tableChoice);
  $('#act-source').addEventListener('change', sourceChoice);
  $('#act-hk-form').addEventListener('change', hkChoice);
  $('#act-observe').addEventListener('click', observe);
  $('#act-step-1').addEventListener('submit', (e) => { e.preventDefault(); if (checkTable()) goto(2); });
  $('#act-step-2').addEventListener('submit', submitDeviation);
  $('#act-step-3').addEventListener('submit', (e) => { e.preventDefault(); compute(); });
  $('#act-next-4').addEventListener('click', () => goto(5));
  $('#act-step-5').addEventListener('submit', saveIt);
  $('#act-date').value = today();
  ctx.onSelection(() => { latest = null; lastResult = null; });
  sourceChoice();
  hkChoice();
}

export function show() {
  loadTable();
  goto(step, false);
}

function goto(n, focus = true) {
  if (n >= 4 && !lastResult) n = Math.min(n, 3);
  step = n;
  for (const f of $$('#page-actualize .step')) f.hidden = Number(f.dataset.step) !== n;
  for (const b of $$('#act-steps button')) {
    const k = Number(b.dataset.step);
    if (k === n) b.setAttribute('aria-current', 'step'); else b.removeAttribute('aria-current');
    b.classList.toggle('done', k < n);
    b.disabled = k >= 4 && !lastResult;
  }
  say($('#act-error'), '');
  if (focus) {
    const first = $(`#act-step-${n}`).querySelector('input:not([type=radio]):not([disabled]), select, button[type=submit], button:not(.ghost)');
    if (first) first.focus();
  }
}

function useRecord() {
  return $('#act-table-record').checked;
}

function tableChoice() {
  $('#act-record-box').hidden = !useRecord();
  $('#act-typed-box').hidden = useRecord();
  lastResult = null;
}

async function loadTable() {
  const p = $('#act-record-table');
  if (!ctx.selection.vessel || !ctx.selection.compass) {
    p.textContent = 'No compass selected (see Vessels): type the coefficients instead, or select one.';
    if (useRecord()) { $('#act-table-typed').checked = true; tableChoice(); }
    return;
  }
  try {
    latest = await ctx.latestAdjustment();
  } catch (e) {
    p.textContent = `The record could not be read: ${e.message}`;
    return;
  }
  if (!latest) {
    p.textContent = 'The selected compass has no full adjustment in the record: save a swing first, or type the coefficients.';
    return;
  }
  if (!useRecord() && !textOf($('#act-coefficients'))) { $('#act-table-record').checked = true; tableChoice(); }
  const c = latest.coefficients;
  p.textContent = `Full adjustment of ${latest.date}${latest.place ? ` at ${fmtText(latest.place)}` : ''}: A ${fmtCoef(c.A)}, B_T ${fmtCoef(c.B)}, C_T ${fmtCoef(c.C)}, D ${fmtCoef(c.D)}, E ${fmtCoef(c.E)}, λ ${latest.lambda !== undefined && latest.lambda !== null ? fmtNum(latest.lambda, 4) : 'not known'}.`;
}

function checkTable() {
  const err = $('#act-error');
  if (useRecord()) {
    if (!ctx.selection.vessel || !ctx.selection.compass) { say(err, 'Select a vessel and a compass on Vessels, or type the coefficients.'); return false; }
    if (!latest) { say(err, 'The selected compass has no full adjustment in the record: save a swing first, or type the coefficients.'); return false; }
    if (latest.lambda === undefined || latest.lambda === null) { say(err, 'The full adjustment has no λ (no H_k/H in its swing): the method needs λ.'); return false; }
    return true;
  }
  if (!textOf($('#act-coefficients')) || numberOf($('#act-lambda')) === undefined) {
    say(err, 'Type the five coefficients A,B,C,D,E and λ.');
    return false;
  }
  return true;
}

function sourceChoice() {
  const src = $('#act-source').value;
  for (const d of $$('#act-step-2 .obs')) d.hidden = d.dataset.obs !== src;
  $('#act-step-2 .obs-compute').hidden = src === 'typed';
  $('#act-obs-result').hidden = true;
  $('#act-obs-warnings').hidden = true;
}

function hkChoice() {
  const f = $('#act-hk-form').value;
  for (const d of $$('#act-step-3 .hk')) d.hidden = d.dataset.hk !== f;
}

/** The observation's options for /api/observe/<method>. */
function observationOptions() {
  const src = $('#act-source').value;
  const common = { 'compass-course': textOf($('#act-course')), date: textOf($('#act-date')) };
  switch (src) {
    case 'leading-line': return ['observe/leading-line', {
      ...common, 'line-bearing': textOf($('#obs-ll-line-bearing')), front: textOf($('#obs-ll-front')), rear: textOf($('#obs-ll-rear')),
      'compass-bearing': textOf($('#obs-ll-compass-bearing')), variation: textOf($('#obs-ll-variation')),
    }];
    case 'bearing': return ['observe/bearing', {
      ...common, lat: textOf($('#obs-b-lat')), lon: textOf($('#obs-b-lon')), object: textOf($('#obs-b-object')),
      'compass-bearing': textOf($('#obs-b-compass-bearing')), variation: textOf($('#obs-b-variation')),
    }];
    case 'sun': return ['observe/sun', {
      'compass-course': common['compass-course'], time: textOf($('#obs-s-time')), lat: textOf($('#obs-s-lat')), lon: textOf($('#obs-s-lon')),
      'compass-bearing': textOf($('#obs-s-compass-bearing')), variation: textOf($('#obs-s-variation')),
    }];
    case 'gyro': return ['observe/gyro', {
      ...common, 'gyro-heading': textOf($('#obs-g-gyro-heading')), 'gyro-error': textOf($('#obs-g-gyro-error')),
      variation: textOf($('#obs-g-variation')), lat: textOf($('#obs-g-lat')), lon: textOf($('#obs-g-lon')),
    }];
    default: return null;
  }
}

async function observe() {
  const err = $('#act-error');
  const out = $('#act-obs-result');
  const req = observationOptions();
  if (!req) return true;
  if (!textOf($('#act-course'))) { say(err, 'Type the compass course steered first.'); $('#act-course').focus(); return false; }
  say(err, '');
  out.hidden = false;
  out.textContent = 'Computing…';
  try {
    const { result } = await apiPost(req[0], req[1]);
    $('#act-deviation').value = String(Number(result.deviation.toFixed(4)));
    $('#act-deviation-source').value = result.source || '';
    if (result.m_deviation) $('#act-m-delta').value = String(Number(result.m_deviation.toFixed(3)));
    out.textContent = `δ = ${fmtDev(result.deviation, 2)} ± ${fmtDeg(result.m_deviation, 2)} on compass course ${fmtCourse(result.compass_course)} (compass error ${fmtDev(result.compass_error, 2)}, variation ${fmtDev(result.variation, 2)}${result.variation_source ? `, ${result.variation_source}` : ''}). m_δ set to ${fmtDeg(result.m_deviation, 2)}.`;
    showWarnings($('#act-obs-warnings'), result.warnings);
    return true;
  } catch (e) {
    out.hidden = true;
    say(err, e.message);
    return false;
  }
}

async function submitDeviation(event) {
  event.preventDefault();
  const err = $('#act-error');
  if (!textOf($('#act-course'))) { say(err, 'Type the compass course steered (e.g. 045).'); $('#act-course').focus(); return; }
  if ($('#act-source').value !== 'typed' && !textOf($('#act-deviation'))) {
    if (!(await observe())) return;
  }
  if (!textOf($('#act-deviation'))) { say(err, 'Type the deviation found on this course (e.g. 2.9E), or compute it from an observation.'); $('#act-deviation').focus(); return; }
  goto(3);
}

/** Every option of the actualize command from the wizard's fields. */
function options() {
  const o = {
    course: textOf($('#act-course')), deviation: textOf($('#act-deviation')),
    'deviation-source': textOf($('#act-deviation-source')),
    'm-delta': numberOf($('#act-m-delta')), 'm-hk': percentOf($('#act-m-hk')), 'm-h': percentOf($('#act-m-h')),
    'm-lambda': percentOf($('#act-m-lambda')),
    date: textOf($('#act-date')), 'earth-h': numberOf($('#act-earth-h')),
    alongside: $('#act-alongside').checked, 'ade-changed': $('#act-ade-changed').checked,
  };
  switch ($('#act-hk-form').value) {
    case 'ratio': o['hk-ratio'] = numberOf($('#act-hk-ratio')); break;
    case 'deflector':
      o['deflector-ashore'] = textOf($('#act-deflector-ashore')); o['deflector-aboard'] = textOf($('#act-deflector-aboard'));
      o['m-deflector'] = numberOf($('#act-m-deflector')); break;
    case 'periods':
      o['period-ashore'] = textOf($('#act-period-ashore')); o['period-aboard'] = textOf($('#act-period-aboard'));
      o['m-period'] = numberOf($('#act-m-period')); break;
    case 'magnetometer':
      o['hk-nt'] = numberOf($('#act-hk-nt')); o['h-nt'] = numberOf($('#act-h-nt'));
      o['m-hk-nt'] = numberOf($('#act-m-hk-nt')); o['m-h-nt'] = numberOf($('#act-m-h-nt')); break;
    default: break;
  }
  if (useRecord()) {
    o.vessel = ctx.vesselRef();
    o.compass = ctx.compassRef();
  } else {
    o.coefficients = textOf($('#act-coefficients'));
    o.lambda = numberOf($('#act-lambda'));
    o['adjustment-date'] = textOf($('#act-adjustment-date'));
  }
  return o;
}

async function compute() {
  const err = $('#act-error');
  if (!checkTable()) { goto(1); say($('#act-error'), 'Step 1: the table is missing.'); return; }
  const o = options();
  if (o['hk-ratio'] === undefined && !o['deflector-ashore'] && !o['period-ashore'] && o['hk-nt'] === undefined) {
    say(err, 'Give the directive force H_k/H in one of its forms.');
    return;
  }
  const body = useRecord() ? { ...o, 'dry-run': true } : o;
  say(err, 'Computing…', 'info');
  try {
    const { result } = await apiPost('actualize', body);
    lastResult = result;
    lastOptions = o;
    showResult(result);
    goto(4);
    $('#act-B').focus?.();
  } catch (e) {
    say(err, e.message);
  }
}

function showResult(r) {
  const set = (id, text, value) => {
    const el = $(id);
    el.textContent = text;
    if (value !== undefined) el.dataset.value = String(value);
  };
  set('#act-B', fmtCoef(r.B), r.B);
  set('#act-C', fmtCoef(r.C), r.C);
  set('#act-B-simplified', fmtCoef(r.B_simplified));
  set('#act-C-simplified', fmtCoef(r.C_simplified));
  set('#act-BT', fmtCoef(r.table && r.table.B));
  set('#act-CT', fmtCoef(r.table && r.table.C));
  set('#act-dB', `ΔB ${fmtCoef(r.dB)}`, r.dB);
  set('#act-dC', `ΔC ${fmtCoef(r.dC)}`, r.dC);
  set('#act-m-dB', r.m_dB !== undefined && r.m_dB !== null ? `±${fmtDeg(r.m_dB)}` : '—', r.m_dB);
  set('#act-m-dC', r.m_dC !== undefined && r.m_dC !== null ? `±${fmtDeg(r.m_dC)}` : '—', r.m_dC);
  $('#act-summary').textContent = `Compass course ${fmtCourse(r.compass_course)}, deviation ${fmtDev(r.deviation, 2)}, H_k/H ${fmtNum(r.hk_ratio && r.hk_ratio.value, 4)}, λ ${fmtNum(r.lambda, 4)}. The exact solution is the answer; the small-angle one (the seed's eqs. 11–12) differs by ${fmtDeg(r.simplified_difference)}.`;
  $('#act-magnetic-course').textContent = fmtCourse(r.magnetic_course);
  fill($('#act-correctors'), ...(r.correctors || []).map((c) => h('li', {}, c.text)));
  if (!(r.correctors || []).length) $('#act-correctors').append(h('li', {}, 'Nothing to move: B and C are the table\'s.'));
  const ab = r.after_B;
  set('#act-after-b', ab ? `the compass reads ${fmtCourse(ab.compass_reading)} (deviation ${fmtDev(ab.deviation, 2)}), deflector H_k/H ${fmtNum(ab.hk_ratio, 4)}` : '—');
  set('#act-target', `the compass should read ${fmtCourse(r.target_reading)} on this heading (now ${fmtCourse(r.compass_course)}); deviation then ${fmtDev(r.target_deviation, 2)}`, r.target_reading);
  set('#act-target-hk', fmtNum(r.target_hk_ratio, 4), r.target_hk_ratio);
  set('#act-accuracy', r.m_dB !== undefined && r.m_dB !== null
    ? `m_ΔB ${fmtDeg(r.m_dB)}, m_ΔC ${fmtDeg(r.m_dC)} (first order through the exact solution; the seed's eq. 16: ${fmtDeg(r.m_dB_eq16)}, ${fmtDeg(r.m_dC_eq16)})`
    : 'not stated: give the error levels m_δ, m_Hk, m_H, m_λ');
  set('#act-hk-used', r.hk_ratio ? `${fmtNum(r.hk_ratio.value, 4)} — ${r.hk_ratio.detail || r.hk_ratio.method}` : '—');
  showWarnings($('#act-warnings'), r.warnings);
}

async function saveIt(event) {
  event.preventDefault();
  const msg = $('#act-save-msg');
  if (!lastResult || !lastOptions) { say(msg, 'Compute the result first (step 4).'); return; }
  if (!useRecord()) {
    say(msg, 'Only an actualization of a compass in the record can be saved: choose "the record" in step 1 (the selected compass needs a full adjustment).');
    return;
  }
  say(msg, 'Saving…', 'info');
  try {
    const { result } = await apiPost('actualize', {
      ...options(), observer: textOf($('#act-observer')), 'corrector-moves': textOf($('#act-corrector-moves')), note: textOf($('#act-note')),
    });
    lastResult = result;
    showResult(result);
    say(msg, `Saved: actualization #${result.actualization_id} — B ${fmtCoef(result.B)}, C ${fmtCoef(result.C)}. See History.`, 'ok');
  } catch (e) {
    say(msg, e.message);
  }
}
