// The model card's plots of the training's own held-out records, from the
// stored training report (the API's validation_figures): raw vs compensated
// bias, predicted drift and Allan deviation before and after, one record at
// a time through a selector. A report stored before the traces were
// recorded has none, and the card says the plots need an upload.
'use strict';

function traceFigures(trace) {
  return ['bias', 'drift', 'allan'].map((kind) => svgNode(trace.figures[kind]));
}

function tracesSection(card) {
  const traces = card.validation_figures || [];
  const heldout = ((card.report || {}).heldout_records || []).length;
  if (!traces.length) {
    const why = card.validation_figures_error
      ? 'The training report\'s validation traces could not be read (' +
        card.validation_figures_error + ').'
      : 'This training report has no validation traces (stored before they were recorded).';
    return [el('p', { class: 'muted', id: 'traces-missing' }, why +
      ' Give the validation records below to plot them.')];
  }
  const figures = el('div', { id: 'trace-figures', class: 'figures' });
  const select = el('select', { id: 'trace-select', onchange: () => {
    figures.replaceChildren(...traceFigures(traces[Number(select.value)]));
    figures.dataset.record = traces[Number(select.value)].name;
  } }, traces.map((t, n) => el('option', { value: n, 'data-record': t.name },
    '#' + (t.index + 1) + ' ' + (t.name || '–') + ' (' + t.num_samples + ' samples)')));
  figures.replaceChildren(...traceFigures(traces[0]));
  figures.dataset.record = traces[0].name;
  const first = traces[0];
  const note = 'The training\'s held-out records as the live path compensated them when the ' +
    'held-out scores were computed, from the stored training report (no upload needed): bias ' +
    'and drift as block means' + (first.samples_per_point > 1
    ? ' (' + first.samples_per_point + ' samples per point for the first record)' : '') +
    ', Allan deviation of the held-out score.' +
    (heldout > traces.length ? ' The first ' + traces.length + ' of ' + heldout +
      ' held-out records are kept.' : '');
  return [el('p', { class: 'muted', id: 'traces-note' }, note),
    el('div', { class: 'controls' }, el('label', { for: 'trace-select' }, 'held-out record '), select),
    figures];
}
