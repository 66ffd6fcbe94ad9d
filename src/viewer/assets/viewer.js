// graspd's viewer: drop a cloud (or open ?experience=ID), call the API, draw what it answered.
// `document.body.dataset.state` is 'idle', 'loading', 'shown' or 'error' (the browser test
// waits on it); `window.graspdViewer` exposes the render timings and an orbit benchmark.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/OrbitControls.js';
import { call, contentTypeOf } from './api.js';
import { readCloud } from './cloud_file.js';
import { answerLayers, bounds, experienceLayers, COLOURS } from './layers.js';
import { nearest, nextPage, showPage } from './experience_table.js';

const $ = (id) => document.getElementById(id);
const statusLine = $('status');

function setStatus(text, isError = false) {
  statusLine.textContent = text;
  statusLine.classList.toggle('error', isError);
  if (isError) document.body.dataset.state = 'error';
}

// ---- three.js stage ----
const canvas = $('canvas');
let renderer;
try {
  // No MSAA: on a software renderer (SwiftShader) it multiplies the cost of every frame.
  renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
} catch (err) {
  setStatus(`this browser cannot draw WebGL: ${err.message}`, true);
  throw err;
}
renderer.setPixelRatio(1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x20262d);
const camera = new THREE.PerspectiveCamera(45, 1, 0.001, 100);
camera.up.set(0, 0, 1);
scene.add(camera);
// No lights: every solid is unlit with its light baked in (baked_shading.js).
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;

// The materials the layers use, compiled once when the page opens (not when an answer
// arrives): on a software renderer a shader program takes tens of milliseconds to build.
function compileMaterials() {
  const warm = new THREE.Scene();
  const triangle = () => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute([1, 1, 1, 1, 1, 1, 1, 1, 1], 3));
    return g;
  };
  warm.add(new THREE.Points(triangle(), new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true })));
  warm.add(new THREE.Mesh(triangle(), new THREE.MeshBasicMaterial({ vertexColors: true })));
  warm.add(new THREE.Mesh(triangle(), new THREE.MeshBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.6, depthWrite: false })));
  warm.add(new THREE.Mesh(triangle(), new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.3, side: THREE.DoubleSide, depthWrite: false })));
  warm.add(new THREE.LineSegments(triangle(), new THREE.LineBasicMaterial({ vertexColors: true })));
  warm.add(new THREE.GridHelper(1, 2));
  renderer.compile(warm, camera);
  warm.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
}
compileMaterials();

let frameRequested = false;
function render() {
  frameRequested = false;
  renderer.render(scene, camera);
}
function requestRender() {
  if (!frameRequested) { frameRequested = true; requestAnimationFrame(render); }
}
controls.addEventListener('change', requestRender);

// While the camera moves the canvas is drawn at ORBIT_PIXEL_RATIO (a quarter of the pixels)
// and the points layer draws every ORBIT_POINT_STRIDE-th point; SETTLE_MS after the last move
// the full picture is drawn again (docs/method.md, *Viewer speed budget*). The stage says so meanwhile.
const ORBIT_PIXEL_RATIO = 0.5;
const SETTLE_MS = 200;
let moving = false;
let settleTimer = null;
let activeLayers = [];
function setMoving(on) {
  if (on === moving) return;
  moving = on;
  renderer.setPixelRatio(on ? ORBIT_PIXEL_RATIO : 1);
  const stageBox = $('stage');
  if (stageBox.clientWidth && stageBox.clientHeight) renderer.setSize(stageBox.clientWidth, stageBox.clientHeight, false);
  for (const layer of activeLayers) if (layer.motion) layer.motion(on);
  $('motion-note').hidden = !on;
  requestRender();
}
controls.addEventListener('start', () => { clearTimeout(settleTimer); setMoving(true); });
controls.addEventListener('end', () => {
  clearTimeout(settleTimer);
  settleTimer = setTimeout(() => setMoving(false), SETTLE_MS);
});

function resize() {
  const stage = $('stage');
  const w = stage.clientWidth, h = stage.clientHeight;
  if (!w || !h) return;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  requestRender();
}
new ResizeObserver(resize).observe($('stage'));

function frame(extent, up) {
  camera.up.copy(up);
  const r = extent.radius;
  const view = new THREE.Vector3(1, -1.4, 0.9).normalize();
  if (Math.abs(view.dot(up)) > 0.95) view.set(1, 0, 0);
  const towards = view.clone().addScaledVector(up, 0.6 - view.dot(up)).normalize();
  camera.position.copy(extent.centre).addScaledVector(towards, r * 2.8);
  camera.near = r / 100;
  camera.far = r * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(extent.centre);
  controls.update();
}

