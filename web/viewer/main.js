// FAE's viewer (docs/viewer.md): the rigs `fae view` wrote, one per strategy, side by side, playing
// one stream in sync; a timeline of the FAPs the stream sends; per-FAP sliders that pose the rigs;
// a view coloured by the distance between two strategies' vertices. Everything comes from
// window.FAE_DATA (data.js, written by `fae view`), so the folder opens offline from file://.
// Bundled with three.js by esbuild at build time (web/CMakeLists.txt); window.fae is the handle
// the browser tests drive.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = window.FAE_DATA;
const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);

function bytesOf(base64) {
  const s = atob(base64);
  const b = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) b[i] = s.charCodeAt(i);
  return b.buffer;
}

// ---- the rigs ---------------------------------------------------------------------------

// A target's weight for value F: the part of [0, F] inside its interval (docs/rig.md).
function targetWeight(t, F) {
  const a = t.open_below ? -Infinity : t.from, b = t.open_above ? Infinity : t.to;
  if (F > 0) return Math.max(0, Math.min(F, b) - Math.max(0, a));
  if (F < 0) return -Math.max(0, Math.min(0, b) - Math.max(F, a));
  return 0;
}

// A turn's angle at F: linear between its borders, the outer slopes continued.
function turnAngle(turn, F) {
  const b = turn.borders, a = turn.angles, K = b.length - 1;
  let k = 0;
  if (F >= b[K - 1]) k = K - 1;
  else if (F > b[0]) while (k < K - 1 && b[k + 1] <= F) ++k;
  const t = b[k + 1] > b[k] ? (F - b[k]) / (b[k + 1] - b[k]) : 0;
  return a[k] + t * (a[k + 1] - a[k]);
}

