// swath view's page: loads /api/scene, builds each item, wires the panel, exposes window.swath
// for scripts and tests (README.md in the web folder).
import * as THREE from 'three';
import { Viewer } from './viewer.js';
import { LodCloud } from './cloud.js';
import { meshFromBlob } from './mesh.js';
import { overlayObject } from './overlays.js';
import { Panel } from './panel.js';

const params = new URLSearchParams(location.search);
const style = {
  mode: 'height',
  palette: 'rainbow',
  pointSize: Number(params.get('size') ?? 2),
  budget: Number(params.get('budget') ?? 2_000_000),
};
const started = performance.now();
const viewer = new Viewer(document.getElementById('view'));
const clouds = [];
const meshes = [];
const objects = [];
const picks = [];
let scene = null;
let itemsLoading = 0;
let bounds = new THREE.Box3();
let readyAt = null;
let firstPointsAt = null;
let error = null;
const waiters = [];

const api = {
  ready: false,
  /** Column-major 4×4 view matrix (world → camera), as WebGL takes it. */
  get viewMatrix() { return viewer.camera.matrixWorldInverse.toArray(); },
  /** Column-major 4×4 projection matrix (camera → clip). */
  get projectionMatrix() { return viewer.camera.projectionMatrix.toArray(); },
  /** Canvas size in CSS pixels (the frame the matrices map to). */
  get viewport() { const { width, height } = viewer.size(); return { width, height }; },
  get error() { return error; },
  scene: () => scene,
  setColourMode: (mode, palette) => { style.mode = mode; if (palette) style.palette = palette; restyle(); return whenReady(); },
  setPointSize: (px) => { style.pointSize = px; restyle(); return whenReady(); },
  setBudget: (points) => { style.budget = points; restyle(); return whenReady(); },
  fit: () => { viewer.fit(bounds); return whenReady(); },
  setView: (eye, target) => { viewer.setView(new THREE.Vector3(...eye), new THREE.Vector3(...target)); return whenReady(); },
  /** Picks at canvas pixel (x, y) like a click: {item, position, attributes}, or null. */
  pick: (x, y) => pick(x, y),
  picks: () => picks.slice(),
  whenReady: () => whenReady(),
  stats: () => ({
    points_shown: clouds.reduce((s, c) => s + (c.shown ?? 0), 0),
    nodes_loaded: clouds.reduce((s, c) => s + c.nodes.filter((n) => n.points).length, 0),
    bytes_loaded: clouds.reduce((s, c) => s + c.bytes, 0),
    first_points_ms: firstPointsAt, ready_ms: readyAt, frames: viewer.frames,
  }),
};
window.swath = api;
const panel = new Panel(api, style, () => restyle(), () => viewer.fit(bounds));

function whenReady() {
  api.ready = false;
  return new Promise((resolve) => { waiters.push(resolve); viewer.request(); });
}

function range(mode) {
  if (mode === 'height') {
    const z = clouds.map((c) => c.summary.bounds);
    if (z.length === 0) return { lo: bounds.min.z, hi: bounds.max.z, unit: 'mm' };
    return { lo: Math.min(...z.map((b) => b.min[2])), hi: Math.max(...z.map((b) => b.max[2])), unit: 'mm' };
  }
  const attrs = clouds.flatMap((c) => c.meta.attributes.filter((a) => a.name === mode));
  if (attrs.length === 0) return { lo: 0, hi: 1, unit: '' };
  return { lo: Math.min(...attrs.map((a) => a.min)), hi: Math.max(...attrs.map((a) => a.max)), unit: attrs[0].unit };
}

function restyle() {
  const r = range(style.mode);
  for (const c of clouds) {
    const has = style.mode === 'height' || c.meta.attributes.some((a) => a.name === style.mode);
    c.setStyle({ ...style, mode: has ? style.mode : 'height', ...(has ? r : range('height')) });
  }
  panel.legend(style.mode, style.palette, r);
  viewer.request();
}

// Before each frame: the clouds choose their nodes; after it, waiting scripts hear when all is loaded.
/** Lets every cloud choose its nodes for the current camera (and start their loads). */
function refine() {
  const { height } = viewer.size();
  viewer.camera.updateMatrixWorld();
  for (const c of clouds) c.update(viewer.camera, height, style.budget / Math.max(clouds.length, 1));
}

