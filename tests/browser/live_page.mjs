// End-to-end test of the live page in headless Chromium, driven by playwright-core.
//
//   SERVE_URL=http://127.0.0.1:PORT/ node live_page.mjs
//
// Env: CHROMIUM (default /usr/bin/chromium), CHANGES (slider changes timed, default 30),
// SCREENSHOT (a path: also save a screenshot of the page with four panels there).
// Prints one JSON line of measurements; exits 1 with a message on the first failed check.
import { chromium } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const url = process.env.SERVE_URL;
if (!url) throw new Error('SERVE_URL is not set');
const changes = Number(process.env.CHANGES || 30);

function check(ok, message) {
  if (!ok) throw new Error('check failed: ' + message);
}

const quantile = (values, q) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.ceil(q * sorted.length) - 1)];
};

/// Moves the shininess slider to `position` (0..1000) as a user would, then waits for the
/// frame of that query to be on screen; returns that frame.
async function moveShininess(page, position) {
  return page.evaluate(async (position) => {
    const live = window.phongLive;
    const slider = document.getElementById('p-shininess');
    slider.value = String(position);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    const before = live.frames.length;
    const deadline = performance.now() + 20000;
    while (performance.now() < deadline) {
      const last = live.frames[live.frames.length - 1];
      const q = new URLSearchParams(last ? last.query : '');
      const value = document.querySelector('#p-shininess + output').value;
      const expected = value === '32' ? null : value;
      if (live.frames.length > before && !live.inFlight && q.get('shininess') === expected) return last;
      await new Promise((r) => setTimeout(r, 2));
    }
    throw new Error(`no frame for shininess position ${position} within 20 s`);
  }, position);
}

/// Waits until no request is in flight or pending.
async function idle(page) {
  await page.waitForFunction(() => !window.phongLive.inFlight && window.phongLive.pending === null);
}

/// The centre of the highlight in the panel at `origin` of side `panel` (the whole picture by
/// default): the centroid of the brightest pixels inside the sphere's disc (radius 0.45·panel;
/// the white background is outside it), in the picture's pixel coordinates.
async function brightest(page, origin = [0, 0], panel = 0) {
  return page.evaluate(([[ox, oy], panel]) => {
    const img = document.getElementById('picture');
    const w = img.naturalWidth;
    const n = panel || w;
    const canvas = document.createElement('canvas');
    canvas.width = w;
    canvas.height = img.naturalHeight;
    const g = canvas.getContext('2d');
    g.drawImage(img, 0, 0);
    const { data } = g.getImageData(0, 0, canvas.width, canvas.height);
    const inside = (x, y) => Math.hypot(x + 0.5 - n / 2, y + 0.5 - n / 2) < 0.43 * n;
    const luma = (x, y) => { const i = 4 * ((oy + y) * w + ox + x); return data[i] + data[i + 1] + data[i + 2]; };
    let max = 0;
    for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) if (inside(x, y)) max = Math.max(max, luma(x, y));
    let sx = 0, sy = 0, count = 0;
    for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) {
      if (inside(x, y) && luma(x, y) >= max - 6) { sx += x; sy += y; count++; }
    }
    return [ox + Math.round(sx / count), oy + Math.round(sy / count)];
  }, [origin, panel]);
}