class Rig {
  constructor(label, gltf) {
    this.label = label;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x202329);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404048, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.4, 0.6, 1);
    this.scene.add(sun);
    this.root = gltf.scene;
    this.scene.add(this.root);
    this.meshes = [];
    this.root.traverse((o) => {
      if (o.isMesh) this.meshes.push(o);
    });
    // The file has a primitive per part over one set of vertices; three.js would build each its
    // own morph texture (targets x all vertices), so they are drawn as one geometry with a group
    // and a material per part.
    if (this.meshes.length > 1) {
      const first = this.meshes[0], geometry = first.geometry.clone();
      const indices = [];
      const materials = [];
      this.meshes.forEach((m, k) => {
        geometry.addGroup(indices.length, m.geometry.index.count, k);
        for (let i = 0; i < m.geometry.index.count; ++i) indices.push(m.geometry.index.getX(i));
        materials.push(m.material);
      });
      geometry.setIndex(indices);
      const merged = first.isSkinnedMesh ? new THREE.SkinnedMesh(geometry, materials) : new THREE.Mesh(geometry, materials);
      merged.name = first.name;
      merged.morphTargetDictionary = first.morphTargetDictionary;
      merged.morphTargetInfluences = first.morphTargetInfluences.slice();
      const parent = first.parent;
      if (first.isSkinnedMesh) merged.bind(first.skeleton, first.bindMatrix);
      const gone = new Set(this.meshes.slice(1).map((m) => m.name));
      for (const m of this.meshes) m.parent.remove(m);
      parent.add(merged);
      this.meshes = [merged];
      for (const clip of gltf.animations)  // the removed primitives' weight tracks
        clip.tracks = clip.tracks.filter((t) => !gone.has(t.name.slice(0, t.name.lastIndexOf('.'))));
    }
    this.targets = (gltf.parser.json.meshes[0].extras || {}).fae_targets || [];
    this.joints = [];
    gltf.parser.json.nodes.forEach((n, i) => {
      if (n.extras && n.extras.fae_turns) this.joints.push({ node: i, turns: n.extras.fae_turns });
    });
    this.bones = {};
    const pending = this.joints.map((j) =>
      gltf.parser.getDependency('node', j.node).then((bone) => (this.bones[j.node] = bone)));
    this.ready = Promise.all(pending);
    this.clip = gltf.animations[0] || null;
    this.mixer = this.clip ? new THREE.AnimationMixer(this.root) : null;
    if (this.mixer) {
      this.action = this.mixer.clipAction(this.clip);
      this.action.play();
    }
    // The mesh the file has (skinned, its morph weights and bones driven by the animation) is
    // not drawn: a software rasteriser (headless Chromium's SwiftShader) pays for every target a
    // shader visits and for every bone texel, so morph targets (each target's moved vertices
    // only) and skinning are applied here, on the CPU, into a plain mesh that is drawn instead,
    // with diffuse (Lambert) shading.
    this.skinned = this.meshes[0];
    this.count = this.skinned.geometry.attributes.position.count;
    const g = this.skinned.geometry;
    this.neutral = g.attributes.position.array.slice();
    this.morphed = new Float32Array(this.neutral.length);
    this.sparse = (g.morphAttributes.position || []).map((a) => {
      const idx = [], val = [];
      for (let i = 0; i < a.count; ++i) {
        const x = a.getX(i), y = a.getY(i), z = a.getZ(i);
        if (x !== 0 || y !== 0 || z !== 0) idx.push(i), val.push(x, y, z);
      }
      return { idx: Uint32Array.from(idx), val: Float32Array.from(val) };
    });
    g.morphAttributes = {};
    const shown = new THREE.BufferGeometry();
    const position = new THREE.BufferAttribute(this.neutral.slice(), 3);
    position.setUsage(THREE.DynamicDrawUsage);
    shown.setAttribute('position', position);
    shown.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(this.neutral.length), 3));
    if (g.attributes.uv) shown.setAttribute('uv', g.attributes.uv);
    shown.setIndex(g.index);
    for (const group of g.groups) shown.addGroup(group.start, group.count, group.materialIndex);
    const diffuse = (m) => new THREE.MeshLambertMaterial({
      name: m.name, color: m.color, map: m.map || null, side: m.side,
      transparent: m.transparent, opacity: m.opacity, alphaTest: m.alphaTest,
    });
    const materials = this.skinned.material;
    this.shown = new THREE.Mesh(shown, Array.isArray(materials) ? materials.map(diffuse) : diffuse(materials));
    this.shown.position.copy(this.skinned.position);
    this.shown.quaternion.copy(this.skinned.quaternion);
    this.shown.scale.copy(this.skinned.scale);
    this.skinned.parent.add(this.shown);
    this.skinned.visible = false;
    // Linear blend skinning as the glTF skin defines it (three's SkinnedMesh, attached mode):
    // bindMatrix⁻¹ · Σ wⱼ · boneMatrixⱼ · bindMatrix · p, with boneMatrixⱼ = joint world · inverse bind.
    this.skin = this.skinned.isSkinnedMesh ? {
      joints: g.attributes.skinIndex.array, weights: g.attributes.skinWeight.array,
      skeleton: this.skinned.skeleton, matrices: new Float32Array(16 * this.skinned.skeleton.bones.length),
    } : null;
    this.applied = null;
    this.appliedBones = null;
  }

  // The stream's pose at time t (the glTF animation, as FAE wrote it).
  atTime(t) {
    if (!this.mixer) return;
    this.action.enabled = true;
    this.mixer.setTime(t);
  }

  // A pose from FAP values (sliders): morph weights by the targets' intervals, joints by their
  // turns (values as given: the joint limits, lid and lip contact the animation has are not
  // applied; the stream's own lip contact targets get weight 0).
  pose(values) {
    if (this.action) this.action.enabled = false;
    const w = this.targets.map((t) => (t.stream ? 0 : targetWeight(t, values[t.fap] || 0)));
    for (const m of this.meshes) for (let i = 0; i < w.length; ++i) m.morphTargetInfluences[i] = w[i];
    for (const j of this.joints) {
      const q = new THREE.Quaternion();
      for (const turn of j.turns) {
        const F = values[turn.fap] || 0;
        if (F === 0) continue;
        const axis = new THREE.Vector3(...turn.axis);
        q.premultiply(new THREE.Quaternion().setFromAxisAngle(axis, turnAngle(turn, F)));
      }
      this.bones[j.node].quaternion.copy(q);
    }
  }

  // The positions for the mesh's current morph weights and joints (skipped when neither has
  // changed), and their normals.
  morph() {
    const w = this.skinned.morphTargetInfluences || [];
    let bones = null;
    if (this.skin) {
      this.root.updateMatrixWorld(true);
      this.skin.skeleton.update();
      bones = this.skin.skeleton.boneMatrices;
    }
    const same = (a, b) => a && a.length === b.length && b.every((x, i) => x === a[i]);
    if (same(this.applied, w) && (!bones || same(this.appliedBones, bones))) return;
    const p = this.morphed;
    p.set(this.neutral);
    w.forEach((weight, k) => {
      if (weight === 0) return;
      const { idx, val } = this.sparse[k];
      for (let j = 0; j < idx.length; ++j) {
        const o = 3 * idx[j];
        p[o] += weight * val[3 * j];
        p[o + 1] += weight * val[3 * j + 1];
        p[o + 2] += weight * val[3 * j + 2];
      }
    });
    const attr = this.shown.geometry.attributes.position, out = attr.array;
    if (bones) this.skinInto(out, p, bones);
    else out.set(p);
    attr.needsUpdate = true;
    this.shown.geometry.computeVertexNormals();
    this.applied = w.slice();
    this.appliedBones = bones ? bones.slice() : null;
  }

  skinInto(out, p, bones) {
    const { joints, weights, matrices } = this.skin;
    const bind = this.skinned.bindMatrix, unbind = this.skinned.bindMatrixInverse;
    const m = new THREE.Matrix4(), b = new THREE.Matrix4();
    for (let j = 0; j < matrices.length / 16; ++j) {
      b.fromArray(bones, 16 * j);
      m.multiplyMatrices(unbind, b).multiply(bind);
      m.toArray(matrices, 16 * j);
    }
    const n = p.length / 3;
    for (let i = 0; i < n; ++i) {
      const x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
      let X = 0, Y = 0, Z = 0;
      for (let k = 0; k < 4; ++k) {
        const wk = weights[4 * i + k];
        if (wk === 0) continue;
        const e = 16 * joints[4 * i + k];
        X += wk * (matrices[e] * x + matrices[e + 4] * y + matrices[e + 8] * z + matrices[e + 12]);
        Y += wk * (matrices[e + 1] * x + matrices[e + 5] * y + matrices[e + 9] * z + matrices[e + 13]);
        Z += wk * (matrices[e + 2] * x + matrices[e + 6] * y + matrices[e + 10] * z + matrices[e + 14]);
      }
      out[3 * i] = X;
      out[3 * i + 1] = Y;
      out[3 * i + 2] = Z;
    }
  }

  // Vertex i as drawn (morph targets, then skinning), in the mesh's frame; call morph() first
  // after a change of pose.
  vertex(i, out = new THREE.Vector3()) {
    return out.fromArray(this.shown.geometry.attributes.position.array, 3 * i);
  }
}

