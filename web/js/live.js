// Live: the open Compensate streams, and for one of them raw and
// compensated bias (server-side bin means) with their rolling std, from the
// Server-Sent Events of /api/v1/live. EventSource cannot send an
// Authorization header, so the events are read from a fetch() body.
'use strict';

let watching = null;  // AbortController of the stream being watched
let updates = 0;

async function listStreams() {
  const data = await api('/api/v1/streams');
  const rows = data.streams.map((s) => el('tr', { 'data-stream': s.id },
    el('td', { class: 'num' }, s.id), el('td', {}, s.serial), el('td', { class: 'num' }, 'v' + s.version),
    el('td', {}, s.client), el('td', { class: 'num' }, s.samples), el('td', { class: 'num' }, num(s.samples_per_s)),
    el('td', {}, s.opened_at),
    el('td', { class: s.alarmed ? 'alarm' : null }, s.alarmed ? 'raised' : 'no'),
    el('td', {}, el('button', { class: 'watch', onclick: () => watch(s) }, 'Watch'))));
  document.getElementById('streams').replaceChildren(rows.length
    ? table('stream-table', ['id', 'serial', 'version', 'station / peer', 'samples', 'samples/s',
                             'since', 'drift alarm', ''], rows)
    : el('p', { class: 'muted' }, 'No Compensate stream is open.'));
  markLoaded('live');
}

function showUpdate(u) {
  updates += 1;
  document.getElementById('live-samples').textContent = u.samples;
  document.getElementById('live-rate').textContent = num(u.samples_per_s);
  document.getElementById('live-std-raw').textContent = num(u.rolling_std_raw_hz);
  document.getElementById('live-std-compensated').textContent = num(u.rolling_std_compensated_hz);
  document.getElementById('live-window').textContent = num(u.window_s);
  document.getElementById('live-updates').textContent = updates;
  // Answers with any validity flag (held, bridged, out of range, untracked
  // mode, warm-up, ...) among the window's samples.
  document.getElementById('live-flagged').textContent = u.window_flagged + ' of ' + u.window_samples;
  document.getElementById('live-sigma').textContent =
    u.window_sigma_hz === null ? 'no confidence (one-member model)' : num(u.window_sigma_hz);
  const alarm = document.getElementById('live-alarm');
  alarm.textContent = u.alarmed ? 'raised' : 'no';
  alarm.className = u.alarmed ? 'alarm' : '';
  document.getElementById('live-figure').replaceChildren(svgNode(u.figure));
}

async function watch(stream) {
  if (watching) watching.abort();
  watching = new AbortController();
  updates = 0;
  document.getElementById('watch-title').textContent =
    'Watching: stream ' + stream.id + ' (' + stream.serial + ' v' + stream.version + ')';
  const headers = token() ? { Authorization: 'Bearer ' + token() } : {};
  try {
    const response = await fetch('/api/v1/live?stream=' + stream.id, { headers, signal: watching.signal });
    if (!response.ok) throw new Error((await response.json()).error.message);
    const reader = response.body.getReader();
    const decoder = new TextDecoder();
    let buffer = '';
    for (;;) {
      const { value, done } = await reader.read();
      if (done) break;
      buffer += decoder.decode(value, { stream: true });
      let end;
      while ((end = buffer.indexOf('\n\n')) >= 0) {
        const block = buffer.slice(0, end);
        buffer = buffer.slice(end + 2);
        const type = (block.match(/^event: (.*)$/m) || [])[1];
        const data = (block.match(/^data: (.*)$/m) || [])[1];
        if (type === 'update') showUpdate(JSON.parse(data));
        if (type === 'closed') status('stream ' + stream.id + ' closed', true);
      }
    }
  } catch (e) {
    if (e.name !== 'AbortError') status(e.message);
  }
}

startPage('Live').then(() => {
  const refresh = () => listStreams().catch((e) => status(e.message));
  refresh();
  setInterval(refresh, 2000);
}).catch(() => {});
