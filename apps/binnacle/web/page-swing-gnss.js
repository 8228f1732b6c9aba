// Swing, GNSS mode: a swing without a gyro. The legs (compass course, mean COG and SOG, optional n and sample
// standard deviations) typed or opened from a legs CSV, or an NMEA log uploaded (when the server's
// `swing gnss` has --log); the velocity circle fitted by `binnacle swing gnss --json` (the current, the speed
// through the water, A–E ± their standard errors, each leg's true heading and residual) and drawn by
// `binnacle plot gnss` (docs/workbench.md, docs/gnss-swing.md).
import {
  renumberRows,
  $, fill, h, apiPost, apiSvg, showPicture, say, debounce, csvField, csvSplit, textOf, offers,
  fmtCourse, fmtDev, fmtCoef, fmtDeg, fmtNum,
} from './util.js';

const DRAFT_KEY = 'binnacle.swing.gnss.draft';
const FIELDS = ['course', 'cog', 'sog', 'n', 'cogsd', 'sogsd', 'note'];
const CSV_COLUMNS = ['compass_course', 'cog', 'sog', 'n', 'cog_sd', 'sog_sd', 'note'];
let seq = 0;
let lastKey = null;
let log = null; // {name, text}: an uploaded NMEA log, used instead of the rows
const runSoon = debounce(run, 300);

export function init() {
  $('#gnss-add-row').addEventListener('click', () => {
    addRow({});
    rows().at(-1).querySelector('.g-course').focus();
    saveDraft();
  });
  $('#gnss-open').addEventListener('change', openFile);
  $('#gnss-log').addEventListener('change', openLog);
  $('#gnss-download').addEventListener('click', () => {
    const a = $('#gnss-download');
    if (a.dataset.objectUrl) URL.revokeObjectURL(a.dataset.objectUrl);
    a.dataset.objectUrl = URL.createObjectURL(new Blob([buildCsv().csv], { type: 'text/csv' }));
    a.href = a.dataset.objectUrl;
  });
  for (const id of ['#gnss-variation', '#gnss-ref-course', '#gnss-ref-dev', '#gnss-ref-sd']) $(id).addEventListener('input', changed);
  $('#gnss-rows').addEventListener('input', () => { log = null; changed(); });
  loadDraft();
}

export function show() {
  // The upload of a log needs `swing gnss --log`: offered only when this server's binnacle has it.
  $('#gnss-log-label').hidden = !offers('swing/gnss', 'log');
  if (lastKey === null) runSoon();
}

function rows() {
  return Array.from($('#gnss-rows').rows);
}

function addRow(v) {
  const tbody = $('#gnss-rows');
  const i = tbody.rows.length + 1;
  const input = (name, label, extra = {}) => h('input', {
    class: `g-${name}`, id: `gnss-${name}-${i}`, dataset: { testid: `gnss-${name}-${i}` }, 'aria-label': `${label}, leg ${i}`,
    value: v[name] || '', autocomplete: 'off', spellcheck: 'false', ...extra,
  });
  const out = (cls) => h('td', { class: `num ${cls}`, dataset: { testid: `gnss-${cls.slice(2)}-${i}` } });
  const tr = h('tr', { dataset: { row: String(i) } },
    h('th', { scope: 'row', class: 'num' }, String(i)),
    h('td', {}, input('course', 'Compass course, degrees', { size: '6', placeholder: i === 1 ? '000' : '' })),
    h('td', {}, input('cog', 'Mean COG, degrees true', { inputmode: 'decimal', size: '6' })),
    h('td', {}, input('sog', 'Mean SOG, knots', { inputmode: 'decimal', size: '5' })),
    h('td', {}, input('n', 'Independent samples of the mean', { inputmode: 'numeric', size: '4' })),
    h('td', {}, input('cogsd', 'COG sample standard deviation, degrees', { inputmode: 'decimal', size: '4' })),
    h('td', {}, input('sogsd', 'SOG sample standard deviation, knots', { inputmode: 'decimal', size: '4' })),
    h('td', {}, input('note', 'Note', { size: '12' })),
    out('r-heading'), out('r-deviation'), out('r-residual'), out('r-alongacross'), out('r-drift'),
    h('td', {}, h('button', {
      type: 'button', class: 'ghost small', 'aria-label': `Remove leg ${i}`, title: 'Remove this leg',
      onclick: () => { tr.remove(); renumber(); changed(); },
    }, '×')));
  tbody.append(tr);
}

