// SPDX-License-Identifier: BSD-3-Clause
// The replay page: a three.js scene of primitive shapes, each fixed to a body or to the world, and
// the recorded poses of every body over time, with play / pause, a time slider, a read-out of the
// time and of the phases it is in, and a playback speed.
// World frame z up (REP-103), a ground grid in the x-y plane, an orbit camera. Data format: the
// C++ writer, src/report/replay.cpp (poses: per frame, per body x y z qx qy qz qw as float32).
import {
  AmbientLight, AxesHelper, BoxGeometry, CapsuleGeometry, Color, CylinderGeometry, DirectionalLight,
  DoubleSide, GridHelper, Group, Mesh, MeshStandardMaterial, PerspectiveCamera, PlaneGeometry,
  Quaternion, Scene, SphereGeometry, Box3, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { readData, f32, f64, addStyle, el, pageCss } from './common.js';

const css = `
body { overflow: hidden; }
#sinew-view { position: absolute; top: 44px; left: 0; right: 0; bottom: 0; }
.sinew-bar { position: absolute; top: 0; left: 0; right: 0; height: 44px; display: flex; align-items: center;
  gap: 12px; padding: 0 12px; background: #f4f4f4; border-bottom: 1px solid #ddd; }
.sinew-bar h1 { font-size: 15px; margin: 0; white-space: nowrap; }
#sinew-slider { flex: 1; }
#sinew-time { font-variant-numeric: tabular-nums; min-width: 150px; }
#sinew-play { min-width: 64px; }
#sinew-phase { color: #555; min-width: 110px; }
`;

// Geometries of three.js are y-up (cylinders along y); sinew's cylinders and capsules are along z.
function geometry(s) {
  const [a, b, c] = s.size;
  switch (s.type) {
    case 'box': return new BoxGeometry(2 * a, 2 * b, 2 * c);
    case 'sphere': return new SphereGeometry(a, 24, 16);
    case 'cylinder': return new CylinderGeometry(a, a, b, 24).rotateX(Math.PI / 2);
    case 'capsule': return new CapsuleGeometry(a, b, 8, 24).rotateX(Math.PI / 2);
    case 'plane': return new PlaneGeometry(2 * a, 2 * b);
    default: throw new Error(`unknown shape type '${s.type}'`);
  }
}

function mesh(s) {
  const m = new MeshStandardMaterial({
    color: new Color(s.color), roughness: 0.7, metalness: 0.1, transparent: s.opacity < 1, opacity: s.opacity,
  });
  if (s.type === 'plane') m.side = DoubleSide;  // seen from below too
  const obj = new Mesh(geometry(s), m);
  obj.position.fromArray(s.position);
  obj.quaternion.fromArray(s.quaternion);
  return obj;
}

// Recorded poses: frame k, body b at poses[(k * nb + b) * 7 ...]; between frames, position is
// interpolated linearly and orientation by slerp.
class Trajectory {
  constructor(d) {
    this.t = d.t ? f64(d.t) : new Float64Array(0);
    this.p = d.poses ? f32(d.poses) : new Float32Array(0);
    this.nb = d.bodies.length;
    if (this.p.length !== this.t.length * this.nb * 7)
      throw new Error(`${this.p.length} pose values for ${this.t.length} frames of ${this.nb} bodies`);
    this.q0 = new Quaternion();
    this.q1 = new Quaternion();
  }
  get start() { return this.t.length ? this.t[0] : 0; }
  get end() { return this.t.length ? this.t[this.t.length - 1] : 0; }
  // Index of the last frame at or before time (binary search).
  frameAt(time) {
    let lo = 0, hi = this.t.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.t[mid] <= time) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  apply(time, groups) {
    if (!this.t.length) return;
    const k = this.frameAt(time);
    const k1 = Math.min(k + 1, this.t.length - 1);
    const span = this.t[k1] - this.t[k];
    const u = span > 0 ? Math.min(1, Math.max(0, (time - this.t[k]) / span)) : 0;
    groups.forEach((g, b) => {
      const i = (k * this.nb + b) * 7, j = (k1 * this.nb + b) * 7, p = this.p;
      g.position.set(p[i] + u * (p[j] - p[i]), p[i + 1] + u * (p[j + 1] - p[i + 1]), p[i + 2] + u * (p[j + 2] - p[i + 2]));
      this.q0.set(p[i + 3], p[i + 4], p[i + 5], p[i + 6]);
      this.q1.set(p[j + 3], p[j + 4], p[j + 5], p[j + 6]);
      g.quaternion.slerpQuaternions(this.q0, this.q1, u);
    });
  }
}

function buildScene(d) {
  const scene = new Scene();
  scene.background = new Color('#eef1f5');
  scene.add(new AmbientLight(0xffffff, 0.9));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, -2, 5);
  scene.add(sun);
  const grid = new GridHelper(4, 40, 0x888888, 0xcccccc);
  grid.rotateX(Math.PI / 2);  // three's grid lies in x-z; the ground here is x-y
  scene.add(grid);
  scene.add(new AxesHelper(0.25));
  const groups = d.bodies.map(() => {
    const g = new Group();
    scene.add(g);
    return g;
  });
  for (const s of d.shapes) {
    if (s.body >= groups.length) throw new Error(`shape on body ${s.body}, but there are ${groups.length} bodies`);
    (s.body < 0 ? scene : groups[s.body]).add(mesh(s));
  }
  return { scene, groups };
}

