// The annotator's WebXR page: one frame's cloud at 1:1, the scissors to grab, a status panel.
//
// Labeling rules live on the server (a LabelingSession per connection); this page only draws
// what the server's state says and sends what the labeler did. Geometry sent and received is in
// the cloud's camera frame (metres; x right, y down, z forward). Built into ../static/vr.js by
// `make vr` (esbuild bundles three.js in), so nothing is fetched from anywhere but our server.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { PALETTE } from './palette.js';
import { GRAB_REACH, ToolReach } from './reach.js';
import { RoiMarkers, circleOutline } from './rois.js';

const VIEW_POINT = new THREE.Vector3(0, 1.3, -0.7); // where the cloud's centroid is placed
const POINT_SIZE = 0.003; // m, about the Kinect's pixel spacing at 1.5 m; the left stick changes it
const POINT_SIZE_STEP = 1.25; // per flick of the left stick
const POINT_SIZE_RANGE = [0.0005, 0.02]; // m
const DISC_RADIUS = 0.05; // m
// Camera frame -> three.js (y up, z back): half a turn about x.
const CAM_TO_THREE = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI);
const Z = new THREE.Vector3(0, 0, 1);
// xr-standard gamepad buttons
const TRIGGER = 0, SQUEEZE = 1, STICK = 3, BTN_LOWER = 4, BTN_UPPER = 5; // A/X, B/Y
const AXIS_X = 2, AXIS_Y = 3; // the thumbstick (y < 0: pushed forward)
const FLICK_ON = 0.7, FLICK_OFF = 0.3; // a stick flick counts once past ON, again after back under OFF

// ---- scene -----------------------------------------------------------------------------------
function softwareRenderer() {
  // WebGL drawn on the CPU (no GPU: SwiftShader, llvmpipe)? Multisampling there halves the frame
  // rate (measured in headless chromium); a headset's GPU does it for free.
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return false;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch (e) {
    return false;
  }
}
const antialias = !softwareRenderer();
const renderer = new THREE.WebGLRenderer({ antialias, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.xr.enabled = true;
renderer.xr.setReferenceSpaceType('local-floor');
document.getElementById('view').appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0x202326);
scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(1, 3, 2);
scene.add(sun);
scene.add(new THREE.GridHelper(10, 20, 0x888888, 0x444444)); // the floor (y = 0)

const camera = new THREE.PerspectiveCamera(60, window.innerWidth / window.innerHeight, 0.01, 50);
camera.position.set(0.05, 1.5, 0.45); // behind the user's place, so the panel is in view too
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.target.copy(VIEW_POINT);
orbit.update();
// Outside VR the view is drawn only when something changed (a software-rendered page would
// otherwise spend the CPU on redrawing a still picture); in VR every frame is drawn.
let needsRender = true;
const redraw = () => { needsRender = true; };
orbit.addEventListener('change', redraw);

const world = new THREE.Group(); // what the free hand moves, turns and scales
scene.add(world);
const cloud = new THREE.Group(); // the sensor's camera frame
cloud.quaternion.copy(CAM_TO_THREE);
world.add(cloud);

const pointsGeom = new THREE.BufferGeometry();
const points = new THREE.Points(pointsGeom, new THREE.PointsMaterial({ size: POINT_SIZE, vertexColors: true }));
let pointSize = POINT_SIZE;
points.frustumCulled = false;
cloud.add(points);

const cropSphere = new THREE.LineSegments(
  new THREE.WireframeGeometry(new THREE.SphereGeometry(1, 16, 12)),
  new THREE.LineBasicMaterial({ color: 0x99bbff, transparent: true, opacity: 0.18, depthWrite: false }),
);
cropSphere.visible = false;
cloud.add(cropSphere);

// The tool, in its own frame: origin = P0, +z = nz (as the GLB is drawn).
const tool = new THREE.Group();
tool.visible = false;
cloud.add(tool);
const disc = new THREE.Mesh(
  new THREE.CircleGeometry(DISC_RADIUS, 48),
  new THREE.MeshBasicMaterial({ color: PALETTE.start, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }),
);
const dot = new THREE.Mesh(new THREE.SphereGeometry(0.004, 16, 12), new THREE.MeshBasicMaterial({ color: PALETTE.p0 }));
const arrow = new THREE.ArrowHelper(Z, new THREE.Vector3(), 0.06, PALETTE.start, 0.015, 0.008);
const discEdge = circleOutline(DISC_RADIUS, PALETTE.start);
tool.add(disc, discEdge, dot, arrow);
const reach = new ToolReach(tool, DISC_RADIUS);
new GLTFLoader().load('scissors.glb', (gltf) => {
  tool.add(gltf.scene);
  reach.setModel(gltf.scene);
  setToolLook();
  redraw();
});
const roiMarkers = new RoiMarkers(cloud);

// ---- the status panel (a canvas texture, floating to the left of the cloud) -------------------
const panelCanvas = document.createElement('canvas');
panelCanvas.width = 960;
panelCanvas.height = 660;
const panelTex = new THREE.CanvasTexture(panelCanvas);
panelTex.colorSpace = THREE.SRGBColorSpace;
const panel = new THREE.Mesh(new THREE.PlaneGeometry(0.48, 0.33), new THREE.MeshBasicMaterial({ map: panelTex, transparent: true }));
panel.position.set(-0.38, 1.68, -0.8);
panel.lookAt(0, 1.5, 0);
scene.add(panel);

// ---- controllers: drawn as simple shapes (three's model loader would fetch from a CDN) --------
const rays = [0, 1].map((i) => {
  const ray = renderer.xr.getController(i); // the target-ray space: -z points where the hand aims
  ray.add(new THREE.Line(
    new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1)]),
    new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.35 }),
  ));
  scene.add(ray);
  return ray;
});
const grips = [0, 1].map((i) => {
  const grip = renderer.xr.getControllerGrip(i);
  const body = new THREE.Mesh(new THREE.BoxGeometry(0.03, 0.03, 0.1), new THREE.MeshStandardMaterial({ color: 0x555a60 }));
  const tip = new THREE.Mesh(new THREE.ConeGeometry(0.012, 0.03, 12), new THREE.MeshStandardMaterial({ color: 0xd0d4d8 }));
  tip.rotation.x = -Math.PI / 2;
  tip.position.z = -0.065;
  grip.add(body, tip);
  grip.userData = { source: null, prev: [], stick: [0, 0], body };
  grip.addEventListener('connected', (e) => { grip.userData.source = e.data; });
  grip.addEventListener('disconnected', () => { endGrab(grip); grip.userData.source = null; });
  scene.add(grip);
  return grip;
});

