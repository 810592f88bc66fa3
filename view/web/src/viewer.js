// The page of `multigoal view`: draws what the C++ side computed (view/src/view_page.cpp) and
// holds no kinematics: every drawn arm is its links' frames, given per frame and per goal.
// The data is JSON in <script type="application/json" id="multigoal-data">, read with
// JSON.parse; nothing in it is ever evaluated or inserted as HTML.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const state = {
  ready: false,
  errors: [],
  framesDrawn: 0,
  firstFrameMs: null,
  time: 0,
  duration: 0,
  playing: false,
};
window.multigoalView = state;
window.addEventListener('error', (e) => state.errors.push(String(e.message)));
window.addEventListener('unhandledrejection', (e) => state.errors.push(String(e.reason)));

const PATH_COLOURS = [0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x17becf];

function el(tag, attributes = {}, text = null) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) node.setAttribute(k, v);
  if (text !== null) node.textContent = text;
  return node;
}

// A pose as the C++ side writes it: rotation row-major (9), then translation (3).
function setPose(object, p, offset = 0) {
  const m = new THREE.Matrix4();
  m.set(p[offset], p[offset + 1], p[offset + 2], p[offset + 9],
        p[offset + 3], p[offset + 4], p[offset + 5], p[offset + 10],
        p[offset + 6], p[offset + 7], p[offset + 8], p[offset + 11],
        0, 0, 0, 1);
  object.matrixAutoUpdate = false;
  object.matrix.copy(m);
  object.matrixWorldNeedsUpdate = true;
}

// FCL's shapes: centred on their frame, axes along z; three.js builds them along y. A mesh
// is in its frame as it is.
function geometryOf(shape) {
  const alongZ = (g) => g.rotateX(Math.PI / 2);
  switch (shape.type) {
    case 'box': return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'sphere': return new THREE.SphereGeometry(shape.radius, 20, 14);
    case 'cylinder': return alongZ(new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 20));
    case 'capsule': return alongZ(new THREE.CapsuleGeometry(shape.radius, shape.length, 6, 16));
    case 'cone': return alongZ(new THREE.ConeGeometry(shape.radius, shape.length, 20));
    case 'mesh': {
      // Its triangles as the page has them: vertices (x y z, flat) and three indices each.
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(shape.vertices, 3));
      g.setIndex(shape.triangles);
      g.computeVertexNormals();
      return g;
    }
    default: throw new Error('unknown shape ' + shape.type);
  }
}

// Without WebGL (disabled, or no GPU and no software fallback) the page says so where the
// picture would be, instead of showing an empty canvas; the controls stay, inert.
function showNoWebGL(canvas, error) {
  const note = el('div', { id: 'no-webgl', role: 'alert' },
                  'WebGL is not available in this browser, so the 3D view cannot be drawn. ' +
                  'Turn on hardware acceleration (or WebGL) in the browser\'s settings, or open ' +
                  'this page in another browser.');
  note.style.cssText = 'position: absolute; inset: 0 0 44px 0; display: flex; align-items: center; ' +
                       'justify-content: center; padding: 2em; font: 16px sans-serif; ' +
                       'text-align: center; background: #f4f4f0';
  canvas.replaceWith(note);
  state.webgl = false;
  state.webglError = String(error && error.message ? error.message : error);
  state.ready = true;
}

