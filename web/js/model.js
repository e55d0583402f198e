// Model card: a version's metadata, its training report (recipe,
// architecture, members, errors, data fingerprint, per-record held-out
// scores, sweep table), plots of its held-out records from the report
// (validation_traces.js) and of records uploaded and evaluated against it.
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

const HELDOUT_BASIS = {
  tail: 'the held-out tail of each training record',
  whole_record: 'each training record, compensated by members solved without it',
  training: 'the training records themselves (none was long enough to hold a tail out: in-sample)'};

// The report's per-record held-out scores; a report stored before they were
// recorded (or imported without them) has none, and says so.
function heldoutSection(report) {
  const title = el('h2', {}, 'Held-out records');
  if (!Array.isArray(report.heldout_records)) {
    return [title, el('p', { class: 'muted', id: 'heldout-missing' },
      'This training report has no per-record held-out scores (stored before they were recorded).')];
  }
  const rows = report.heldout_records.map((r) => el('tr', { 'data-record': r.name },
    el('td', { class: 'num' }, r.index + 1), el('td', { class: 'name' }, r.name || '–'),
    el('td', { class: 'num samples' }, r.num_samples),
    el('td', { class: 'num std-before' }, num(r.std_before_hz)),
    el('td', { class: 'num std-after' }, num(r.std_after_hz)),
    el('td', { class: 'num ratio' }, num(r.ratio))));
  return [title,
    el('p', { class: 'muted' }, 'Scored on ' + (HELDOUT_BASIS[report.heldout_basis] || report.heldout_basis) +
      '; pooled (weights samples - 1) they give the held-out std ratio above.'),
    table('heldout-table', ['#', 'record', 'samples', 'std before (Hz)', 'std after (Hz)', 'ratio'], rows)];
}

function pct(flagged, samples) {
  return samples > 0 ? (100 * flagged / samples).toFixed(2) + ' %' : '–';
}

// The live comparisons of Compensate streams that ran this version as the
// primary with a shadow, or as the shadow (`gyrocomp models compare`).
function comparisonSection(comparisons) {
  const title = el('h2', {}, 'Shadow comparisons');
  if (!comparisons.length) {
    return [title, el('p', { class: 'muted', id: 'comparisons-none' },
      'No Compensate stream has run this version beside another yet (a stream header\'s shadow ' +
      'selector, or gyrocomp compensate --shadow).')];
  }
  const rows = comparisons.map((c) => el('tr', {
    'data-primary': c.primary_version, 'data-shadow': c.shadow_version },
  el('td', { class: 'num primary' }, 'v' + c.primary_version),
  el('td', { class: 'num shadow' }, 'v' + c.shadow_version),
  el('td', { class: 'num samples' }, c.samples),
  el('td', { class: 'num primary-std' }, num(c.primary_std_hz)),
  el('td', { class: 'num shadow-std' }, num(c.shadow_std_hz)),
  el('td', { class: 'num ratio' }, num(c.std_ratio)),
  el('td', { class: 'num primary-flagged' }, pct(c.primary_flagged, c.samples)),
  el('td', { class: 'num shadow-flagged' }, pct(c.shadow_flagged, c.samples)),
  el('td', { class: 'verdict' }, c.std_ratio > 0 && c.std_ratio < 1 ? 'shadow ahead' : 'primary ahead'),
  el('td', {}, c.updated_at)));
  const allan = comparisons.flatMap((c) => c.allan.map((p) => el('tr', {},
    el('td', {}, 'v' + c.primary_version + ' vs v' + c.shadow_version),
    el('td', { class: 'num' }, num(p.tau_s)),
    el('td', { class: 'num' }, num(p.primary_adev_hz)),
    el('td', { class: 'num' }, num(p.shadow_adev_hz)))));
  return [title,
    el('p', { class: 'muted' }, 'Both series compensated on the same live samples; the answers ' +
      'were the primary\'s. Std ratio = shadow / primary (below 1: the shadow compensates better).'),
    table('comparison-table', ['primary', 'shadow', 'samples', 'primary std (Hz)', 'shadow std (Hz)',
      'std ratio', 'primary flagged', 'shadow flagged', 'verdict', 'updated'], rows),
    el('h3', {}, 'Allan deviation, primary vs shadow'),
    table('comparison-allan', ['comparison', 'tau (s)', 'primary (Hz)', 'shadow (Hz)'], allan)];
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
  document.getElementById('heldout').replaceChildren(...heldoutSection(report));
  document.getElementById('comparisons').replaceChildren(...comparisonSection(card.comparisons || []));
  document.getElementById('traces').replaceChildren(...tracesSection(card));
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