// ---- talking to the server ---------------------------------------------------------------------
let socket = null;
let connected = false;
let state = null; // the last state the server sent
let cloudSeq = 0; // sequence number of the cloud on screen
let placedSeq = -1; // cloud placed in front of the user for this sequence number
let lastError = '';
let movedSinceState = false; // a grab's pose was sent and its state has not come back yet
const sent = []; // every op sent (read by the tests)

function send(op, fields = {}) {
  if (!socket || socket.readyState !== WebSocket.OPEN) return;
  const msg = { op, ...fields };
  sent.push(msg);
  socket.send(JSON.stringify(msg));
}

function connect() {
  const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
  socket = new WebSocket(url);
  socket.binaryType = 'arraybuffer';
  socket.onopen = () => { connected = true; lastError = ''; drawPanel(); };
  socket.onclose = () => {
    connected = false;
    drawPanel();
    setTimeout(connect, 2000);
  };
  socket.onmessage = (ev) => {
    if (ev.data instanceof ArrayBuffer) { showCloud(ev.data); return; }
    const msg = JSON.parse(ev.data);
    if (msg.type === 'state') { state = msg; lastError = ''; movedSinceState = false; showState(); }
    else if (msg.type === 'error') { lastError = msg.text; drawPanel(); }
  };
}

const SRGB_TO_LINEAR = new Float32Array(256).map((_, i) => {
  const c = i / 255;
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
});

