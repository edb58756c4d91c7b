// Seams (polylines), obstacle boxes (wireframes) and plan targets (dots and arrows), drawn on
// top of everything (no depth test) with lines a few pixels wide. Shapes: crates/swath-view/src/overlays.rs.
import * as THREE from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';

/** Colours of the overlays, as the README lists them. */
export const COLOURS = { seams: 0xff00ff, boxes: 0xffa000, path: 0x00e0ff, arrows: 0xffff00 };
const BOX_EDGES = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]];

function lineMaterial(colour, widthPx) {
  return new LineMaterial({ color: colour, linewidth: widthPx, depthTest: false, transparent: true });
}

function onTop(object) {
  object.renderOrder = 10;
  object.frustumCulled = false;
  return object;
}

/** Builds the overlay `value` (from /api/items/i/overlay); `scale` (mm) sizes the arrows. */
export function overlayObject(value, name, scale, materials) {
  const group = new THREE.Group();
  group.name = name;
  const add = (object, material) => { materials.push(material); group.add(onTop(object)); };
  if (value.kind === 'seams') {
    value.polylines.forEach((points, k) => {
      const ring = value.closed[k] && points.length > 2 ? [...points, points[0]] : points;
      if (ring.length < 2) return;
      const g = new LineGeometry();
      g.setPositions(ring.flat());
      const m = lineMaterial(COLOURS.seams, 4);
      add(new Line2(g, m), m);
    });
  } else if (value.kind === 'boxes') {
    const flat = value.boxes.flatMap((c) => BOX_EDGES.flatMap(([a, b]) => [...c[a], ...c[b]]));
    const g = new LineSegmentsGeometry();
    g.setPositions(flat);
    const m = lineMaterial(COLOURS.boxes, 3);
    add(new LineSegments2(g, m), m);
  } else if (value.kind === 'path') {
    addPath(value.targets, scale, add);
  }
  return group;
}

function addPath(targets, scale, add) {
  const length = 0.05 * scale;
  if (targets.length > 1) {
    const g = new LineGeometry();
    g.setPositions(targets.flatMap((t) => t.position));
    const m = lineMaterial(COLOURS.path, 2);
    add(new Line2(g, m), m);
  }
  const arrows = targets.flatMap((t) => [...t.position, ...t.position.map((v, k) => v + length * t.z_axis[k])]);
  const g = new LineSegmentsGeometry();
  g.setPositions(arrows);
  const m = lineMaterial(COLOURS.arrows, 3);
  add(new LineSegments2(g, m), m);
  const cone = new THREE.ConeGeometry(0.15 * length, 0.3 * length, 12);
  cone.translate(0, -0.15 * length, 0);
  const coneMaterial = new THREE.MeshBasicMaterial({ color: COLOURS.arrows, depthTest: false, transparent: true });
  const heads = new THREE.InstancedMesh(cone, coneMaterial, targets.length);
  const up = new THREE.Vector3(0, 1, 0);
  targets.forEach((t, k) => {
    const dir = new THREE.Vector3(...t.z_axis).normalize();
    const tip = new THREE.Vector3(...t.position).addScaledVector(dir, length);
    heads.setMatrixAt(k, new THREE.Matrix4().compose(tip, new THREE.Quaternion().setFromUnitVectors(up, dir), new THREE.Vector3(1, 1, 1)));
  });
  add(heads, coneMaterial);
  const dots = new THREE.BufferGeometry();
  dots.setAttribute('position', new THREE.Float32BufferAttribute(targets.flatMap((t) => t.position), 3));
  const dotMaterial = new THREE.PointsMaterial({ color: COLOURS.path, size: 8, sizeAttenuation: false, depthTest: false, transparent: true });
  add(new THREE.Points(dots, dotMaterial), dotMaterial);
}