function main() {
  state.timings = { script: performance.now() };
  const data = JSON.parse(document.getElementById('multigoal-data').textContent);
  state.timings.parsed = performance.now();
  const canvas = document.getElementById('view');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    showNoWebGL(canvas, e);
    return;
  }
  state.webgl = true;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  state.timings.context = performance.now();
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f0);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
  camera.up.set(0, 0, 1);  // the robot's base frame: z up
  // Looking over the robot's shoulder at the scene: from the side of the base away from the
  // objects' centre, turned 40 degrees, so that the objects do not hide the arm.
  const centre = new THREE.Vector3();
  for (const o of data.objects) centre.add(new THREE.Vector3(o.pose[9], o.pose[10], o.pose[11]));
  if (data.objects.length) centre.divideScalar(data.objects.length);
  const away = new THREE.Vector2(-centre.x, -centre.y);
  if (away.length() < 1e-3) away.set(-1, -1);
  away.normalize().rotateAround(new THREE.Vector2(0, 0), 0.7);
  const target = new THREE.Vector3(centre.x / 2, centre.y / 2, 0.3);
  camera.position.set(target.x + 2.0 * away.x, target.y + 2.0 * away.y, 1.4);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(target);
  controls.update();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -1, 3);
  scene.add(sun);
  const grid = new THREE.GridHelper(2, 20, 0xb0b0a8, 0xd8d8d0);
  grid.rotateX(Math.PI / 2);
  scene.add(grid);

  const objectMaterial = new THREE.MeshLambertMaterial({ color: 0x9c8f7a });
  for (const o of data.objects) {
    const mesh = new THREE.Mesh(geometryOf(o.shape), objectMaterial);
    setPose(mesh, o.pose);
    scene.add(mesh);
  }

  // One arm: a group per link (1..6) holding that link's bodies; the base's bodies are fixed.
  const geometries = data.bodies.map((b) => geometryOf(b.shape));
  function makeArm(material) {
    const links = [];
    const arm = new THREE.Group();
    for (let l = 0; l <= 6; ++l) {
      const link = new THREE.Group();
      link.matrixAutoUpdate = false;
      links.push(link);
      arm.add(link);
    }
    data.bodies.forEach((b, i) => {
      const mesh = new THREE.Mesh(geometries[i], material);
      setPose(mesh, b.pose);
      links[b.link].add(mesh);
    });
    arm.userData.links = links;
    scene.add(arm);
    return arm;
  }
  function poseArm(arm, frames, offset) {
    // frames: the links 1..6, 12 numbers each.
    for (let l = 1; l <= 6; ++l) setPose(arm.userData.links[l], frames, offset + 12 * (l - 1));
  }

  // Goals: ghost arms coloured by rank, green (closest) to red (farthest), made when first
  // shown (a few hundred arms of ten bodies each would slow the first frame).
  const goalArms = data.goals.map(() => null);
  function goalArm(i) {
    if (goalArms[i] === null) {
      const g = data.goals[i];
      const hue = data.goals.length > 1 ? 0.33 * (1 - (g.rank - 1) / (data.goals.length - 1)) : 0.33;
      const material = new THREE.MeshLambertMaterial({
        color: new THREE.Color().setHSL(hue, 0.8, 0.5), transparent: true, opacity: 0.18,
        depthWrite: false });
      goalArms[i] = makeArm(material);
      goalArms[i].userData.goal = i;
      goalArms[i].userData.material = material;
      poseArm(goalArms[i], g.frames, 0);
    }
    return goalArms[i];
  }
  const reached = new Set(data.paths.map((p) => p.reached_goal).filter((i) => i >= 0));

  const paths = data.paths.map((p, i) => {
    const colour = PATH_COLOURS[i % PATH_COLOURS.length];
    const arm = makeArm(new THREE.MeshLambertMaterial({ color: colour }));
    const points = p.tcp.map((t) => new THREE.Vector3(t[0], t[1], t[2]));
    const trace = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                                 new THREE.LineBasicMaterial({ color: colour }));
    scene.add(trace);
    state.duration = Math.max(state.duration, p.times[p.times.length - 1]);
    return { data: p, arm, colour };
  });

  // The panel: each path's figures, warnings, and the joint values under the slider.
  const panel = document.getElementById('panel');
  panel.append(el('h1', {}, data.title));
  for (const w of data.warnings) panel.append(el('p', { class: 'warning' }, w));
  const jointCells = [];
  paths.forEach((p) => {
    const box = el('div', { class: 'path' });
    const swatch = el('span', { class: 'swatch' });
    swatch.style.background = '#' + p.colour.toString(16).padStart(6, '0');
    const head = el('h2');
    head.append(swatch, document.createTextNode(p.data.label));
    box.append(head);
    const table = el('table');
    for (const [k, v] of p.data.figures) {
      const row = el('tr');
      row.append(el('th', {}, k), el('td', {}, v));
      table.append(row);
    }
    const q = el('tr');
    q.append(el('th', {}, 'q (rad)'));
    const cell = el('td', { class: 'joints' });
    q.append(cell);
    table.append(q);
    jointCells.push(cell);
    box.append(table);
    panel.append(box);
  });

  const slider = document.getElementById('slider');
  const clock = document.getElementById('clock');
  const play = document.getElementById('play');
  const speed = document.getElementById('speed');
  const goalsShown = document.getElementById('goals');

  function frameAt(p, t) {
    const times = p.data.times;
    let lo = 0, hi = times.length - 1;
    if (t >= times[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }

  // One goal alone ('one'): the goal of the rank asked, drawn less faint, its figures in the
  // panel. data.goals is in rank order, so the rank's goal is found by its field, not its place.
  const goalRank = document.getElementById('goal-rank');
  goalRank.max = String(data.goals.length ? data.goals[data.goals.length - 1].rank : 1);
  const goalBox = el('div', { class: 'path', id: 'goal-info' });
  panel.append(goalBox);
  state.selectedGoal = null;
  function showGoals() {
    const mode = goalsShown.value;
    const rank = Number(goalRank.value);
    let selected = null;
    data.goals.forEach((g, i) => {
      const one = mode === 'one' && g.rank === rank;
      if (one) selected = i;
      const shown = mode === 'all' || one ||
                    (mode !== 'none' && mode !== 'one' && (reached.has(i) || g.rank <= 8));
      if (shown) {
        goalArm(i).visible = true;
        goalArm(i).userData.material.opacity = one ? 0.45 : 0.18;
      } else if (goalArms[i] !== null) {
        goalArms[i].visible = false;
      }
    });
    goalBox.replaceChildren();
    state.selectedGoal = selected === null ? null : {
      index: selected, rank: data.goals[selected].rank, branch: data.goals[selected].branch,
      equivalent: data.goals[selected].equivalent };
    if (selected !== null) {
      const g = data.goals[selected];
      goalBox.append(el('h2', {}, `goal of rank ${g.rank}` + (reached.has(selected) ? ' (reached)' : '')));
      const table = el('table');
      for (const [k, v] of [['IK branch', String(g.branch)], ['equivalent', String(g.equivalent)],
                            ['q (rad)', g.q.map((x) => x.toFixed(2)).join(' ')]]) {
        const row = el('tr');
        row.append(el('th', {}, k), el('td', { class: k === 'q (rad)' ? 'joints' : '' }, v));
        table.append(row);
      }
      goalBox.append(table);
    } else if (mode === 'one') {
      goalBox.append(el('p', { class: 'warning' }, goalRank.value === ''
        ? 'type a rank, or click a ghost arm' : `no goal of rank ${goalRank.value} on this page`));
    }
  }
  // Shows the goal of rank `rank` alone.
  state.selectGoal = (rank) => {
    goalsShown.value = 'one';
    goalRank.value = String(rank);
    showGoals();
  };
  state.visibleGoals = () => goalArms.filter((a) => a !== null && a.visible).length;

  // A click (the main button pressed and released without a drag, one pointer only) on a
  // ghost arm shows that goal alone; what is nearer the eye (a scene object, a path's arm)
  // takes the click.
  const raycaster = new THREE.Raycaster();
  const pointers = new Map();  // pointerId -> where it went down
  let click = null;
  canvas.addEventListener('pointerdown', (e) => {
    pointers.set(e.pointerId, [e.clientX, e.clientY]);
    click = pointers.size === 1 && e.button === 0 ? e.pointerId : null;
  });
  canvas.addEventListener('pointercancel', (e) => { pointers.delete(e.pointerId); click = null; });
  canvas.addEventListener('pointerup', (e) => {
    const down = pointers.get(e.pointerId);
    pointers.delete(e.pointerId);
    if (click !== e.pointerId || !down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    click = null;
    const box = canvas.getBoundingClientRect();
    raycaster.setFromCamera(new THREE.Vector2((e.clientX - box.left) / box.width * 2 - 1,
                                              1 - (e.clientY - box.top) / box.height * 2), camera);
    const shown = (o) => { for (; o; o = o.parent) if (!o.visible) return false; return true; };
    const hit = raycaster.intersectObjects(scene.children, true)
      .find((h) => h.object.isMesh && shown(h.object));
    let arm = hit ? hit.object : null;
    while (arm && arm.userData.goal === undefined) arm = arm.parent;
    if (arm) state.selectGoal(data.goals[arm.userData.goal].rank);
  });

  function setTime(t) {
    state.time = Math.min(Math.max(t, 0), state.duration);
    state.q = paths.map((p) => {
      const k = frameAt(p, state.time);
      poseArm(p.arm, p.data.frames[k], 0);
      return p.data.q[k];
    });
    state.q.forEach((q, i) => { jointCells[i].textContent = q.map((v) => v.toFixed(2)).join(' '); });
    slider.value = String(state.duration > 0 ? Math.round(1000 * state.time / state.duration) : 0);
    clock.textContent = state.time.toFixed(2) + ' / ' + state.duration.toFixed(2) + ' s';
  }
  state.setTime = setTime;
  state.play = () => { state.playing = true; play.textContent = 'Pause'; };
  state.pause = () => { state.playing = false; play.textContent = 'Play'; };
  play.addEventListener('click', () => (state.playing ? state.pause() : state.play()));
  slider.addEventListener('input', () => { state.pause(); setTime(state.duration * slider.value / 1000); });
  goalsShown.addEventListener('change', showGoals);
  goalRank.addEventListener('input', () => { goalsShown.value = 'one'; showGoals(); });

  // For the browser test: the canvas as RGBA (drawn at its own size), and where a point lands.
  // The canvas as RGBA, or the part of it from (x, y), w by h pixels.
  state.pixels = (x = 0, y = 0, w = canvas.width, h = canvas.height) => {
    const c = document.createElement('canvas');
    c.width = canvas.width;
    c.height = canvas.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    return { width: w, height: h, data: Array.from(ctx.getImageData(x, y, w, h).data) };
  };
  // Every arm shown or hidden, or only path `only`'s.
  state.showArms = (visible, only = null) => {
    paths.forEach((p, i) => {
      if (only !== null && only !== i) return;
      p.arm.visible = visible;
      for (const group of p.arm.userData.links) group.visible = true;
    });
    if (only !== null) return;
    if (visible) showGoals(); else for (const a of goalArms) if (a !== null) a.visible = false;
  };
  // Only link `link` (0..6) of path i drawn, no other arm; showArms(true) draws them all again.
  state.showOnlyLink = (i, link) => {
    state.showArms(false);
    paths[i].arm.visible = true;
    paths[i].arm.userData.links.forEach((group, l) => { group.visible = l === link; });
  };
  // Where path i's link frames 1..6 are now (their origins), as the C++ side computed them.
  state.linkOrigins = (i) => {
    const f = paths[i].data.frames[frameAt(paths[i], state.time)];
    return [0, 1, 2, 3, 4, 5].map((l) => [f[12 * l + 9], f[12 * l + 10], f[12 * l + 11]]);
  };
  state.project = (p) => {
    const v = new THREE.Vector3(p[0], p[1], p[2]).project(camera);
    return [(v.x + 1) / 2 * canvas.width, (1 - v.y) / 2 * canvas.height];
  };

  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) ||
        canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
  }

  let last = performance.now();
  function frame(now) {
    if (state.playing) {
      let t = state.time + (now - last) / 1000 * Number(speed.value);
      if (t > state.duration) t = 0;
      setTime(t);
    }
    last = now;
    resize();
    controls.update();
    renderer.render(scene, camera);
    state.framesDrawn += 1;
    requestAnimationFrame(frame);
  }
  showGoals();
  setTime(0);
  resize();
  state.timings.built = performance.now();
  renderer.render(scene, camera);
  state.framesDrawn = 1;
  state.firstFrameMs = performance.now();  // since the page's navigation began
  state.ready = true;
  requestAnimationFrame(frame);
}

try {
  main();
} catch (e) {
  state.errors.push(String(e && e.stack ? e.stack : e));
  throw e;
}
