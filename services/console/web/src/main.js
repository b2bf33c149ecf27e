// fathom console: the operator station page. three.js scene of the operator's virtual copy
// (arm, valve, task frames, model states), the robot's delayed state as a ghost, a transform
// gizmo / keys / gamepad / WebXR controller driving the tool; everything goes to the console
// service over one WebSocket, which validates it (this page is not trusted).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1); // the ROV frame: x forward, z up

const $ = (id) => document.getElementById(id);
const view = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: false, powerPreference: 'high-performance' });
renderer.setPixelRatio(1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x0b1622);
scene.add(new THREE.HemisphereLight(0xcfe6ff, 0x20303f, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(1.2, -1.0, 2.0);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(50, 1, 0.02, 20);
const orbit = new OrbitControls(camera, renderer.domElement);
const gizmo = new TransformControls(camera, renderer.domElement);
gizmo.setSize(0.9);
gizmo.setSpace('world');
scene.add(gizmo.getHelper());
gizmo.addEventListener('dragging-changed', (e) => { orbit.enabled = !e.value; });

const tool = new THREE.Object3D(); // the pose the person drives
tool.add(new THREE.AxesHelper(0.08));
scene.add(tool);
gizmo.attach(tool);

const VIEWS = {
  persp: { pos: [0.15, -1.35, 0.55], at: [1.25, 0.0, -0.25] },
  top: { pos: [1.3, -0.001, 1.6], at: [1.3, 0.0, -0.2] },
  side: { pos: [1.25, -1.7, -0.2], at: [1.25, 0.0, -0.2] },
  front: { pos: [-0.2, 0.0, -0.15], at: [1.5, 0.0, -0.2] },
};
function setView(name) {
  const v = VIEWS[name];
  camera.position.set(...v.pos);
  orbit.target.set(...v.at);
  camera.lookAt(orbit.target);
  orbit.update();
  for (const k of Object.keys(VIEWS)) $('v-' + k).classList.toggle('on', k === name);
}

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = w + 'px';
  renderer.domElement.style.height = h + 'px';
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);

// ---------------------------------------------------------------- scene from the service
const mjQuat = (q) => new THREE.Quaternion(q[1], q[2], q[3], q[0]); // MuJoCo w x y z -> three x y z w
const bodies = {}, ghost = {};
let ellipsoidGroup = null, valvePose = null, valveAxis = new THREE.Vector3(0, 0, 1);
const GHOST_BODIES = new Set(['arm_base', 'link1', 'link2', 'link3', 'link4', 'link5', 'link6']);
const ghostMaterial = new THREE.MeshLambertMaterial({ color: 0x6fd6ff, transparent: true, opacity: 0.35, depthWrite: false });

function geomMesh(g, material) {
  let geo;
  const s = g.size;
  if (g.type === 'box') geo = new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
  else if (g.type === 'sphere') geo = new THREE.SphereGeometry(s[0], 16, 12);
  else if (g.type === 'capsule') geo = new THREE.CapsuleGeometry(s[0], 2 * s[1], 4, 12).rotateX(Math.PI / 2);
  else geo = new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 16).rotateX(Math.PI / 2);
  const mesh = new THREE.Mesh(geo, material);
  mesh.position.set(...g.pos);
  mesh.quaternion.copy(mjQuat(g.quat));
  return mesh;
}

function setPose(obj, p) { obj.position.set(p[0], p[1], p[2]); obj.quaternion.copy(mjQuat(p.slice(3))); }