function renumber() {
  renumberRows(rows(), 'gnss', 'leg');
}

function rowValues(tr) {
  const v = {};
  for (const f of FIELDS) v[f] = tr.querySelector(`.g-${f}`).value.trim();
  return v;
}

/** The legs as CSV (the format of `binnacle swing gnss LEGS.csv`), and which row each CSV line came from. */
export function buildCsv() {
  const lines = [CSV_COLUMNS.join(',')];
  const lineToRow = new Map();
  rows().forEach((tr, k) => {
    const v = rowValues(tr);
    if (v.cog === '' && v.sog === '') return; // a course not run
    lines.push(FIELDS.map((f) => csvField(v[f])).join(','));
    lineToRow.set(lines.length, k);
  });
  return { csv: `${lines.join('\n')}\n`, count: lines.length - 1, lineToRow };
}

function changed() {
  saveDraft();
  runSoon();
}

function saveDraft() {
  try {
    localStorage.setItem(DRAFT_KEY, JSON.stringify({ rows: rows().map(rowValues), variation: $('#gnss-variation').value }));
  } catch { /* ignore */ }
}

function loadDraft() {
  let draft = null;
  try {
    draft = JSON.parse(localStorage.getItem(DRAFT_KEY) || 'null');
  } catch { /* ignore */ }
  fill($('#gnss-rows'));
  if (draft && Array.isArray(draft.rows) && draft.rows.length) {
    for (const v of draft.rows) addRow(v);
    if (typeof draft.variation === 'string') $('#gnss-variation').value = draft.variation;
  } else {
    for (let i = 0; i < 8; i++) addRow({ course: String(i * 45).padStart(3, '0') });
  }
}

/** The reference KK,DEV[,SD] when its course and deviation are both given. */
function reference() {
  const kk = textOf($('#gnss-ref-course'));
  const dev = textOf($('#gnss-ref-dev'));
  if (!kk || !dev) return undefined;
  const sd = textOf($('#gnss-ref-sd'));
  return [kk, dev, sd].filter(Boolean).join(',');
}

function clearRowResults() {
  for (const tr of rows()) {
    tr.classList.remove('flagged', 'bad');
    tr.title = '';
    for (const td of tr.querySelectorAll('td.num')) td.textContent = '';
  }
}

