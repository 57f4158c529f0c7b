// The page's player: builds one three.js object per part of the scene, then moves them to
// the recorded frame at the current time. The data (parts, frame times, per-frame placements)
// is in the JSON block `robofmu-data`; nothing is fetched.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';

const data = JSON.parse(document.getElementById('robofmu-data').textContent);
const FLOATS = 10; // per part and frame: position (3), quaternion x y z w (4), size (3)

function bytesOf(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}
const frames = new Float32Array(bytesOf(data.frames).buffer);
const times = data.times;
const nParts = data.parts.length;

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f4);
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
camera.up.set(0, 0, 1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2, -3, 5);
scene.add(sun);

// Unit shapes, scaled per frame by the part's size; cylinders along local z.
const cylinder = new THREE.CylinderGeometry(0.5, 0.5, 1, 24).rotateX(Math.PI / 2);
const box = new THREE.BoxGeometry(1, 1, 1);
const sphere = new THREE.SphereGeometry(0.5, 20, 14);
const stl = new STLLoader();
const meshes = {};
function meshGeometry(file) {
  if (!meshes[file]) meshes[file] = stl.parse(bytesOf(data.meshes[file]).buffer);
  return meshes[file];
}
const objects = data.parts.map((p) => {
  const color = new THREE.Color(`rgb(${p.color[0]},${p.color[1]},${p.color[2]})`);
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.1 });
  let o;
  switch (p.shape) {
    case 'cylinder': o = new THREE.Mesh(cylinder, material); break;
    case 'box': o = new THREE.Mesh(box, material); break;
    case 'sphere': o = new THREE.Mesh(sphere, material); break;
    case 'axes': o = new THREE.AxesHelper(1); break;
    default: o = new THREE.Mesh(meshGeometry(p.mesh), material);
  }
  o.matrixAutoUpdate = true;
  scene.add(o);
  return o;
});

// Ground grid in the z = 0 plane, sized from the bounds of the whole run.
const [lo, hi] = [data.bounds.min, data.bounds.max];
const center = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
const span = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-3);
const grid = new THREE.GridHelper(4 * span, 20, 0xbbbbbb, 0xdddddd);
grid.rotateX(Math.PI / 2);
grid.position.set(center.x, center.y, Math.min(lo[2], 0));
scene.add(grid);
camera.position.set(center.x + 1.0 * span, center.y - 1.45 * span, center.z + 0.75 * span);
const controls = new OrbitControls(camera, canvas);
controls.target.copy(center);
controls.update();

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}

// Index of the last frame at or before t.
function frameAt(t) {
  let a = 0, b = times.length - 1;
  if (t >= times[b]) return b;
  while (a < b) {
    const m = (a + b + 1) >> 1;
    if (times[m] <= t) a = m; else b = m - 1;
  }
  return a;
}

const timeText = document.getElementById('time');
const outputText = document.getElementById('output');
const slider = document.getElementById('slider');
slider.max = String(times.length - 1);
const fmt = (v) => (Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(4) : v.toFixed(4));
let current = 0;
function show(k) {
  current = k;
  const base = k * nParts * FLOATS;
  for (let i = 0; i < nParts; i++) {
    const f = base + i * FLOATS, o = objects[i];
    o.position.set(frames[f], frames[f + 1], frames[f + 2]);
    o.quaternion.set(frames[f + 3], frames[f + 4], frames[f + 5], frames[f + 6]);
    o.scale.set(frames[f + 7], frames[f + 8], frames[f + 9]);
  }
  timeText.textContent = `t = ${times[k].toFixed(3)} s`;
  if (data.output) {
    const u = data.output.unit ? ` ${data.output.unit}` : '';
    outputText.textContent = `${data.output.name} = ${fmt(data.output.values[k])}${u}`;
  }
  slider.value = String(k);
  renderer.render(scene, camera);
}

// Playback: the clock runs at `speed` times real time and loops at the end.
let playing = false, speed = 1, t = times[0], last = null;
const play = document.getElementById('play');
function setPlaying(p) {
  playing = p;
  play.textContent = p ? 'pause' : 'play';
  last = null;
}
play.onclick = () => {
  if (!playing && current === times.length - 1) t = times[0];
  setPlaying(!playing);
};
slider.oninput = () => { setPlaying(false); t = times[Number(slider.value)]; show(Number(slider.value)); };
document.getElementById('speed').onchange = (e) => { speed = Number(e.target.value); };
controls.addEventListener('change', () => renderer.render(scene, camera));
function tick(now) {
  if (playing) {
    if (last !== null) {
      t += ((now - last) / 1000) * speed;
      if (t > times[times.length - 1]) t = times[0];
    }
    last = now;
    show(frameAt(t));
  }
  requestAnimationFrame(tick);
}

// `?t=end`, `?t=0` or `?t=<seconds>` freezes the view at that time (screenshots, tests);
// `&w=<px>&h=<px>` fixes the canvas size, so that pages laid out in windows of different
// heights (a screenshot's, a DOM dump's) draw the same picture.
const query = new URLSearchParams(location.search);
const frozen = query.get('t');
if (query.get('w') && query.get('h')) {
  canvas.style.width = `${Number(query.get('w'))}px`;
  canvas.style.height = `${Number(query.get('h'))}px`;
}
window.addEventListener('resize', () => { resize(); show(current); });
resize();
if (frozen !== null) {
  t = frozen === 'end' ? times[times.length - 1] : Number(frozen);
  show(frameAt(t));
} else {
  show(0);
  if (times.length > 1) setPlaying(true);
}
if (times.length < 2) document.getElementById('controls').style.display = 'none';
// For tests: the shown frame and every part's centre in canvas pixels (x right, y down).
const v = new THREE.Vector3();
const onScreen = objects.map((o) => {
  v.copy(o.position).project(camera);
  return [Math.round((v.x + 1) / 2 * canvas.clientWidth), Math.round((1 - v.y) / 2 * canvas.clientHeight)];
});
document.body.dataset.frame = String(current);
document.body.dataset.canvas = `${canvas.clientWidth}x${canvas.clientHeight}`;
document.body.dataset.screen = JSON.stringify(onScreen);
document.body.dataset.loadMs = performance.now().toFixed(1); // navigation start to drawn
document.body.dataset.ready = '1';
window.robofmuView = { show, frameAt, frames: times.length };
requestAnimationFrame(tick);