function buildScene(msg) {
  for (const g of msg.geometry) {
    if (!bodies[g.body]) { bodies[g.body] = new THREE.Group(); scene.add(bodies[g.body]); }
    const c = g.rgba;
    const mat = new THREE.MeshLambertMaterial({ color: new THREE.Color(c[0], c[1], c[2]), transparent: c[3] < 1, opacity: c[3] });
    bodies[g.body].add(geomMesh(g, mat));
    if (GHOST_BODIES.has(g.body)) {
      if (!ghost[g.body]) { ghost[g.body] = new THREE.Group(); ghost[g.body].visible = false; scene.add(ghost[g.body]); }
      ghost[g.body].add(geomMesh(g, ghostMaterial));
    }
  }
  bodies.rov.children.forEach((m) => { // the hull as edges: a big transparent box costs a full-screen blend
    m.visible = false;
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(m.geometry), new THREE.LineBasicMaterial({ color: 0x8a8a3a }));
    edges.position.copy(m.position); edges.quaternion.copy(m.quaternion);
    bodies.rov.add(edges);
  });
  for (const [name, p] of Object.entries(msg.bodies)) if (bodies[name]) setPose(bodies[name], p);
  for (const [name, p] of Object.entries(msg.frames)) { // the task frames
    const f = new THREE.AxesHelper(0.15);
    setPose(f, p);
    scene.add(f);
  }
  valvePose = msg.valve;
  valveAxis = new THREE.Vector3(0, 0, 1).applyQuaternion(mjQuat(valvePose.slice(3)));
  ellipsoidGroup = new THREE.Group();
  // 2-sigma, drawn over the arm: the states lie along the approach, inside the gripper's path
  const ellMat = new THREE.MeshLambertMaterial({ color: 0xd070ff, transparent: true, opacity: 0.35, depthWrite: false, depthTest: false });
  const unit = new THREE.SphereGeometry(1, 20, 14);
  for (const e of msg.ellipsoids) {
    const m = new THREE.Mesh(unit, ellMat);
    const a = e.axes; // rows: the principal axes
    const basis = new THREE.Matrix4().makeBasis(new THREE.Vector3(...a[0]), new THREE.Vector3(...a[1]), new THREE.Vector3(...a[2]));
    m.quaternion.setFromRotationMatrix(basis);
    m.scale.set(...e.radii.map((r) => 2 * r));
    m.renderOrder = 10;
    m.position.set(...e.centre);
    ellipsoidGroup.add(m);
  }
  scene.add(ellipsoidGroup);
  const w = msg.workspace; // the box the tool is clamped to
  scene.add(new THREE.Box3Helper(new THREE.Box3(new THREE.Vector3(...w.lo), new THREE.Vector3(...w.hi)), 0x35506b));
  scene.add(new THREE.GridHelper(3, 30, 0x2a4258, 0x1a2c3d).rotateX(Math.PI / 2).translateY(-0.75));
  setPose(tool, msg.pose);
  hbars(msg.frame_names || ['base', 'valve']);
  if (msg.demos) { // recording demonstrations: record / stop instead of the link's controls
    $('demos').style.display = 'block';
    $('b-record').onclick = () => send({ type: 'button', name: 'record' });
    $('b-stop').onclick = () => send({ type: 'button', name: 'stop' });
  }
  built = true;
}

// ---------------------------------------------------------------- the connection
let ws = null, built = false, lastInputTs = 0, lastLocalInput = -1e9, dragging = false;
const latest = { view: null, sent: 0 };
function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.binaryType = 'blob';
  ws.onopen = () => { $('conn').textContent = 'connected'; };
  ws.onclose = () => { $('conn').textContent = 'disconnected: retrying'; setTimeout(connect, 1000); };
  ws.onmessage = (ev) => {
    if (typeof ev.data !== 'string') { showVideo(ev.data); return; }
    const msg = JSON.parse(ev.data);
    if (msg.type === 'scene' && !built) buildScene(msg);
    else if (msg.type === 'reload') location.reload(); // a new scene (the next demonstration's valve)
    else if (msg.type === 'view') onView(msg);
    else if (msg.type === 'role') onRole(msg);
  };
}
// one page drives: the others are viewers (the console refuses what they send to drive)
let role = 'viewer';
function onRole(msg) {
  role = msg.role;
  $('role').textContent = role === 'control' ? 'in control' : `viewer${msg.free ? ': no page is in control' : ''}`;
  $('role').className = role;
  $('b-take').style.display = role === 'control' ? 'none' : 'inline-block';
  $('b-hand').style.display = role === 'control' && msg.pages > 1 ? 'inline-block' : 'none';
  gizmo.enabled = role === 'control';
}
function send(obj) { if (ws && ws.readyState === 1) { ws.send(JSON.stringify(obj)); latest.sent++; } }
function nowEpochMs() { return performance.timeOrigin + performance.now(); }