function showCloud(buf) {
  const head = new DataView(buf, 0, 12);
  const magic = String.fromCharCode(...new Uint8Array(buf, 0, 4));
  if (magic !== 'CLD1') { lastError = 'bad cloud message'; return; }
  const n = head.getUint32(4, true);
  cloudSeq = head.getUint32(8, true);
  const pos = new Float32Array(buf, 12, 3 * n);
  const rgb = new Uint8Array(buf, 12 + 12 * n, 3 * n);
  const col = new Float32Array(3 * n);
  for (let i = 0; i < 3 * n; i++) col[i] = SRGB_TO_LINEAR[rgb[i]];
  pointsGeom.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  pointsGeom.setAttribute('color', new THREE.BufferAttribute(col, 3));
  pointsGeom.computeBoundingSphere();
  redraw();
  window.annotatorVR.cloudsReceived += 1;
}

function placeCloud(centroid) {
  // The sensor's view, with the cloud's centroid at VIEW_POINT; the world transform starts over.
  const c = new THREE.Vector3(...centroid).applyQuaternion(CAM_TO_THREE);
  cloud.position.copy(VIEW_POINT).sub(c);
  world.position.set(0, 0, 0);
  world.quaternion.identity();
  world.scale.setScalar(1);
  worldGrabs.clear();
}

function showState() {
  if (state.cloud_seq !== placedSeq && state.cloud_seq === cloudSeq && state.centroid) {
    placeCloud(state.centroid);
    placedSeq = state.cloud_seq;
  }
  if (state.crop_center) {
    cropSphere.position.set(...state.crop_center);
    cropSphere.scale.setScalar(state.crop_radius_m);
    cropSphere.visible = true;
  } else cropSphere.visible = false;
  // Another frame or ROI (a button pressed mid-grab): the grab was of the tool that left.
  if (toolGrab && (state.frame_id !== toolGrab.frame || state.selected !== toolGrab.roi)) toolGrab = null;
  if (state.tool_p0 && state.tool_nz) {
    if (!toolGrab) {
      tool.position.set(...state.tool_p0);
      const nz = new THREE.Vector3(...state.tool_nz).normalize();
      // keep the roll the labeler left (it is not part of the label) unless nz changed
      if (Z.clone().applyQuaternion(tool.quaternion).dot(nz) < 1 - 1e-9) tool.quaternion.setFromUnitVectors(Z, nz);
    }
    tool.visible = true;
  } else tool.visible = false;
  roiMarkers.update(state);
  setToolLook();
  drawPanel();
}

let toolLit = false; // a hand is within reach of the scissors (or holds them)

function setToolLook() {
  const placed = !!(state && state.tool_placed);
  const suggested = !!(state && state.suggestion) && !placed;
  dot.material.color.set(state && state.outside_crop ? PALETTE.warning : PALETTE.p0);
  disc.material.color.set(placed ? PALETTE.placed : suggested ? PALETTE.suggested : PALETTE.start);
  discEdge.material.color.copy(disc.material.color);
  arrow.setColor(disc.material.color); // nz in its plane's colour, as on the desktop
  disc.material.opacity = placed || suggested ? 0.4 : 0.25;
  tool.traverse((o) => {
    if (!o.isMesh || o === disc) return;
    o.material.transparent = !placed;
    o.material.opacity = placed ? 1.0 : 0.45;
    if (o.material.emissive) o.material.emissive.set(toolLit ? PALETTE.reach : 0x000000);
  });
}

function fmtSpread(s) {
  return s.spread_m == null ? '' : ` (spread ${(s.spread_m * 1000).toFixed(1)} mm, ${s.spread_deg.toFixed(1)}°)`;
}