// ---- layers and their switches ----
const shown = { points: true, mesh: true, parts: false, plane: true, contacts: true, hand: true, axes: true, scale: true };
let layerRoot = new THREE.Group();
scene.add(layerRoot);

function showLayers(layers) {
  activeLayers = layers;
  scene.remove(layerRoot);
  layerRoot.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
  layerRoot = new THREE.Group();
  const box = $('layers');
  box.replaceChildren();
  for (const layer of layers) {
    const on = shown[layer.name] !== false;
    setVisible(layer, on);
    if (moving && layer.motion) layer.motion(true);
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.id = `layer-${layer.name}`;
    input.checked = on;
    input.addEventListener('change', () => {
      shown[layer.name] = input.checked;
      setVisible(layer, input.checked);
      if (layer.name === 'parts' && input.checked) toggle(layers, 'mesh', false);
      if (layer.name === 'mesh' && input.checked) toggle(layers, 'parts', false);
      requestRender();
    });
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = `#${new THREE.Color(layer.swatch ?? 0xffffff).getHexString()}`;
    label.append(input, swatch, layer.label);
    box.appendChild(label);
  }
  scene.add(layerRoot);
}

/** Shows or hides `layer`, building it first if it was left to be built when shown. */
function setVisible(layer, on) {
  if (!layer.group && on) layer.group = layer.build();
  if (!layer.group) return;
  layer.group.visible = on;
  if (layer.group.parent !== layerRoot) layerRoot.add(layer.group);
}

function toggle(layers, name, on) {
  const layer = layers.find((l) => l.name === name);
  if (!layer) return;
  shown[name] = on;
  setVisible(layer, on);
  $(`layer-${name}`).checked = on;
}

// ---- the numbers ----
function fmt(v, digits = 4) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return Number.isInteger(v) ? String(v) : v.toFixed(digits);
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (Array.isArray(v)) return `[${v.map((x) => fmt(x, 3)).join(', ')}]`;
  return String(v);
}

function showNumbers(rows, timings, warnings) {
  const dl = $('summary');
  dl.replaceChildren();
  for (const [key, label, value, digits] of rows) {
    if (value === undefined) continue;
    const dt = document.createElement('dt');
    dt.textContent = label;
    const dd = document.createElement('dd');
    dd.id = `n-${key}`;
    dd.textContent = fmt(value, digits);
    if (typeof value === 'number') dd.title = String(value);
    dl.append(dt, dd);
  }
  const tbody = $('timings').querySelector('tbody');
  tbody.replaceChildren();
  for (const [stage, ms] of Object.entries(timings || {})) {
    const tr = document.createElement('tr');
    tr.innerHTML = '<td></td><td></td>';
    tr.children[0].textContent = stage;
    tr.children[1].textContent = typeof ms === 'number' ? ms.toFixed(1) : String(ms);
    tbody.appendChild(tr);
  }
  const ul = $('warnings');
  ul.replaceChildren();
  for (const w of warnings) {
    const li = document.createElement('li');
    li.textContent = typeof w === 'string' ? w : (w.message || w.code || JSON.stringify(w));
    ul.appendChild(li);
  }
}

/** What an answer should not let look confident. */
function warningsOf(answer, object, grasp, threshold) {
  const list = Array.isArray(answer.warnings) ? [...answer.warnings] : [];
  if (answer.scene && Array.isArray(answer.scene.warnings)) list.push(...answer.scene.warnings);
  if (Array.isArray(object.warnings)) list.push(...object.warnings);
  if (grasp) {
    if (Array.isArray(grasp.warnings)) list.push(...grasp.warnings);
    if (grasp.force_closure === false) list.push('no force closure: the grasp does not resist every wrench');
    else if (typeof grasp.quality === 'number' && grasp.quality < threshold) list.push(`quality ${grasp.quality.toFixed(4)} is under the threshold ${threshold}`);
    if (grasp.hand && grasp.hand.collision_free === false) list.push('the hand collides with the object or its surroundings (drawn red)');
    if (Array.isArray(grasp.contacts) && grasp.contacts.some((c) => c.observed === false)) list.push('a contact lies on completed (unseen) surface (drawn hollow)');
  }
  if (typeof object.mesh_confidence === 'number' && object.mesh_confidence < 0.95) list.push(`mesh confidence ${object.mesh_confidence.toFixed(3)}: under 0.95`);
  if (typeof object.supported_area === 'number' && object.supported_area < 0.95 && object.completion === undefined) list.push(`${(100 * (1 - object.supported_area)).toFixed(0)} % of the mesh lies far from every point`);
  if (typeof object.observed_fraction === 'number' && object.observed_fraction < 0.5) list.push(`only ${(100 * object.observed_fraction).toFixed(0)} % of the mesh was observed`);
  return list;
}