/// Drags from the centre of the panel at `origin` to the picture pixel `target`.
async function dragTo(page, origin, panel, target) {
  // Ticking a checkbox far down the controls scrolls the picture out of view: bring it back.
  await page.locator('#picture').scrollIntoViewIfNeeded();
  const box = await page.locator('#picture').boundingBox();
  const natural = await page.evaluate(() => document.getElementById('picture').naturalWidth);
  const s = box.width / natural;
  const start = [origin[0] + panel / 2, origin[1] + panel / 2];
  await page.mouse.move(box.x + s * start[0], box.y + s * start[1]);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) {
    const t = k / 10;
    await page.mouse.move(box.x + s * (start[0] + t * (target[0] - start[0])),
      box.y + s * (start[1] + t * (target[1] - start[1])));
  }
  await page.mouse.up();
  await idle(page);
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox'],
});
try {
  const context = await browser.newContext({ viewport: { width: 1300, height: 900 }, acceptDownloads: true });
  const page = await context.newPage();
  const failures = [];
  page.on('pageerror', (e) => failures.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.phongLive && window.phongLive.frames.length >= 1);
  check(await page.locator('#p-shininess').count() === 1, 'a shininess slider is built from /params');
  check(await page.locator('#p-wireframe').count() === 1, 'a wireframe checkbox is built from /params');

  // The shininess slider changes the picture.
  const before = await page.locator('#picture').screenshot();
  await moveShininess(page, 900);
  const after = await page.locator('#picture').screenshot();
  check(!before.equals(after), 'moving the shininess slider changes the picture');

  // Rapid changes: at most one request in flight, only the newest waits; the last value wins.
  const framesBefore = await page.evaluate(() => window.phongLive.frames.length);
  await page.evaluate(() => {
    const slider = document.getElementById('p-shininess');
    for (let p = 300; p <= 700; p += 20) {
      slider.value = String(p);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    }
  });
  await idle(page);
  const burst = await page.evaluate(() => {
    const live = window.phongLive;
    return { frames: live.frames.length, last: live.shown.query, value: document.querySelector('#p-shininess + output').value };
  });
  const drawn = burst.frames - framesBefore;
  check(drawn >= 1 && drawn <= 2, `21 rapid changes drew ${drawn} frames (one in flight + the newest)`);
  check(new URLSearchParams(burst.last).get('shininess') === burst.value, `the last frame shows the last value (${burst.last})`);

  // Dragging on the sphere moves the highlight to the pointer.
  const natural = await page.evaluate(() => document.getElementById('picture').naturalWidth);
  const [hx, hy] = await brightest(page);
  const target = [natural * (0.5 + 0.45 * 0.45), natural * (0.5 + 0.45 * 0.3)]; // lower right
  const drawnBeforeDrag = await page.evaluate(() => window.phongLive.frames.length);
  await dragTo(page, [0, 0], natural, target);
  const dragFrames = (await page.evaluate(() => window.phongLive.frames.length)) - drawnBeforeDrag;
  const [gx, gy] = await brightest(page);
  const moved = Math.hypot(gx - hx, gy - hy);
  const miss = Math.hypot(gx - target[0], gy - target[1]);
  check(moved > 0.2 * natural, `the highlight moved (${hx},${hy} → ${gx},${gy})`);
  check(miss < 0.06 * natural, `the highlight is under the pointer (${gx},${gy} vs ${target.map(Math.round)})`);
  const lightQuery = await page.evaluate(() => new URLSearchParams(window.phongLive.shown.query).get('light-dir'));
  check(lightQuery !== null, 'the drag set light-dir');

  // The command and the scene file of what is shown.
  await page.click('#show-command');
  await page.waitForFunction(() => document.getElementById('command').textContent.length > 0);
  const command = await page.locator('#command').textContent();
  const shown = await page.evaluate(() => window.phongLive.shown.query);
  const params = new URLSearchParams(shown);
  check(command.startsWith('phong-figures render '), `command: ${command}`);
  check(command.includes(`--shininess=${params.get('shininess')}`), `command has the shininess: ${command}`);
  check(command.includes(`--light-dir=${params.get('light-dir')}`), `command has the light: ${command}`);
  check(command.endsWith('-o figure.png'), `command ends with the output: ${command}`);
  const toml = await page.locator('#toml').textContent();
  check(toml.includes(`shininess = ${params.get('shininess')}`), 'the scene TOML has the shininess');

  // The PNG export is the picture on screen, byte for byte.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  const saved = join(tmpdir(), `phong-live-${process.pid}.png`);
  await download.saveAs(saved);
  const exported = readFileSync(saved);
  const onScreen = Buffer.from(await page.evaluate(async () => {
    const bytes = new Uint8Array(await window.phongLive.shown.blob.arrayBuffer());
    return Array.from(bytes);
  }));
  const fresh = Buffer.from(await (await fetch(new URL('render.png?' + shown, url))).arrayBuffer());
  check(exported.equals(onScreen) && exported.equals(fresh), 'the PNG download is the picture shown');

  // Time from a slider change to the new picture on screen, 512 px, one panel.
  const latencies = [], server = [];
  for (let k = 0; k < changes; k++) {
    const frame = await moveShininess(page, 200 + ((k * 37) % 600));
    latencies.push(frame.shownAt - frame.changedAt);
    server.push(frame.serverMs);
  }

  // With three panels, a drag on the third puts the highlight under the pointer there.
  await page.check('#p-shading-flat');
  await page.check('#p-shading-analytic');
  await page.waitForFunction(() => window.phongLive.shown.layout.origins.length === 3 && !window.phongLive.inFlight);
  const { panel, origins } = await page.evaluate(() => window.phongLive.shown.layout);
  const third = origins[2];
  const aim = [third[0] + panel * (0.5 - 0.45 * 0.4), third[1] + panel * (0.5 + 0.45 * 0.4)]; // lower left
  await dragTo(page, third, panel, aim);
  const [px, py] = await brightest(page, third, panel);
  check(Math.hypot(px - aim[0], py - aim[1]) < 0.06 * panel,
    `in the third of three panels the highlight is under the pointer (${px},${py} vs ${aim.map(Math.round)})`);
  check(failures.length === 0, 'no script errors: ' + failures.join('; '));

  if (process.env.SCREENSHOT) {
    await page.evaluate(() => {
      for (const mode of ['flat', 'gouraud', 'analytic']) {
        document.getElementById('p-shading-' + mode).checked = true;
      }
      const size = document.getElementById('p-size');
      size.value = String(Math.round(1000 * (208 - 64) / (2048 - 64)));
      size.dispatchEvent(new Event('input', { bubbles: true }));
      document.getElementById('p-light-dir').value = '1,-1,-1.2';
      const shininess = document.getElementById('p-shininess');
      shininess.value = '600'; // 1024^0.6 ≈ 64
      shininess.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.evaluate(() => document.getElementById('controls').dispatchEvent(new Event('change')));
    await idle(page);
    await page.click('#show-command');
    await page.waitForTimeout(300);
    await page.screenshot({ path: process.env.SCREENSHOT });
  }
  console.log(JSON.stringify({
    changes,
    slider_to_screen_ms: { median: quantile(latencies, 0.5), p95: quantile(latencies, 0.95) },
    server_render_ms: { median: quantile(server, 0.5), p95: quantile(server, 0.95) },
    burst_frames: drawn,
    drag_frames: dragFrames,
    highlight: { from: [hx, hy], to: [gx, gy], pointer: target.map(Math.round) },
  }));
} finally {
  await browser.close();
}
