// Shared by every console page: the header with the token form, calls to
// the JSON API (docs/API.md "Console JSON API") and small DOM helpers.
'use strict';

const TOKEN_KEY = 'gyrocomp-token';

function token() { return sessionStorage.getItem(TOKEN_KEY) || ''; }

// Calls the JSON API. The token goes in the Authorization header (never a
// cookie); writes also carry X-Gyrocomp-CSRF, which cross-site pages
// cannot send. Throws an Error with the server's message on failure.
async function api(path, options = {}) {
  const headers = {};
  if (token()) headers['Authorization'] = 'Bearer ' + token();
  const init = { method: options.method || 'GET', headers };
  if (options.body !== undefined) {
    headers['Content-Type'] = 'application/json';
    headers['X-Gyrocomp-CSRF'] = '1';
    init.body = JSON.stringify(options.body);
  }
  const response = await fetch(path, init);
  const data = await response.json().catch(() => ({}));
  if (!response.ok) {
    const e = data.error || {};
    const error = new Error((e.code || response.status) + ': ' + (e.message || response.statusText));
    error.code = e.code;
    throw error;
  }
  return data;
}

// el('td', {class: 'num'}, 'text', child, ...)
function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) node.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined) continue;
    node.append(c instanceof Node ? c : String(c));
  }
  return node;
}

function num(v, digits = 4) {
  if (v === null || v === undefined) return '–';
  if (typeof v !== 'number') return String(v);
  if (Number.isInteger(v)) return String(v);
  return Math.abs(v) >= 1e-3 && Math.abs(v) < 1e5 ? v.toPrecision(digits) : v.toExponential(digits - 1);
}

function table(id, headings, rows) {
  return el('table', { id },
    el('thead', {}, el('tr', {}, headings.map((h) => el('th', {}, h)))),
    el('tbody', {}, rows));
}

function status(message, ok = false) {
  const s = document.getElementById('status');
  s.textContent = message || '';
  s.className = ok ? 'ok' : '';
}

// An SVG document from the server (core/plot) as a DOM node; parsed as XML,
// so nothing in it runs.
function svgNode(text) {
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  return document.importNode(doc.documentElement, true);
}

function param(name) { return new URLSearchParams(location.search).get(name) || ''; }

let session = { caller: '', role: '', can_write: false };

// Draws the header; resolves to the session (caller, role, can_write).
async function startPage(current) {
  const pages = [['index.html', 'Fleet'], ['evaluate.html', 'Evaluate'], ['live.html', 'Live']];
  const input = el('input', { id: 'token', type: 'password', placeholder: 'bearer token',
                              autocomplete: 'off' });
  const who = el('span', { id: 'who', class: 'who' });
  const form = el('form', { id: 'token-form', onsubmit: (e) => {
    e.preventDefault();
    sessionStorage.setItem(TOKEN_KEY, input.value.trim());
    location.reload();
  } }, who, input, el('button', { type: 'submit' }, 'Use token'));
  document.body.prepend(el('header', {},
    el('a', { class: 'brand', href: 'index.html' }, 'gyrocomp'),
    pages.map(([href, name]) => el('a', { href, class: current === name ? 'current' : null }, name)),
    form));
  try {
    session = await api('/api/v1/session');
    who.textContent = session.caller + ' (' + session.role + ')';
  } catch (e) {
    who.textContent = 'not signed in';
    status(e.message);
    throw e;
  }
  return session;
}

// Marks the page as drawn: data-loaded names it (the browser tests wait for
// it) and data-loaded-ms says when, in ms since navigation started
// (docs/PERFORMANCE.md "Web console").
function markLoaded(name) {
  document.body.dataset.loadedMs = performance.now().toFixed(1);
  document.body.dataset.loaded = name;
}