// ---- a plan or analysis of a cloud ----
const viewerState = { file: null, answer: null, positions: null, viewpoint: null, candidate: 0, route: 'grasp', mu: 1, threshold: 0.15 };
window.graspdViewer = { lastRender: null, state: viewerState };

function query() {
  const route = document.querySelector('input[name=route]:checked').value;
  const q = new URLSearchParams({ include: 'mesh,parts', seed: $('seed').value || '1' });
  if (route === 'grasp') {
    // The hand is drawn from the solids the collision check placed.
    q.set('include', 'mesh,parts,hand_solids');
    q.set('hand', $('hand').value);
    q.set('mu', $('mu').value || '1');
    q.set('learn', $('learn').checked ? 'true' : 'false');
    const k = Number($('candidates').value);
    if (k > 1) q.set('candidates', String(k));
  }
  // A file's own viewpoint travels in its bytes; this field is for files without one.
  const viewpoint = $('viewpoint').value.trim();
  if (viewpoint) q.set('viewpoint', viewpoint);
  const extra = new URLSearchParams($('extra').value.trim());
  for (const [k, v] of extra) q.set(k, v);
  return { route, q };
}

function drawAnswer() {
  const { answer, positions, candidate } = viewerState;
  const object = answer.object || answer;
  const grasps = Array.isArray(answer.grasps) && answer.grasps.length ? answer.grasps : answer.grasp ? [answer.grasp] : [];
  const grasp = grasps[candidate] || null;
  const handSolids = Array.isArray(answer.hand_solids) ? answer.hand_solids[candidate] : null;
  const extent = bounds(positions, answer.mesh && answer.mesh.vertices);
  const { layers, info } = answerLayers({ answer, positions, grasp, handSolids, mu: viewerState.mu, extent });
  showLayers(layers);
  const rows = [
    ['case', 'case', answer.case], ['source', 'source', answer.source],
    ['experience_id', 'experience', answer.experience_id], ['stored', 'stored', answer.stored],
    ['quality', 'quality (eps_L1)', grasp ? grasp.quality : undefined],
    ['force_closure', 'force closure', grasp ? grasp.force_closure : undefined],
    ['collision_free', 'hand collision-free', grasp && grasp.hand ? grasp.hand.collision_free : undefined],
    ['width', 'opening width (m)', grasp ? grasp.width ?? grasp.hand?.width : undefined],
    ['candidate', 'candidate', grasps.length > 1 ? `${candidate + 1} of ${grasps.length}` : undefined],
    ['candidates_found', 'candidates found', answer.candidates ? `${answer.candidates.found} of ${answer.candidates.requested}` : undefined],
    ['mesh_confidence', 'mesh confidence', object.mesh_confidence],
    ['supported_area', 'supported area', object.supported_area],
    ['thin_wall_points', 'points on thin walls', object.thin_wall_points],
    ['completion', 'completion', object.completion], ['observed_fraction', 'observed fraction', object.observed_fraction],
    ['viewpoint', 'viewpoint in the file', viewerState.viewpoint ?? undefined],
    ['viewpoints_known', 'viewpoint used', answer.scene ? answer.scene.viewpoints_known : undefined],
    ['convexity', 'convexity', object.convexity], ['parts', 'parts', object.parts],
    ['volume', 'volume (m³)', object.volume, 7], ['surface_area', 'surface area (m²)', object.surface_area, 5],
    ['points_in', 'points in', object.points_in], ['points_used', 'points used', object.points_used],
    ['points_drawn', 'points drawn', positions ? positions.length / 3 : undefined],
    ['observed_faces', 'faces observed', info.observedFaces],
  ];
  if (info.pointCounts && answer.scene) {
    for (const [label, n] of Object.entries(info.pointCounts)) rows.push([`drawn_${label}`, `drawn as ${label}`, n]);
  }
  showNumbers(rows, answer.timings_ms, [...warningsOf(answer, object, grasp, viewerState.threshold), ...info.notes]);
  showCandidates(grasps);
  const legend = $('legend');
  legend.innerHTML = '';
  if (answer.scene) {
    for (const [name, hex] of [['object', COLOURS.target], ['table', COLOURS.table], ['other clusters', COLOURS.clusters[0]], ['outliers', COLOURS.outlier]]) {
      const span = document.createElement('span');
      span.innerHTML = `<i class="swatch" style="background:#${new THREE.Color(hex).getHexString()}"></i> `;
      span.append(name);
      legend.appendChild(span);
    }
  }
  // The view takes in the hand as well: its palm is what says where the hand comes from.
  const palm = grasp && grasp.hand && Array.isArray(grasp.hand.position) ? new THREE.Vector3(...grasp.hand.position) : null;
  const reach = palm ? palm.distanceTo(extent.centre) : 0;
  return { centre: extent.centre, radius: palm ? 1.25 * Math.max(extent.radius, reach) : extent.radius };
}

