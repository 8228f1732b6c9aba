// Swing: enter a full swing (8 or 24 headings), see A–E, λ, σ, residuals, the table and the pictures live,
// and save it to the record as the selected compass's full adjustment.
import {
  renumberRows,
  $, fill, fmtText, h, apiPost, apiSvg, showPicture, say, debounce, csvField, textOf, numberOf, today,
  fmtCourse, fmtDev, fmtCoef, fmtDeg, fmtNum, csvSplit,
} from './util.js';
import * as gnss from './page-swing-gnss.js';

const DRAFT_KEY = 'binnacle.swing.draft';
let ctx;
let seq = 0;
let lastCsv = null;
let lastGood = null; // {csv, result}
const analyzeSoon = debounce(analyze, 300);

export function init(c) {
  ctx = c;
  $('#swing-headings').addEventListener('change', () => {
    if (hasDeviations() && !confirm('Replace the rows with a new set of headings? The deviations typed are lost.')) {
      $('#swing-headings').value = String(rows().length === 24 ? 24 : 8);
      return;
    }
    fillRows(Number($('#swing-headings').value));
    changed();
  });
  $('#swing-add-row').addEventListener('click', () => {
    addRow({});
    rows().at(-1).querySelector('.f-course').focus();
    saveDraft();
  });
  $('#swing-clear').addEventListener('click', () => {
    for (const r of rows()) for (const i of r.querySelectorAll('.f-dev, .f-hk')) i.value = '';
    changed();
  });
  $('#swing-open').addEventListener('change', openFile);
  $('#swing-download').addEventListener('click', () => {
    const a = $('#swing-download');
    if (a.dataset.objectUrl) URL.revokeObjectURL(a.dataset.objectUrl);
    a.dataset.objectUrl = URL.createObjectURL(new Blob([buildCsv().csv], { type: 'text/csv' }));
    a.href = a.dataset.objectUrl;
  });
  $('#swing-step').addEventListener('change', () => { lastCsv = null; analyzeSoon(); });
  $('#swing-limit').addEventListener('input', () => { lastCsv = null; analyzeSoon(); });
  $('#swing-save-form').addEventListener('submit', save);
  $('#swing-date').value = today();
  for (const r of document.querySelectorAll('input[name="swing-mode"]')) r.addEventListener('change', setMode);
  gnss.init(c);
  const tbody = $('#swing-rows');
  tbody.addEventListener('input', changed);
  tbody.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' || !(e.target instanceof HTMLInputElement)) return;
    e.preventDefault();
    const row = e.target.closest('tr');
    const cls = [...e.target.classList].find((k) => k.startsWith('f-'));
    const next = row.nextElementSibling;
    if (next && cls) next.querySelector(`.${cls}`).focus();
    else analyzeSoon.now();
  });
  loadDraft();
}

export function show() {
  updateSaveState();
  setMode();
  if (lastCsv === null) analyzeSoon();
}

/** "With a gyro or bearings" (the deviations typed) or "GNSS legs" (page-swing-gnss.js). */
function setMode() {
  const gnssMode = $('#swing-mode-gnss').checked;
  $('#swing-gyro-mode').hidden = gnssMode;
  $('#swing-gnss-mode').hidden = !gnssMode;
  if (gnssMode) gnss.show();
}

function rows() {
  return Array.from($('#swing-rows').rows);
}

function hasDeviations() {
  return rows().some((r) => r.querySelector('.f-dev').value.trim() !== '');
}

function fillRows(n) {
  fill($('#swing-rows'));
  const step = 360 / n;
  for (let i = 0; i < n; i++) addRow({ course: String(Math.round(i * step)).padStart(3, '0') });
}

