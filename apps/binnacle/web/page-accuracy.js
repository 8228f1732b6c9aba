// Accuracy: the seed's Fig. 1 for the user's error levels, on the selected compass's table or typed
// coefficients — the picture (/api/plot/accuracy) and the numbers (accuracy --json), best courses.
import { $, fill, fmtText, h, apiGet, apiSvg, showPicture, say, textOf, numberOf, percentOf, fmtCourse, fmtDeg, fmtCoef, fmtNum } from './util.js';

let ctx;
let seq = 0;

export function init(c) {
  ctx = c;
  $('#acc-form').addEventListener('submit', (e) => { e.preventDefault(); compute(); });
  $('#acc-table').addEventListener('change', () => compute());
}

export function show() {
  compute();
}

async function tableOptions() {
  const which = $('#acc-table').value;
  if (which === 'typed') {
    return { coefficients: textOf($('#acc-coefficients')), lambda: numberOf($('#acc-lambda')), text: 'the coefficients typed' };
  }
  if (which === 'record') {
    const a = await ctx.latestAdjustment().catch(() => null);
    if (a && a.lambda !== undefined && a.lambda !== null) {
      const c = a.coefficients;
      const coefficients = ['A', 'B', 'C', 'D', 'E'].map((k) => Number(c[k].toFixed(4))).join(',');
      const lambda = Number(a.lambda.toFixed(5));
      $('#acc-coefficients').value = coefficients;
      $('#acc-lambda').value = String(lambda);
      return { coefficients, lambda, text: `the table of ${a.date} (A ${fmtCoef(c.A)}, B ${fmtCoef(c.B)}, C ${fmtCoef(c.C)}, D ${fmtCoef(c.D)}, E ${fmtCoef(c.E)}, λ ${fmtNum(a.lambda, 4)})` };
    }
    return { text: 'an ideal compass (the selected compass has no table with λ in the record)' };
  }
  return { text: 'an ideal compass (all coefficients 0, λ 1)' };
}

async function compute() {
  const mySeq = ++seq;
  const err = $('#acc-error');
  say(err, '');
  const t = await tableOptions();
  if (mySeq !== seq) return;
  const opts = {
    'm-delta': numberOf($('#acc-m-delta')), 'm-hk': percentOf($('#acc-m-hk')), 'm-h': percentOf($('#acc-m-h')),
    'm-lambda': percentOf($('#acc-m-lambda')), coefficients: t.coefficients, lambda: t.lambda,
  };
  $('#acc-source').textContent = `On ${t.text}; m_δ in degrees, the others relative.`;
  try {
    const { result } = await apiGet('accuracy', { ...opts, step: $('#acc-step').value });
    if (mySeq !== seq) return;
    showNumbers(Array.isArray(result) ? result : [result]);
  } catch (e) {
    if (mySeq !== seq) return;
    say(err, e.message);
    fill($('#acc-rows'));
    fill($('#acc-best'));
    return;
  }
  try {
    const url = await apiSvg('plot/accuracy', opts);
    if (mySeq !== seq) { URL.revokeObjectURL(url); return; }
    showPicture($('#acc-plot'), url, 'Accuracy of B and C by compass course');
    say($('#acc-plot-msg'), '');
  } catch (e) {
    $('#acc-plot').hidden = true;
    say($('#acc-plot-msg'), `Picture not available: ${e.message}`, 'info');
  }
}

function showNumbers(list) {
  fill($('#acc-rows'), ...list.map((r) => h('tr', {},
    h('td', { class: 'num' }, fmtCourse(r.compass_course, 0)),
    h('td', { class: 'num' }, fmtDeg(r.m_dB)),
    h('td', { class: 'num' }, fmtDeg(r.m_dC)),
    h('td', { class: 'num' }, fmtDeg(Math.hypot(r.m_dB, r.m_dC))))));
  if (!list.length) return;
  const best = (f) => {
    const min = Math.min(...list.map(f));
    return { min, courses: list.filter((r) => f(r) <= min + 1e-9).map((r) => fmtCourse(r.compass_course, 0)) };
  };
  const b = best((r) => r.m_dB);
  const c = best((r) => r.m_dC);
  const both = best((r) => Math.max(r.m_dB, r.m_dC));
  fill($('#acc-best'), 
    h('li', {}, `For B alone: ${b.courses.join(', ')} (m_ΔB ${fmtDeg(b.min)})`),
    h('li', {}, `For C alone: ${c.courses.join(', ')} (m_ΔC ${fmtDeg(c.min)})`),
    h('li', {}, `For B and C together: ${both.courses.join(', ')} (both within ${fmtDeg(both.min)})`));
}