function showCandidates(grasps) {
  const box = $('candidates-box');
  box.hidden = grasps.length < 2;
  if (box.hidden) return;
  const list = $('cand-list');
  list.replaceChildren();
  grasps.forEach((g, i) => {
    const li = document.createElement('li');
    li.textContent = `q ${fmt(g.quality)}${g.width !== undefined ? `, w ${fmt(g.width, 3)} m` : ''}${g.hand && g.hand.collision_free === false ? ', collides' : ''}`;
    li.classList.toggle('current', i === viewerState.candidate);
    li.addEventListener('click', () => selectCandidate(i));
    list.appendChild(li);
  });
  $('cand-label').textContent = `${viewerState.candidate + 1} / ${grasps.length}`;
}

function selectCandidate(i) {
  const n = (viewerState.answer.grasps || []).length;
  if (!n) return;
  viewerState.candidate = (i + n) % n;
  drawAnswer();
  requestRender();
}
$('cand-prev').addEventListener('click', () => selectCandidate(viewerState.candidate - 1));
$('cand-next').addEventListener('click', () => selectCandidate(viewerState.candidate + 1));

async function plan() {
  const file = viewerState.file;
  if (!file) return;
  const type = contentTypeOf(file.name);
  if (!type) { setStatus(`${file.name}: unknown extension (use .ply, .pcd, .json, .xyz or .txt)`, true); return; }
  document.body.dataset.state = 'loading';
  const { route, q } = query();
  setStatus(`${file.name}: ${route}…`);
  const started = performance.now();
  try {
    const { json, receivedAt } = await call('POST', `/v1/${route}?${q}`, file.bytes, type);
    viewerState.answer = json;
    viewerState.candidate = 0;
    viewerState.mu = Number(q.get('mu') || 1);
    viewerState.threshold = Number(q.get('threshold') || 0.15);
    const parsedAt = performance.now();
    const extent = drawAnswer();
    const layersAt = performance.now();
    frame(extent, answerUp(json));
    resize();
    render();
    const builtAt = performance.now();
    const drawn = { ...renderer.info.render };
    requestAnimationFrame(() => {
      const shownAt = performance.now();
      window.graspdViewer.lastRender = {
        request_ms: receivedAt - started, read_and_parse_ms: parsedAt - receivedAt,
        layers_ms: layersAt - parsedAt, draw_ms: builtAt - layersAt,
        build_and_draw_ms: builtAt - parsedAt, first_frame_ms: shownAt - receivedAt,
        points: viewerState.positions ? viewerState.positions.length / 3 : 0,
        faces: json.mesh ? json.mesh.faces.length : 0,
        draw_calls: drawn.calls, triangles: drawn.triangles, programs: renderer.info.programs.length,
      };
      document.body.dataset.state = 'shown';
    });
    setStatus(`${file.name}: ${route} answered in ${(receivedAt - started).toFixed(0)} ms`);
  } catch (err) {
    setStatus(`${file.name}: ${err.message}`, true);
  }
}

function answerUp(answer) {
  const plane = answer.scene && answer.scene.support_plane;
  return Array.isArray(plane) ? new THREE.Vector3(plane[0], plane[1], plane[2]).normalize() : new THREE.Vector3(0, 0, 1);
}

async function openFile(file) {
  try {
    const bytes = await file.arrayBuffer();
    let positions = null;
    let viewpoint = null;
    try { ({ positions, viewpoint } = readCloud(file.name, bytes)); } catch (err) {
      positions = null;
      setStatus(`${file.name}: points not drawn (${err.message}); asking the server anyway`);
    }
    viewerState.file = { name: file.name, bytes };
    viewerState.positions = positions;
    viewerState.viewpoint = viewpoint;
    $('replan').disabled = false;
    showTab('plan');
    await plan();
  } catch (err) {
    setStatus(`${file.name}: ${err.message}`, true);
  }
}

