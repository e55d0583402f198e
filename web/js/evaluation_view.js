// Runs an Evaluate call on chosen CSV files and shows its score table and
// figures (shared by the Evaluate page and the model card).
'use strict';

async function readFiles(input) {
  return Promise.all([...input.files].map(async (f) => ({ name: f.name, csv: await f.text() })));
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
          [...result.records.map((r) => row(r, 'record')), row(result.overall, 'overall')]));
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
