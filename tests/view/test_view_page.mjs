// The 3D page in a real browser: Debian's chromium, headless, driven by puppeteer-core.
// Usage: node test_view_page.mjs WEB_DIR PAGE.html PATH.csv [SCREENSHOT.png], where WEB_DIR
// (view/web) holds the node_modules that npm ci installed.
// Opens the page from a file URL and checks: no console error or page error; the first frame
// drawn (time reported); the picture changes where the robot stands when the arms are hidden; the
// picture at t = 0 and at the end differ; at the slider's last position the first path's arm
// shows its last waypoint (the goal configuration), read from the page's exposed state. Prints
// the frames drawn in one second of playback (a figure, not asserted). Exit 0 when all hold.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const [web_dir, page_file, path_csv, screenshot] = process.argv.slice(2);
const puppeteer = createRequire(web_dir + '/package.json')('puppeteer-core');
const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
}

const rows = readFileSync(path_csv, 'utf8').trim().split(/\r?\n/).slice(1);
const goal = rows[rows.length - 1].split(',').map(Number);

const browser = await puppeteer.launch({
  executablePath: process.env.MULTIGOAL_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--window-size=1000,700'],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1000, height: 700 });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  // The first WebGL context of a browser starts its GPU process (SwiftShader here: 0.1-1.3 s);
  // a page opened in a running browser finds it started, so the figure below is the page's own.
  await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  await page.goto(pathToFileURL(page_file).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.multigoalView && window.multigoalView.ready,
                             { timeout: 20000 });
  const first = await page.evaluate(() => window.multigoalView.firstFrameMs);
  const t = await page.evaluate(() => window.multigoalView.timings);
  console.log(`first frame drawn ${first.toFixed(0)} ms after navigation began (script ` +
              `${t.script.toFixed(0)}, data parsed ${t.parsed.toFixed(0)}, WebGL context ${t.context.toFixed(0)}, scene built ${t.built.toFixed(0)} ms)`);

  // Two animation frames after a change of time, the canvas shows it.
  const settle = () => page.evaluate(() => new Promise((r) =>
    requestAnimationFrame(() => requestAnimationFrame(r))));
  const pixels = () => page.evaluate(() => window.multigoalView.pixels());
  await page.evaluate(() => { window.multigoalView.pause(); window.multigoalView.setTime(0); });
  await settle();
  const start = await pixels();
  if (screenshot) await page.screenshot({ path: screenshot });

  // The robot stands at the base frame's origin, its shoulder about 0.1-0.4 m up: there the
  // picture changes when the arms are hidden.
  await page.evaluate(() => window.multigoalView.showArms(false));
  await settle();
  const bare = await pixels();
  await page.evaluate(() => window.multigoalView.showArms(true));
  await settle();
  const [cx, cy] = await page.evaluate(() => window.multigoalView.project([0, 0, 0.25]));
  const differ = (a, b, i) => Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) +
                              Math.abs(a.data[i + 2] - b.data[i + 2]) > 30;
  let robot = 0, window_pixels = 0;
  for (let y = Math.round(cy) - 40; y <= cy + 40; y += 4) {
    for (let x = Math.round(cx) - 40; x <= cx + 40; x += 4) {
      if (x < 0 || y < 0 || x >= start.width || y >= start.height) continue;
      window_pixels += 1;
      if (differ(start, bare, 4 * (y * start.width + x))) robot += 1;
    }
  }
  check(window_pixels > 0 && robot > 0.1 * window_pixels,
        `the robot is drawn where it stands (${robot} of ${window_pixels} pixels change when it is hidden)`);

  const duration = await page.evaluate(() => window.multigoalView.duration);
  await page.evaluate((d) => window.multigoalView.setTime(d), duration);
  await settle();
  const end = await pixels();
  let moved = 0;
  for (let i = 0; i < end.data.length; i += 4 * 7) if (differ(end, start, i)) moved += 1;
  check(moved > 50, `the pictures at t = 0 and at the end differ where the arm moved (${moved} sampled pixels)`);

  const slider = await page.evaluate(() => document.getElementById('slider').value);
  const q = await page.evaluate(() => window.multigoalView.q[0]);
  const off = Math.max(...q.map((v, j) => Math.abs(v - goal[j])));
  check(slider === '1000' && off < 1e-4,
        `at the slider's end the arm is at the path's goal (largest joint difference ${off.toExponential(1)} rad)`);

  const before = await page.evaluate(() => { window.multigoalView.play(); return window.multigoalView.framesDrawn; });
  await new Promise((r) => setTimeout(r, 1000));
  const after = await page.evaluate(() => { window.multigoalView.pause(); return window.multigoalView.framesDrawn; });
  console.log(`frames drawn in 1 s of playback: ${after - before}`);
  check(after > before, 'playback draws frames');

  const page_errors = await page.evaluate(() => window.multigoalView.errors);
  check(errors.length === 0 && page_errors.length === 0,
        `no console or page errors (${[...errors, ...page_errors].join('; ')})`);
} finally {
  await browser.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