// ---- the page ---------------------------------------------------------------------------

const state = {
  rigs: [],
  time: 0,
  playing: params.get('autoplay') !== '0',
  posing: false,
  values: {},
  difference: false,
  frameMs: 0,
  drawn: 0,  // frames drawn since the page loaded
};
const stream = data.stream;
const duration = stream && stream.times.length ? stream.times[stream.times.length - 1] : 0;

const canvas = $('view');
// Multisampling doubles a software rasteriser's frame (SwiftShader, llvmpipe: no GPU), so it is
// on by default only with a GPU; ?aa=1 or ?aa=0 chooses.
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  if (gl) gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}
const antialias = params.has('aa') ? params.get('aa') !== '0' : !softwareRenderer();
const renderer = new THREE.WebGLRenderer({ canvas, antialias, preserveDrawingBuffer: false });
renderer.setPixelRatio(1);

// The camera FAE's renderer uses for decode's pictures: the neutral's bounding sphere, 1.1 times
// (the picture sink's anchors), fitted with its margin at a 25 degree field of view.
function faeCamera(aspect) {
  const c = data.camera;
  const radius = c.radius * c.anchor_scale;
  const halfExtent = Math.tan((0.5 * c.fov_deg * Math.PI) / 180);
  const alpha = Math.atan(halfExtent * (1 - 2 * c.margin));
  const distance = radius / Math.sin(alpha);
  const near = Math.max((distance - radius) * 0.9, distance * 1e-4), far = distance + 1.1 * radius;
  // fov_deg spans the smaller image side; three's fov is vertical.
  const vertical = aspect >= 1 ? c.fov_deg : (2 * Math.atan(halfExtent / aspect) * 180) / Math.PI;
  const cam = new THREE.PerspectiveCamera(vertical, aspect, near, far);
  cam.position.set(c.target[0], c.target[1], c.target[2] + distance);
  cam.lookAt(c.target[0], c.target[1], c.target[2]);
  return cam;
}