function panelLines() {
  if (!state) return [[connected ? 'waiting for the server…' : 'connecting…', '#ddd']];
  const i = state.rois.findIndex((r) => r.roi_id === state.selected);
  const roi = state.rois[i];
  const others = state.rois.filter((r) => r !== roi).map((r) => `${r.roi_id}: ${r.status ?? 'not labeled'}`);
  const lines = [
    [`Frame ${state.index + 1} / ${state.n_frames}   ${state.frame_id}`, '#fff'],
    [`${state.annotator} · round ${state.round} · done ${state.done} / ${state.total}`, '#bbb'],
    [roi ? `ROI ${i + 1} of ${state.rois.length}: ${roi.roi_id}, ${roi.status ?? 'not labeled'}` : 'no ROI on this frame: aim at an ear, pull the trigger', '#fd4'],
  ];
  if (others.length) lines.push([`   ${others.join(' · ')}  (right stick left / right)`, '#bbb']);
  if (state.suggestion && !state.tool_placed) {
    lines.push([`suggested by ${state.suggestion.model}${fmtSpread(state.suggestion)}`, '#8af']);
    lines.push(['   trigger accepts it; or grab the scissors (grip) to adjust', '#8af']);
  } else if (roi && !state.tool_placed) lines.push(['grey scissors: a starting pose; grab them (grip) to place', '#bbb']);
  if (toolGrab) lines.push(['holding the scissors: let go of the grip to put them there', '#8cf']);
  lines.push([state.dirty ? 'unsaved changes' : 'no unsaved changes', state.dirty ? '#f0c040' : '#70d070']);
  if (state.outside_crop) lines.push(['P0 is outside the crop sphere', '#ffa000']);
  for (const m of state.messages) lines.push([m.text, { info: '#9cf', warning: '#fc6', error: '#f77' }[m.level] || '#ddd']);
  if (lastError) lines.push([lastError, '#f77']);
  if (!connected) lines.push(['disconnected: reconnecting…', '#f77']);
  return lines;
}

const CONTROLS = [
  'trigger save / accept suggestion · grip grab · A / X next / prev frame · B unsure · Y skip',
  `right stick: left / right ROI, press undo · left stick: up / down point size (${(1000 * POINT_SIZE).toFixed(1)} mm), press next unlabeled`,
];

function drawPanel() {
  const lines = panelLines();
  const g = panelCanvas.getContext('2d');
  g.clearRect(0, 0, panelCanvas.width, panelCanvas.height);
  g.fillStyle = 'rgba(15,18,22,0.85)';
  g.fillRect(0, 0, panelCanvas.width, panelCanvas.height);
  g.font = '36px sans-serif';
  lines.slice(0, 10).forEach(([text, color], k) => { g.fillStyle = color; g.fillText(text, 26, 56 + 50 * k, panelCanvas.width - 44); });
  g.font = '23px sans-serif';
  g.fillStyle = '#99a';
  const controls = [CONTROLS[0], CONTROLS[1].replace(/\([\d.]+ mm\)/, `(${(1000 * pointSize).toFixed(1)} mm)`)];
  controls.forEach((t, k) => g.fillText(t, 26, panelCanvas.height - 54 + 33 * k, panelCanvas.width - 44));
  panelTex.needsUpdate = true;
  redraw();
  document.getElementById('info').textContent = [...lines.map(([t]) => t), ...controls].join('\n');
}

// ---- grabbing ----------------------------------------------------------------------------------
let toolGrab = null; // {grip, offset: tool's matrixWorld in the grip's frame, frame, roi: what it holds}
const worldGrabs = new Map(); // grip -> {grip0: Matrix4, world0: Matrix4}
const gripPos = (grip) => new THREE.Vector3().setFromMatrixPosition(grip.matrixWorld);

function anchorWorldGrabs() {
  for (const [grip, g] of worldGrabs) {
    g.grip0 = grip.matrixWorld.clone();
    g.world0 = world.matrix.clone();
  }
}

function inReach(grip) {
  return tool.visible && reach.distance(gripPos(grip)) < GRAB_REACH;
}

function startGrab(grip) {
  if (!toolGrab && inReach(grip)) {
    toolGrab = { grip, offset: grip.matrixWorld.clone().invert().multiply(tool.matrixWorld), frame: state.frame_id, roi: state.selected };
    drawPanel();
    return;
  }
  worldGrabs.set(grip, {});
  anchorWorldGrabs();
}

function endGrab(grip) {
  if (toolGrab && toolGrab.grip === grip) {
    toolGrab = null;
    const nz = Z.clone().applyQuaternion(tool.quaternion).normalize();
    send('move_tool', { p0: tool.position.toArray(), nz: nz.toArray(), end: true });
    movedSinceState = true;
    drawPanel();
  } else if (worldGrabs.delete(grip)) anchorWorldGrabs();
}

function updateReach() {
  // The scissors glow while a free hand could grab them (or one holds them); so does that hand.
  let lit = !!toolGrab;
  for (const grip of grips) {
    const near = !!grip.userData.source && !worldGrabs.has(grip) && (toolGrab ? toolGrab.grip === grip : inReach(grip));
    grip.userData.body.material.emissive.set(near ? PALETTE.reach : 0x000000);
    lit = lit || near;
  }
  if (lit !== toolLit) { toolLit = lit; setToolLook(); }
}