function sendPose(ts) {
  if (role !== 'control') return; // a viewer's tool follows the page in control
  const p = tool.position, q = tool.quaternion;
  send({ type: 'pose', pose: [p.x, p.y, p.z, q.w, q.x, q.y, q.z], t: ts, s: nowEpochMs() });
  lastLocalInput = performance.now();
}

// input event time: pointer events that drive the gizmo, keys, gamepad polls
renderer.domElement.addEventListener('pointermove', (e) => { lastInputTs = performance.timeOrigin + e.timeStamp; }, { capture: true });
renderer.domElement.addEventListener('pointerdown', (e) => { lastInputTs = performance.timeOrigin + e.timeStamp; }, { capture: true });
gizmo.addEventListener('objectChange', () => sendPose(lastInputTs || nowEpochMs()));
// Chromium hands pointermove to the page once per animation frame; pointerrawupdate comes as
// the input arrives (secure contexts, which 127.0.0.1 is): while dragging, move the gizmo on it
// so the pose leaves for the console without waiting for the next frame
const inputCounts = { pointermove: 0, pointerrawupdate: 0 };
renderer.domElement.addEventListener('pointermove', () => { inputCounts.pointermove++; });
renderer.domElement.addEventListener('pointerrawupdate', (e) => {
  inputCounts.pointerrawupdate++;
  if (!gizmo.dragging) return;
  lastInputTs = performance.timeOrigin + e.timeStamp;
  gizmo.pointerMove(gizmo._getPointer(e));
});
gizmo.addEventListener('dragging-changed', (e) => { dragging = e.value; });

// ---------------------------------------------------------------- keyboard nudges
const turnAbout = (axis, rad) => { tool.quaternion.premultiply(new THREE.Quaternion().setFromAxisAngle(axis, rad)); };
window.addEventListener('keydown', (e) => {
  if (role !== 'control') return;
  const step = e.shiftKey ? 0.001 : 0.005, turn = (e.shiftKey ? 0.5 : 3) * Math.PI / 180;
  const k = e.key.toLowerCase();
  const moves = { arrowup: [step, 0, 0], w: [step, 0, 0], arrowdown: [-step, 0, 0], s: [-step, 0, 0],
    arrowleft: [0, step, 0], a: [0, step, 0], arrowright: [0, -step, 0], d: [0, -step, 0], r: [0, 0, step], f: [0, 0, -step] };
  if (moves[k]) tool.position.add(new THREE.Vector3(...moves[k]));
  else if (k === 'q') turnAbout(valveAxis, turn);
  else if (k === 'e') turnAbout(valveAxis, -turn);
  else return;
  e.preventDefault();
  sendPose(performance.timeOrigin + e.timeStamp);
});

// ---------------------------------------------------------------- gamepad (where offered)
let gamepadSeen = false;
function pollGamepad(dt) {
  const pads = navigator.getGamepads ? navigator.getGamepads() : [];
  const pad = pads && Array.from(pads).find((p) => p && p.connected);
  if (!pad) return;
  gamepadSeen = true;
  const dead = (v) => (Math.abs(v) < 0.12 ? 0 : v);
  const ax = pad.axes, v = 0.15 * dt; // m per frame at full stick
  const dx = -dead(ax[1] || 0) * v, dy = -dead(ax[0] || 0) * v, dz = -dead(ax[3] || 0) * v;
  const tr = ((pad.buttons[4]?.value || 0) - (pad.buttons[5]?.value || 0)) * 0.8 * dt;
  if (dx || dy || dz || tr) {
    tool.position.add(new THREE.Vector3(dx, dy, dz));
    if (tr) turnAbout(valveAxis, tr);
    sendPose(nowEpochMs());
  }
}