async function run() {
  const { csv, count, lineToRow } = buildCsv();
  const options = { variation: textOf($('#gnss-variation')) || '0', reference: reference() };
  const key = JSON.stringify([log ? log.text : csv, options]);
  if (key === lastKey) return;
  lastKey = key;
  const mySeq = ++seq;
  const error = $('#gnss-error');
  const status = $('#gnss-status');
  if (!log && count < 5) {
    say(error, '');
    status.textContent = count === 0
      ? 'Type the mean COG and SOG of each leg.'
      : `${count} leg${count === 1 ? '' : 's'} entered: at least 5 on different courses round the circle are needed (8 recommended).`;
    $('#gnss-results').hidden = true;
    $('#gnss-circle').hidden = true;
    clearRowResults();
    return;
  }
  status.textContent = 'Computing…';
  say(error, '');
  // The numbers: `swing gnss --json`, when this server's binnacle has it.
  if (offers('swing/gnss')) {
    try {
      const body = log ? { log: '-', stdin: log.text, ...options } : { stdin: csv, ...options };
      const { result } = await apiPost('swing/gnss', body);
      if (mySeq !== seq) return;
      say($('#gnss-numbers-msg'), '');
      status.textContent = `${(result.legs || []).length} legs; the velocity circle fitted (${result.method || 'gnss-velocity-circle'}).`;
      if (log) { // the legs the log gave, into the table (editable from here on: an edit leaves the log)
        fill($('#gnss-rows'));
        for (const leg of result.legs || []) {
          addRow({ course: fmtCourse(leg.compass_course, 1).replace('°', ''), cog: String(leg.cog), sog: String(leg.sog), note: leg.note || '' });
        }
      }
      showResult(result, log ? new Map() : lineToRow);
    } catch (e) {
      if (mySeq !== seq) return;
      clearRowResults();
      $('#gnss-results').hidden = true;
      status.textContent = '';
      say(error, explain(e.message, lineToRow));
    }
  } else {
    $('#gnss-results').hidden = true;
    clearRowResults();
    status.textContent = `${count} legs.`;
    say($('#gnss-numbers-msg'), 'This binnacle has no `swing gnss` command: the picture below shows the fit, the numbers need a newer binnacle.', 'info');
  }
  if (log) { // the picture draws legs; a log's legs come from `swing gnss --log` (the table above)
    $('#gnss-circle').hidden = true;
    say($('#gnss-circle-msg'), 'The picture of a log: download its legs from the table as CSV and open them.', 'info');
    return;
  }
  try {
    const url = await apiSvg('plot/gnss', { stdin: csv, ...options }, 'POST');
    if (mySeq !== seq) { URL.revokeObjectURL(url); return; }
    showPicture($('#gnss-circle'), url, 'Velocity circle of the GNSS swing');
    say($('#gnss-circle-msg'), '');
    if (!offers('swing/gnss')) status.textContent = `${count} legs; the velocity circle fitted.`;
  } catch (e) {
    if (mySeq !== seq) return;
    $('#gnss-circle').hidden = true;
    if (!offers('swing/gnss')) { status.textContent = ''; say(error, explain(e.message, lineToRow)); }
    else say($('#gnss-circle-msg'), `Picture not available: ${e.message}`, 'info');
  }
}

/** "stdin:4: field 'cog': …" → names the table's row and highlights it. */
function explain(message, lineToRow) {
  const m = /(?:^|\s|:)(?:stdin|-|<stdin>)?:(\d+):\s*(.*)$/.exec(message) || /\bline (\d+)\b[:,]?\s*(.*)$/.exec(message);
  if (!m) return message;
  const k = lineToRow.get(Number(m[1]));
  if (k === undefined) return message;
  const tr = rows()[k];
  tr.classList.add('bad');
  return `Leg ${k + 1} (compass course ${rowValues(tr).course || '?'}): ${m[2] || message}`;
}

const kn = (x, d = 2) => (Number.isFinite(Number(x)) ? `${Number(x).toFixed(d)} kn` : '—');