function addRow(v) {
  const tbody = $('#swing-rows');
  const i = tbody.rows.length + 1;
  const input = (cls, name, label, value, extra = {}) => h('input', {
    class: cls, id: `swing-${name}-${i}`, dataset: { testid: `swing-${name}-${i}` }, 'aria-label': `${label}, row ${i}`,
    value: value || '', autocomplete: 'off', spellcheck: 'false', ...extra,
  });
  const tr = h('tr', { dataset: { row: String(i) } },
    h('th', { scope: 'row', class: 'num' }, String(i)),
    h('td', {}, input('f-course', 'course', 'Compass course, degrees', v.course, { inputmode: 'decimal', size: '6' })),
    h('td', {}, input('f-dev', 'dev', 'Deviation, degrees E or W', v.dev, { size: '8', placeholder: i === 1 ? 'e.g. 1.5E' : '' })),
    h('td', {}, input('f-hk', 'hk', 'H_k/H ratio', v.hk, { inputmode: 'decimal', size: '7' })),
    h('td', {}, input('f-source', 'source', 'Source of the deviation', v.source, { size: '10' })),
    h('td', {}, input('f-note', 'note', 'Note', v.note, { size: '12' })),
    h('td', { class: 'num r-fitted', dataset: { testid: `swing-fitted-${i}` } }),
    h('td', { class: 'num r-residual', dataset: { testid: `swing-residual-${i}` } }),
    h('td', { class: 'num r-t' }),
    h('td', {}, h('button', {
      type: 'button', class: 'ghost small', 'aria-label': `Remove row ${i}`, title: 'Remove this row',
      onclick: () => { tr.remove(); renumber(); changed(); },
    }, '×')));
  tbody.append(tr);
}

function renumber() {
  renumberRows(rows(), 'swing', 'row');
}

function rowValues(tr) {
  const get = (cls) => tr.querySelector(cls).value.trim();
  return { course: get('.f-course'), dev: get('.f-dev'), hk: get('.f-hk'), source: get('.f-source'), note: get('.f-note') };
}

/** The swing as CSV (examples/swing.csv), and which table row each CSV line came from. */
export function buildCsv() {
  const lines = ['compass_course,deviation,hk_ratio,source,note'];
  const lineToRow = new Map();
  rows().forEach((tr, k) => {
    const v = rowValues(tr);
    if (v.dev === '' && v.hk === '') return; // an empty heading: not observed
    lines.push([v.course, v.dev, v.hk, v.source, v.note].map(csvField).join(','));
    lineToRow.set(lines.length, k);
  });
  return { csv: `${lines.join('\n')}\n`, count: lines.length - 1, lineToRow };
}

function changed() {
  say($('#swing-save-msg'), ''); // a message about the swing saved before no longer applies
  saveDraft();
  analyzeSoon();
}

function saveDraft() {
  try {
    localStorage.setItem(DRAFT_KEY, JSON.stringify(rows().map(rowValues)));
  } catch { /* ignore */ }
}

function loadDraft() {
  let draft = null;
  try {
    draft = JSON.parse(localStorage.getItem(DRAFT_KEY) || 'null');
  } catch { /* ignore */ }
  if (Array.isArray(draft) && draft.length) {
    fill($('#swing-rows'));
    for (const v of draft) addRow(v);
    $('#swing-headings').value = draft.length === 24 ? '24' : '8';
  } else {
    fillRows(8);
  }
}

function clearRowResults() {
  for (const tr of rows()) {
    tr.classList.remove('flagged', 'bad');
    for (const td of tr.querySelectorAll('.r-fitted, .r-residual, .r-t')) td.textContent = '';
  }
}

async function analyze() {
  const { csv, count, lineToRow } = buildCsv();
  if (csv === lastCsv) return;
  const mySeq = ++seq;
  const error = $('#swing-error');
  const status = $('#swing-status');
  if (count < 5) {
    lastCsv = csv;
    lastGood = null;
    say(error, '');
    status.textContent = count === 0
      ? 'Type the deviation on each heading.'
      : `${count} heading${count === 1 ? '' : 's'} entered: at least 5 are needed for A–E (8 or more, round the circle, recommended).`;
    $('#swing-results').hidden = true;
    clearRowResults();
    updateSaveState();
    return;
  }
  status.textContent = 'Computing…';
  try {
    const { result } = await apiPost('analyze', { stdin: csv, step: $('#swing-step').value, limit: textOf($('#swing-limit')) });
    if (mySeq !== seq) return;
    lastCsv = csv;
    lastGood = { csv, result };
    say(error, '');
    status.textContent = `${result.observations} observations on ${result.distinct_headings} distinct headings.`;
    showResult(result, lineToRow);
    pictures(csv, mySeq);
  } catch (e) {
    if (mySeq !== seq) return;
    lastCsv = csv;
    lastGood = null;
    clearRowResults();
    status.textContent = '';
    say(error, explain(e.message, lineToRow));
  }
  updateSaveState();
}

