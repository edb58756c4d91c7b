// A cloud's level-of-detail octree (served by swath view, layout in crates/swath-view/src/lod):
// nodes are fetched coarse to fine, largest on screen first, within a point budget, and drawn as
// THREE.Points with one shader whose colour mode and range are uniforms.
import * as THREE from 'three';
import { RAMP_GLSL } from './palette.js';

export const MODES = { height: 0, intensity: 1, width: 2, scan_id: 3, rgb: 4 };
const MIN_NODE_PIXELS = 60; // a node smaller than this on screen is not refined
const MAX_REQUESTS = 6;

const VERTEX = /* glsl */ `
uniform float pointSize;
uniform int mode;
uniform float lo;
uniform float hi;
uniform int grey;
attribute float intensity;
attribute float width;
attribute float scan_id;
attribute vec3 rgb;
varying vec3 vColour;
${RAMP_GLSL}
void main() {
  float v = mode == 0 ? position.z : mode == 1 ? intensity : mode == 2 ? width : scan_id;
  vColour = mode == 4 ? rgb : ramp((v - lo) / max(hi - lo, 1e-6), grey);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
  gl_PointSize = pointSize;
}`;

const FRAGMENT = /* glsl */ `
varying vec3 vColour;
void main() {
  vec2 d = gl_PointCoord - vec2(0.5);
  if (dot(d, d) > 0.25) discard;
  gl_FragColor = vec4(vColour, 1.0);
}`;

export class LodCloud {
  constructor(index, summary, meta, onChange) {
    this.index = index;
    this.summary = summary;
    this.meta = meta;
    this.onChange = onChange;
    this.group = new THREE.Group();
    this.group.name = summary.name;
    this.material = new THREE.ShaderMaterial({
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      uniforms: { pointSize: { value: 2 }, mode: { value: 0 }, lo: { value: 0 }, hi: { value: 1 }, grey: { value: 0 } },
    });
    this.nodes = meta.nodes.map((n, k) => ({
      k, ...n,
      box: new THREE.Box3(new THREE.Vector3(...n.cube.min), new THREE.Vector3(...n.cube.max)),
      points: null, loading: false, lastUsed: 0,
    }));
    this.pending = 0;
    this.wanted = [];
    this.bytes = 0;
    this.frame = 0;
  }

