// Binnacle workbench: the single-page app's shell — hash routes, the selected vessel and compass
// (kept in localStorage, shown in the header), the day/night theme. Each page is its own module.
import { $, $$, apiGet, say, setOffered, fmtText } from './util.js';
import * as vessels from './page-vessels.js';
import * as swing from './page-swing.js';
import * as actualize from './page-actualize.js';
import * as adjust from './page-adjust.js';
import * as accuracy from './page-accuracy.js';
import * as historyPage from './page-history.js';

const pages = { vessels, swing, actualize, adjust, accuracy, history: historyPage };
const SELECTION_KEY = 'binnacle.selection';
const THEME_KEY = 'binnacle.theme';

/** The app's shared state, handed to every page. */
const ctx = {
  info: null,
  selection: loadSelection(),
  listeners: new Set(),
  /** {vessel: {id, name, imo, call_sign}, compass: {id, name, role}} or parts null. */
  select(vessel, compass) {
    this.selection = { vessel: vessel || null, compass: vessel ? compass || null : null };
    try {
      localStorage.setItem(SELECTION_KEY, JSON.stringify(this.selection));
    } catch { /* private mode: keep it in memory */ }
    showSelection();
    for (const fn of this.listeners) fn(this.selection);
  },
  onSelection(fn) {
    this.listeners.add(fn);
  },
  /** The CLI's identifiers of the selection: "#id" is unambiguous for both. */
  vesselRef() {
    return this.selection.vessel ? `#${this.selection.vessel.id}` : undefined;
  },
  compassRef() {
    return this.selection.compass ? `#${this.selection.compass.id}` : undefined;
  },
  /** The latest full adjustment of the selected compass (from history), or null. */
  async latestAdjustment() {
    if (!this.selection.vessel || !this.selection.compass) return null;
    const { result } = await apiGet('history', { vessel: this.vesselRef(), compass: this.compassRef() });
    const compass = (result.compasses || []).find((c) => c.id === this.selection.compass.id) || (result.compasses || [])[0];
    const adjustments = (compass ? compass.history : []).filter((e) => e.type === 'adjustment');
    return adjustments.length ? adjustments[adjustments.length - 1] : null;
  },
};

function loadSelection() {
  try {
    const s = JSON.parse(localStorage.getItem(SELECTION_KEY) || 'null');
    if (s && typeof s === 'object') return { vessel: s.vessel || null, compass: s.compass || null };
  } catch { /* ignore a damaged entry */ }
  return { vessel: null, compass: null };
}

function showSelection() {
  const { vessel, compass } = ctx.selection;
  const el = $('#selection');
  if (!vessel) {
    el.textContent = 'No vessel selected — pick one on Vessels';
    el.dataset.state = 'none';
  } else {
    const imo = vessel.imo ? ` (IMO ${vessel.imo})` : '';
    el.textContent = `${fmtText(vessel.name)}${imo} · ${compass ? `${fmtText(compass.name)} compass` : 'no compass selected'}`;
    el.dataset.state = compass ? 'ok' : 'partial';
  }
  const compassText = compass && vessel ? `the ${fmtText(compass.name)} compass of ${fmtText(vessel.name)}` : 'the selected compass (none yet: see Vessels)';
  for (const span of $$('.sel-compass')) span.textContent = compassText;
}

function route() {
  const name = (location.hash.match(/^#\/([a-z]+)/) || [])[1];
  const page = pages[name] ? name : 'vessels';
  if (!pages[name] && location.hash !== '#/vessels') {
    window.history.replaceState(null, '', '#/vessels');
  }
  for (const section of $$('.page')) section.hidden = section.dataset.page !== page;
  for (const a of $$('nav.tabs a')) {
    if (a.getAttribute('href') === `#/${page}`) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
  document.title = `Binnacle · ${$(`#page-${page} h1`).textContent}`;
  pages[page].show(ctx);
}

function setTheme(theme) {
  document.documentElement.dataset.theme = theme;
  const btn = $('#theme-toggle');
  btn.setAttribute('aria-pressed', theme === 'night' ? 'true' : 'false');
  btn.textContent = theme === 'night' ? 'Day' : 'Night';
  try {
    localStorage.setItem(THEME_KEY, theme);
  } catch { /* ignore */ }
}

async function start() {
  let theme = 'day';
  try {
    theme = localStorage.getItem(THEME_KEY) || 'day';
  } catch { /* ignore */ }
  setTheme(theme);
  $('#theme-toggle').addEventListener('click', () => setTheme(document.documentElement.dataset.theme === 'night' ? 'day' : 'night'));
  showSelection();
  // The skip link must not change the hash (the routes live there): it moves the focus instead.
  $('.skip').addEventListener('click', (e) => { e.preventDefault(); $('#main').focus(); });
  for (const p of Object.values(pages)) p.init(ctx);
  window.addEventListener('hashchange', route);
  try {
    const response = await fetch('/api/info');
    ctx.info = await response.json();
    setOffered(ctx.info);
    $('#server-version').textContent = ctx.info.version ? `v${ctx.info.version}` : '';
    $('#db-path').textContent = fmtText(ctx.info.db || '(unknown)');
  } catch (e) {
    say($('#global-error'), `The Binnacle server does not answer (${e.message}). Is "binnacle serve" running?`);
  }
  route();
  document.body.dataset.ready = 'true';
}

start();
