// Evaluate: upload CSV records, score them against a chosen version and
// show the score table and figures.
'use strict';

startPage('Evaluate').then(() => {
  if (param('serial')) document.getElementById('serial').value = param('serial');
  if (param('selector')) document.getElementById('selector').value = param('selector');
  document.getElementById('evaluate-form').addEventListener('submit', (e) => {
    e.preventDefault();
    evaluateFiles(document.getElementById('serial').value.trim(),
      document.getElementById('selector').value.trim() || 'latest',
      document.getElementById('files'), document.getElementById('scores'),
      document.getElementById('figures')).catch((x) => status(x.message));
  });
  markLoaded('evaluate');
}).catch(() => {});