viewer.beforeRender.push(() => {
  refine();
  const shown = clouds.reduce((s, c) => s + (c.shown ?? 0), 0);
  if (shown > 0 && firstPointsAt === null) firstPointsAt = performance.now() - started;
  const settled = scene !== null && itemsLoading === 0 && clouds.every((c) => c.settled());
  panel.status(api.stats(), clouds);
  if (settled) {
    requestAnimationFrame(() => {
      if (itemsLoading > 0 || !clouds.every((c) => c.settled())) return;
      if (readyAt === null) readyAt = performance.now() - started;
      api.ready = true;
      while (waiters.length) waiters.shift()();
    });
  }
});

function pick(x, y) {
  const { width, height } = viewer.size();
  viewer.camera.updateMatrixWorld();
  let best = null;
  for (const c of clouds) {
    const p = c.pick(x, y, viewer.camera, width, height, style.pointSize / 2 + 1);
    if (p && (!best || p.depth < best.depth)) best = p;
  }
  if (!best && meshes.length) {
    const ray = new THREE.Raycaster();
    ray.setFromCamera(new THREE.Vector2((x / width) * 2 - 1, 1 - (y / height) * 2), viewer.camera);
    const hit = ray.intersectObjects(meshes, false)[0];
    if (hit) best = { item: hit.object.name, position: hit.point.toArray(), attributes: {}, depth: hit.distance };
  }
  if (best) {
    picks.push(best);
    if (picks.length > 2) picks.shift();
  }
  panel.picked(picks, best);
  markPicks();
  return best;
}

// The picks on screen: white dots, and the line between two.
const pickMarks = new THREE.Points(new THREE.BufferGeometry(),
  new THREE.PointsMaterial({ color: 0xffffff, size: 9, sizeAttenuation: false, depthTest: false, transparent: true }));
const pickLine = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xffffff, depthTest: false, transparent: true }));
for (const o of [pickMarks, pickLine]) { o.renderOrder = 20; o.frustumCulled = false; viewer.scene.add(o); }

function markPicks() {
  const flat = picks.flatMap((p) => p.position);
  for (const o of [pickMarks, pickLine]) {
    o.geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    o.geometry.computeBoundingSphere();
  }
  pickLine.visible = picks.length === 2;
  viewer.request();
}

/** Builds item `i` once its data has come; the camera is already placed from /api/scene's bounds. */
async function loadItem(s, i, scale) {
  let object;
  if (s.kind === 'cloud') {
    const meta = await (await fetch(`/api/items/${i}/lod`)).json();
    const cloud = new LodCloud(i, s, meta, () => { refine(); viewer.request(); });
    clouds.push(cloud);
    object = cloud.group;
  } else if (s.kind === 'mesh') {
    object = meshFromBlob(await (await fetch(`/api/items/${i}/mesh`)).arrayBuffer(), s.name);
    meshes.push(object);
  } else {
    object = overlayObject(await (await fetch(`/api/items/${i}/overlay`)).json(), s.name, scale, viewer.lineMaterials);
    viewer.resize();
  }
  objects[i].add(object);
  panel.modes(['height', ...new Set(clouds.flatMap((c) => c.meta.attributes.map((a) => a.name)))]);
  restyle();
}

async function load() {
  const res = await fetch('/api/scene');
  if (!res.ok) throw new Error(`/api/scene: HTTP ${res.status}`);
  const listed = await res.json();
  listed.items.forEach((s) => bounds.union(new THREE.Box3(new THREE.Vector3(...s.bounds.min), new THREE.Vector3(...s.bounds.max))));
  const scale = bounds.getSize(new THREE.Vector3()).length();
  listed.items.forEach((s, i) => { objects[i] = new THREE.Group(); objects[i].name = s.name; viewer.scene.add(objects[i]); });
  panel.items(listed.items, objects, () => viewer.request());
  viewer.fit(bounds);
  itemsLoading = listed.items.length;
  scene = listed;
  // Each item is drawn as soon as it has come (a cloud's first nodes need not wait for a large mesh).
  await Promise.all(listed.items.map((s, i) => loadItem(s, i, scale).finally(() => { itemsLoading -= 1; viewer.request(); })));
}

load().catch((e) => { error = String(e); panel.error(error); });