// ---------------------------------------------------------------- WebXR (where offered)
let xrController = null, xrGrab = null;
async function setupXR() {
  const info = $('xrinfo');
  if (!navigator.xr || !navigator.xr.isSessionSupported) { info.textContent = 'WebXR is not offered by this browser.'; return; }
  let ok = false;
  try { ok = await navigator.xr.isSessionSupported('immersive-vr'); } catch (e) { ok = false; }
  if (!ok) { info.textContent = 'No VR headset offered: WebXR is off.'; return; }
  renderer.xr.enabled = true;
  const b = document.createElement('button');
  b.textContent = 'enter VR';
  b.onclick = async () => {
    const session = await navigator.xr.requestSession('immersive-vr', { optionalFeatures: ['local-floor'] });
    renderer.xr.setSession(session);
  };
  $('xrslot').appendChild(b);
  xrController = renderer.xr.getController(0);
  scene.add(xrController);
  // while the trigger is held the tool follows the controller, keeping the offset at the grab
  xrController.addEventListener('selectstart', () => {
    xrGrab = new THREE.Matrix4().copy(xrController.matrixWorld).invert().multiply(tool.matrixWorld);
  });
  xrController.addEventListener('selectend', () => { xrGrab = null; });
  info.textContent = 'VR: hold the controller trigger to carry the tool.';
}
function followXR() {
  if (!xrController || !xrGrab) return;
  const m = new THREE.Matrix4().multiplyMatrices(xrController.matrixWorld, xrGrab);
  m.decompose(tool.position, tool.quaternion, new THREE.Vector3());
  sendPose(nowEpochMs());
}

// ---------------------------------------------------------------- what comes back
let hbarEls = [];
function hbars(names) {
  const box = $('hbars');
  box.innerHTML = '';
  hbarEls = names.map((n) => {
    const row = document.createElement('div');
    row.innerHTML = `<div class="bar"><span>${n} (you)</span><div class="track"><div class="fill"></div></div><em>-</em></div>` +
      `<div class="bar"><span>${n} (robot)</span><div class="track"><div class="fill engine"></div></div><em>-</em></div>`;
    box.appendChild(row);
    const fills = row.querySelectorAll('.fill'), ems = row.querySelectorAll('em');
    return { fills, ems };
  });
}
function setBar(i, which, v) {
  const el = hbarEls[i];
  if (!el) return;
  const ok = typeof v === 'number' && isFinite(v);
  el.fills[which].style.width = ok ? `${Math.max(0, Math.min(1, v)) * 100}%` : '0';
  el.ems[which].textContent = ok ? v.toFixed(2) : '-';
}

