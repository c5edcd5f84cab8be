// The gallery's 3D viewer: each figure's glTF (exported by FACT Studio, render/gltf.h) in an
// orbitable WebGL view beside its ray-traced image. Bundled with three.js into one classic
// script (CMake runs esbuild), because a page opened from file:// may load classic scripts
// but neither ES modules nor files by fetch: each model arrives as a script too,
// FIGURE.glb.js, which hands its bytes (base64) to factModel().
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const waiting = new Map();  // model id -> resolve(base64)
window.factModel = (id, data) => {
  const resolve = waiting.get(id);
  if (resolve) resolve(data);
};

function bytesOf(base64) {
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
  return bytes.buffer;
}

function loadModel(id, src) {
  return new Promise((resolve, reject) => {
    waiting.set(id, resolve);
    const s = document.createElement('script');
    s.src = src;
    s.onerror = () => reject(new Error('cannot load ' + src));
    document.head.appendChild(s);
  });
}

// At most this many live WebGL contexts: browsers drop the oldest beyond about sixteen.
const kMaxOpen = 6;
const open = [];

function close(viewer) {
  viewer.renderer.dispose();
  viewer.renderer.forceContextLoss();
  viewer.box.replaceChildren(viewer.button);
  viewer.box.classList.remove('open');
  open.splice(open.indexOf(viewer), 1);
}

async function show(box, button) {
  const id = box.dataset.id;
  button.disabled = true;
  button.textContent = 'Loading the 3D view...';
  const gltf = await new Promise(async (resolve, reject) => {
    try {
      const data = await loadModel(id, box.dataset.model);
      new GLTFLoader().parse(bytesOf(data), '', resolve, reject);
    } catch (e) {
      reject(e);
    }
  });
  while (open.length >= kMaxOpen) close(open[0]);

  const width = box.clientWidth || 480, height = Math.round(width * 0.75);
  const canvas = document.createElement('canvas');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  scene.add(sun);
  scene.add(gltf.scene);

  // The robots stand along z: orbit about z, from the same side the figures are drawn from.
  const bounds = new THREE.Box3().setFromObject(gltf.scene);
  const centre = bounds.getCenter(new THREE.Vector3()), radius = bounds.getSize(new THREE.Vector3()).length() / 2 || 1;
  const camera = new THREE.PerspectiveCamera(30, width / height, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  const distance = radius / Math.sin((15 * Math.PI) / 180);
  const az = (-35 * Math.PI) / 180, el = (25 * Math.PI) / 180;
  camera.position.set(centre.x + distance * Math.sin(az) * Math.cos(el), centre.y - distance * Math.cos(az) * Math.cos(el), centre.z + distance * Math.sin(el));
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);
  const draw = () => {
    sun.position.copy(camera.position).add(new THREE.Vector3(0, 0, radius));
    renderer.render(scene, camera);
  };
  controls.addEventListener('change', draw);
  controls.update();
  draw();

  // A switch for each family of the figure (mechanism, constraint lines, spaces, motions...).
  const switches = document.createElement('div');
  switches.className = 'families';
  for (const group of gltf.scene.children) {
    if (!group.name || group.name === 'labels') continue;
    const label = document.createElement('label');
    const tick = document.createElement('input');
    tick.type = 'checkbox';
    tick.checked = true;
    tick.dataset.family = group.name;
    tick.addEventListener('change', () => {
      group.visible = tick.checked;
      draw();
    });
    label.append(tick, ' ' + group.name.replace(/_/g, ' '));  // three.js writes node names with _ for spaces
    switches.append(label);
  }
  const hint = document.createElement('p');
  hint.className = 'hint';
  hint.textContent = 'Drag to orbit, scroll to zoom, right-drag to pan.';
  box.replaceChildren(canvas, switches, hint);
  box.classList.add('open');
  const viewer = { id, box, button, canvas, renderer, draw };
  open.push(viewer);
  box.dataset.ready = 'true';
  return viewer;
}

function attach() {
  for (const box of document.querySelectorAll('.viewer3d')) {
    const button = box.querySelector('button');
    if (!button) continue;
    button.addEventListener('click', () =>
      show(box, button).catch((e) => {
        button.textContent = 'The 3D view could not be shown: ' + e.message;
        box.dataset.ready = 'failed';
      }));
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', attach);
else attach();
