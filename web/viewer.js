// The gallery's 3D viewer: each figure's glTF (exported by FACT Studio, render/gltf.h) in an
// orbitable WebGL view beside its ray-traced image. Bundled with three.js into one classic
// script (CMake runs esbuild), because a page opened from file:// may load classic scripts
// but neither ES modules nor files by fetch: each model arrives as a script too,
// FIGURE.glb.js, which hands its bytes (base64) to factModel().
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { attachActuation } from './actuation.js';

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
  if (viewer.onClose) viewer.onClose();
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
  // The file is y-up, as glTF is: its root node "robot" turns the scene's z-up frame to +y.
  // This viewer works in the scene's own frame (z up, as the figures are drawn), so it undoes
  // the turn; the families of parts hang from the root.
  const robotRoot = gltf.scene.children.find((g) => g.name === 'robot');
  if (robotRoot) robotRoot.quaternion.identity();
  gltf.scene.updateMatrixWorld(true);
  const families = (robotRoot || gltf.scene).children.filter((g) => !g.isCamera && !g.getObjectByProperty('isCamera', true));

  // The robots stand along z: orbit about z, from the same side the figures are drawn from.
  const bounds = new THREE.Box3().setFromObject(gltf.scene);
  const centre = bounds.getCenter(new THREE.Vector3()), radius = bounds.getSize(new THREE.Vector3()).length() / 2 || 1;
  const camera = new THREE.PerspectiveCamera(30, width / height, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  const distance = radius / Math.sin((15 * Math.PI) / 180);
  const az = (-35 * Math.PI) / 180, el = (25 * Math.PI) / 180;
  const home = new THREE.Vector3(centre.x + distance * Math.sin(az) * Math.cos(el), centre.y - distance * Math.cos(az) * Math.cos(el), centre.z + distance * Math.sin(el));
  camera.position.copy(home);
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(centre);

  // Labels in 3D: the figure's own (the glTF's "labels" node, each with its text in extras),
  // and whatever the Actuation panel adds, placed over the canvas where their anchors project.
  const frame = document.createElement('div');
  frame.className = 'frame';
  const layer = document.createElement('div');
  layer.className = 'labels3d';
  frame.append(canvas, layer);
  const overlays = [];
  const labelGroup = families.find((g) => g.name === 'labels');
  for (const node of labelGroup ? labelGroup.children : [])
    if (node.userData && node.userData.label) overlays.push({ object: node, text: node.userData.label, at: () => node.getWorldPosition(new THREE.Vector3()), color: node.userData.color });
  const placeLabels = () => {
    while (layer.children.length < overlays.length) layer.append(document.createElement('span'));
    overlays.forEach((o, k) => {
      const tag = layer.children[k];
      const at = o.at();
      let visible = !!at;
      for (let p = o.object; p && visible; p = p.parent) visible = p.visible;
      const q = visible ? at.clone().project(camera) : null;
      if (!q || q.z > 1 || Math.abs(q.x) > 1 || Math.abs(q.y) > 1) {
        tag.hidden = true;
        return;
      }
      tag.hidden = false;
      tag.textContent = o.text;
      if (o.color) tag.style.color = 'rgb(' + o.color.map((c) => Math.round(255 * c)).join(',') + ')';
      tag.style.left = ((q.x + 1) / 2) * 100 + '%';
      tag.style.top = ((1 - q.y) / 2) * 100 + '%';
    });
  };
  const draw = () => {
    sun.position.copy(camera.position).add(new THREE.Vector3(0, 0, radius));
    renderer.render(scene, camera);
    placeLabels();
  };
  controls.addEventListener('change', draw);
  controls.update();
  draw();

  // The key: a switch for each family of the figure (mechanism, constraint lines, spaces,
  // motions...), with its colour; labels have their own switch.
  const switches = document.createElement('div');
  switches.className = 'families key';
  for (const group of families) {
    if (!group.name) continue;
    const label = document.createElement('label');
    const tick = document.createElement('input');
    tick.type = 'checkbox';
    tick.checked = true;
    tick.dataset.family = group.name;
    tick.addEventListener('change', () => {
      group.visible = tick.checked;
      draw();
    });
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    let mesh = null;
    group.traverse((o) => (mesh = mesh || (o.isMesh ? o : null)));
    if (mesh && mesh.material && mesh.material.color) swatch.style.background = '#' + mesh.material.color.getHexString();
    label.append(tick, swatch, ' ' + group.name.replace(/_/g, ' '));  // three.js writes node names with _ for spaces
    switches.append(label);
  }
  const resetView = document.createElement('button');
  resetView.type = 'button';
  resetView.className = 'reset-view';
  resetView.textContent = 'Reset view';
  resetView.addEventListener('click', () => {
    camera.position.copy(home);
    controls.target.copy(centre);
    controls.update();
    draw();
  });
  const hint = document.createElement('p');
  hint.className = 'hint';
  hint.textContent = 'Drag to orbit, scroll to zoom, right-drag to pan.';
  hint.append(' ', resetView);
  box.replaceChildren(frame, switches, hint);
  box.classList.add('open');
  const viewer = { id, box, button, canvas, renderer, draw, scene, camera, radius, overlays };
  box.factViewer = viewer;
  open.push(viewer);
  box.dataset.ready = 'true';
  if (box.dataset.robot) attachActuation(viewer).catch((e) => { box.dataset.actuation = 'error: ' + e.message; });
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
