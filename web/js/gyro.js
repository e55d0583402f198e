// Gyro: versions with lineage, aliases with their history, and (admin
// role) promote / roll back an alias with compare-and-set and delete an
// unaliased version. The server enforces the role; the buttons only show
// for a caller who may use them.
'use strict';

const serial = param('serial');
let gyro = null;

function modelLink(v) {
  return el('a', { href: 'model.html?serial=' + encodeURIComponent(serial) + '&version=' + v }, 'v' + v);
}

// The alias's current version, 0 when it does not exist (the
// compare-and-set value the server checks).
function currentVersion(alias) {
  const a = gyro.aliases.find((x) => x.alias === alias);
  return a ? a.version : 0;
}

async function moveAlias(alias, version, expected) {
  const event = await api('/api/v1/alias', { method: 'POST', body: {
    serial, alias, version, expected_version: expected } });
  status('alias ' + alias + ' moved to v' + event.to_version + ' by ' + event.actor, true);
  await load();
}

// The version the alias pointed at before its last move, if any.
function previousVersion(alias) {
  const moves = gyro.history.filter((e) => e.alias === alias);
  const last = moves[moves.length - 1];
  return last ? last.from_version : null;
}

function run(fn) { return fn().catch((e) => status(e.message)); }

function render() {
  document.getElementById('title').textContent = 'Gyro ' + serial;
  const aliasRows = gyro.aliases.map((a) => {
    const back = previousVersion(a.alias);
    return el('tr', { 'data-alias': a.alias },
      el('td', {}, a.alias), el('td', { class: 'num' }, modelLink(a.version)),
      el('td', {}, a.updated_at),
      el('td', {}, session.can_write && back ? el('button', {
        class: 'rollback', 'data-alias': a.alias,
        onclick: () => run(() => moveAlias(a.alias, back, a.version)) }, 'Roll back to v' + back) : ''));
  });
  document.getElementById('aliases').replaceChildren(aliasRows.length
    ? table('alias-table', ['alias', 'version', 'moved at', ''], aliasRows)
    : el('p', { class: 'muted' }, 'No aliases.'));

  const versionRows = gyro.versions.map((v) => {
    const at = gyro.aliases.filter((a) => a.version === v.version);
    return el('tr', { 'data-version': v.version },
      el('td', { class: 'num' }, modelLink(v.version)),
      el('td', { class: 'num' }, v.parent_version ? modelLink(v.parent_version) : '–'),
      el('td', {}, at.map((a) => el('span', { class: 'alias' }, a.alias))),
      el('td', {}, v.recipe), el('td', { class: 'num' }, num(v.heldout_ratio)),
      el('td', {}, v.trained_at), el('td', {}, v.station), el('td', {}, v.notes),
      el('td', {}, session.can_write && at.length === 0 ? el('button', {
        class: 'delete', 'data-version': v.version, onclick: () => run(async () => {
          if (!confirm('Delete version ' + v.version + ' of ' + serial + '?')) return;
          await api('/api/v1/delete-version', { method: 'POST', body: { serial, version: v.version } });
          status('deleted v' + v.version, true);
          await load();
        }) }, 'Delete') : ''));
  });
  document.getElementById('versions').replaceChildren(table('version-table',
    ['version', 'parent', 'aliases', 'recipe', 'held-out ratio', 'trained at', 'station', 'notes', ''],
    versionRows));

  const historyRows = gyro.history.slice().reverse().map((e) => el('tr', {},
    el('td', {}, e.at), el('td', {}, e.alias),
    el('td', { class: 'num' }, e.from_version ? 'v' + e.from_version : '(new)'),
    el('td', { class: 'num' }, e.to_version ? 'v' + e.to_version : '(removed)'),
    el('td', { class: 'actor' }, e.actor)));
  document.getElementById('history').replaceChildren(historyRows.length
    ? table('history-table', ['at', 'alias', 'from', 'to', 'by'], historyRows)
    : el('p', { class: 'muted' }, 'No alias moves yet.'));

  const form = document.getElementById('promote');
  form.hidden = !session.can_write;
  const select = document.getElementById('promote-version');
  select.replaceChildren(...gyro.versions.map((v) => el('option', { value: v.version }, 'v' + v.version)));
  markLoaded('gyro');
}

async function load() {
  gyro = await api('/api/v1/gyro?serial=' + encodeURIComponent(serial));
  render();
}

document.getElementById('promote').addEventListener('submit', (e) => {
  e.preventDefault();
  const alias = document.getElementById('promote-alias').value.trim();
  const version = Number(document.getElementById('promote-version').value);
  run(() => moveAlias(alias, version, currentVersion(alias)));
});
// The session (for the write controls) and the gyro are fetched together.
run(async () => {
  const [, data] = await Promise.all([startPage(''),
    api('/api/v1/gyro?serial=' + encodeURIComponent(serial))]);
  gyro = data;
  render();
});