function onView(msg) {
  latest.view = msg;
  if (!built) return;
  for (const [name, p] of Object.entries(msg.bodies || {})) if (bodies[name] && name !== 'rov') setPose(bodies[name], p);
  const showGhost = $('t-ghost').checked && msg.ghost_bodies;
  for (const [name, g] of Object.entries(ghost)) {
    g.visible = !!showGhost;
    if (showGhost && msg.ghost_bodies[name]) setPose(g, msg.ghost_bodies[name]);
  }
  // the held pose: snap the tool to it when the person is not moving it (a clamp moved it,
  // or another page drives)
  if (role !== 'control' || (!dragging && performance.now() - lastLocalInput > 400)) {
    const p = msg.pose;
    if (Math.hypot(p[0] - tool.position.x, p[1] - tool.position.y, p[2] - tool.position.z) > 5e-4) setPose(tool, p);
  }
  const e = msg.engine;
  const mode = e ? e.mode : '-';
  $('mode').textContent = mode;
  $('mode').className = mode;
  $('why').textContent = e ? e.why : 'waiting for the engine\'s status (it comes down the link)';
  showReach(e);
  (msg.h || []).forEach((v, i) => setBar(i, 0, v));
  hbarEls.forEach((_, i) => setBar(i, 1, e && e.h ? e.h[i] : undefined));
  const l = msg.link;
  $('linkstate').textContent = `${l.state}${e && e.link_health ? ` (engine sees ${e.link_health})` : ''}`;
  $('up').textContent = `${l.up_kbit_s.toFixed(1)} kbit/s`;
  $('down').textContent = `${l.down_kbit_s.toFixed(1)} kbit/s`;
  $('ghostage').textContent = msg.ghost ? `${msg.ghost.age_s.toFixed(1)} s${msg.ghost.grasped ? ', grasped' : ''}, valve ${(msg.ghost.valve_angle * 180 / Math.PI).toFixed(0)}°` : '-';
  const c = msg.console;
  $('pub').textContent = `${c.states} states, ${c.publish_hz.toFixed(1)} Hz${msg.streaming ? '' : ' (stopped: no page input)'}`;
  $('lat').textContent = c.latency_ms_median == null ? '-' : `${c.latency_ms_median.toFixed(1)} ms median, ${c.latency_ms_p95.toFixed(1)} p95`;
  $('toolpos').textContent = msg.pose.slice(0, 3).map((v) => v.toFixed(3)).join(', ');
  $('notice').textContent = c.notice || '';
  $('b-mixed').classList.toggle('on', !msg.direct);
  $('b-direct').classList.toggle('on', !!msg.direct);
}

let videoUrl = null;
function showVideo(blob) {
  const img = $('video');
  if (videoUrl) URL.revokeObjectURL(videoUrl);
  videoUrl = URL.createObjectURL(blob);
  img.src = videoUrl;
  img.style.display = 'block';
  $('novideo').style.display = 'none';
}

// the key pose the arm cannot reach (the engine's own account, robot base frame -> world
// by the console), drawn while the engine says unreachable
let reachMarker = null;
function showReach(e) {
  const pose = e && e.reach === 'unreachable' ? e.reach_pose_world : null;
  if (!pose) { if (reachMarker) reachMarker.visible = false; $('reach').textContent = e && e.reach && e.reach !== 'unknown' ? e.reach : ''; return; }
  if (!reachMarker) {
    reachMarker = new THREE.Group();
    reachMarker.add(new THREE.Mesh(new THREE.SphereGeometry(0.03, 16, 10),
      new THREE.MeshBasicMaterial({ color: 0xff3b30, transparent: true, opacity: 0.6, depthTest: false })));
    reachMarker.add(new THREE.AxesHelper(0.12));
    reachMarker.renderOrder = 20;
    scene.add(reachMarker);
  }
  setPose(reachMarker, pose);
  reachMarker.visible = true;
  const miss = typeof e.reach_miss_m === 'number' ? ` by ${(e.reach_miss_m * 1000).toFixed(0)} mm` : '';
  $('reach').textContent = `unreachable${miss}: the red marker is the key pose the arm cannot reach`;
}

// ---------------------------------------------------------------- buttons
$('b-take').onclick = () => send({ type: 'control', op: 'take' });
$('b-hand').onclick = () => send({ type: 'control', op: 'hand' });
for (const name of ['mixed', 'direct', 'autonomous', 'abort']) $('b-' + name).onclick = () => send({ type: 'button', name });
$('b-cut').onclick = () => send({ type: 'link', op: 'cut' });
$('b-restore').onclick = () => send({ type: 'link', op: 'restore' });
$('g-translate').onclick = () => { gizmo.setMode('translate'); gizmo.setSpace('world'); $('g-translate').classList.add('on'); $('g-rotate').classList.remove('on'); };
$('g-rotate').onclick = () => { gizmo.setMode('rotate'); gizmo.setSpace('local'); $('g-rotate').classList.add('on'); $('g-translate').classList.remove('on'); };
for (const k of Object.keys(VIEWS)) $('v-' + k).onclick = () => setView(k);
$('t-ell').onchange = () => { if (ellipsoidGroup) ellipsoidGroup.visible = $('t-ell').checked; };