let camera = faeCamera(1);
const controls = new OrbitControls(camera, canvas);
controls.target.set(...data.camera.target);
controls.update();

function views() {
  const n = state.rigs.length + (state.difference && state.rigs.length >= 2 ? 1 : 0);
  return Math.max(1, n);
}

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) renderer.setSize(w, h, false);
  const aspect = w / views() / h;
  if (Math.abs(camera.aspect - aspect) > 1e-6) {
    const fresh = faeCamera(aspect);
    camera.fov = fresh.fov;
    camera.aspect = aspect;
    camera.near = fresh.near;
    camera.far = fresh.far;
    camera.updateProjectionMatrix();
  }
}

// ---- difference view: rig 0 coloured by its distance to rig 1 --------------------------

let diffRig = null;
function colourMap(t) {  // dark blue -> teal -> yellow
  t = Math.min(1, Math.max(0, t));
  return [0.15 + 0.85 * t * t, 0.1 + 0.8 * Math.sqrt(t), 0.45 + 0.2 * t - 0.55 * t * t];
}
function updateDifference() {
  if (!diffRig) return;
  const [a, b] = state.rigs;
  const n = a.count, pa = new THREE.Vector3(), pb = new THREE.Vector3();
  const d = new Float32Array(n);
  a.morph();
  b.morph();
  let most = 0;
  for (let i = 0; i < n; ++i) {
    d[i] = a.vertex(i, pa).distanceTo(b.vertex(i, pb));
    most = Math.max(most, d[i]);
  }
  const scale = Math.max(most, 1e-4 * data.camera.radius);
  const colours = diffRig.colours;
  for (let i = 0; i < n; ++i) colours.setXYZ(i, ...colourMap(d[i] / scale));
  colours.needsUpdate = true;
  $('diff-scale').textContent = `largest ${(most / data.head_height).toExponential(2)} head heights`;
  state.lastDifference = most;
}

// ---- timeline: the values the stream sends -------------------------------------------

const palette = ['#e6194b', '#3cb44b', '#ffe119', '#4363d8', '#f58231', '#911eb4', '#46f0f0', '#f032e6',
  '#bcf60c', '#fabebe', '#008080', '#e6beff', '#9a6324', '#fffac8', '#800000', '#aaffc3'];
// The curves are drawn once (and again when the canvas changes size); the cursor is an element
// moved over them, so a frame redraws nothing here.
let timelineSize = '';
function drawTimeline() {
  const c = $('timeline');
  const W = c.clientWidth, H = c.clientHeight;
  $('cursor').style.left = `${(state.time / (duration || 1)) * W}px`;
  if (timelineSize === `${W}x${H}`) return;
  timelineSize = `${W}x${H}`;
  const g = c.getContext('2d');
  c.width = W;
  c.height = H;
  g.fillStyle = '#15171b';
  g.fillRect(0, 0, W, H);
  if (!stream || !stream.times.length) return;
  // Each FAP scaled by its own largest |value|, so that small ones show.
  const faps = Object.keys(stream.sent);
  g.strokeStyle = '#444';
  g.beginPath();
  g.moveTo(0, H / 2);
  g.lineTo(W, H / 2);
  g.stroke();
  faps.forEach((f, k) => {
    g.strokeStyle = palette[k % palette.length];
    g.beginPath();
    let most = 1e-9;
    for (const v of stream.sent[f]) most = Math.max(most, Math.abs(v));
    stream.sent[f].forEach((v, i) => {
      const x = (stream.times[i] / (duration || 1)) * W, y = H / 2 - (v / most) * (H / 2 - 4);
      i ? g.lineTo(x, y) : g.moveTo(x, y);
    });
    g.stroke();
  });
  g.fillStyle = '#ccc';
  g.font = '11px sans-serif';
  g.fillText(`${faps.length} FAPs sent (each scaled to its largest |value|): ` +
    faps.map((f) => (data.faps.find((x) => String(x.number) === f) || { name: `FAP ${f}` }).name).slice(0, 12).join(', ') + (faps.length > 12 ? ', ...' : '') +
    '; click to seek', 6, 12);
}

