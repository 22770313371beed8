// d2k view: loads model.xml in MuJoCo 3.x (WebAssembly), poses it from trajectory.csv frame by
// frame (qpos, then mj_forward) and draws every geom and site with three.js at the poses
// MuJoCo computed. Under it a strip plots joint torques against their ratings and the path
// error; joint sliders pose the design by hand and save the pose as .l or the view as PNG.
// Exposes window.d2kViewer for tests (setFrame, play, pause, showRobot, setJoint).
import * as THREE from 'three';
import { OrbitControls } from './OrbitControls.js';
import loadMujoco from './mujoco_wasm.js';
import { makeStrip } from './strip.mjs';

const $ = (id) => document.getElementById(id);
const api = { ready: false, error: null, frames: 0, frame: 0, playing: false, rendered: 0, manual: false };
window.d2kViewer = api;

function fail(message) {
  api.error = message;
  document.body.dataset.state = 'error';
  $('status').style.display = 'block';
  $('status').textContent = message;
  $('info').textContent = '';
}

// MuJoCo geom types (mjtGeom)
const PLANE = 0, SPHERE = 2, CAPSULE = 3, ELLIPSOID = 4, CYLINDER = 5, BOX = 6, MESH = 7;
const DEFAULT_RGBA = [0.5, 0.5, 0.5, 1];  // a geom rgba left at MuJoCo's default gives way to its material

// the trajectory CSV: header, then one row of numbers per step (d2k eval --record)
function parseCsv(text) {
  const lines = text.split('\n').filter((l) => l.trim() !== '');
  const columns = lines[0].split(',');
  const rows = lines.slice(1).map((l) => Float64Array.from(l.split(','), Number));
  return { columns, rows };
}

// a colour from MuJoCo's [0, 1] rgb, taken as sRGB like MuJoCo's own renderer shows it
function colour(r, g, b) {
  return new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace);
}

function material(rgba) {
  return new THREE.MeshStandardMaterial({
    color: colour(rgba[0], rgba[1], rgba[2]), roughness: 0.55, metalness: 0.15,
    transparent: rgba[3] < 1, opacity: rgba[3],
  });
}

// the shape of a geom or site in its own frame (MuJoCo's axis of symmetry is z; three's is y)
function shape(type, size, mesh) {
  let g = null;
  if (type === SPHERE) g = new THREE.SphereGeometry(size[0], 32, 16);
  if (type === ELLIPSOID) g = new THREE.SphereGeometry(1, 32, 16).scale(size[0], size[1], size[2]);
  if (type === BOX) g = new THREE.BoxGeometry(2 * size[0], 2 * size[1], 2 * size[2]);
  if (type === CYLINDER) g = new THREE.CylinderGeometry(size[0], size[0], 2 * size[1], 40).rotateX(Math.PI / 2);
  if (type === CAPSULE) g = new THREE.CapsuleGeometry(size[0], 2 * size[1], 10, 32).rotateX(Math.PI / 2);
  if (type === PLANE) g = new THREE.PlaneGeometry(2 * size[0], 2 * size[1]);
  if (type === MESH && mesh) g = mesh;
  return g;
}

// a mesh asset as flat-shaded triangles (d2k's meshes are polyhedra)
function meshGeometry(m, id) {
  const v0 = m.mesh_vertadr[id], nv = m.mesh_vertnum[id];
  const f0 = m.mesh_faceadr[id], nf = m.mesh_facenum[id];
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(m.mesh_vert.subarray(3 * v0, 3 * (v0 + nv))), 3));
  g.setIndex(Array.from(m.mesh_face.subarray(3 * f0, 3 * (f0 + nf))));
  const flat = g.toNonIndexed();
  flat.computeVertexNormals();
  return flat;
}

// the floor: MuJoCo's infinite plane as a large checkerboard in the template's colours
function floorMesh() {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const c = canvas.getContext('2d');
  c.fillStyle = 'rgb(77, 84, 92)';
  c.fillRect(0, 0, 64, 64);
  c.fillStyle = 'rgb(51, 56, 61)';
  c.fillRect(0, 0, 32, 32);
  c.fillRect(32, 32, 32, 32);
  const tex = new THREE.CanvasTexture(canvas);
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  tex.repeat.set(150, 150);  // 60 m / 150 = 0.4 m per repeat: 0.2 m squares
  tex.anisotropy = 4;
  const mesh = new THREE.Mesh(new THREE.PlaneGeometry(60, 60),
    new THREE.MeshStandardMaterial({ map: tex, roughness: 0.9, metalness: 0 }));
  mesh.receiveShadow = true;
  return mesh;
}

