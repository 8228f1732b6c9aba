// History: the full adjustments and actualizations of the selected compass, its status, the B/C picture
// and the deviation card (PDF / SVG / PNG).
import { $, fill, fmtText, h, apiGet, apiSvg, showPicture, say, query, fmtCourse, fmtDev, fmtCoef, fmtDeg, fmtNum, fmtDate } from './util.js';

let ctx;

export function init(c) {
  ctx = c;
  $('#card-paper').addEventListener('change', cardLinks);
  $('#card-step').addEventListener('change', cardLinks);
}

export function show() {
  load();
}

function cardLinks() {
  const have = Boolean(ctx.selection.vessel && ctx.selection.compass);
  for (const format of ['pdf', 'svg', 'png']) {
    const a = $(`#card-${format}`);
    if (!have) {
      a.removeAttribute('href');
      a.setAttribute('aria-disabled', 'true');
      continue;
    }
    a.removeAttribute('aria-disabled');
    a.href = `/api/card${query({ vessel: ctx.vesselRef(), compass: ctx.compassRef(), format, paper: $('#card-paper').value, step: $('#card-step').value })}`;
    const name = `${ctx.selection.vessel.name}-${ctx.selection.compass.name}-deviation-card.${format}`.replace(/[^\w.-]+/g, '_');
    a.setAttribute('download', name);
  }
}

async function load() {
  const err = $('#history-error');
  say(err, '');
  cardLinks();
  const rowsEl = $('#history-rows');
  const statusEl = $('#history-status');
  if (!ctx.selection.vessel || !ctx.selection.compass) {
    fill(rowsEl);
    fill(statusEl, h('p', {}, 'Select a vessel and a compass on the Vessels page.'));
    $('#history-plot').hidden = true;
    return;
  }
  const params = { vessel: ctx.vesselRef(), compass: ctx.compassRef() };
  let hist;
  let status;
  try {
    [hist, status] = await Promise.all([apiGet('history', params), apiGet('status', { vessel: ctx.vesselRef() })]);
  } catch (e) {
    say(err, e.message);
    return;
  }
  const id = ctx.selection.compass.id;
  const comp = (hist.result.compasses || []).find((c) => c.id === id) || (hist.result.compasses || [])[0];
  const st = ((status.result && status.result.compasses) || []).find((c) => c.id === id);
  showStatus(statusEl, st, status.result && status.result.date);
  const entries = comp ? comp.history : [];
  fill(rowsEl, ...entries.slice().reverse().map(row)); // the latest on top
  if (!entries.length) rowsEl.append(h('tr', {}, h('td', { colspan: '13', class: 'muted' }, 'Nothing recorded for this compass yet.')));
  if (entries.length) {
    try {
      const url = await apiSvg('plot/history', params);
      showPicture($('#history-plot'), url, 'B and C of the compass over time');
      say($('#history-plot-msg'), '');
    } catch (e) {
      $('#history-plot').hidden = true;
      say($('#history-plot-msg'), `Picture not available: ${e.message}`, 'info');
    }
  } else {
    $('#history-plot').hidden = true;
    say($('#history-plot-msg'), 'No picture: nothing recorded yet.', 'info');
  }
}

function showStatus(el, st, date) {
  if (!st) {
    fill(el, h('p', {}, 'No status for this compass.'));
    return;
  }
  fill(el, 
    h('h2', {}, 'Status ', h('span', { class: `state state-${st.state.replace(/\s+/g, '-')}`, dataset: { testid: 'history-state' } }, st.state)),
    h('p', {}, [
      st.valid_until ? `Table good until ${fmtDate(st.valid_until)}.` : 'No valid table.',
      st.last_adjustment ? ` Full adjustment ${fmtDate(st.last_adjustment)}.` : '',
      st.last_actualization ? ` Last actualization ${fmtDate(st.last_actualization)}.` : '',
      date ? ` (as of ${fmtDate(date)})` : '',
    ].join('')),
    st.warnings && st.warnings.length ? h('ul', { class: 'warnings' }, st.warnings.map((w) => h('li', {}, w))) : null);
}

function row(e) {
  const c = e.coefficients || {};
  if (e.type === 'adjustment') {
    return h('tr', { class: 'adjustment', dataset: { testid: 'history-adjustment', uid: e.uid } },
      h('td', { class: 'nowrap' }, fmtDate(e.date)), h('td', {}, `full adjustment (${fmtText(e.observations)} headings)`), h('td', {}, e.place || ''),
      h('td', { class: 'num' }, fmtCoef(c.A)), h('td', { class: 'num' }, fmtCoef(c.B)), h('td', { class: 'num' }, fmtCoef(c.C)),
      h('td', { class: 'num' }, fmtCoef(c.D)), h('td', { class: 'num' }, fmtCoef(c.E)),
      h('td', { class: 'num' }, e.lambda !== undefined && e.lambda !== null ? fmtNum(e.lambda, 4) : '—'),
      h('td', {}), h('td', {}), h('td', { class: 'num' }, e.residual_rms !== undefined ? `RMS ${fmtDeg(e.residual_rms)}` : ''),
      h('td', {}, e.adjuster || ''));
  }
  return h('tr', { class: 'actualization', dataset: { testid: 'history-actualization', uid: e.uid } },
    h('td', { class: 'nowrap' }, fmtDate(e.date)), h('td', {}, 'actualization'),
    h('td', {}, `KK ${fmtCourse(e.compass_course)}, δ ${fmtDev(e.deviation, 1)}, H_k/H ${fmtNum(e.hk_ratio, 3)}`),
    h('td', {}), h('td', { class: 'num', dataset: { testid: 'history-B', value: String(e.B) } }, fmtCoef(e.B)),
    h('td', { class: 'num', dataset: { testid: 'history-C', value: String(e.C) } }, fmtCoef(e.C)),
    h('td', {}), h('td', {}), h('td', {}),
    h('td', { class: 'num' }, fmtCoef(e.dB)), h('td', { class: 'num' }, fmtCoef(e.dC)),
    h('td', { class: 'num' }, e.m_dB !== undefined && e.m_dB !== null ? `${fmtDeg(e.m_dB)} / ${fmtDeg(e.m_dC)}` : '—'),
    h('td', {}, e.observer || ''));
}