/** "stdin:4: field 'deviation': …" → names the table's row and highlights it. */
function explain(message, lineToRow) {
  const m = /(?:^|\s|:)(?:stdin|-|<stdin>)?:(\d+):\s*(.*)$/.exec(message) || /\bline (\d+)\b[:,]?\s*(.*)$/.exec(message);
  if (!m) return message;
  const k = lineToRow.get(Number(m[1]));
  if (k === undefined) return message;
  const tr = rows()[k];
  tr.classList.add('bad');
  const course = rowValues(tr).course;
  return `Row ${k + 1} (compass course ${course || '?'}): ${m[2] || message}`;
}

function showResult(r, lineToRow) {
  $('#swing-results').hidden = false;
  for (const k of ['A', 'B', 'C', 'D', 'E']) {
    $(`#swing-${k}`).textContent = fmtCoef(r.coefficients[k]);
    $(`#swing-${k}`).dataset.value = String(r.coefficients[k]);
    $(`#swing-se-${k}`).textContent = r.std_errors ? `±${fmtDeg(r.std_errors[k])}` : '— (5 headings)';
    $(`#swing-cl-${k}`).textContent = r.classical ? fmtCoef(r.classical[k]) : '—';
  }
  const lam = $('#swing-lambda');
  if (r.lambda !== undefined && r.lambda !== null) {
    lam.textContent = `${fmtNum(r.lambda, 4)}${r.lambda_std_error ? ` ± ${fmtNum(r.lambda_std_error, 4)}` : ''} (least squares on ${r.lambda_count} H_k/H)${r.lambda_mean !== undefined ? `; mean of H_k/H ${fmtNum(r.lambda_mean, 4)}` : ''}`;
    lam.dataset.value = String(r.lambda);
  } else {
    lam.textContent = 'not known: enter H_k/H on the headings';
    delete lam.dataset.value;
  }
  $('#swing-rms').textContent = fmtDeg(r.residual_rms);
  $('#swing-sigma').textContent = r.sigma !== undefined && r.sigma !== null ? fmtDeg(r.sigma) : '—';
  $('#swing-mnuv').textContent = `M = ${fmtCoef(r.M, 3)}, N = ${fmtNum(r.N, 5)}, U = ${fmtCoef(r.U, 3)}, V = ${fmtNum(r.V, 5)}`;
  const L = r.largest_deviation;
  $('#swing-largest').textContent = L
    ? `${fmtDev(L.deviation, 2)} on compass course ${fmtCourse(L.compass_course)}: ${L.within_limit ? 'within' : 'beyond'} the ${fmtDeg(L.limit, 0)} limit`
    : '—';
  $('#swing-largest').classList.toggle('bad-text', L && !L.within_limit);
  const ul = $('#swing-warnings');
  fill(ul, ...(r.warnings || []).map((w) => h('li', {}, w)));
  ul.hidden = !(r.warnings && r.warnings.length);

  clearRowResults();
  for (const res of r.residuals || []) {
    const k = lineToRow.get(res.line);
    if (k === undefined) continue;
    const tr = rows()[k];
    tr.querySelector('.r-fitted').textContent = fmtDev(res.fitted, 2);
    tr.querySelector('.r-residual').textContent = fmtCoef(res.residual, 2);
    // t is the residual over the scatter of the others: meaningless for a noise-free (simulated) swing
    const noiseFree = !(r.sigma >= 0.005);
    tr.querySelector('.r-t').textContent = !noiseFree && res.studentized !== undefined && res.studentized !== null ? fmtNum(res.studentized, 1) : '—';
    if (res.flagged) {
      tr.classList.add('flagged');
      tr.title = `|t| > 3: re-observe compass course ${fmtCourse(res.compass_course)}`;
    } else tr.title = '';
  }
  fill($('#swing-table-rows'), ...(r.table || []).map((t) => h('tr', {},
    h('td', { class: 'num' }, fmtCourse(t.compass_course, 0)),
    h('td', { class: 'num' }, fmtDev(t.deviation, 1)),
    h('td', { class: 'num' }, fmtCourse(t.magnetic_course, 1)))));
}

