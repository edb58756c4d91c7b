// A mesh blob (crates/swath-view/src/mesh_blob.rs) as a shaded THREE.Mesh; vertex colours
// (e.g. `swath deviation`'s) when the file has them.
import * as THREE from 'three';

export function meshFromBlob(buffer, name) {
  const [n, t, flags] = new Uint32Array(buffer, 0, 4);
  let offset = 16;
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(buffer, offset, 3 * n), 3));
  offset += 12 * n;
  if (flags & 1) {
    geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(buffer, offset, 3 * n), 3));
    offset += 12 * n;
  }
  geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(buffer, offset, 3 * t), 1));
  offset += 12 * t;
  const coloured = (flags & 2) !== 0;
  if (coloured) geometry.setAttribute('color', new THREE.BufferAttribute(new Uint8Array(buffer, offset, 3 * n), 3, true));
  if (!(flags & 1)) geometry.computeVertexNormals();
  const material = new THREE.MeshStandardMaterial({
    color: coloured ? 0xffffff : 0xb8bcc4, vertexColors: coloured, side: THREE.DoubleSide, roughness: 0.7, metalness: 0.05,
  });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = name;
  return mesh;
}
