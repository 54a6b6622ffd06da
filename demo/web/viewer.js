// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The ReSy viewer page (doc/viewer.md). A classic script (no modules), so that the page opens from
// the file system: scene.js calls RESY_VIEW.scene(manifest), then every data script listed there
// calls RESY_VIEW.add({name, buffers}) with base64-packed typed arrays.
(function () {
  'use strict';

  const params = new URLSearchParams(window.location.search);
  const state = {
    manifest: null, data: {}, layers: {}, n: 4, started: performance.now(),
    design: { elements: [], pending: null, loop: { clicked: [], path: [], closed: false } },
    clip: { on: false, axis: 'z', flip: false, offset: 0 },
    frames: {}, dirty: true, graph: null, served: window.location.protocol === 'http:' || window.location.protocol === 'https:'
  };
  const V = window.RESY_VIEW = { state: state };
  let renderer, scene, camera, controls, surfaceMesh, clipPlane, center, radius, overlay;

  // ---- loading ---------------------------------------------------------------------------
  function status(text, isError) {
    const s = document.getElementById('status');
    s.textContent = text;
    s.className = isError ? 'error' : '';
    if (isError) output({ error: text }, 'RESY_TEST_FAILED: ' + text);
  }
  function output(object, title) {
    document.getElementById('resy-output').textContent = typeof object === 'string' ? object : JSON.stringify(object);
    if (title) document.title = title;
  }
  function loadScript(src) {
    return new Promise((resolve, reject) => {
      const s = document.createElement('script');
      s.src = src;
      s.onload = () => resolve();
      s.onerror = () => reject(new Error('cannot load ' + src));
      document.head.appendChild(s);
    });
  }
  const typed = { f32: Float32Array, u32: Uint32Array, i8: Int8Array, u8: Uint8Array, i32: Int32Array };
  function decode(b) {
    const bin = atob(b.data);
    const n = bin.length, bytes = new Uint8Array(n);
    for (let i = 0; i < n; ++i) bytes[i] = bin.charCodeAt(i);
    const T = typed[b.type];
    return new T(bytes.buffer, 0, n / T.BYTES_PER_ELEMENT);
  }
  function decodeAll(object) {
    const out = {};
    for (const key in object.buffers || {}) out[key] = decode(object.buffers[key]);
    return out;
  }
  V.add = function (object) { state.data[object.name] = object; };
  V.scene = function (manifest) {
    state.manifest = manifest;
    state.n = manifest.n > 0 ? manifest.n : 4;
    const chain = manifest.files.reduce((p, f) => p.then(() => loadScript(f)), Promise.resolve());
    chain.then(start).catch(e => status(e.message + ' (is the folder complete?)', true));
  };

  // ---- scene -----------------------------------------------------------------------------
  function color(name) { return new THREE.Color(state.manifest.colors[name]); }
  function lineLayer(positions, index, colorName) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', positions);
    if (index) g.setIndex(new THREE.BufferAttribute(index, 1));
    return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: color(colorName) }));
  }
  function twoSidedMaterial(front, back, flat) {
    const m = new THREE.MeshPhongMaterial({ color: front, side: THREE.DoubleSide, shininess: 40, specular: new THREE.Color(0.15, 0.15, 0.15),
      flatShading: !!flat,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
    m.onBeforeCompile = shader => {
      shader.uniforms.resyBackColor = { value: back };
      shader.fragmentShader = 'uniform vec3 resyBackColor;\n' + shader.fragmentShader.replace(
        'vec4 diffuseColor = vec4( diffuse, opacity );',
        'vec4 diffuseColor = vec4( gl_FrontFacing ? diffuse : resyBackColor, opacity );');
    };
    return m;
  }
  function pointsMaterial() {
    return new THREE.ShaderMaterial({
      clipping: true,
      uniforms: { scale: { value: window.devicePixelRatio || 1 } },
      vertexShader: 'attribute float psize; attribute vec3 pcolor; varying vec3 vColor; uniform float scale;\n' +
        '#include <clipping_planes_pars_vertex>\nvoid main() { vColor = pcolor; vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);\n' +
        'gl_Position = projectionMatrix * mvPosition; gl_PointSize = psize * scale;\n#include <clipping_planes_vertex>\n}',
      fragmentShader: 'varying vec3 vColor;\n#include <clipping_planes_pars_fragment>\nvoid main() {\n#include <clipping_planes_fragment>\n' +
        'vec2 c = 2.0 * gl_PointCoord - 1.0; float r = dot(c, c); if (r > 1.0) discard;\n' +
        'gl_FragColor = vec4(r > 0.55 ? vec3(1.0) : vColor, 1.0); }'
    });
  }
  function pointsLayer(points) { // [{position, color, size}]
    const g = new THREE.BufferGeometry();
    const p = new Float32Array(3 * points.length), c = new Float32Array(3 * points.length), s = new Float32Array(points.length);
    points.forEach((q, i) => { p.set(q.position, 3 * i); c.set([q.color.r, q.color.g, q.color.b], 3 * i); s[i] = q.size; });
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setAttribute('pcolor', new THREE.BufferAttribute(c, 3));
    g.setAttribute('psize', new THREE.BufferAttribute(s, 1));
    return new THREE.Points(g, pointsMaterial());
  }
  function setLayer(name, object) {
    const old = state.layers[name];
    if (old) { scene.remove(old.object); old.object.geometry && old.object.geometry.dispose(); }
    const visible = old ? old.visible : layerVisibleAtStart(name);
    object.visible = visible;
    state.layers[name] = { object: object, visible: visible };
    scene.add(object);
    state.dirty = true;
  }
  function layerVisibleAtStart(name) {
    const hide = (params.get('hide') || '').split(','), show = (params.get('show') || '').split(',');
    if (hide.indexOf(name) >= 0) return false;
    if (show.indexOf(name) >= 0) return true;
    const entry = state.manifest.layers.find(l => l.name === name);
    return entry ? entry.visible !== false : true;
  }

  function buildSurface() {
    const b = decodeAll(state.data.surface);
    state.surface = b;
    const g = new THREE.BufferGeometry();
    const positions = new THREE.BufferAttribute(b.positions, 3);
    g.setAttribute('position', positions);
    g.setAttribute('normal', new THREE.BufferAttribute(b.normals, 3, true));
    g.setIndex(new THREE.BufferAttribute(b.index, 1));
    g.computeBoundingSphere();
    surfaceMesh = new THREE.Mesh(g, twoSidedMaterial(color('front'), color('back')));
    setLayer('surface', surfaceMesh);
    setLayer('seam', lineLayer(positions, b.seam, 'seam'));
    setLayer('boundary', lineLayer(positions, b.boundary, 'boundary'));
    if (b.nonmanifold.length) setLayer('nonmanifold', lineLayer(positions, b.nonmanifold, 'nonmanifold'));
  }
  function buildField(field) {
    const b = decodeAll(field);
    setLayer('streamlines', lineLayer(new THREE.BufferAttribute(b.streamlines, 3), null, 'streamlines'));
    setLayer('glyphs', lineLayer(new THREE.BufferAttribute(b.glyphs, 3), null, 'glyphs'));
    state.singularities = field.singularities;
    const pos = color('positive'), neg = color('negative');
    setLayer('singularities', pointsLayer(field.singularities.map(s => ({
      position: s.position, color: s.index_numerator > 0 ? pos : neg, size: 7 + 3 * Math.min(4, Math.abs(s.index_numerator))
    }))));
    state.fieldInfo = field;
  }
  function buildSoup(name, object) {
    const b = decodeAll(object);
    const g = new THREE.BufferGeometry();
    const positions = new THREE.BufferAttribute(b.positions, 3);
    g.setAttribute('position', positions);
    g.setIndex(new THREE.BufferAttribute(b.index, 1));
    const group = new THREE.Group(); // flat shading: vertex normals of a misoriented soup would cancel
    // One colour on both sides: the triangles of a soup need not be oriented alike.
    const hue = new THREE.Color({ cover: '#9c7bd0', remesh: '#8fbf8f' }[name] || '#b0b0b0');
    group.add(new THREE.Mesh(g, twoSidedMaterial(hue, hue, true)));
    g.computeBoundingBox();
    state.extraBox = (state.extraBox || g.boundingBox.clone()).union(g.boundingBox);
    if (b.edges && b.edges.length) group.add(lineLayer(positions, b.edges, 'glyphs'));
    group.geometry = null;
    setLayer(name, group);
  }

  function fitCamera() {
    let box = state.manifest.bounding_box;
    if (state.extraBox) { // the extra soups too (a cover layout may lie beside the surface)
      const b = state.extraBox;
      box = [Math.min(box[0], b.min.x), Math.min(box[1], b.min.y), Math.min(box[2], b.min.z),
        Math.max(box[3], b.max.x), Math.max(box[4], b.max.y), Math.max(box[5], b.max.z)];
    }
    center = new THREE.Vector3((box[0] + box[3]) / 2, (box[1] + box[4]) / 2, (box[2] + box[5]) / 2);
    radius = Math.max(1e-9, 0.5 * Math.hypot(box[3] - box[0], box[4] - box[1], box[5] - box[2]));
    const view = (params.get('view') || '30,25').split(',').map(Number);
    const az = view[0] * Math.PI / 180, el = view[1] * Math.PI / 180;
    camera.up.set(0, 0, 1);
    camera.near = radius / 100; camera.far = radius * 100;
    const distance = radius / Math.sin(camera.fov * Math.PI / 360) * 0.9;
    camera.position.set(center.x + distance * Math.cos(el) * Math.cos(az), center.y + distance * Math.cos(el) * Math.sin(az),
      center.z + distance * Math.sin(el));
    camera.updateProjectionMatrix();
    controls.target.copy(center);
    controls.update();
  }
  function resize() {
    const view = document.getElementById('view');
    const w = Math.max(1, view.clientWidth), h = Math.max(1, view.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    state.dirty = true;
  }

  function start() {
    const m = state.manifest;
    state.loadedMs = performance.now();
    if (params.get('bare')) document.body.classList.add('bare');
    document.title = 'ReSy: ' + m.title;
    document.getElementById('title').textContent = m.title;
    const view = document.getElementById('view');
    try {
      renderer = new THREE.WebGLRenderer({ antialias: !params.get('test'), preserveDrawingBuffer: true });
    } catch (e) {
      status('WebGL is not available: ' + e.message, true);
      return;
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xffffff, 1);
    view.appendChild(renderer.domElement);
    scene = new THREE.Scene();
    camera = new THREE.PerspectiveCamera(30, 1, 0.01, 100);
    scene.add(camera);
    scene.add(new THREE.AmbientLight(0xffffff, 0.3));
    const light = new THREE.DirectionalLight(0xffffff, 0.7);
    light.position.set(-0.3, 0.4, 1);
    camera.add(light);
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.addEventListener('change', () => { state.dirty = true; });
    clipPlane = new THREE.Plane(new THREE.Vector3(0, 0, 1), 0);
    overlay = new THREE.Group();
    scene.add(overlay);
    buildSurface();
    state.surfaceBuiltMs = performance.now();
    if (state.data.field) buildField(state.data.field);
    (m.soups || []).forEach(s => buildSoup(s.name, state.data[s.name]));
    fitCamera();
    resize();
    window.addEventListener('resize', resize);
    buildPanel();
    if (params.get('clip')) { // clip=AXIS,OFFSET[,flip]
      const c = params.get('clip').split(',');
      document.getElementById('clip-on').checked = true;
      document.getElementById('clip-axis').value = c[0];
      document.getElementById('clip-offset').value = c[1] || 0;
      document.getElementById('clip-flip').checked = c[2] === 'flip';
      document.getElementById('clip-on').dispatchEvent(new Event('input'));
    }
    bindPointer();
    state.builtMs = performance.now();
    state.ready = true;
    status('');
    requestAnimationFrame(frame);
    if (V.runTest) V.runTest();
  }

  function frame() {
    requestAnimationFrame(frame);
    if (state.clip.on && state.clip.axis === 'view') updateClip();
    if (state.bench) state.bench.step();
    if (!state.dirty) return;
    state.dirty = false;
    renderer.render(scene, camera);
    if (!state.firstFrameMs) {
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); // waits for the GPU
      state.firstFrameMs = performance.now();
      if (state.onFirstFrame) state.onFirstFrame();
    }
  }
  V.render = function () { renderer.render(scene, camera); };

  // ---- panel -----------------------------------------------------------------------------
  function infoRows() {
    const m = state.manifest, rows = [['mesh', m.mesh_name], ['vertices', m.vertices], ['faces', m.faces],
      ['χ (V − E + F)', m.euler_characteristic], ['seam edges', m.seam_edges], ['boundary edges', m.boundary_edges]];
    if (m.nonmanifold_edges) rows.push(['non-manifold edges', m.nonmanifold_edges]);
    const f = state.fieldInfo;
    if (f) {
      rows.push(['field', 'N = ' + f.n + ', ' + f.streamlines + ' streamlines']);
      rows.push(['singular triangles', f.singularities.length]);
      rows.push(['index sum', f.index_sum_numerator + '/' + f.n + ' (N·χ = ' + f.n * f.euler_characteristic + ')']);
    }
    const table = document.getElementById('info');
    table.innerHTML = '';
    rows.forEach(r => {
      const tr = table.insertRow();
      tr.insertCell().textContent = r[0];
      tr.insertCell().textContent = r[1];
    });
  }
  function buildLayerList() {
    const box = document.getElementById('layers');
    box.innerHTML = '';
    state.manifest.layers.forEach(l => {
      if (!state.layers[l.name]) return;
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.id = 'layer-' + l.name;
      input.checked = state.layers[l.name].visible;
      input.addEventListener('change', () => V.toggle(l.name, input.checked));
      label.appendChild(input);
      label.appendChild(document.createTextNode(' ' + l.label + (l.count !== undefined ? ' (' + l.count + ')' : '')));
      box.appendChild(label);
    });
  }
  function buildPanel() {
    infoRows();
    buildLayerList();
    const clipOn = document.getElementById('clip-on'), axis = document.getElementById('clip-axis');
    const flip = document.getElementById('clip-flip'), offset = document.getElementById('clip-offset');
    const onClip = () => {
      state.clip = { on: clipOn.checked, axis: axis.value, flip: flip.checked, offset: Number(offset.value) };
      updateClip();
    };
    [clipOn, axis, flip, offset].forEach(e => e.addEventListener('input', onClip));
    document.getElementById('design-n').value = state.n;
    document.getElementById('design-n').addEventListener('change', e => { state.n = Math.max(1, Math.round(Number(e.target.value)) || 1); writeFiles(); });
    document.querySelectorAll('input[name=mode]').forEach(r => r.addEventListener('change', () => setMode(r.value)));
    document.getElementById('undo').addEventListener('click', undo);
    document.getElementById('clear').addEventListener('click', () => {
      state.design = { elements: [], pending: null, loop: { clicked: [], path: [], closed: false } };
      writeFiles();
    });
    document.getElementById('close-loop').addEventListener('click', closeLoop);
    document.getElementById('download-constraints').addEventListener('click', () => download('constraints.txt', document.getElementById('constraints').value));
    document.getElementById('download-loop').addEventListener('click', () => download('loop.txt', document.getElementById('loop').value));
    document.getElementById('copy-constraints').addEventListener('click', () => copy('constraints'));
    document.getElementById('copy-loop').addEventListener('click', () => copy('loop'));
    const recompute = document.getElementById('recompute');
    recompute.disabled = !state.served;
    recompute.addEventListener('click', () => V.recompute());
    buildSequences();
    writeFiles();
  }
  V.toggle = function (name, visible) {
    const layer = state.layers[name];
    if (!layer) return;
    layer.visible = visible;
    layer.object.visible = visible;
    const box = document.getElementById('layer-' + name);
    if (box) box.checked = visible;
    state.dirty = true;
  };
  function updateClip() {
    const c = state.clip;
    if (!c.on) { renderer.clippingPlanes = []; state.dirty = true; return; }
    const n = c.axis === 'view' ? camera.getWorldDirection(new THREE.Vector3())
      : new THREE.Vector3(c.axis === 'x' ? 1 : 0, c.axis === 'y' ? 1 : 0, c.axis === 'z' ? 1 : 0);
    if (c.flip) n.negate();
    clipPlane.setFromNormalAndCoplanarPoint(n, center.clone().addScaledVector(n, c.offset * radius));
    renderer.clippingPlanes = [clipPlane];
    state.dirty = true;
  }
  function download(name, text) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
    a.download = name;
    document.body.appendChild(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }
  function copy(id) {
    const area = document.getElementById(id);
    area.select();
    if (navigator.clipboard && window.isSecureContext) navigator.clipboard.writeText(area.value);
    else document.execCommand('copy');
  }

  // ---- picking ---------------------------------------------------------------------------
  const raycaster = new THREE.Raycaster();
  /// the surface point under client pixel (x, y): face, barycentric coordinates of its stored vertices, point
  function pick(x, y) {
    const rect = renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hits = raycaster.intersectObject(surfaceMesh, false);
    const hit = hits.find(h => !state.clip.on || clipPlane.distanceToPoint(h.point) >= 0);
    if (!hit) return null;
    const f = hit.faceIndex, b = state.surface, corner = [], p = [];
    for (let k = 0; k < 3; ++k) {
      const v = b.index[3 * f + k];
      corner.push(v);
      p.push(new THREE.Vector3(b.positions[3 * v], b.positions[3 * v + 1], b.positions[3 * v + 2]));
    }
    const w = new THREE.Triangle(p[0], p[1], p[2]).getBarycoord(hit.point, new THREE.Vector3());
    let bary = [Math.max(0, w.x), Math.max(0, w.y), Math.max(0, w.z)];
    const sum = bary[0] + bary[1] + bary[2] || 1;
    bary = bary.map(x => x / sum);
    const reversed = (b.reversed_bits[f >> 3] >> (f & 7)) & 1;
    // The buffer holds the shown copy: stored (a,b,c), or reversed (a,c,b).
    const stored = reversed ? [bary[0], bary[2], bary[1]] : bary;
    const storedVertices = (reversed ? [corner[0], corner[2], corner[1]] : corner).map(v => b.base_vertex[v]);
    return { face: f, bary: stored, vertices: storedVertices, point: hit.point.clone() };
  }
  V.pick = pick;
  /// the 3D point of face f at barycentric coordinates of its stored vertices, and the face normal
  function facePoint(f, bary) {
    const b = state.surface, idx = [b.index[3 * f], b.index[3 * f + 1], b.index[3 * f + 2]];
    const reversed = (b.reversed_bits[f >> 3] >> (f & 7)) & 1;
    const stored = reversed ? [idx[0], idx[2], idx[1]] : idx;
    const q = stored.map(v => new THREE.Vector3(b.positions[3 * v], b.positions[3 * v + 1], b.positions[3 * v + 2]));
    const point = new THREE.Vector3();
    q.forEach((x, k) => point.addScaledVector(x, bary[k]));
    const normal = new THREE.Vector3().subVectors(q[1], q[0]).cross(new THREE.Vector3().subVectors(q[2], q[0])).normalize();
    return { point: point, normal: normal, corners: q };
  }
  function vertexPosition(base) {
    const b = state.surface;
    if (!state.bufferOfBase) {
      state.bufferOfBase = new Int32Array(state.manifest.vertices).fill(-1);
      for (let i = b.base_vertex.length - 1; i >= 0; --i) state.bufferOfBase[b.base_vertex[i]] = i;
    }
    const v = state.bufferOfBase[base];
    return v < 0 ? null : new THREE.Vector3(b.positions[3 * v], b.positions[3 * v + 1], b.positions[3 * v + 2]);
  }
  function toScreen(p) {
    const rect = renderer.domElement.getBoundingClientRect();
    const q = p.clone().project(camera);
    return { x: rect.left + (q.x + 1) / 2 * rect.width, y: rect.top + (1 - q.y) / 2 * rect.height, z: q.z };
  }

  function bindPointer() {
    const el = renderer.domElement;
    let down = null;
    el.addEventListener('pointerdown', e => { down = { x: e.clientX, y: e.clientY }; });
    el.addEventListener('pointerup', e => {
      if (down && Math.hypot(e.clientX - down.x, e.clientY - down.y) < 4 && e.button === 0) V.click(e.clientX, e.clientY);
      down = null;
    });
    let pending = null;
    el.addEventListener('pointermove', e => {
      if (pending) return;
      pending = requestAnimationFrame(() => { pending = null; hover(e.clientX, e.clientY); });
    });
  }
  function hover(x, y) {
    const tip = document.getElementById('tooltip');
    const layer = state.layers.singularities;
    let best = null, bestD = 10;
    if (layer && layer.visible && state.singularities) {
      state.singularities.forEach(s => {
        const p = new THREE.Vector3().fromArray(s.position);
        if (state.clip.on && clipPlane.distanceToPoint(p) < 0) return;
        const q = toScreen(p);
        const d = Math.hypot(q.x - x, q.y - y);
        if (q.z < 1 && d < bestD) { bestD = d; best = s; }
      });
    }
    if (!best) { tip.style.display = 'none'; return; }
    tip.textContent = 'index ' + best.index_fraction + '  (triangle ' + best.face + ')';
    tip.style.left = (x + 12) + 'px';
    tip.style.top = (y + 12) + 'px';
    tip.style.display = 'block';
  }

  // ---- design ----------------------------------------------------------------------------
  function mode() { return document.querySelector('input[name=mode]:checked').value; }
  function setMode(m) {
    document.querySelector('input[name=mode][value=' + m + ']').checked = true;
    state.design.pending = null;
    const hints = { view: 'Drag to turn, wheel to zoom, right-drag to pan.',
      regular: 'Click a point, then click where its direction points.',
      singular: 'Click a point: a singularity of index k/N there.',
      loop: 'Click vertices; the loop follows shortest edge paths. "close loop" joins the last to the first.' };
    document.getElementById('hint').textContent = hints[m];
    drawOverlay();
  }
  V.setMode = setMode;
  V.click = function (x, y) {
    const m = mode();
    if (m === 'view') return null;
    const hit = pick(x, y);
    if (!hit) return null;
    const d = state.design;
    if (m === 'regular') {
      if (!d.pending) { d.pending = hit; }
      else {
        const dir = hit.point.clone().sub(d.pending.point);
        if (dir.lengthSq() > 0) d.elements.push({ kind: 'regular', face: d.pending.face, bary: d.pending.bary, point: d.pending.point, dir: dir.normalize() });
        d.pending = null;
      }
    } else if (m === 'singular') {
      const k = Math.round(Number(document.getElementById('design-k').value));
      if (k !== 0) d.elements.push({ kind: 'singular', face: hit.face, bary: hit.bary, point: hit.point, k: k });
    } else if (m === 'loop') {
      let best = 0;
      for (let j = 1; j < 3; ++j) if (hit.bary[j] > hit.bary[best]) best = j;
      addLoopVertex(hit.vertices[best]);
    }
    writeFiles();
    return hit;
  };
  function undo() {
    const d = state.design;
    if (mode() === 'loop' && d.loop.clicked.length) {
      const clicked = d.loop.clicked.slice(0, -1);
      d.loop = { clicked: [], path: [], closed: false };
      clicked.forEach(addLoopVertex);
    } else if (d.pending) d.pending = null;
    else d.elements.pop();
    writeFiles();
  }
  function edgeGraph() {
    if (state.graph) return state.graph;
    const b = state.surface, V0 = state.manifest.vertices, F = b.index.length / 3;
    const degree = new Uint32Array(V0 + 1);
    const base = k => b.base_vertex[b.index[k]];
    for (let f = 0; f < F; ++f) for (let k = 0; k < 3; ++k) { degree[base(3 * f + k)] += 2; }
    const offset = new Uint32Array(V0 + 1);
    for (let v = 0; v < V0; ++v) offset[v + 1] = offset[v] + degree[v];
    const fill = offset.slice(0, V0), adjacent = new Uint32Array(offset[V0]);
    for (let f = 0; f < F; ++f) for (let k = 0; k < 3; ++k) {
      const a = base(3 * f + k), c = base(3 * f + (k + 1) % 3);
      if (a === c) continue;
      adjacent[fill[a]++] = c; adjacent[fill[c]++] = a;
    }
    state.graph = { offset: offset, fill: fill, adjacent: adjacent };
    return state.graph;
  }
  /// the shortest edge path from a to b (Dijkstra, Euclidean lengths), a and b included
  function shortestPath(a, b) {
    if (a === b) return [a];
    const g = edgeGraph(), n = state.manifest.vertices;
    const dist = new Float64Array(n).fill(Infinity), prev = new Int32Array(n).fill(-1);
    const heap = [[0, a]];
    dist[a] = 0;
    const pos = v => vertexPosition(v);
    const push = x => { heap.push(x); let i = heap.length - 1; while (i > 0) { const p = (i - 1) >> 1; if (heap[p][0] <= heap[i][0]) break; [heap[p], heap[i]] = [heap[i], heap[p]]; i = p; } };
    const pop = () => { const top = heap[0], last = heap.pop(); if (heap.length) { heap[0] = last; let i = 0; for (;;) { const l = 2 * i + 1, r = l + 1; let m = i; if (l < heap.length && heap[l][0] < heap[m][0]) m = l; if (r < heap.length && heap[r][0] < heap[m][0]) m = r; if (m === i) break; [heap[m], heap[i]] = [heap[i], heap[m]]; i = m; } } return top; };
    while (heap.length) {
      const [d, v] = pop();
      if (d > dist[v]) continue;
      if (v === b) break;
      const pv = pos(v);
      for (let k = g.offset[v]; k < g.fill[v]; ++k) {
        const w = g.adjacent[k], nd = d + pv.distanceTo(pos(w));
        if (nd < dist[w]) { dist[w] = nd; prev[w] = v; push([nd, w]); }
      }
    }
    if (prev[b] < 0) return null;
    const path = [b];
    while (path[path.length - 1] !== a) path.push(prev[path[path.length - 1]]);
    return path.reverse();
  }
  function addLoopVertex(v) {
    const loop = state.design.loop;
    if (loop.closed) loop.closed = false;
    if (!loop.clicked.length) { loop.clicked.push(v); loop.path = [v]; return; }
    const path = shortestPath(loop.path[loop.path.length - 1], v);
    if (!path) { document.getElementById('server-message').textContent = 'vertex ' + v + ' is not connected to the loop'; return; }
    loop.clicked.push(v);
    loop.path = loop.path.concat(path.slice(1));
  }
  V.addLoopVertex = addLoopVertex;
  function closeLoop() {
    const loop = state.design.loop;
    if (loop.path.length < 3 || loop.closed) return;
    const path = shortestPath(loop.path[loop.path.length - 1], loop.path[0]);
    if (!path) return;
    loop.path = loop.path.concat(path.slice(1, -1));
    loop.closed = true;
    writeFiles();
  }
  V.closeLoop = closeLoop;

  function number(x) { return Number(x.toPrecision(9)).toString(); }
  function constraintText() {
    const m = state.manifest, lines = ['# design elements placed in the ReSy viewer on ' + m.mesh_name + ' (' + m.vertices + ' vertices, ' + m.faces + ' faces)',
      '# read by: resy field MESH --method design --constraints FILE', 'symmetry ' + state.n];
    state.design.elements.forEach(e => {
      const where = 'face ' + e.face + ' ' + e.bary.map(number).join(' ');
      if (e.kind === 'regular') lines.push('regular ' + where + ' direction ' + [e.dir.x, e.dir.y, e.dir.z].map(number).join(' '));
      else lines.push('singular ' + where + ' index ' + e.k);
    });
    return lines.join('\n') + '\n';
  }
  function loopText() {
    const m = state.manifest, loop = state.design.loop, path = loop.path;
    const simple = new Set(path).size === path.length;
    const lines = ['RESY_LOOP 1', '# drawn in the ReSy viewer on ' + m.mesh_name + '; consecutive vertices share an edge' + (loop.closed ? ', and the last joins the first' : '')];
    if (!simple) lines.push('# warning: the path visits a vertex twice (not a simple loop)');
    lines.push('vertices ' + m.vertices, 'faces ' + m.faces, 'closed ' + (loop.closed ? 1 : 0), 'count ' + path.length);
    path.forEach(v => lines.push(String(v)));
    return lines.join('\n') + '\n';
  }
  V.constraintText = constraintText;
  V.loopText = loopText;
  function writeFiles() {
    document.getElementById('constraints').value = constraintText();
    document.getElementById('loop').value = loopText();
    drawOverlay();
  }
  function drawOverlay() {
    if (!overlay) return;
    while (overlay.children.length) { const c = overlay.children.pop(); c.geometry && c.geometry.dispose(); }
    const d = state.design, pts = [], segments = [];
    const arrow = radius * 0.06;
    d.elements.forEach(e => {
      pts.push({ position: e.point.toArray(), color: e.kind === 'regular' ? new THREE.Color('#ffcc00') : (e.k > 0 ? color('positive') : color('negative')), size: 12 });
      if (e.kind === 'regular') segments.push(e.point, e.point.clone().addScaledVector(e.dir, arrow));
    });
    if (d.pending) pts.push({ position: d.pending.point.toArray(), color: new THREE.Color('#ffcc00'), size: 9 });
    const loop = d.loop.path.map(vertexPosition).filter(p => p);
    for (let i = 0; i + 1 < loop.length; ++i) segments.push(loop[i], loop[i + 1]);
    if (d.loop.closed && loop.length > 2) segments.push(loop[loop.length - 1], loop[0]);
    d.loop.clicked.forEach(v => { const p = vertexPosition(v); if (p) pts.push({ position: p.toArray(), color: new THREE.Color('#ff00ff'), size: 8 }); });
    if (pts.length) { const p = pointsLayer(pts); p.material.depthTest = false; p.renderOrder = 10; overlay.add(p); }
    if (segments.length) {
      const g = new THREE.BufferGeometry().setFromPoints(segments);
      const l = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0xff00ff, depthTest: false }));
      l.renderOrder = 9;
      overlay.add(l);
    }
    state.dirty = true;
  }

  // ---- the server: recompute the designed field ---------------------------------------------
  V.recompute = function () {
    const message = document.getElementById('server-message');
    message.textContent = 'computing…';
    return fetch('api/field', { method: 'POST', headers: { 'Content-Type': 'text/plain', 'X-ReSy-Request': '1' }, body: constraintText() })
      .then(r => r.json().then(j => ({ status: r.status, json: j })))
      .then(r => {
        if (!r.json.ok) { message.textContent = 'server: ' + r.status + ' ' + r.json.message; return r; }
        r.json.name = 'field';
        [['streamlines', 'streamlines', true], ['glyphs', 'glyphs (N directions per vertex)', false], ['singularities', 'singularities (red +, blue -)', true]]
          .forEach(l => { if (!state.manifest.layers.find(x => x.name === l[0])) state.manifest.layers.push({ name: l[0], label: l[1], visible: l[2] }); });
        buildField(r.json);
        infoRows();
        buildLayerList();
        message.textContent = 'designed field: ' + r.json.design_elements + ' elements, ' + r.json.singularities.length +
          ' singular triangles, index sum ' + r.json.index_sum_numerator + '/' + r.json.n + ' (' + r.json.seconds.toFixed(2) + ' s); saved ' + r.json.saved.join(', ');
        return r;
      })
      .catch(e => { message.textContent = 'server: ' + e.message; return { status: 0, json: { ok: false, message: e.message } }; });
  };

  // ---- frame sequences (doc/viewer.md: frame_NNNN.obj, layout_NNNN.obj) ----------------------
  function buildSequences() {
    const box = document.getElementById('sequences');
    box.innerHTML = '';
    (state.manifest.sequences || []).forEach(s => {
      const h = document.createElement('h2');
      h.textContent = s.label + ' (' + s.count + ')';
      const slider = document.createElement('input');
      slider.type = 'range'; slider.min = 0; slider.max = s.count - 1; slider.step = 1; slider.value = 0; slider.id = 'seq-' + s.name;
      const play = document.createElement('button');
      play.textContent = 'play';
      const label = document.createElement('span');
      label.textContent = ' 0';
      slider.addEventListener('input', () => { label.textContent = ' ' + slider.value; V.showFrame(s.name, Number(slider.value)); });
      let timer = null;
      play.addEventListener('click', () => {
        if (timer) { clearInterval(timer); timer = null; play.textContent = 'play'; return; }
        play.textContent = 'stop';
        timer = setInterval(() => { slider.value = (Number(slider.value) + 1) % s.count; slider.dispatchEvent(new Event('input')); }, 120);
      });
      const row = document.createElement('div');
      row.className = 'row';
      row.appendChild(play); row.appendChild(label);
      box.appendChild(h); box.appendChild(slider); box.appendChild(row);
    });
  }
  V.showFrame = function (sequence, i) {
    const s = state.manifest.sequences.find(x => x.name === sequence);
    if (!s || i < 0 || i >= s.count) return Promise.resolve(false);
    const name = sequence + '_' + String(i).padStart(4, '0');
    const ready = state.data[name] ? Promise.resolve() : loadScript(s.files[i]);
    return ready.then(() => {
      const object = state.data[name];
      if (object.kind === 'positions') {
        const p = decodeAll(object).positions;
        const attribute = surfaceMesh.geometry.getAttribute('position');
        attribute.array.set(p);
        attribute.needsUpdate = true;
        state.surface.positions = attribute.array;
        // Normals of the moved surface from its shown copies (each side of the seam on its own).
        surfaceMesh.geometry.deleteAttribute('normal');
        surfaceMesh.geometry.computeVertexNormals();
        surfaceMesh.geometry.computeBoundingSphere();
        state.graph = null;
      } else {
        buildSoup('sequence_' + sequence, object);
      }
      state.frames[sequence] = i;
      state.dirty = true;
      return true;
    });
  };

  // What the test and benchmark modes (viewer_test_modes.js) use.
  Object.assign(V, { output: output, pick: pick, facePoint: facePoint, vertexPosition: vertexPosition, toScreen: toScreen,
    fitCamera: () => fitCamera(), hover: hover, params: params,
    three: () => ({ renderer: renderer, scene: scene, camera: camera, controls: controls, center: center, radius: radius }) });
  window.addEventListener('error', e => output({ error: e.message }, 'RESY_TEST_FAILED: ' + e.message));
})();