// the sky: MuJoCo's gradient skybox of the template, light above, dark below
function skyTexture() {
  const canvas = document.createElement('canvas');
  canvas.width = 4;
  canvas.height = 256;
  const c = canvas.getContext('2d');
  const grad = c.createLinearGradient(0, 0, 0, 256);
  grad.addColorStop(0, 'rgb(153, 179, 204)');
  grad.addColorStop(1, 'rgb(26, 26, 38)');
  c.fillStyle = grad;
  c.fillRect(0, 0, 4, 256);
  const tex = new THREE.CanvasTexture(canvas);
  tex.colorSpace = THREE.SRGBColorSpace;
  return tex;
}

// writes a MuJoCo position and row-major 3x3 rotation into an object's matrix
function place(obj, pos, mat, i) {
  const p = 3 * i, r = 9 * i;
  obj.matrix.set(mat[r], mat[r + 1], mat[r + 2], pos[p],
    mat[r + 3], mat[r + 4], mat[r + 5], pos[p + 1],
    mat[r + 6], mat[r + 7], mat[r + 8], pos[p + 2],
    0, 0, 0, 1);
  obj.matrixWorldNeedsUpdate = true;
}

function line(points, color, dashed) {
  const g = new THREE.BufferGeometry().setFromPoints(points);
  const mat = dashed ? new THREE.LineDashedMaterial({ color, dashSize: 0.02, gapSize: 0.015 })
    : new THREE.LineBasicMaterial({ color });
  const l = new THREE.Line(g, mat);
  if (dashed) l.computeLineDistances();
  return l;
}