// ---------------------------------------------------------------- the loop
let renderMs = 0, frames = 0, fpsT0 = performance.now(), fps = 0, lastT = performance.now(), lastHb = 0;
function frame(t) {
  const dt = Math.min(0.1, (t - lastT) / 1000);
  lastT = t;
  pollGamepad(dt);
  followXR();
  const r0 = performance.now();
  renderer.render(scene, camera);
  renderMs = 0.95 * renderMs + 0.05 * (performance.now() - r0);
  frames++;
  if (t - fpsT0 >= 1000) {
    fps = (frames * 1000) / (t - fpsT0); frames = 0; fpsT0 = t;
    adaptScale();
    $('fps').textContent = `${fps.toFixed(0)} (render scale ${renderScale.toFixed(2)})`;
  }
  if (t - lastHb >= 100) { lastHb = t; send({ type: 'hb', fps }); }
}

// dynamic resolution: software WebGL (no GPU) fills pixels on the CPU, so below 50 fps the
// drawing buffer shrinks (CSS scales it up), and grows back when there is headroom
let renderScale = 1.0, slowSeconds = 0, fastSeconds = 0;
function adaptScale() {
  if (renderer.xr.isPresenting) return;
  slowSeconds = fps < 52 ? slowSeconds + 1 : 0;
  fastSeconds = fps > 58 ? fastSeconds + 1 : 0;
  let s = renderScale;
  if (slowSeconds >= 2 && s > 0.4) { s = Math.max(0.4, s * 0.8); slowSeconds = 0; }
  else if (fastSeconds >= 5 && s < 1.0) { s = Math.min(1.0, s * 1.15); fastSeconds = 0; }
  if (s !== renderScale) { renderScale = s; renderer.setPixelRatio(s); resize(); }
}

// a recorded person's input, replayed as the page's own input (benchmarks): each sample goes
// when its time comes, as a pointer event would, at the browser's 60 Hz input cadence
const replay = { running: false, sent: 0 };
function startReplay(times, poses) {
  if (!Array.isArray(times) || !Array.isArray(poses) || times.length !== poses.length) return false;
  const t0 = performance.now();
  let i = 0;
  replay.running = true; replay.sent = 0;
  const tick = setInterval(() => {
    const el = (performance.now() - t0) / 1000;
    let due = -1;
    while (i < times.length && times[i] <= el) due = i++;
    if (due >= 0) { setPose(tool, poses[due]); sendPose(nowEpochMs()); replay.sent++; }
    if (i >= times.length) { clearInterval(tick); replay.running = false; }
  }, 1000 / 60);
  return true;
}

// read-only hooks for tests and scripts: where things are on screen, what the page shows
window.fathomConsole = {
  replay: startReplay,
  get replaying() { return replay.running; },
  get replayed() { return replay.sent; },
  toScreen(x, y, z) {
    const v = new THREE.Vector3(x, y, z).project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height];
  },
  tool() { const p = tool.position, q = tool.quaternion; return [p.x, p.y, p.z, q.w, q.x, q.y, q.z]; },
  get view() { return latest.view; },
  get fps() { return fps; },
  get renderScale() { return renderScale; },
  get renderStats() { return { ms: renderMs, calls: renderer.info.render.calls, triangles: renderer.info.render.triangles }; },
  get inputCounts() { return inputCounts; },
  debug: { scene, renderer, gizmo },
  get built() { return built; },
  get role() { return role; },
  get reachShown() { return !!(reachMarker && reachMarker.visible); },
  get gamepad() { return gamepadSeen; },
  get xr() { return !!renderer.xr.enabled; },
};

resize();
setView('persp');
connect();
setupXR();
renderer.setAnimationLoop(frame);