function showResult(r, lineToRow) {
  $('#gnss-results').hidden = false;
  for (const k of ['A', 'B', 'C', 'D', 'E']) {
    $(`#gnss-${k}`).textContent = fmtCoef(r.coefficients[k]);
    $(`#gnss-${k}`).dataset.value = String(r.coefficients[k]);
    $(`#gnss-se-${k}`).textContent = r.std_errors ? `±${fmtDeg(r.std_errors[k])}` : '—';
  }
  const c = r.current || {};
  $('#gnss-current').textContent = `${fmtCourse(c.set, 0)}${c.set_sd !== undefined && c.set_sd !== null ? ` ± ${fmtDeg(c.set_sd, 0)}` : ''}, `
    + `${kn(c.drift_kn)}${c.drift_sd_kn !== undefined && c.drift_sd_kn !== null ? ` ± ${kn(c.drift_sd_kn)}` : ''}`
    + ` (east ${kn(c.east_kn)}, north ${kn(c.north_kn)})`;
  $('#gnss-current').dataset.set = String(c.set);
  $('#gnss-current').dataset.drift = String(c.drift_kn);
  $('#gnss-speed').textContent = kn(r.speed_through_water_kn);
  $('#gnss-speed').dataset.value = String(r.speed_through_water_kn);
  const ref = r.reference;
  $('#gnss-reference').textContent = ref && typeof ref === 'object'
    ? Object.entries(ref).map(([k, v]) => `${k.replace(/_/g, ' ')} ${typeof v === 'number' ? fmtNum(v, 2) : v}`).join(', ')
    : 'none given';
  fill($('#gnss-warnings'), ...(r.warnings || []).map((w) => h('li', {}, w)));
  $('#gnss-warnings').hidden = !(r.warnings && r.warnings.length);
  clearRowResults();
  (r.legs || []).forEach((leg, k) => {
    const row = lineToRow.size ? lineToRow.get(leg.line) : k;
    const tr = row === undefined ? null : rows()[row];
    if (!tr) return;
    const set = (cls, text) => { tr.querySelector(`.${cls}`).textContent = text; };
    set('r-heading', fmtCourse(leg.true_heading));
    set('r-deviation', `${fmtDev(leg.deviation, 2)} ± ${fmtDeg(leg.m_deviation)}`);
    set('r-residual', fmtCoef(leg.residual, 2));
    set('r-alongacross', `${fmtNum(leg.along_residual_kn, 3)} / ${fmtNum(leg.across_residual_kn, 3)}`);
    set('r-drift', fmtCoef(leg.drift_angle, 1));
    tr.querySelector('.r-deviation').dataset.value = String(leg.deviation);
    if (leg.flagged) {
      tr.classList.add('flagged');
      tr.title = leg.note || `this leg does not fit the circle: re-run compass course ${fmtCourse(leg.compass_course, 0)}`;
    }
  });
  fill($('#gnss-table-rows'), ...(r.table || []).map((t) => h('tr', {},
    h('td', { class: 'num' }, fmtCourse(t.compass_course, 0)),
    h('td', { class: 'num' }, fmtDev(t.deviation, 1)),
    h('td', { class: 'num' }, fmtCourse(t.magnetic_course, 1)))));
}

/** Reads a legs CSV from the user's disk into the rows; nothing is uploaded. */
async function openFile(event) {
  const file = event.target.files && event.target.files[0];
  event.target.value = '';
  if (!file) return;
  const error = $('#gnss-error');
  const lines = (await file.text()).split(/\r?\n/).filter((l) => l.trim() !== '' && !l.trimStart().startsWith('#'));
  if (!lines.length) { say(error, `${file.name}: no header and no data`); return; }
  const header = csvSplit(lines[0]).map((x) => x.toLowerCase());
  const col = (name) => header.indexOf(name);
  if (col('compass_course') < 0 || col('cog') < 0 || col('sog') < 0) {
    say(error, `${file.name}: the header must name compass_course, cog and sog (as examples/gnss_legs.csv)`);
    return;
  }
  fill($('#gnss-rows'));
  for (const l of lines.slice(1)) {
    const f = csvSplit(l);
    const v = {};
    FIELDS.forEach((name, k) => { v[name] = col(CSV_COLUMNS[k]) >= 0 ? f[col(CSV_COLUMNS[k])] || '' : ''; });
    addRow(v);
  }
  log = null;
  say(error, '');
  changed();
}

/** An NMEA log (compass HDG/HDM and GNSS RMC/VTG) for `swing gnss --log`, which finds the steady legs. */
async function openLog(event) {
  const file = event.target.files && event.target.files[0];
  event.target.value = '';
  if (!file) return;
  log = { name: file.name, text: await file.text() };
  $('#gnss-status').textContent = `${file.name}: finding the steady legs…`;
  lastKey = null;
  runSoon.now();
}
