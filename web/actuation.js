// The Actuation panel of a 3D view: a slider per TCA chamber, one for a TCA's chambers alike
// and one per wire actuator, each within its calibrated range and starting at the operating
// point. A move solves the robot in the page (the model library compiled to WebAssembly,
// factstudio-live.js, app/web/live_module.cpp), warm from the last pose, and the view follows:
// the stage moves, the legs bend along their solved centre lines (geometry::bentAlong's rule)
// and the finite-screw axis is redrawn. The robot's description arrives as FIGURE.glb.robot.js
// (a page opened from file:// may load scripts, not fetch files), written by the same code
// as `factstudio export`'s.
import * as THREE from 'three';

const descriptions = new Map();  // figure id -> resolve(model description text)
window.factRobot = (id, text) => {
  const resolve = descriptions.get(id);
  if (resolve) resolve(text);
};

function loadScript(src) {
  return new Promise((resolve, reject) => {
    const s = document.createElement('script');
    s.src = src;
    s.onload = resolve;
    s.onerror = () => reject(new Error('cannot load ' + src));
    document.head.appendChild(s);
  });
}

function description(id, src) {
  return new Promise((resolve, reject) => {
    descriptions.set(id, resolve);
    loadScript(src).catch(reject);
  });
}

// One module for the page, loaded when the first panel opens.
let module = null;
function liveModule() {
  if (!module)
    module = loadScript('factstudio-live.js')
      .then(() => {
        if (typeof window.factLiveModule !== 'function') throw new Error('factstudio-live.js holds no solver');
        return window.factLiveModule();
      })
      .then((M) => ({
        load: M.cwrap('factLiveLoad', 'string', ['string', 'string']),
        solve: M.cwrap('factLiveSolve', 'string', ['number', 'string']),
        free: M.cwrap('factLiveFree', null, ['number']),
      }));
  return module;
}

function element(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  e.append(...children);
  return e;
}

const fmt = (x) => (Math.abs(x) < 1e-12 ? '0' : Number(x).toPrecision(4));
const fmtVec = (v) => (v ? '(' + v.map(fmt).join(', ') + ')' : '\u2013');

// A leg's mesh and its rest vertices in world coordinates, bent as bentAlong bends one: a
// vertex at axial coordinate s keeps its offset from the rest axis, turned by the frame at s
// relative to the frame at the base.
class BentLeg {
  constructor(mesh, ground, stage) {
    this.mesh = mesh;
    this.ground = new THREE.Vector3(...ground);
    this.axis = new THREE.Vector3(...stage).sub(this.ground).normalize();
    const p = mesh.geometry.attributes.position;
    this.rest = new Float64Array(p.count * 3);
    for (let i = 0; i < p.count; ++i) {
      this.rest[3 * i] = p.getX(i) + mesh.position.x;
      this.rest[3 * i + 1] = p.getY(i) + mesh.position.y;
      this.rest[3 * i + 2] = p.getZ(i) + mesh.position.z;
    }
  }
  bend(line) {
    if (!line || line.length < 2) return;
    const nodes = line.map(([s, x, y, z, qx, qy, qz, qw]) => ({ s, p: new THREE.Vector3(x, y, z), q: new THREE.Quaternion(qx, qy, qz, qw) }));
    const base = nodes[0].q.clone().invert();
    const s0 = nodes[0].s, s1 = nodes[nodes.length - 1].s;
    const p = this.mesh.geometry.attributes.position, origin = this.mesh.position;
    const v = new THREE.Vector3(), offset = new THREE.Vector3(), centre = new THREE.Vector3(), q = new THREE.Quaternion();
    for (let i = 0; i < p.count; ++i) {
      v.set(this.rest[3 * i], this.rest[3 * i + 1], this.rest[3 * i + 2]);
      const s = Math.min(Math.max(offset.copy(v).sub(this.ground).dot(this.axis), s0), s1);
      offset.copy(v).sub(this.ground).addScaledVector(this.axis, -s);
      let k = 1;
      while (k < nodes.length - 1 && nodes[k].s < s) ++k;
      const A = nodes[k - 1], B = nodes[k];
      const w = B.s > A.s ? (s - A.s) / (B.s - A.s) : 0;
      centre.copy(A.p).lerp(B.p, w);
      q.copy(A.q).slerp(B.q, w).multiply(base);
      offset.applyQuaternion(q).add(centre).sub(origin);
      p.setXYZ(i, offset.x, offset.y, offset.z);
    }
    p.needsUpdate = true;
    this.mesh.geometry.computeVertexNormals();
    this.mesh.geometry.computeBoundingSphere();
    this.mesh.geometry.computeBoundingBox();
  }
}

