// The live page: controls built from /params, one render request in flight at most, the newest
// change waiting behind it (older ones are dropped), and dragging on a sphere to move the light.
'use strict';

const page = {
  params: [],
  controls: [],       // { param, value(): string[] of values to send ([] for the default) }
  inFlight: false,
  pending: null,      // the newest query waiting for the one in flight
  shown: null,        // { query, blob, url, layout }
  changedAt: 0,       // performance.now() of the latest control change
  frames: [],         // { query, changedAt, shownAt, serverMs } of every frame put on screen
};
window.phongLive = page;

const $ = (id) => document.getElementById(id);

async function init() {
  const meta = await (await fetch('/params')).json();
  page.params = meta.params;
  const form = $('controls');
  for (const p of meta.params) {
    const control = makeControl(p);
    if (!control) continue;
    const label = document.createElement('label');
    label.className = 'name';
    label.textContent = p.name;
    label.title = p.help;
    label.htmlFor = 'p-' + p.name;
    form.append(label, control.element);
    page.controls.push(control);
  }
  form.addEventListener('submit', (e) => e.preventDefault());
  form.addEventListener('input', changed);
  form.addEventListener('change', changed);
  const img = $('picture');
  img.addEventListener('pointerdown', (e) => { img.setPointerCapture(e.pointerId); drag(e); });
  img.addEventListener('pointermove', (e) => { if (img.hasPointerCapture(e.pointerId)) drag(e); });
  $('export-png').addEventListener('click', exportPng);
  $('export-svg').addEventListener('click', () => exportVector('svg'));
  $('export-pdf').addEventListener('click', () => exportVector('pdf'));
  $('show-command').addEventListener('click', showCommand);
  schedule();
}

/// A control for one parameter, chosen by its kind.
function makeControl(p) {
  const row = document.createElement('div');
  row.className = 'row';
  row.title = p.help;
  const id = 'p-' + p.name;
  if (p.kind === 'switch') {
    const box = input('checkbox', id);
    row.append(box);
    return { param: p, element: row, value: () => (box.checked ? ['true'] : []) };
  }
  if (p.kind === 'choice' && p.list) {
    row.classList.add('words');
    row.id = id;
    const defaults = p.default.split(',');
    const boxes = p.values.map((v) => {
      const box = input('checkbox', id + '-' + v.name);
      box.value = v.name;
      box.checked = defaults.includes(v.name);
      const label = document.createElement('label');
      label.title = v.help;
      label.append(box, ' ' + v.name);
      row.append(label);
      return box;
    });
    const value = () => {
      const on = boxes.filter((b) => b.checked).map((b) => b.value).join(',');
      return on === '' || on === p.default ? [] : [on];
    };
    return { param: p, element: row, value };
  }
  if (p.kind === 'choice') {
    const select = document.createElement('select');
    select.id = id;
    if (p.default === '') select.append(new Option('(none)', ''));
    for (const v of p.values) {
      const option = new Option(v.name, v.name);
      option.title = v.help;
      select.append(option);
    }
    select.value = p.default;
    row.append(select);
    return { param: p, element: row, value: () => (select.value && select.value !== p.default ? [select.value] : []) };
  }
  if (p.kind === 'number' && p.min !== undefined && p.default !== '') {
    return slider(p, row, id);
  }
  const text = input(p.kind === 'number' ? 'number' : 'text', id);
  text.value = p.default;
  text.placeholder = p.value_name || '';
  row.append(text);
  if (p.value_name === 'R,G,B') row.append(colourPicker(text));
  const value = () => {
    const v = text.value.trim();
    if (v === '' || v === p.default) return [];
    return p.repeat ? v.split(/\s+/) : [v];
  };
  return { param: p, element: row, value, set: (v) => { text.value = v; } };
}

function input(type, id) {
  const e = document.createElement('input');
  e.type = type;
  e.id = id;
  return e;
}

/// A slider (logarithmic where the parameter spans decades) with its value shown beside it.
function slider(p, row, id) {
  const range = input('range', id);
  const shown = document.createElement('output');
  const steps = 1000;
  const decimals = p.step >= 1 ? 0 : Math.max(0, Math.ceil(-Math.log10(p.step)));
  const toValue = (pos) => {
    const t = pos / steps;
    const v = p.log ? p.min * Math.pow(p.max / p.min, t) : p.min + t * (p.max - p.min);
    const snapped = Math.round(v / p.step) * p.step;
    return Number(snapped.toFixed(decimals));
  };
  const toPos = (v) => {
    const t = p.log ? Math.log(v / p.min) / Math.log(p.max / p.min) : (v - p.min) / (p.max - p.min);
    return Math.round(Math.min(1, Math.max(0, t)) * steps);
  };
  range.min = 0;
  range.max = steps;
  range.step = 1;
  range.value = toPos(Number(p.default));
  let current = Number(p.default);
  const update = () => { current = toValue(Number(range.value)); shown.value = String(current); };
  range.addEventListener('input', update);
  shown.value = p.default;
  row.append(range, shown);
  const value = () => (current === Number(p.default) ? [] : [String(current)]);
  return { param: p, element: row, value };
}