  /** Which nodes the camera needs, by screen size, within `budget` points; starts their loads. */
  update(camera, heightPx, budget) {
    this.frame += 1;
    const frustum = new THREE.Frustum().setFromProjectionMatrix(
      new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse));
    const factor = (0.5 * heightPx) / Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
    const eye = camera.position;
    const size = (node) => {
      const centre = node.box.getCenter(new THREE.Vector3());
      const r = node.box.getSize(new THREE.Vector3()).length() / 2;
      const d = Math.max(centre.distanceTo(eye), 1e-6);
      return d <= r ? Infinity : (r / d) * factor;
    };
    const queue = [{ node: this.nodes[0], priority: Infinity }];
    const wanted = [];
    let points = 0;
    while (queue.length > 0) {
      queue.sort((a, b) => a.priority - b.priority);
      const { node } = queue.pop();
      if (!frustum.intersectsBox(node.box)) continue;
      if (points + node.count > budget && wanted.length > 0) break;
      wanted.push(node);
      points += node.count;
      if (!node.points) continue; // refine only below loaded nodes
      for (const c of node.children) {
        const child = this.nodes[c];
        const priority = size(child);
        if (priority > MIN_NODE_PIXELS) queue.push({ node: child, priority });
      }
    }
    const keep = new Set(wanted.map((n) => n.k));
    for (const node of this.nodes) {
      if (node.points) node.points.visible = keep.has(node.k);
    }
    for (const node of wanted) node.lastUsed = this.frame;
    this.wanted = wanted;
    this.shown = wanted.filter((n) => n.points).reduce((s, n) => s + n.count, 0);
    for (const node of wanted) {
      if (this.pending >= MAX_REQUESTS) break;
      if (!node.points && !node.loading) this.load(node);
    }
    this.evict(2 * budget, keep);
  }

  /** True when every wanted node is loaded and nothing is in flight. */
  settled() {
    return this.pending === 0 && this.wanted.every((n) => n.points);
  }

  async load(node) {
    node.loading = true;
    this.pending += 1;
    try {
      const res = await fetch(`/api/items/${this.index}/nodes/${node.k}`);
      if (!res.ok) throw new Error(`node ${node.k}: HTTP ${res.status}`);
      const buffer = await res.arrayBuffer();
      node.points = this.decode(buffer, node.count);
      node.points.visible = false;
      this.group.add(node.points);
      this.bytes += buffer.byteLength;
    } catch (e) {
      this.error = String(e);
    } finally {
      node.loading = false;
      this.pending -= 1;
      this.onChange();
    }
  }

  decode(buffer, count) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(buffer, 0, 3 * count), 3));
    let offset = 12 * count;
    for (const a of this.meta.attributes) {
      if (a.storage === 'u16') {
        geometry.setAttribute(a.name, new THREE.BufferAttribute(new Uint16Array(buffer, offset, count), 1));
        offset += Math.ceil((2 * count) / 4) * 4;
      } else {
        geometry.setAttribute(a.name, new THREE.BufferAttribute(new Uint8Array(buffer, offset, 3 * count), 3, true));
        offset += Math.ceil((3 * count) / 4) * 4;
      }
    }
    geometry.boundingBox = null;
    const points = new THREE.Points(geometry, this.material);
    points.frustumCulled = false;
    return points;
  }

  /** Drops the least recently wanted nodes while more than `limit` points are loaded. */
  evict(limit, keep) {
    const loaded = this.nodes.filter((n) => n.points);
    let total = loaded.reduce((s, n) => s + n.count, 0);
    loaded.sort((a, b) => a.lastUsed - b.lastUsed);
    for (const node of loaded) {
      if (total <= limit) break;
      if (keep.has(node.k) || node.k === 0) continue;
      this.group.remove(node.points);
      node.points.geometry.dispose();
      this.bytes -= node.points.geometry.attributes.position.array.buffer.byteLength;
      node.points = null;
      total -= node.count;
    }
  }

  setStyle({ mode, palette, pointSize, lo, hi }) {
    const u = this.material.uniforms;
    u.mode.value = MODES[mode] ?? 0;
    u.grey.value = palette === 'grey' ? 1 : 0;
    u.pointSize.value = pointSize * window.devicePixelRatio;
    u.lo.value = lo;
    u.hi.value = hi;
  }

  /** The nearest visible point to pixel (x, y) within `radius` px: {position, attributes, depth}. */
  pick(x, y, camera, width, height, radius) {
    const m = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).elements;
    let best = null;
    for (const node of this.nodes) {
      if (!node.points || !node.points.visible) continue;
      const p = node.points.geometry.attributes.position.array;
      for (let i = 0; i < node.count; i += 1) {
        const px = p[3 * i], py = p[3 * i + 1], pz = p[3 * i + 2];
        const w = m[3] * px + m[7] * py + m[11] * pz + m[15];
        if (w <= 0) continue;
        const sx = ((m[0] * px + m[4] * py + m[8] * pz + m[12]) / w + 1) * 0.5 * width;
        const sy = (1 - (m[1] * px + m[5] * py + m[9] * pz + m[13]) / w) * 0.5 * height;
        const d2 = (sx - x) ** 2 + (sy - y) ** 2;
        if (d2 > radius * radius) continue;
        const depth = w;
        if (!best || depth < best.depth - 1e-3 || (Math.abs(depth - best.depth) < 1e-3 && d2 < best.d2)) {
          best = { depth, d2, node, i, position: [px, py, pz] };
        }
      }
    }
    if (!best) return null;
    const attributes = {};
    for (const a of this.meta.attributes) {
      const arr = best.node.points.geometry.attributes[a.name].array;
      attributes[a.name] = a.storage === 'u16' ? arr[best.i] : [arr[3 * best.i], arr[3 * best.i + 1], arr[3 * best.i + 2]];
    }
    return { item: this.summary.name, position: best.position, attributes, depth: best.depth };
  }
}