// ---- controls -----------------------------------------------------------------------

function frameIndex(t) {
  const ts = stream ? stream.times : [];
  let lo = 0, hi = ts.length - 1;
  if (hi < 0) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    ts[mid] <= t + 1e-6 ? (lo = mid) : (hi = mid - 1);
  }
  return lo;
}

function setTime(t) {
  state.time = Math.min(Math.max(0, t), duration);
  state.posing = false;
  for (const r of state.rigs) r.atTime(state.time);
  if (diffRig) diffRig.rig.atTime(state.time);
  $('scrub').value = String(duration ? state.time / duration : 0);
}

function buildSliders() {
  const box = $('sliders');
  for (const f of data.faps) {
    const row = document.createElement('label');
    row.className = 'slider';
    row.innerHTML = `<span title="FAP ${f.number}">${f.number} ${f.name}</span>` +
      `<input type="range" min="${f.low}" max="${f.high}" step="1" value="0" data-fap="${f.number}">` +
      '<output>0</output>';
    const input = row.querySelector('input'), out = row.querySelector('output');
    input.addEventListener('input', () => {
      state.values[f.number] = Number(input.value);
      out.textContent = input.value;
      state.playing = false;
      state.posing = true;
      for (const r of state.rigs) r.pose(state.values);
      if (diffRig) diffRig.rig.pose(state.values);
      $('play').textContent = 'Play';
    });
    box.appendChild(row);
  }
}

function render() {
  resize();
  const W = canvas.width, H = canvas.height, n = views(), w = Math.floor(W / n);
  renderer.setScissorTest(true);
  for (const r of state.rigs) r.morph();
  if (diffRig && state.difference) diffRig.rig.morph();
  const scenes = state.rigs.map((r) => r.scene);
  if (diffRig && state.difference) scenes.push(diffRig.rig.scene);
  scenes.forEach((scene, i) => {
    renderer.setViewport(i * w, 0, w, H);
    renderer.setScissor(i * w, 0, w, H);
    renderer.render(scene, camera);
  });
  renderer.setScissorTest(false);
}

let last = performance.now();
function tick(now) {
  const dt = (now - last) / 1000;
  last = now;
  if (state.playing && duration > 0) {
    let t = state.time + dt;
    if (t > duration) t = 0;
    setTime(t);
  }
  const start = performance.now();
  if (state.difference) updateDifference();
  render();
  state.frameMs = performance.now() - start;
  state.drawn++;
  const f = frameIndex(state.time);
  $('clock').textContent = state.posing ? 'posed by the sliders'
    : `frame ${f} / ${stream ? stream.times.length - 1 : 0}, ${state.time.toFixed(2)} s`;
  $('frame-ms').textContent = `${state.frameMs.toFixed(1)} ms of script a frame`;
  drawTimeline();
  requestAnimationFrame(tick);
}

// ---- start --------------------------------------------------------------------------

