// The scene, camera, controls and render-on-demand loop: z up, mm, everything in the frame
// of its file.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export class Viewer {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0x1e1f22);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(45, 1, 1, 1e6);
    this.camera.up.set(0, 0, 1);
    // A soft fill from above and a head light from just over the camera's shoulder, pointing
    // where the camera looks (its target rides with the camera), so faces shade by direction.
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 0.8));
    this.light = new THREE.DirectionalLight(0xffffff, 2.6);
    this.camera.add(this.light);
    this.camera.add(this.light.target);
    this.light.position.set(0.3, 0.6, 1);
    this.light.target.position.set(0, 0, -1);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.request());
    this.lineMaterials = [];
    this.beforeRender = [];
    this.frames = 0;
    this.scheduled = false;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  size() {
    return { width: this.container.clientWidth, height: this.container.clientHeight };
  }

  resize() {
    const { width, height } = this.size();
    this.renderer.setSize(width, height, false);
    this.renderer.domElement.style.width = `${width}px`;
    this.renderer.domElement.style.height = `${height}px`;
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
    for (const m of this.lineMaterials) if (m.resolution) m.resolution.set(width, height);
    this.request();
  }

  /** Schedules one frame. */
  request() {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(() => {
      this.scheduled = false;
      this.camera.updateMatrixWorld();
      for (const f of this.beforeRender) f();
      this.renderer.render(this.scene, this.camera);
      this.frames += 1;
    });
  }

  /** Looks at `box` (THREE.Box3) from the front-left-above, the whole box in view. */
  fit(box) {
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1);
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov) / 2);
    const dir = new THREE.Vector3(-0.55, -0.75, 0.6).normalize();
    this.setView(centre.clone().addScaledVector(dir, distance), centre, radius);
  }

  /** Puts the camera at `eye` looking at `target` (mm); `radius` sets the clipping planes. */
  setView(eye, target, radius) {
    const r = radius ?? eye.distanceTo(target);
    this.camera.position.copy(eye);
    this.camera.near = Math.max(r / 1000, 0.01);
    this.camera.far = eye.distanceTo(target) + 4 * r;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(target);
    this.controls.update();
    this.request();
  }
}