export async function attachActuation(viewer) {
  const { box, scene, draw, radius } = viewer;
  const panel = element('details', { class: 'actuation', open: true }, element('summary', {}, 'Actuation'));
  const status = element('p', { class: 'status', 'data-state': 'loading' }, 'Loading the solver\u2026');
  panel.append(status);
  box.append(panel);
  const say = (state, text) => {
    status.dataset.state = state;
    status.textContent = text;
    box.dataset.actuation = state;
  };

  let live, robot;
  try {
    live = await liveModule();
  } catch (e) {
    say('unavailable', 'The live solver (factstudio-live.js, WebAssembly) is not beside this page: this FACT Studio was built without Emscripten. ' +
                       'The 3D view works without it.');
    return;
  }
  try {
    robot = JSON.parse(live.load(await description(box.dataset.id, box.dataset.robot), box.dataset.id + '.robot.js'));
  } catch (e) {
    say('error', 'The robot of this view could not be loaded: ' + e.message);
    return;
  }
  if (robot.error) return say('error', 'The robot of this view could not be loaded: ' + robot.error);
  viewer.onClose = () => live.free(robot.id);
  if (!robot.actuators.length) return say('none', 'This robot has no actuator with a range (a TCA needs a calibration).');

  // The parts the solve moves, by their glTF names (three.js writes them sanitised).
  const named = new Map();
  scene.traverse((o) => o.isMesh && named.set(o.name, o));
  const part = (name) => named.get(THREE.PropertyBinding.sanitizeNodeName(name));
  const stage = part('stage');
  const stageRest = stage ? stage.position.clone() : null;
  const legs = robot.legs.map((l) => (part(l.name) ? new BentLeg(part(l.name), l.ground, l.stage) : null));
  const axisMaterial = new THREE.LineBasicMaterial({ color: 0xc0392b });
  const axisLine = new THREE.Line(new THREE.BufferGeometry(), axisMaterial);
  axisLine.name = 'finite screw axis (live)';
  axisLine.visible = false;
  scene.add(axisLine);
  viewer.overlays.push({ object: axisLine, text: 'finite screw axis', at: () => axisLine.userData.anchor });

  // Sliders: per TCA one for its chambers alike, then one per chamber; one per wire.
  const values = robot.actuators.map((a) => a.start);
  const inputs = [];
  const sliders = element('div', { class: 'sliders' });
  const slider = (label, a, onValue) => {
    const input = element('input', { type: 'range', min: a.lo, max: a.hi, step: 'any', value: a.start });
    const out = element('output', {}, fmt(a.start) + ' ' + a.unit);
    input.setAttribute('aria-label', label);
    const step = (a.hi - a.lo) / 100;
    input.addEventListener('keydown', (e) => {
      const d = { ArrowUp: 1, ArrowRight: 1, ArrowDown: -1, ArrowLeft: -1 }[e.key];
      if (!d) return;
      e.preventDefault();
      input.value = String(Math.min(a.hi, Math.max(a.lo, Number(input.value) + d * step)));
      input.dispatchEvent(new Event('input', { bubbles: true }));
    });
    input.addEventListener('input', (e) => {
      out.textContent = fmt(Number(input.value)) + ' ' + a.unit;
      onValue(Number(input.value), e.timeStamp);
    });
    sliders.append(element('label', {}, element('span', {}, label), input, out));
    return { input, out };
  };
  const set = (k, x) => {
    values[k] = x;
    inputs[k].input.value = String(x);
    inputs[k].out.textContent = fmt(x) + ' ' + robot.actuators[k].unit;
  };
  for (let k = 0; k < robot.actuators.length; ++k) {
    const a = robot.actuators[k];
    if (a.chamber === 1) {
      const all = slider(a.constraint + ', all chambers', a, (x, t) => {
        for (let c = 0; c < 3; ++c) set(k + c, x);
        request(t);
      });
      all.input.dataset.all = a.constraint;
    }
    inputs[k] = slider(a.chamber ? a.constraint + ', chamber ' + a.chamber : a.constraint + ' (force)', a, (x, t) => {
      values[k] = x;
      request(t);
    });
    inputs[k].input.dataset.actuator = a.name;
  }

  const model = element('fieldset', { class: 'model' }, element('legend', {}, 'Model'));
  for (const m of ['linear', 'large']) {
    const r = element('input', { type: 'radio', name: 'model-' + box.dataset.id, value: m, checked: m === robot.model });
    r.addEventListener('change', () => request(performance.now()));
    model.append(element('label', {}, r, ' ' + (m === 'large' ? 'large deflection' : 'linear (FACT)')));
  }
  const chosenModel = () => model.querySelector('input:checked').value;

  const u = robot.units;
  const readouts = element('dl', { class: 'readouts' });
  const readout = (key, title) => {
    const dd = element('dd', { 'data-key': key }, '\u2013');
    readouts.append(element('dt', {}, title), dd);
    return dd;
  };
  const rDtheta = readout('dtheta', '\u0394\u03b8 (rad)'), rV = readout('v', 'axis v'), rC = readout('c', 'axis point c (' + u.length + ')');
  const rT = readout('translation', "X\u2032Y\u2032Z\u2032 translation (" + u.length + ')'), rP = readout('pressures', 'pressures (' + u.pressure + ')');
  const rTime = readout('solve', 'solve');
  const show = (dd, value, text) => {
    dd.dataset.value = JSON.stringify(value ?? null);
    dd.textContent = text;
  };

  const copy = element('button', { type: 'button', class: 'copy' }, 'Copy as scene entry');
  const reset = element('button', { type: 'button', class: 'reset-pressures' }, 'Back to the start');
  const entry = element('textarea', { class: 'scene-entry', readOnly: true, rows: 3, hidden: true });
  entry.setAttribute('aria-label', 'scene entry');
  const buttons = element('div', { class: 'buttons' }, copy, reset);
  panel.append(model, sliders, readouts, buttons, entry);

  let last = null;
  copy.addEventListener('click', async () => {
    if (!last) return;
    entry.value = last.scene_entry;
    entry.hidden = false;
    entry.select();
    try {
      await navigator.clipboard.writeText(last.scene_entry);
      copy.textContent = 'Copied: paste it under actuation:';
    } catch (e) {
      copy.textContent = 'Select the text below and copy it';
    }
  });
  reset.addEventListener('click', () => {
    robot.actuators.forEach((a, k) => set(k, a.start));
    for (const all of sliders.querySelectorAll('input[data-all]')) all.value = String(robot.actuators.find((a) => a.constraint === all.dataset.all).start);
    request(performance.now());
  });

  const apply = (r) => {
    if (stage && r.stage) {
      const R = new THREE.Matrix4().set(...r.stage.rotation.slice(0, 3), 0, ...r.stage.rotation.slice(3, 6), 0, ...r.stage.rotation.slice(6, 9), 0, 0, 0, 0, 1);
      stage.quaternion.setFromRotationMatrix(R);
      stage.position.copy(stageRest).applyMatrix4(R).add(new THREE.Vector3(...r.stage.translation));
    }
    for (const leg of r.legs || []) {
      const k = robot.legs.findIndex((l) => l.name === leg.name);
      if (k >= 0 && legs[k]) legs[k].bend(leg.centre_line);
    }
    const m = r.motion;
    const L = robot.metres_per_length;
    if (m && (m.kind === 'rotation' || m.kind === 'screw')) {
      const c = new THREE.Vector3(...m.c).multiplyScalar(L), v = new THREE.Vector3(...m.v);
      axisLine.geometry.setFromPoints([c.clone().addScaledVector(v, -radius), c.clone().addScaledVector(v, radius)]);
      axisLine.geometry.computeBoundingBox();
      axisLine.geometry.computeBoundingSphere();
      axisLine.userData.anchor = c.clone().addScaledVector(v, 0.8 * radius);
      axisLine.visible = true;
    } else {
      axisLine.visible = false;
    }
    show(rDtheta, m ? m.dtheta : null, m ? fmt(m.dtheta) : '\u2013');
    show(rV, m && m.v, fmtVec(m && m.v));
    show(rC, m && m.c, fmtVec(m && m.c));
    const t = m && m.at_reference.translation;
    show(rT, t, fmtVec(t));
  };

  // One solve a frame: moves that land while one runs are taken by the next.
  let pending = null, busy = false;
  const request = (inputTime) => {
    pending = pending ?? inputTime;
    if (!busy) {
      busy = true;
      requestAnimationFrame(solve);
    }
  };
  let solves = 0;
  const solve = () => {
    const inputTime = pending;
    pending = null;
    const t0 = performance.now();
    const r = JSON.parse(live.solve(robot.id, JSON.stringify({ values, model: chosenModel() })));
    const ms = performance.now() - t0;
    ++solves;
    if (r.error) {
      say('error', r.error);
    } else {
      last = r;
      apply(r);
      show(rP, values, values.map(fmt).join(', '));
      show(rTime, ms, ms.toFixed(2) + ' ms, ' + (r.model === 'large' ? 'large deflection' : 'linear'));
      if (r.converged) say('converged', 'Solved: ' + (r.model === 'large' ? 'equilibrium of the rods' : 'the linear FACT model') + '.');
      else say('limit', 'A limit point' + (r.limit_point != null ? ' at ' + (100 * r.limit_point).toFixed(1) + ' % of the way' : '') +
                        ': the robot cannot follow this actuation; the last equilibrium is shown. ' + (r.message || ''));
    }
    draw();
    box.dataset.solves = String(solves);
    box.dataset.solveMs = String(ms);
    requestAnimationFrame(() => {
      // From the input to the frame after the one it was drawn into.
      box.dataset.inputToPaintMs = String(performance.now() - inputTime);
      busy = false;
      if (pending != null) {
        busy = true;
        requestAnimationFrame(solve);
      }
    });
  };
  viewer.stagePose = () => {
    const R = new THREE.Matrix4().makeRotationFromQuaternion(stage.quaternion);
    const t = stage.position.clone().sub(stageRest.clone().applyMatrix4(R));
    return { rotation: R.elements, translation: [t.x, t.y, t.z] };
  };
  // Where the parts a solve moves are drawn, in canvas pixels (their bounding boxes projected).
  const screenBox = (objects) => {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const { canvas } = viewer, v = new THREE.Vector3();
    for (const o of objects) {
      if (!o || !o.visible) continue;
      const b = new THREE.Box3().setFromObject(o);
      for (let k = 0; k < 8; ++k) {
        v.set(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z).project(viewer.camera);
        const x = ((v.x + 1) / 2) * canvas.width, y = ((1 - v.y) / 2) * canvas.height;
        x0 = Math.min(x0, x), y0 = Math.min(y0, y), x1 = Math.max(x1, x), y1 = Math.max(y1, y);
      }
    }
    return x1 >= x0 ? [x0, y0, x1, y1] : null;
  };
  viewer.stageScreenBox = () => screenBox([stage]);
  viewer.movingScreenBox = () => screenBox([stage, axisLine, ...legs.map((l) => l && l.mesh)]);
  request(performance.now());
}