/// A colour picker that writes r,g,b in [0, 1] into `text`.
function colourPicker(text) {
  const picker = input('color', text.id + '-picker');
  const toHex = (rgb) => '#' + rgb.split(',').map((c) => Math.round(Math.min(1, Math.max(0, Number(c))) * 255).toString(16).padStart(2, '0')).join('');
  if (/^[\d.]+,[\d.]+,[\d.]+$/.test(text.value)) picker.value = toHex(text.value);
  picker.addEventListener('input', () => {
    const h = picker.value;
    text.value = [1, 3, 5].map((i) => Number((parseInt(h.slice(i, i + 2), 16) / 255).toFixed(3))).join(',');
  });
  return picker;
}

/// The query of the controls' current values (defaults left out).
function query() {
  const parts = [];
  for (const c of page.controls) {
    for (const v of c.value()) parts.push(encodeURIComponent(c.param.name) + '=' + encodeURIComponent(v));
  }
  return parts.join('&');
}

function changed() {
  page.changedAt = performance.now();
  schedule();
}

/// Sends the current query now, or leaves it as the one pending (replacing an older one).
function schedule() {
  const q = query();
  if (page.inFlight) {
    page.pending = q;
  } else if (!page.shown || page.shown.query !== q) {
    send(q);
  }
}

async function send(q) {
  page.inFlight = true;
  const changedAt = page.changedAt;
  try {
    const response = await fetch('/render.png?' + q);
    if (!response.ok) {
      $('error').textContent = (await response.text()).trim();
    } else {
      const serverMs = Number(response.headers.get('X-Render-Ms'));
      const layout = parseLayout(response.headers.get('X-Panels'));
      const blob = await response.blob();
      const url = URL.createObjectURL(blob);
      const img = $('picture');
      img.src = url;
      await img.decode();
      await new Promise((done) => requestAnimationFrame(() => done()));
      const shownAt = performance.now();
      if (page.shown) URL.revokeObjectURL(page.shown.url);
      page.shown = { query: q, blob, url, layout };
      page.frames.push({ query: q, changedAt, shownAt, serverMs });
      $('error').textContent = '';
      $('timing').textContent = `render ${serverMs.toFixed(0)} ms · on screen ${(shownAt - changedAt).toFixed(0)} ms after the change · ${img.naturalWidth}×${img.naturalHeight} px`;
    }
  } catch (e) {
    $('error').textContent = String(e);
  }
  page.inFlight = false;
  if (page.pending !== null) {
    const next = page.pending;
    page.pending = null;
    if (!page.shown || next !== page.shown.query) send(next);
  }
}

/// `512;0,0;544,0` → { panel: 512, origins: [[0, 0], [544, 0]] }.
function parseLayout(header) {
  const [panel, ...origins] = (header || '').split(';');
  return { panel: Number(panel), origins: origins.map((o) => o.split(',').map(Number)) };
}

/// Points the light so that the highlight sits under the pointer: with the viewer along +z,
/// the sphere's normal n there must halve the way to the light, so L = 2(n·z)n − z and the
/// direction the light travels is −L.
function drag(e) {
  e.preventDefault();
  const img = $('picture');
  if (!page.shown || !img.naturalWidth) return;
  const box = img.getBoundingClientRect();
  const scale = img.naturalWidth / box.width;
  const px = (e.clientX - box.left) * scale;
  const py = (e.clientY - box.top) * scale;
  const { panel, origins } = page.shown.layout;
  if (!panel || origins.length === 0) return;
  const centre = ([x, y]) => [x + panel / 2, y + panel / 2];
  const nearest = origins.map(centre).reduce((best, c) =>
    Math.hypot(px - c[0], py - c[1]) < Math.hypot(px - best[0], py - best[1]) ? c : best);
  let u = (px - nearest[0]) / (0.45 * panel);
  let v = -(py - nearest[1]) / (0.45 * panel);
  const r = Math.hypot(u, v);
  if (r > 0.999) { u *= 0.999 / r; v *= 0.999 / r; }
  const nz = Math.sqrt(Math.max(0, 1 - u * u - v * v));
  const toLight = [2 * nz * u, 2 * nz * v, 2 * nz * nz - 1];
  const dir = toLight.map((c) => Number((-c).toFixed(3)) + 0);
  const light = page.controls.find((c) => c.param.name === 'light-dir');
  if (!light || !light.set) return;
  light.set(dir.join(','));
  changed();
}

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

/// The PNG on screen, byte for byte.
function exportPng() {
  if (page.shown) download(page.shown.blob, 'figure.png');
}

/// The SVG or PDF the command line writes for the figure on screen.
async function exportVector(kind) {
  if (!page.shown) return;
  const response = await fetch('/render.' + kind + '?' + page.shown.query);
  if (!response.ok) {
    $('error').textContent = (await response.text()).trim();
    return;
  }
  download(await response.blob(), 'figure.' + kind);
}

/// The command line and scene file of the figure on screen.
async function showCommand() {
  if (!page.shown) return;
  const q = page.shown.query;
  const [command, toml] = await Promise.all(
    ['/command?', '/scene.toml?'].map(async (path) => (await fetch(path + q)).text()));
  $('command').textContent = command.trim();
  $('toml').textContent = toml;
}

init().catch((e) => { $('error').textContent = 'could not start: ' + e; });