function updateGrabs() {
  if (toolGrab) {
    // tool (in the cloud frame) = cloud^-1 * grip * offset: rigid, keeping the grab offset
    const m = cloud.matrixWorld.clone().invert().multiply(toolGrab.grip.matrixWorld).multiply(toolGrab.offset);
    const s = new THREE.Vector3();
    m.decompose(tool.position, tool.quaternion, s);
  }
  const grabs = [...worldGrabs.entries()];
  let m = null;
  if (grabs.length === 1) {
    const [grip, g] = grabs[0];
    m = grip.matrixWorld.clone().multiply(g.grip0.clone().invert()).multiply(g.world0);
  } else if (grabs.length >= 2) {
    const p = grabs.slice(0, 2).map(([grip, g]) => [
      new THREE.Vector3().setFromMatrixPosition(g.grip0), new THREE.Vector3().setFromMatrixPosition(grip.matrixWorld)]);
    const mid0 = p[0][0].clone().add(p[1][0]).multiplyScalar(0.5);
    const mid = p[0][1].clone().add(p[1][1]).multiplyScalar(0.5);
    const s = p[0][1].distanceTo(p[1][1]) / Math.max(p[0][0].distanceTo(p[1][0]), 1e-3);
    m = new THREE.Matrix4().makeTranslation(mid.x, mid.y, mid.z)
      .multiply(new THREE.Matrix4().makeScale(s, s, s))
      .multiply(new THREE.Matrix4().makeTranslation(-mid0.x, -mid0.y, -mid0.z))
      .multiply(grabs[0][1].world0);
  }
  if (m) m.decompose(world.position, world.quaternion, world.scale);
}

function sendClick(ray) {
  // the ray in the cloud's camera frame (the session picks the cloud point it passes)
  const inv = cloud.matrixWorld.clone().invert();
  const origin = new THREE.Vector3().setFromMatrixPosition(ray.matrixWorld).applyMatrix4(inv);
  const dir = new THREE.Vector3(0, 0, -1).transformDirection(ray.matrixWorld).transformDirection(inv);
  send('click', { origin: origin.toArray(), direction: dir.toArray() });
}

// ---- buttons -----------------------------------------------------------------------------------
function trigger(grip) {
  if (!state) return;
  // No ROI on this frame yet: the trigger adds one where the ray meets the cloud.
  if (!state.selected) sendClick(rays[grips.indexOf(grip)]);
  // A model's suggestion nobody moved: the trigger accepts it as it is (the panel says so).
  else if (state.suggestion && !state.tool_placed && !movedSinceState && !toolGrab) send('accept_suggestion');
  else send('save');
}

function selectRoi(step) {
  if (!state || !state.rois.length) return;
  const ids = state.rois.map((r) => r.roi_id);
  const i = ids.indexOf(state.selected);
  send('select_roi', { roi_id: ids[(i + step + ids.length) % ids.length] });
}

function setPointSize(size) {
  pointSize = Math.min(POINT_SIZE_RANGE[1], Math.max(POINT_SIZE_RANGE[0], size));
  points.material.size = pointSize;
  drawPanel();
}

function flicks(grip, axes) {
  // -1 / +1 on the frame a stick axis is pushed past FLICK_ON, 0 otherwise
  const out = [0, 0];
  [AXIS_X, AXIS_Y].forEach((a, k) => {
    const v = axes[a] || 0;
    const latched = grip.userData.stick[k];
    if (!latched && Math.abs(v) > FLICK_ON) { grip.userData.stick[k] = Math.sign(v); out[k] = Math.sign(v); }
    else if (latched && Math.abs(v) < FLICK_OFF) grip.userData.stick[k] = 0;
  });
  return out;
}