// Camera looking at the bounding box of every shape but the planes over the recording (sampled at
// nine times), from the front right, z up.
function frame(camera, controls, scene, traj, groups) {
  const box = new Box3();
  for (let k = 0; k <= 8; k++) {
    traj.apply(traj.start + (k / 8) * (traj.end - traj.start), groups);
    scene.updateMatrixWorld(true);
    scene.traverse((o) => { if (o.isMesh && o.geometry.type !== 'PlaneGeometry') box.expandByObject(o); });
  }
  const centre = box.isEmpty() ? new Vector3() : box.getCenter(new Vector3());
  const r = box.isEmpty() ? 1 : Math.max(0.3, box.getSize(new Vector3()).length() / 2);
  camera.position.copy(centre).add(new Vector3(1.6, -1.9, 1.1).multiplyScalar(r));  // 2.7 r away: the box fills the view
  controls.target.copy(centre);
  controls.update();
}

function main() {
  addStyle(pageCss + css);
  const root = document.getElementById('app') || document.body;
  try {
    const d = readData();
    document.title = d.title;
    const bar = el(root, 'div', 'sinew-bar');
    el(bar, 'h1', '', d.title);
    const play = el(bar, 'button', '', 'Play');
    play.id = 'sinew-play';
    const slider = el(bar, 'input');
    slider.id = 'sinew-slider';
    slider.type = 'range';
    const readout = el(bar, 'span', '');
    readout.id = 'sinew-time';
    const phaseLabel = el(bar, 'span', '');
    phaseLabel.id = 'sinew-phase';
    const speed = el(bar, 'select');
    speed.id = 'sinew-speed';
    speed.title = 'playback speed';
    for (const s of [0.1, 0.25, 0.5, 1, 2]) {
      const o = el(speed, 'option', '', `${s}x`);
      o.value = s;
      o.selected = s === 1;
    }
    const view = el(root, 'div');
    view.id = 'sinew-view';

    const traj = new Trajectory(d);
    const { scene, groups } = buildScene(d);
    const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio);
    view.appendChild(renderer.domElement);
    const camera = new PerspectiveCamera(45, 1, 0.01, 100);
    camera.up.set(0, 0, 1);
    const controls = new OrbitControls(camera, renderer.domElement);
    controls.enableDamping = false;

    slider.min = traj.start;
    slider.max = traj.end;
    slider.step = 'any';
    slider.disabled = traj.t.length < 2;
    play.disabled = traj.t.length < 2;
    const phases = d.phases || [];
    let time = traj.start, playing = false, last = 0;
    const show = (t) => {
      time = Math.min(traj.end, Math.max(traj.start, t));
      traj.apply(time, groups);
      slider.value = time;
      readout.textContent = `t = ${time.toFixed(3)} s / ${traj.end.toFixed(3)} s`;
      phaseLabel.textContent = phases.filter((p) => time >= p.t_start && time <= p.t_end).map((p) => p.name).join(', ');
    };
    const setPlaying = (p) => {
      playing = p;
      play.textContent = p ? 'Pause' : 'Play';
      last = performance.now();
    };
    play.addEventListener('click', () => {
      if (!playing && time >= traj.end) show(traj.start);
      setPlaying(!playing);
    });
    slider.addEventListener('input', () => { setPlaying(false); show(Number(slider.value)); });
    const resize = () => {
      renderer.setSize(view.clientWidth, view.clientHeight);
      camera.aspect = view.clientWidth / Math.max(1, view.clientHeight);
      camera.updateProjectionMatrix();
    };
    window.addEventListener('resize', resize);
    resize();
    frame(camera, controls, scene, traj, groups);
    show(traj.start);
    const loop = (now) => {
      if (playing) {
        show(time + (Number(speed.value) * (now - last)) / 1000);  // 1x: 1 s of the recording per second
        last = now;
        if (time >= traj.end) setPlaying(false);
      }
      renderer.render(scene, camera);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
    window.sinewReplay = { ready: true, frames: traj.t.length, bodies: groups.length, time: () => time };
  } catch (e) {
    el(root, 'pre', 'sinew-error', `sinew replay: ${e.message}`);
    throw e;
  }
}

main();