$('file').addEventListener('change', (e) => { if (e.target.files[0]) openFile(e.target.files[0]); });
$('replan').addEventListener('click', plan);
const stage = $('stage');
for (const type of ['dragenter', 'dragover']) {
  window.addEventListener(type, (e) => { e.preventDefault(); stage.classList.add('dragging'); });
}
window.addEventListener('dragleave', (e) => { if (!e.relatedTarget) stage.classList.remove('dragging'); });
window.addEventListener('drop', (e) => {
  e.preventDefault();
  stage.classList.remove('dragging');
  const file = e.dataTransfer && e.dataTransfer.files[0];
  if (file) openFile(file);
});

// ---- one stored entry: ?experience=ID ----
async function openExperience(id) {
  document.body.dataset.state = 'loading';
  setStatus(`experience #${id}…`);
  try {
    const { json: entry } = await call('GET', `/v1/experiences/${encodeURIComponent(id)}`);
    const { layers, extent } = experienceLayers(entry);
    showLayers(layers);
    const r = entry.reliability || {};
    const near = await nearest(entry).catch(() => []);
    showNumbers([
      ['experience_id', 'experience', entry.id], ['robot_id', 'robot', entry.robot_id ?? '—'],
      ['created_at', 'created', entry.created_at], ['planned_as', 'planned as', entry.planned_as],
      ['quality', 'quality (eps_L1)', entry.quality], ['mu', 'mu', entry.mu],
      ['successes', 'successes', entry.successes], ['failures', 'failures', entry.failures],
      ['success_probability', 'reliability', r.success_probability, 3], ['passed_over', 'passed over', r.passed_over],
      ['volume', 'volume (m³)', entry.volume, 7],
      ['nearest', 'nearest by descriptor', near.length ? near.map((n) => `#${n.id} (${n.distance.toFixed(3)})`).join(', ') : '—'],
    ], {}, [
      'contacts are drawn in the object\'s normalised frame (centre of mass at the origin, principal axes, volume^(1/3) = 1)',
      ...(r.passed_over ? ['lookups pass this entry over: its failures outnumber its successes'] : []),
    ]);
    showCandidates([]);
    $('legend').innerHTML = '';
    frame(extent, new THREE.Vector3(0, 0, 1));
    resize();
    render();
    requestAnimationFrame(() => { document.body.dataset.state = 'shown'; });
    setStatus(`experience #${entry.id}`);
  } catch (err) {
    setStatus(`experience #${id}: ${err.message}`, true);
  }
}

// ---- tabs ----
function showTab(name) {
  $('view-plan').hidden = name !== 'plan';
  $('view-table').hidden = name !== 'table';
  $('tab-plan').classList.toggle('active', name === 'plan');
  $('tab-table').classList.toggle('active', name === 'table');
  if (name === 'plan') resize();
}
$('tab-plan').addEventListener('click', () => showTab('plan'));
$('tab-table').addEventListener('click', () => { showTab('table'); showPage(null, setStatus); });
$('table-first').addEventListener('click', () => showPage(null, setStatus));
$('table-next').addEventListener('click', () => nextPage(setStatus));
$('robot-filter').addEventListener('change', () => showPage(null, setStatus));

/**
 * Orbits the camera once around its target in `frames` animation frames, drawing each, and
 * answers `{frames, ms, fps}` (the rate the page reached, measured in the page).
 */
window.graspdViewer.measureOrbit = (frames = 120) => new Promise((resolve) => {
  const offset = camera.position.clone().sub(controls.target);
  const axis = camera.up.clone().normalize();
  let drawn = 0; let start = null;
  clearTimeout(settleTimer);
  setMoving(true); // as a user's drag does
  function step(now) {
    if (start === null) start = now;
    offset.applyAxisAngle(axis, (2 * Math.PI) / frames);
    camera.position.copy(controls.target).add(offset);
    camera.lookAt(controls.target);
    renderer.render(scene, camera);
    drawn += 1;
    if (drawn <= frames) requestAnimationFrame(step);
    else {
      const ms = now - start;
      const measured = {
        frames, ms, fps: (frames * 1000) / ms, width: canvas.width, height: canvas.height,
        pixel_ratio: renderer.getPixelRatio(), draw_calls: renderer.info.render.calls,
        points: renderer.info.render.points, triangles: renderer.info.render.triangles,
      };
      setMoving(false);
      resolve(measured);
    }
  }
  requestAnimationFrame(step);
});

document.body.dataset.state = 'idle';
resize();
const params = new URLSearchParams(location.search);
if (params.get('experience')) openExperience(params.get('experience'));
