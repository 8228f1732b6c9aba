// Vessels: pick the vessel and the compass from the record, with each compass's state; add either.
import { $, fill, fmtText, h, apiGet, apiPost, say, textOf, fmtDate } from './util.js';

let ctx;
let vessels = [];

export function init(c) {
  ctx = c;
  $('#vessel-add-form').addEventListener('submit', addVessel);
  $('#compass-add-form').addEventListener('submit', addCompass);
}

export function show() {
  loadVessels();
}

async function loadVessels() {
  say($('#vessel-list-msg'), '');
  try {
    const { result } = await apiGet('vessel/list');
    vessels = Array.isArray(result) ? result : [];
  } catch (e) {
    say($('#vessel-list-msg'), e.message);
    vessels = [];
  }
  const sel = ctx.selection.vessel;
  // Keep the stored selection only if the vessel is still in this record.
  if (sel) {
    const fresh = vessels.find((v) => v.id === sel.id && v.name === sel.name);
    if (!fresh) ctx.select(null, null);
    else if (fresh.imo !== sel.imo || fresh.call_sign !== sel.call_sign) ctx.select(fresh, ctx.selection.compass);
  }
  renderVessels();
  await loadCompasses();
}

function renderVessels() {
  const list = $('#vessel-list');
  if (!vessels.length) {
    fill(list, h('p', { class: 'muted' }, 'No vessel in the record yet: add one below.'));
    return;
  }
  const current = ctx.selection.vessel && ctx.selection.vessel.id;
  fill(list, ...vessels.map((v) => h('label', { class: 'choice', dataset: { testid: `vessel-${v.id}` } },
    h('input', {
      type: 'radio', name: 'vessel', value: String(v.id), checked: v.id === current,
      onchange: () => { ctx.select(v, null); loadCompasses(); },
    }),
    h('span', { class: 'choice-main' }, v.name),
    h('span', { class: 'muted' }, [v.imo ? `IMO ${v.imo}` : 'no IMO', v.call_sign ? ` · ${v.call_sign}` : ''].join('')))));
}

async function loadCompasses() {
  const vessel = ctx.selection.vessel;
  const list = $('#compass-list');
  say($('#compass-list-msg'), '');
  $('#compass-vessel-name').textContent = vessel ? fmtText(vessel.name) : 'the vessel';
  $('#compass-add-vessel').textContent = vessel ? fmtText(vessel.name) : 'the selected vessel (select one first)';
  $('#compass-add').disabled = !vessel;
  if (!vessel) {
    fill(list, h('p', { class: 'muted' }, 'Select a vessel.'));
    return;
  }
  let compasses = [];
  let status = null;
  try {
    const [c, s] = await Promise.all([
      apiGet('compass/list', { vessel: ctx.vesselRef() }),
      apiGet('status', { vessel: ctx.vesselRef() }),
    ]);
    compasses = Array.isArray(c.result) ? c.result : [];
    status = s.result;
  } catch (e) {
    say($('#compass-list-msg'), e.message);
  }
  const states = new Map(((status && status.compasses) || []).map((s) => [s.id, s]));
  let current = ctx.selection.compass && compasses.find((c) => c.id === ctx.selection.compass.id);
  if (!current && compasses.length) {
    current = compasses.find((c) => c.role === 'standard') || compasses[0];
    ctx.select(vessel, current);
  } else if (!current && ctx.selection.compass) {
    ctx.select(vessel, null);
  }
  if (!compasses.length) {
    fill(list, h('p', { class: 'muted' }, 'No compass yet: add one below.'));
    return;
  }
  fill(list, ...compasses.map((c) => {
    const st = states.get(c.id);
    const state = st ? st.state : 'unknown';
    return h('label', { class: 'choice', dataset: { testid: `compass-${c.id}` } },
      h('input', {
        type: 'radio', name: 'compass', value: String(c.id), checked: current && c.id === current.id,
        onchange: () => ctx.select(vessel, c),
      }),
      h('span', { class: 'choice-main' }, `${c.name}`),
      h('span', { class: 'muted' }, [c.role, c.make, c.position].filter(Boolean).join(' · ')),
      h('span', { class: `state state-${state.replace(/\s+/g, '-')}`, dataset: { testid: `compass-state-${c.id}` } }, state),
      st && st.valid_until ? h('span', { class: 'muted' }, `table good until ${fmtDate(st.valid_until)}`) : null,
      st && st.last_adjustment ? h('span', { class: 'muted' }, `adjusted ${fmtDate(st.last_adjustment)}${st.last_actualization ? `, actualized ${fmtDate(st.last_actualization)}` : ''}`) : null,
      st && st.warnings && st.warnings.length ? h('ul', { class: 'warnings' }, st.warnings.map((w) => h('li', {}, w))) : null);
  }));
}

async function addVessel(event) {
  event.preventDefault();
  const msg = $('#vessel-add-msg');
  const name = textOf($('#vessel-name'));
  if (!name) {
    say(msg, 'The vessel needs a name.');
    $('#vessel-name').focus();
    return;
  }
  say(msg, 'Adding…', 'info');
  try {
    const { result } = await apiPost('vessel/add', {
      name, imo: textOf($('#vessel-imo')), 'call-sign': textOf($('#vessel-call-sign')), note: textOf($('#vessel-note')),
    });
    say(msg, `Added ${result.name}${result.imo ? ` (IMO ${result.imo})` : ''}; selected.`, 'ok');
    event.target.reset();
    ctx.select(result, null);
    await loadVessels();
  } catch (e) {
    say(msg, e.message);
  }
}

async function addCompass(event) {
  event.preventDefault();
  const msg = $('#compass-add-msg');
  const vessel = ctx.selection.vessel;
  if (!vessel) {
    say(msg, 'Select a vessel first.');
    return;
  }
  say(msg, 'Adding…', 'info');
  try {
    const { result } = await apiPost('compass/add', {
      vessel: ctx.vesselRef(), role: $('#compass-role').value, name: textOf($('#compass-name')),
      make: textOf($('#compass-make')), serial: textOf($('#compass-serial')), position: textOf($('#compass-position')),
    });
    say(msg, `Added the ${result.name} compass; selected.`, 'ok');
    event.target.reset();
    ctx.select(vessel, result);
    await loadCompasses();
  } catch (e) {
    say(msg, e.message);
  }
}