async function main() {
  if (location.protocol === 'file:') {
    fail('This page loads a WebAssembly module, which browsers refuse from file://. Serve the folder over http, ' +
      'e.g. python3 -m http.server -d THIS_FOLDER 8000, and open http://127.0.0.1:8000/ (see docs/viewer.md).');
    return;
  }
  const get = (file) => fetch(file).then((r) => { if (!r.ok) throw new Error('cannot fetch ' + file); return r; });
  const info = await get('view.json').then((r) => r.json());
  const [xml, csv, design] = await Promise.all([
    get('model.xml').then((r) => r.text()),
    info.trajectory ? get('trajectory.csv').then((r) => r.text()) : null,
    get('design.l').then((r) => r.text()),
  ]);
  const mujoco = await loadMujoco();
  mujoco.FS.writeFile('/model.xml', xml);
  const m = mujoco.MjModel.loadFromXML('/model.xml');
  const d = new mujoco.MjData(m);
  if (m.nkey > 0) mujoco.mj_resetDataKeyframe(m, d, 0);
  const qpos0 = Float64Array.from(d.qpos);
  const JOINT = mujoco.mjtObj.mjOBJ_JOINT.value;
  const jointId = new Map();
  for (let j = 0; j < m.njnt; j++) jointId.set(mujoco.mj_id2name(m, JOINT, j), j);
  // a posed .l file's joint values replace the keyframe's
  for (const [name, value] of Object.entries(info.pose || {})) qpos0[m.jnt_qposadr[jointId.get(name)]] = value;

  // trajectory columns to qpos indices: q:<joint> for scalar joints, q:<joint>:<k> otherwise
  const coordinate = new Map();
  for (let j = 0; j < m.njnt; j++) {
    const name = mujoco.mj_id2name(m, JOINT, j);
    const n = m.jnt_type[j] === 0 ? 7 : m.jnt_type[j] === 1 ? 4 : 1;
    for (let k = 0; k < n; k++) coordinate.set('q:' + name + (n > 1 ? ':' + k : ''), m.jnt_qposadr[j] + k);
  }
  const traj = csv ? parseCsv(csv) : { columns: ['time'], rows: [Float64Array.of(0)] };
  const qcols = [];
  traj.columns.forEach((c, i) => { if (coordinate.has(c)) qcols.push([i, coordinate.get(c)]); });
  const col = (name) => traj.columns.indexOf(name);

  // renderer, scene, lights
  const host = $('scene');
  if (!csv) {  // no trajectory, nothing to plot: the 3D view takes the strip's place
    $('strip').hidden = true;
    host.style.bottom = '64px';
  }
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(host.clientWidth, host.clientHeight);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFSoftShadowMap;
  host.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = skyTexture();
  scene.add(new THREE.HemisphereLight(0xdde6f0, 0x30343a, 1.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  sun.shadow.bias = -0.0005;
  scene.add(sun, sun.target);

  // one three.js object per visible geom and site (MuJoCo shows groups 0-2 by default)
  const geoms = [], sites = [], robot = [];
  const meshes = new Map();
  for (let g = 0; g < m.ngeom; g++) {
    if (m.geom_group[g] > 2) continue;
    const type = m.geom_type[g];
    const size = m.geom_size.subarray(3 * g, 3 * g + 3);
    if (type === PLANE && m.geom_bodyid[g] === 0 && size[0] === 0) {
      scene.add(floorMesh());  // the infinite floor
      continue;
    }
    let meshGeom = null;
    if (type === MESH) {
      const id = m.geom_dataid[g];
      if (!meshes.has(id)) meshes.set(id, meshGeometry(m, id));
      meshGeom = meshes.get(id);
    }
    const geometry = shape(type, size, meshGeom);
    if (!geometry) continue;
    let rgba = Array.from(m.geom_rgba.subarray(4 * g, 4 * g + 4));
    const mat = m.geom_matid[g];
    if (mat >= 0 && rgba.every((v, k) => Math.abs(v - DEFAULT_RGBA[k]) < 1e-6)) {
      rgba = Array.from(m.mat_rgba.subarray(4 * mat, 4 * mat + 4));
    }
    const obj = new THREE.Mesh(geometry, material(rgba));
    obj.matrixAutoUpdate = false;
    obj.castShadow = obj.receiveShadow = true;
    scene.add(obj);
    geoms.push([g, obj]);
    if (m.geom_bodyid[g] !== 0) robot.push(obj);
  }
  for (let s = 0; s < m.nsite; s++) {
    if (m.site_group[s] > 2) continue;
    const geometry = shape(m.site_type[s], m.site_size.subarray(3 * s, 3 * s + 3), null);
    if (!geometry) continue;
    const obj = new THREE.Mesh(geometry, material(Array.from(m.site_rgba.subarray(4 * s, 4 * s + 4))));
    obj.matrixAutoUpdate = false;
    scene.add(obj);
    sites.push([s, obj]);
    if (m.site_bodyid[s] !== 0) robot.push(obj);
  }

  // recorded tool and target paths, and the current target
  const paths = new THREE.Group();
  const targets = [];
  for (let k = 0; col('tcp' + k + '.x') >= 0; k++) {
    const [tx, ty, tz] = ['x', 'y', 'z'].map((a) => col('tcp' + k + '.' + a));
    const [gx, gy, gz] = ['x', 'y', 'z'].map((a) => col('target' + k + '.' + a));
    const tool = traj.rows.map((r) => new THREE.Vector3(r[tx], r[ty], r[tz]));
    paths.add(line(tool, 0xf28e2b, false));
    if (gx >= 0) {
      const goal = traj.rows.filter((r) => Number.isFinite(r[gx])).map((r) => new THREE.Vector3(r[gx], r[gy], r[gz]));
      paths.add(line(goal, 0x59c1e8, true));
      const marker = new THREE.Mesh(new THREE.SphereGeometry(0.012, 20, 10),
        new THREE.MeshBasicMaterial({ color: 0x59c1e8, transparent: true, opacity: 0.8 }));
      paths.add(marker);
      targets.push([marker, gx, gy, gz]);
    }
  }
  scene.add(paths);

  let dirty = true;  // the picture is out of date
  // every object at the poses MuJoCo computes for d.qpos
  function show() {
    dirty = true;
    mujoco.mj_forward(m, d);
    const gx = d.geom_xpos, gm = d.geom_xmat, sx = d.site_xpos, sm = d.site_xmat;
    for (const [g, obj] of geoms) place(obj, gx, gm, g);
    for (const [s, obj] of sites) place(obj, sx, sm, s);
  }
  let manual = null;  // qpos set by the joint sliders, or null to follow the trajectory
  let strip = null, sliders = [];
  // pose one frame: the trajectory's joint positions into qpos, then every object
  function pose(i) {
    manual = null;
    api.manual = false;
    const row = traj.rows[i];
    d.qpos.set(qpos0);
    for (const [c, q] of qcols) d.qpos[q] = row[c];
    show();
    for (const [marker, x, y, z] of targets) {
      marker.visible = Number.isFinite(row[x]);
      if (marker.visible) marker.position.set(row[x], row[y], row[z]);
    }
    api.frame = i;
    $('time').value = String(i);
    $('clock').textContent = 't = ' + row[0].toFixed(3) + ' s / ' + traj.rows[traj.rows.length - 1][0].toFixed(2) + ' s';
    $('pose-mode').textContent = '';
    for (const s of sliders) s.update();
    if (strip) strip.draw(i);
  }

  // the camera frames the robot's first pose, the via points and the paths, as d2k render does
  pose(0);
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  for (const obj of robot) box.expandByObject(obj);
  for (const [, obj] of sites) box.expandByObject(obj);
  box.expandByObject(paths);
  if (box.isEmpty()) box.setFromCenterAndSize(new THREE.Vector3(0, 0, 0.5), new THREE.Vector3(1, 1, 1));
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const camera = new THREE.PerspectiveCamera(45, host.clientWidth / host.clientHeight, 0.01, 100);
  camera.up.set(0, 0, 1);
  const az = 135 * Math.PI / 180, el = -25 * Math.PI / 180;  // MuJoCo's free camera angles of d2k render
  const forward = new THREE.Vector3(Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el));
  // from the distance at which the box's sphere fits, come closer while the box's corners stay in view
  const corners = [];
  for (let k = 0; k < 8; k++) {
    corners.push(new THREE.Vector3(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z));
  }
  const fits = (dist) => {
    camera.position.copy(sphere.center).addScaledVector(forward, -dist);
    camera.lookAt(sphere.center);
    camera.updateMatrixWorld(true);
    return corners.every((c) => { const p = c.clone().project(camera); return Math.abs(p.x) < 0.9 && Math.abs(p.y) < 0.9; });
  };
  let distance = sphere.radius / Math.sin(22.5 * Math.PI / 180);
  for (let k = 0; k < 40 && fits(0.95 * distance); k++) distance *= 0.95;
  camera.position.copy(sphere.center).addScaledVector(forward, -distance);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);
  controls.enableDamping = true;
  controls.update();
  const reach = Math.max(1, 2 * sphere.radius);
  scene.fog = new THREE.Fog(0x8a9bb0, 4 * reach, 14 * reach);  // the floor fades into the sky at the horizon
  sun.position.copy(sphere.center).add(new THREE.Vector3(-0.3, 0.3, 1).multiplyScalar(5 * reach));
  sun.target.position.copy(sphere.center);
  Object.assign(sun.shadow.camera, { left: -reach, right: reach, top: reach, bottom: -reach, near: 0.1, far: 20 * reach });
  sun.shadow.camera.updateProjectionMatrix();

  // the strip: torques against ratings and the path error, with the frame's cursor
  if (csv) {
    strip = makeStrip($('strip-canvas'), $('strip-legend'), traj, info.actuators || [], (i) => api.setFrame(i));
    strip.draw(api.frame);
  }
  sliders = jointSliders();
  $('joints').hidden = sliders.length === 0;
  $('save-l').addEventListener('click', () => download(posedDesign(), baseName() + '_pose.l', 'text/plain'));
  $('save-png').addEventListener('click', () => {
    renderer.render(scene, camera);
    renderer.domElement.toBlob((png) => download(png, baseName() + '.png', 'image/png'), 'image/png');
  });

  // one slider per hinge and slide joint (Darwin2K's displayCfg): moving one poses the design
  // by hand from the frame shown, and pauses playback
  function jointSliders() {
    const list = [];
    for (let j = 0; j < m.njnt; j++) {
      const type = m.jnt_type[j];
      if (type !== 2 && type !== 3) continue;  // mjJNT_SLIDE, mjJNT_HINGE
      const name = mujoco.mj_id2name(m, JOINT, j), adr = m.jnt_qposadr[j];
      let lo = m.jnt_range[2 * j], hi = m.jnt_range[2 * j + 1];
      if (!(lo < hi)) [lo, hi] = type === 3 ? [-Math.PI, Math.PI] : [-1, 1];
      const label = document.createElement('label');
      const value = document.createElement('span');
      value.className = 'value';
      const input = document.createElement('input');
      Object.assign(input, { type: 'range', min: String(lo), max: String(hi), step: String((hi - lo) / 1000) });
      input.dataset.joint = name;
      label.append(name, value, input);
      $('joint-sliders').append(label);
      const shown = (q) => type === 3 ? (q * 180 / Math.PI).toFixed(1) + '\u00b0' : (1000 * q).toFixed(1) + ' mm';
      const update = () => { input.value = String(d.qpos[adr]); value.textContent = shown(d.qpos[adr]); };
      input.addEventListener('input', () => setJoint(name, Number(input.value)));
      list.push({ name, adr, update });
    }
    return list;
  }
  function setJoint(name, q) {
    const s = sliders.find((x) => x.name === name);
    if (!s) throw new Error('no joint slider ' + name);
    setPlaying(false);
    if (!manual) manual = Float64Array.from(d.qpos);
    manual[s.adr] = q;
    d.qpos.set(manual);
    show();
    for (const x of sliders) x.update();
    api.manual = true;
    $('pose-mode').textContent = '(posed by hand)';
  }
  // design.l with the pose of every slider joint (docs/configuration-format.md)
  function posedDesign() {
    const text = design.replace(/\(pose[^]*$/, '').trimEnd();
    return text + '\n(pose' + sliders.map((s) => ' (' + s.name + ' ' + String(d.qpos[s.adr]) + ')').join('') + ')\n';
  }
  function baseName() { return info.title.split(' ')[0].replace(/\.l$/, ''); }
  function download(content, name, type) {
    const blob = content instanceof Blob ? content : new Blob([content], { type });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }

  // playback in simulated time: the frame shown is the last one at or before the clock
  const slider = $('time'), button = $('play');
  const times = traj.rows.map((r) => r[0]);
  slider.max = String(traj.rows.length - 1);
  slider.disabled = button.disabled = traj.rows.length < 2;
  let clock = 0, last = 0;
  function frameAt(t) {
    let lo = 0, hi = times.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function setPlaying(on) {
    api.playing = on && traj.rows.length > 1;
    button.textContent = api.playing ? 'Pause' : 'Play';
    if (api.playing && api.frame >= traj.rows.length - 1) pose(0);
    else if (api.playing && manual) pose(api.frame);  // back from a pose by hand
    clock = times[api.frame];
    last = performance.now();
  }
  button.addEventListener('click', () => setPlaying(!api.playing));
  slider.addEventListener('input', () => { setPlaying(false); pose(Number(slider.value)); });
  window.addEventListener('keydown', (e) => { if (e.code === 'Space' && !button.disabled) { e.preventDefault(); setPlaying(!api.playing); } });
  window.addEventListener('resize', () => {
    renderer.setSize(host.clientWidth, host.clientHeight);
    camera.aspect = host.clientWidth / host.clientHeight;
    camera.updateProjectionMatrix();
    if (strip) strip.draw(api.frame);
    dirty = true;
  });

  // draws only when something changed: a pose, the camera, the window size
  renderer.setAnimationLoop(() => {
    if (api.playing) {
      const now = performance.now();
      clock += (now - last) / 1000 * Number($('speed').value);
      last = now;
      if (clock >= times[times.length - 1]) { pose(times.length - 1); setPlaying(false); } else pose(frameAt(clock));
    }
    if (controls.update()) dirty = true;
    if (!dirty) return;
    dirty = false;
    renderer.render(scene, camera);
    api.rendered++;
  });

  // the page's state, and hooks for tests
  const title = info.title;
  document.title = 'd2k view: ' + title;
  $('title').textContent = title;
  $('info').textContent = 'MuJoCo ' + mujoco.mj_versionString() + ' \u00b7 ' + (m.nbody - 1) + ' bodies \u00b7 ' +
    m.njnt + ' joints \u00b7 ' + (csv ? traj.rows.length + ' frames' : 'no trajectory: initial pose');
  // the legend names what is drawn
  $('legend-tool').hidden = col('tcp0.x') < 0;
  $('legend-target').hidden = targets.length === 0;
  $('legend-via').hidden = !sites.some(([s]) => m.site_bodyid[s] === 0);
  $('legend').hidden = $('legend-tool').hidden && $('legend-target').hidden && $('legend-via').hidden;
  api.frames = traj.rows.length;
  api.setFrame = (i) => { setPlaying(false); pose(Math.max(0, Math.min(traj.rows.length - 1, i))); };
  api.play = () => setPlaying(true);
  api.pause = () => setPlaying(false);
  api.showRobot = (on) => { for (const obj of robot) obj.visible = on; dirty = true; };
  api.setJoint = setJoint;
  api.joints = () => Object.fromEntries(sliders.map((s) => [s.name, d.qpos[s.adr]]));
  api.posedDesign = posedDesign;
  api.strip = strip && { peaks: strip.peaks, errorPeak: strip.errorPeak, cursor: strip.cursor };
  api.ready = true;
  document.body.dataset.state = 'ready';
  if (!new URLSearchParams(location.search).has('paused')) setPlaying(true);
}

main().catch((e) => fail('The viewer failed: ' + (e && e.message ? e.message : e)));
