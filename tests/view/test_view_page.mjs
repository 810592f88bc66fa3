// The 3D page in a real browser: Debian's chromium, headless, driven by puppeteer-core.
// Usage: node test_view_page.mjs WEB_DIR PAGE.html PATH.csv [SCREENSHOT.png], where WEB_DIR
// (view/web) holds the node_modules that npm ci installed.
// Opens the page from a file URL and checks: no console error or page error; the first frame
// drawn (time reported); the picture changes where the robot stands when the arms are hidden; the
// picture at t = 0 and at the end differ; at the slider's last position the first path's arm
// shows its last waypoint (the goal configuration), read from the page's exposed state; a goal
// chosen by rank, or by a click on its ghost, is drawn alone with its figures. Prints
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

  // The first path's arm is drawn where the library's forward kinematics puts its links: with
  // only link l's bodies drawn, the picture around link l's frame origin differs from the
  // picture with no arm at all, for most links (a scene object may hide one or two; a link's
  // bodies drawn at another link's frame would leave its own origin bare).
  await page.evaluate(() => window.multigoalView.showArms(false));
  await settle();
  const without = await pixels();
  const origins = await page.evaluate(() =>
    window.multigoalView.linkOrigins(0).map((p) => window.multigoalView.project(p)));
  let links_seen = 0;
  for (let l = 1; l <= 6; ++l) {
    await page.evaluate((link) => window.multigoalView.showOnlyLink(0, link), l);
    await settle();
    // The 13 x 13 pixels about the origin, clipped to the canvas.
    const [lx, ly] = origins[l - 1].map(Math.round);
    const x0 = Math.max(0, lx - 6), y0 = Math.max(0, ly - 6);
    const w = Math.min(end.width, lx + 7) - x0, h = Math.min(end.height, ly + 7) - y0;
    if (w <= 0 || h <= 0) continue;
    const alone = await page.evaluate((a, b, c, d) => window.multigoalView.pixels(a, b, c, d), x0, y0, w, h);
    let changed = 0;
    for (let y = 0; y < h; ++y) {
      for (let x = 0; x < w; ++x) {
        const i = 4 * (y * w + x), j = 4 * ((y0 + y) * end.width + x0 + x);
        const d = Math.abs(alone.data[i] - without.data[j]) + Math.abs(alone.data[i + 1] - without.data[j + 1]) +
                  Math.abs(alone.data[i + 2] - without.data[j + 2]);
        if (d > 30) changed += 1;
      }
    }
    if (changed > 0.3 * w * h) links_seen += 1;
  }
  await page.evaluate(() => window.multigoalView.showArms(true));
  await settle();
  check(links_seen >= 4,
        `the first path's links are drawn at their own frames (${links_seen} of 6 link origins show their link)`);

  // One goal alone, chosen by its rank: from the reached and 8 closest shown, only it is drawn,
  // its figures in the panel.
  const one = await page.evaluate(() => {
    const v = window.multigoalView;
    v.showArms(false);  // no path's arm in front of a ghost
    const goals = document.getElementById('goals');
    goals.value = 'near';
    goals.dispatchEvent(new Event('change'));
    const shownBefore = v.visibleGoals();
    v.selectGoal(3);
    return { before: shownBefore, shown: v.visibleGoals(), goal: v.selectedGoal,
             text: document.getElementById('goal-info').textContent };
  });
  check(one.before >= 8 && one.shown === 1 && one.goal !== null && one.goal.rank === 3 &&
        one.text.startsWith('goal of rank 3') && one.text.includes('IK branch' + one.goal.branch),
        `a goal chosen by rank is drawn alone with its figures (${one.before} shown, then ` +
        `${one.shown}: ${one.text})`);
  // A click (no drag) on the ghost shown alone selects it again, by its own rank: at the
  // centre of its upper arm's first body (the body's pose in its link's frame, that frame's
  // pose in the goal's frames; each pose 9 rotation numbers by rows, then the translation).
  if (one.goal !== null) {
    const [gx, gy] = await page.evaluate(() => {
      const v = window.multigoalView;
      const data = JSON.parse(document.getElementById('multigoal-data').textContent);
      const f = data.goals[v.selectedGoal.index].frames.slice(12, 24);  // link 2's frame
      const t = data.bodies.find((b) => b.link === 2).pose.slice(9, 12);
      const mid = [0, 1, 2].map((r) => f[3 * r] * t[0] + f[3 * r + 1] * t[1] + f[3 * r + 2] * t[2] + f[9 + r]);
      v.selectedGoal = null;  // the click alone sets it again
      const canvas = document.getElementById('view');
      const box = canvas.getBoundingClientRect();
      const [x, y] = v.project(mid);
      return [box.left + x * box.width / canvas.width, box.top + y * box.height / canvas.height];
    });
    await settle();
    await page.mouse.click(gx, gy);
    const clicked = await page.evaluate(() => window.multigoalView.selectedGoal);
    check(clicked !== null && clicked.rank === 3 &&
          (await page.evaluate(() => window.multigoalView.visibleGoals())) === 1,
          `a click on a ghost arm shows that goal alone (rank ${clicked && clicked.rank})`);
    // A right-button click (a pan) selects nothing.
    await page.evaluate(() => { window.multigoalView.selectedGoal = null; });
    await page.mouse.click(gx, gy, { button: 'right' });
    check((await page.evaluate(() => window.multigoalView.selectedGoal)) === null,
          'a right-button click on a ghost arm selects nothing');
  }
  await page.evaluate(() => {
    const goals = document.getElementById('goals');
    goals.value = 'near';
    goals.dispatchEvent(new Event('change'));
    window.multigoalView.showArms(true);
  });
  await settle();
  await settle();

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

// In a browser without WebGL the page says so instead of showing an empty canvas.
const plain = await puppeteer.launch({
  executablePath: process.env.MULTIGOAL_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-webgl', '--disable-3d-apis', '--disable-gpu'],
});
try {
  const page = await plain.newPage();
  await page.goto(pathToFileURL(page_file).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.multigoalView && window.multigoalView.ready,
                             { timeout: 20000 });
  const shown = await page.evaluate(() => {
    const note = document.getElementById('no-webgl');
    return { webgl: window.multigoalView.webgl, text: note ? note.textContent : null,
             canvas: document.getElementById('view') !== null };
  });
  check(shown.webgl === false && shown.text !== null &&
        shown.text.startsWith('WebGL is not available in this browser') && !shown.canvas,
        `without WebGL the page says so (${shown.text})`);
} finally {
  await plain.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