async function pictures(csv, mySeq) {
  for (const [cmd, img, msg, alt] of [
    ['plot/curve', '#swing-curve', '#swing-curve-msg', 'Deviation curve of the swing'],
    ['plot/napier', '#swing-napier', '#swing-napier-msg', 'Napier diagram of the swing'],
  ]) {
    try {
      const url = await apiSvg(cmd, { swing: '-', stdin: csv, ...(cmd === 'plot/curve' ? { limit: textOf($('#swing-limit')) } : {}) }, 'POST');
      if (mySeq !== seq) { URL.revokeObjectURL(url); return; }
      showPicture($(img), url, alt);
      say($(msg), '');
    } catch (e) {
      if (mySeq !== seq) return;
      $(img).hidden = true;
      say($(msg), `Picture not available: ${e.message}`, 'info');
    }
  }
}

function updateSaveState() {
  const ok = Boolean(lastGood && ctx.selection.vessel && ctx.selection.compass);
  $('#swing-save').disabled = !ok;
  $('#swing-save').title = ok ? '' : !lastGood ? 'Enter a swing that analyses first' : 'Select a vessel and a compass on Vessels';
}

async function save(event) {
  event.preventDefault();
  const msg = $('#swing-save-msg');
  await analyzeSoon.now();
  if (!lastGood) {
    say(msg, 'Nothing to save: the swing does not analyse yet.');
    return;
  }
  if (!ctx.selection.vessel || !ctx.selection.compass) {
    say(msg, 'Select a vessel and a compass on the Vessels page first.');
    return;
  }
  say(msg, 'Saving…', 'info');
  try {
    const { result } = await apiPost('swing/record', {
      stdin: lastGood.csv, vessel: ctx.vesselRef(), compass: ctx.compassRef(),
      date: textOf($('#swing-date')), place: textOf($('#swing-place')), adjuster: textOf($('#swing-adjuster')),
      lat: numberOf($('#swing-lat')), lon: numberOf($('#swing-lon')),
      'h-nt': numberOf($('#swing-h-nt')), 'z-nt': numberOf($('#swing-z-nt')),
      source: textOf($('#swing-source')), 'correctors-text': textOf($('#swing-correctors')), note: textOf($('#swing-note')),
    });
    say(msg, `Saved: full adjustment #${result.adjustment_id} of the ${result.compass} compass of ${result.vessel}, ${result.date} (λ ${result.lambda !== undefined && result.lambda !== null ? fmtNum(result.lambda, 4) : 'not known'}).`, 'ok');
  } catch (e) {
    say(msg, e.message);
  }
}

/** Reads a swing CSV (examples/swing.csv's format) from the user's disk into the rows; nothing is uploaded. */
async function openFile(event) {
  const file = event.target.files && event.target.files[0];
  event.target.value = '';
  if (!file) return;
  const error = $('#swing-error');
  const text = await file.text();
  const lines = text.split(/\r?\n/).filter((l) => l.trim() !== '' && !l.trimStart().startsWith('#'));
  if (!lines.length) { say(error, `${file.name}: no header and no data`); return; }
  const header = csvSplit(lines[0]).map((x) => x.toLowerCase());
  const col = (name) => header.indexOf(name);
  if (col('compass_course') < 0 || col('deviation') < 0) {
    say(error, `${file.name}: the header must name compass_course and deviation (as examples/swing.csv)`);
    return;
  }
  fill($('#swing-rows'));
  for (const l of lines.slice(1)) {
    const f = csvSplit(l);
    const get = (name) => (col(name) >= 0 ? f[col(name)] || '' : '');
    addRow({ course: get('compass_course'), dev: get('deviation'), hk: get('hk_ratio'), source: get('source'), note: get('note') });
  }
  $('#swing-headings').value = rows().length === 24 ? '24' : '8';
  say(error, '');
  changed();
}