async function load() {
  const loader = new GLTFLoader();
  const parse = (rig) => loader.parseAsync(bytesOf(rig.glb), '');
  const labels = $('labels');
  for (const r of data.rigs) {
    const rig = new Rig(r.label, await parse(r));
    await rig.ready;
    state.rigs.push(rig);
    const span = document.createElement('span');
    span.textContent = r.label;
    labels.appendChild(span);
  }
  if (data.rigs.length >= 2) {
    const rig = new Rig(`${data.rigs[0].label} vs ${data.rigs[1].label}`, await parse(data.rigs[0]));
    await rig.ready;
    const colours = new THREE.BufferAttribute(new Float32Array(rig.count * 3).fill(0.5), 3);
    const m = rig.shown;
    m.geometry.setAttribute('color', colours);
    const recolour = (material) => {
      const c = material.clone();
      c.vertexColors = true;
      c.color.set(0xffffff);
      return c;
    };
    m.material = Array.isArray(m.material) ? m.material.map(recolour) : recolour(m.material);
    diffRig = { rig, colours };
    $('difference').disabled = false;
  }
  buildSliders();
  $('play').addEventListener('click', () => {
    state.playing = !state.playing;
    if (state.playing && state.posing) setTime(state.time);
    $('play').textContent = state.playing ? 'Pause' : 'Play';
  });
  $('play').textContent = state.playing ? 'Pause' : 'Play';
  $('scrub').addEventListener('input', (e) => {
    state.playing = false;
    $('play').textContent = 'Play';
    setTime(Number(e.target.value) * duration);
  });
  $('timeline').addEventListener('click', (e) => {
    const r = e.target.getBoundingClientRect();
    setTime(((e.clientX - r.left) / r.width) * duration);
  });
  $('difference').addEventListener('change', (e) => {
    state.difference = e.target.checked;
    $('diff-scale').textContent = '';
    const labels = $('labels');
    if (state.difference) {
      const span = document.createElement('span');
      span.id = 'diff-label';
      span.textContent = diffRig.rig.label;
      labels.appendChild(span);
    } else if ($('diff-label')) $('diff-label').remove();
  });
  $('reset').addEventListener('click', () => {
    state.values = {};
    for (const input of document.querySelectorAll('#sliders input')) input.value = '0';
    for (const o of document.querySelectorAll('#sliders output')) o.textContent = '0';
    setTime(state.time);
  });
  $('title').textContent = `${data.title}`;
  setTime(0);
  requestAnimationFrame(tick);
}

// What the browser tests use (web/tests/viewer.test.mjs).
window.fae = {
  ready: null,
  state,
  duration,
  rigs: () => state.rigs.map((r) => r.label),
  times: () => state.rigs.map((r) => (r.mixer ? r.mixer.time : 0)),
  play: () => { state.playing = true; },
  pause: () => { state.playing = false; },
  setTime,
  frameTime: (f) => stream.times[f],
  vertexCount: (rig) => state.rigs[rig].count,
  vertex: (rig, i) => {
    state.rigs[rig].morph();
    return state.rigs[rig].vertex(i).toArray();
  },
  // The largest distance between the page's CPU skinning and three.js's own
  // (SkinnedMesh.applyBoneTransform) of the same morphed positions, over every vertex.
  skinningError: (rig) => {
    const r = state.rigs[rig];
    r.morph();
    if (!r.skin) return 0;
    const v = new THREE.Vector3(), mine = new THREE.Vector3();
    let most = 0;
    for (let i = 0; i < r.count; ++i) {
      r.skinned.applyBoneTransform(i, v.fromArray(r.morphed, 3 * i));
      most = Math.max(most, v.distanceTo(r.vertex(i, mine)));
    }
    return most;
  },
  setDifference: (on) => {
    const box = $('difference');
    box.checked = on;
    box.dispatchEvent(new Event('change'));
  },
  // One rig alone, from FAE's camera for decode's pictures, on a plain background: what the
  // silhouette test compares with FAE's own picture of the same frame.
  renderAlone: (rig, width, height) => {
    const cam = faeCamera(width / height);
    renderer.setSize(width, height, false);
    renderer.setViewport(0, 0, width, height);
    state.rigs[rig].morph();
    const scene = state.rigs[rig].scene;
    const background = scene.background;
    scene.background = new THREE.Color(0x000000);
    renderer.render(scene, cam);
    scene.background = background;
    return canvas.toDataURL('image/png');
  },
};
window.fae.ready = load().catch((e) => {
  console.error(e);
  throw e;
});
