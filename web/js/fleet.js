// Fleet: every gyro with its versions, aliases and newest version, by
// serial prefix, a page at a time (keyset paging: the page tokens of the
// pages seen are kept for "Previous").
'use strict';

const PAGE_SIZE = 50;
let pageTokens = [''];  // token of each page seen; the last is the current page

function aliasChips(aliases) {
  return aliases.map((a) => el('span', { class: 'alias', 'data-alias': a.alias }, a.alias + ' → v' + a.version));
}

async function showPage() {
  const prefix = document.getElementById('prefix').value.trim();
  const current = pageTokens[pageTokens.length - 1];
  const started = performance.now();
  const q = new URLSearchParams({ prefix, page_token: current, page_size: PAGE_SIZE });
  const data = await api('/api/v1/gyros?' + q);
  const rows = data.gyros.map((g) => {
    const latest = g.latest || {};
    return el('tr', { 'data-serial': g.serial },
      el('td', {}, el('a', { href: 'gyro.html?serial=' + encodeURIComponent(g.serial) }, g.serial)),
      el('td', { class: 'num' }, g.num_versions),
      el('td', { class: 'num' }, g.latest_version ? el('a', {
        href: 'model.html?serial=' + encodeURIComponent(g.serial) + '&version=' + g.latest_version },
        'v' + g.latest_version) : '–'),
      el('td', {}, aliasChips(g.aliases)),
      el('td', {}, latest.recipe || '–'),
      el('td', { class: 'num heldout' }, num(latest.heldout_ratio)),
      el('td', {}, latest.trained_at || '–'),
      el('td', {}, latest.station || '–'));
  });
  const fleet = document.getElementById('fleet');
  fleet.replaceChildren(rows.length ? table('fleet-table',
    ['serial', 'versions', 'newest', 'aliases', 'recipe', 'held-out ratio', 'trained at', 'station'],
    rows) : el('p', { class: 'muted' }, 'No gyro matches.'));
  document.getElementById('next').disabled = !data.next_page_token;
  document.getElementById('next').dataset.token = data.next_page_token;
  document.getElementById('prev').disabled = pageTokens.length < 2;
  document.getElementById('page-info').textContent = 'page ' + pageTokens.length + ' · ' +
    rows.length + ' gyros · ' + Math.round(performance.now() - started) + ' ms';
  markLoaded('fleet');
}

function run(fn) { fn().catch((e) => status(e.message)); }

// The header's session call and the first page's data go out together.
document.getElementById('prefix').value = param('prefix');
startPage('Fleet').catch(() => {});
document.getElementById('search').addEventListener('submit', (e) => {
  e.preventDefault();
  pageTokens = [''];
  run(showPage);
});
document.getElementById('next').addEventListener('click', (e) => {
  pageTokens.push(e.target.dataset.token);
  run(showPage);
});
document.getElementById('prev').addEventListener('click', () => {
  pageTokens.pop();
  run(showPage);
});
run(showPage);
