// Runs an Evaluate call on chosen CSV files and shows its score table and
// figures (shared by the Evaluate page and the model card).
'use strict';

async function readFiles(input) {
  return Promise.all([...input.files].map(async (f) => ({ name: f.name, csv: await f.text() })));
}

// The IEEE Std 952 terms as the server's noise JSON names them
// (core/metrics/noise_json.h).
const NOISE_TERMS = [
  ['angle_random_walk', 'angle random walk N', 'Hz·√s', 'value_hz_sqrt_s', '°/√h', 'value_deg_per_sqrt_h'],
  ['bias_instability', 'bias instability B', 'Hz', 'value_hz', '°/h', 'value_deg_per_h'],
  ['rate_random_walk', 'rate random walk K', 'Hz/√s', 'value_hz_per_sqrt_s', '°/h/√h', 'value_deg_per_h_per_sqrt_h'],
  ['rate_ramp', 'rate ramp R', 'Hz/s', 'value_hz_per_s', '°/h/h', 'value_deg_per_h_per_h']];

function termCell(t, key) {
  if (!t || !t.identified) return 'not identifiable';
  return num(t[key]) + ' ± ' + (100 * t.relative_uncertainty).toFixed(1) + ' % (τ ' +
    num(t.tau_min_s, 3) + '..' + num(t.tau_max_s, 3) + ' s)';
}

// The before/after datasheet of a score: bias stability at 10 s and 100 s
// and the noise coefficients with their 1-sigma and fit range, in Hz, and in
// deg/h when the gyro has a scale factor.
function datasheet(id, s, scale) {
  const systems = [{ deg: false }];
  if (scale) systems.push({ deg: true });
  const rows = [];
  for (const sys of systems) {
    const stab = (v) => (v === null || v === undefined ? '–' : num(sys.deg ? v / scale : v));
    const unit = sys.deg ? '°/h' : 'Hz';
    rows.push(el('tr', { 'data-figure': 'stability_10s', 'data-unit': unit }, el('th', {}, 'bias stability 10 s'),
      el('td', {}, unit), el('td', { class: 'num before' }, stab(s.stability_10s_before_hz)),
      el('td', { class: 'num after' }, stab(s.stability_10s_after_hz))));
    rows.push(el('tr', { 'data-figure': 'stability_100s', 'data-unit': unit }, el('th', {}, 'bias stability 100 s'),
      el('td', {}, unit), el('td', { class: 'num before' }, stab(s.stability_100s_before_hz)),
      el('td', { class: 'num after' }, stab(s.stability_100s_after_hz))));
    for (const [key, label, hzUnit, hzKey, degUnit, degKey] of NOISE_TERMS) {
      const valueKey = sys.deg ? degKey : hzKey;
      const termUnit = sys.deg ? degUnit : hzUnit;
      rows.push(el('tr', { 'data-figure': key, 'data-unit': termUnit }, el('th', {}, label),
        el('td', {}, termUnit),
        el('td', { class: 'num before' }, termCell((s.noise_before || {})[key], valueKey)),
        el('td', { class: 'num after' }, termCell((s.noise_after || {})[key], valueKey))));
    }
  }
  return table(id, ['figure', 'unit', 'before', 'after'], rows);
}

function showEvaluation(result, scoresDiv, figuresDiv) {
  const row = (r, cls) => el('tr', { class: cls, 'data-record': r.name || 'overall' },
    el('td', {}, r.name || 'overall'), el('td', { class: 'num' }, r.num_samples),
    el('td', { class: 'num std-before' }, num(r.std_before_hz)),
    el('td', { class: 'num std-after' }, num(r.std_after_hz)),
    el('td', { class: 'num ratio' }, num(r.ratio)),
    el('td', { class: 'num' }, num(r.step_rmse_hz)));
  scoresDiv.replaceChildren(
    el('p', {}, 'Version v' + result.version + ' of ' + result.serial + ' (' + result.resolved_from + ')'),
    table('score-table', ['record', 'samples', 'std before (Hz)', 'std after (Hz)', 'ratio',
                          'step RMSE (Hz)'],
          [...result.records.map((r) => row(r, 'record')), row(result.overall, 'overall')]),
    el('h3', {}, 'Datasheet, all records (IEEE Std 952)'),
    el('p', { class: 'muted' }, result.scale_factor_hz_per_deg_per_h
      ? 'Scale factor ' + num(result.scale_factor_hz_per_deg_per_h, 6) + ' Hz per °/h (the registry\'s).'
      : 'In Hz only: the gyro has no scale factor in the registry (gyrocomp gyros set-scale-factor).'),
    datasheet('datasheet-table', result.overall, result.scale_factor_hz_per_deg_per_h),
    el('p', { class: 'muted' }, '± is 1 sigma; τ is the range each term was read on.'));
  const figures = [];
  for (const r of result.records) {
    for (const kind of ['bias', 'drift', 'allan']) figures.push(svgNode(r.figures[kind]));
  }
  if (result.records.length > 1) figures.push(svgNode(result.overall_allan));
  figuresDiv.replaceChildren(...figures);
}

async function evaluateFiles(serial, selector, input, scoresDiv, figuresDiv) {
  if (!input.files.length) throw new Error('choose one or more CSV files first');
  status('evaluating ' + input.files.length + ' file(s)…', true);
  const result = await api('/api/v1/evaluate', { method: 'POST', body: {
    serial, selector, records: await readFiles(input) } });
  showEvaluation(result, scoresDiv, figuresDiv);
  status('evaluated v' + result.version + ': ratio ' + num(result.overall.ratio), true);
  document.body.dataset.evaluated = '1';
  return result;
}