function pollButtons() {
  for (const grip of grips) {
    const src = grip.userData.source;
    if (!src || !src.gamepad) continue;
    const left = src.handedness === 'left';
    const now = src.gamepad.buttons.map((b) => b.pressed);
    const prev = grip.userData.prev;
    const pressed = (k) => now[k] && !prev[k];
    const released = (k) => !now[k] && prev[k];
    if (pressed(SQUEEZE)) startGrab(grip);
    if (released(SQUEEZE)) endGrab(grip);
    if (pressed(TRIGGER)) trigger(grip);
    if (pressed(BTN_LOWER)) send(left ? 'prev' : 'next');
    if (pressed(BTN_UPPER)) send('mark', { status: left ? 'skip' : 'unsure' });
    if (pressed(STICK)) send(left ? 'next_unlabeled' : 'undo');
    const [fx, fy] = flicks(grip, src.gamepad.axes);
    if (left && fy) setPointSize(pointSize * (fy < 0 ? POINT_SIZE_STEP : 1 / POINT_SIZE_STEP));
    if (!left && fx) selectRoi(fx);
    grip.userData.prev = now;
  }
}

// ---- the Enter VR button (says why it is disabled) ---------------------------------------------
const enterBtn = document.getElementById('enter');
const why = document.getElementById('why');
async function setupEnterButton() {
  const no = (reason) => { enterBtn.disabled = true; why.textContent = reason; };
  if (!window.isSecureContext) return no('VR needs a secure context: open this page over https (annotator serve --https) or on localhost (adb reverse for a Quest).');
  if (!navigator.xr) return no('This browser has no WebXR (navigator.xr is missing): use the Quest browser, or Chrome with a SteamVR/OpenXR headset.');
  let ok = false;
  try { ok = await navigator.xr.isSessionSupported('immersive-vr'); } catch (e) { return no(`WebXR refused: ${e.message}`); }
  if (!ok) return no('No VR headset: this browser supports WebXR but not immersive-vr (is the headset connected and its runtime running?).');
  enterBtn.disabled = false;
  why.textContent = '';
  enterBtn.onclick = async () => {
    if (renderer.xr.isPresenting) { renderer.xr.getSession().end(); return; }
    try {
      const session = await navigator.xr.requestSession('immersive-vr', { optionalFeatures: ['local-floor', 'bounded-floor'] });
      await renderer.xr.setSession(session);
      enterBtn.textContent = 'Exit VR';
      session.addEventListener('end', () => { enterBtn.textContent = 'Enter VR'; toolGrab = null; worldGrabs.clear(); redraw(); });
    } catch (e) { why.textContent = `could not enter VR: ${e.message}`; }
  };
}

// ---- the loop ----------------------------------------------------------------------------------
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  redraw();
});

renderer.setAnimationLoop(() => {
  window.annotatorVR.ticks += 1;
  const xr = renderer.xr.isPresenting;
  orbit.enabled = !xr;
  if (!xr && !needsRender) return;
  needsRender = false;
  scene.updateMatrixWorld(true);
  if (xr) {
    pollButtons();
    updateGrabs();
    updateReach();
  }
  renderer.render(scene, camera);
  window.annotatorVR.framesRendered += 1;
});

// Read-only view of the page for tests and debugging.
window.annotatorVR = {
  ticks: 0, // animation-loop turns
  framesRendered: 0,
  cloudsReceived: 0,
  get state() { return state; },
  get connected() { return connected; },
  get presenting() { return renderer.xr.isPresenting; },
  get grabbingTool() { return !!toolGrab; },
  get toolLit() { return toolLit; }, // a hand is within reach of the scissors, or holds them
  get pointSize() { return pointSize; },
  antialias, // false on a software renderer
  get pointCount() { return pointsGeom.getAttribute('position') ? pointsGeom.getAttribute('position').count : 0; },
  get sent() { return sent.slice(); },
  toolMatrixWorld: () => tool.matrixWorld.toArray(),
  cloudMatrixWorld: () => cloud.matrixWorld.toArray(),
  worldMatrix: () => world.matrixWorld.toArray(),
  gripMatrixWorld: (hand) => {
    const g = grips.find((x) => x.userData.source && x.userData.source.handedness === hand);
    return g ? g.matrixWorld.toArray() : null;
  },
  toolDistance: (hand) => { // m (world), from the hand's grip to the scissors
    const g = grips.find((x) => x.userData.source && x.userData.source.handedness === hand);
    return g ? reach.distance(gripPos(g)) : null;
  },
};

drawPanel();
setupEnterButton();
connect();
