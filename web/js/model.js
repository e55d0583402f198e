// Model card: a version's metadata, its training report (recipe,
// architecture, members, errors, data fingerprint, sweep table) and plots
// of validation records evaluated against it.
'use strict';

const serial = param('serial');
const version = Number(param('version'));

const REPORT_FIELDS = [
  ['recipe', 'recipe'], ['layer_sizes', 'architecture (layer sizes)'],
  ['ensemble_size', 'ensemble members'], ['epochs', 'epochs (selected member)'],
  ['train_rmse_hz', 'train per-step RMSE (Hz)'], ['validation_rmse_hz', 'held-out per-step RMSE (Hz)'],
  ['validation_ratio', 'held-out std ratio'], ['glitches_replaced', 'glitches replaced'],
  ['hops_found', 'mode hops found'], ['modes_tracked', 'modes tracked'],
  ['num_records', 'training records'], ['num_samples', 'training samples'],
  ['data_fingerprint', 'data fingerprint (SHA-256)']];

function kv(id, pairs) {
  return el('table', { id }, el('tbody', {}, pairs.map(([k, v, key]) =>
    el('tr', { 'data-field': key || k }, el('th', {}, k), el('td', {}, v)))));
}

function show(card) {
  const i = card.info;
  document.getElementById('title').textContent = 'Model card: ' + serial + ' v' + version;
  document.getElementById('info').replaceChildren(kv('info-table', [
    ['gyro', el('a', { href: 'gyro.html?serial=' + encodeURIComponent(serial) }, serial), 'serial'],
    ['version', 'v' + i.version, 'version'],
    ['parent', i.parent_version ? 'v' + i.parent_version : '–', 'parent_version'],
    ['aliases', card.aliases.join(', ') || '–', 'aliases'],
    ['trained at', i.trained_at, 'trained_at'], ['station', i.station || '–', 'station'],
    ['notes', i.notes || '–', 'notes'], ['model size (bytes)', i.model_size_bytes, 'model_size_bytes']]));
  const report = card.report || {};
  document.getElementById('report').replaceChildren(kv('report-table', REPORT_FIELDS
    .filter(([key]) => key in report)
    .map(([key, label]) => [label, Array.isArray(report[key]) ? report[key].join('-') : num(report[key], 6), key])));
  if (Array.isArray(report.sweep) && report.sweep.length) {
    const cols = Object.keys(report.sweep[0]);
    document.getElementById('sweep').replaceChildren(el('h2', {}, 'Sweep'),
      table('sweep-table', cols, report.sweep.map((row, n) => el('tr', {
        class: n + 1 === report.sweep_picked ? 'picked' : null },
        cols.map((c) => el('td', { class: 'num' }, Array.isArray(row[c]) ? row[c].join('-') : num(row[c])))))),
      el('p', { class: 'muted' }, 'picked: row ' + (report.sweep_picked || '–')));
  }
  markLoaded('model');
}

document.getElementById('plot-form').addEventListener('submit', (e) => {
  e.preventDefault();
  evaluateFiles(serial, String(version), document.getElementById('files'),
    document.getElementById('scores'), document.getElementById('figures')).catch((x) => status(x.message));
});
// The header's session call and the card go out together.
Promise.all([startPage(''),
  api('/api/v1/model?serial=' + encodeURIComponent(serial) + '&version=' + version)])
  .then(([, card]) => show(card)).catch((e) => status(e.message));
