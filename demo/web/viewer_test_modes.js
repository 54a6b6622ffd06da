// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The test and benchmark modes of the viewer page (doc/viewer.md, "Test modes of the page"):
// index.html?test=NAME runs one of them once the scene is built, through the same code paths as the
// mouse, and writes its result as JSON into <pre id="resy-output"> with the title RESY_TEST_DONE.
(function () {
  'use strict';
  const V = window.RESY_VIEW, params = V.params, state = V.state;
  let renderer, scene, camera, controls, center, radius; // from V.three() when a test starts
  const output = V.output, facePoint = V.facePoint, vertexPosition = V.vertexPosition, toScreen = V.toScreen;
  const setMode = m => V.setMode(m), constraintText = () => V.constraintText(), loopText = () => V.loopText();
  const closeLoop = () => V.closeLoop(), fitCamera = () => V.fitCamera(), pick = (x, y) => V.pick(x, y), hover = (x, y) => V.hover(x, y);

  function lookAt(point, normal) {
    const distance = radius * Number(params.get("distance") || 0.05);
    camera.position.copy(point).addScaledVector(normal, distance);
    controls.target.copy(point);
    controls.update();
    renderer.render(scene, camera);
  }
  function clickAt(point) {
    const q = toScreen(point);
    return V.click(q.x, q.y);
  }
  function placeTest() {
    const face = Number(params.get('face') || 0), bary = (params.get('bary') || '0.2,0.3,0.5').split(',').map(Number);
    const f = facePoint(face, bary);
    setMode('regular');
    lookAt(f.point, f.normal);
    const first = clickAt(f.point);
    const edge = new THREE.Vector3().subVectors(f.corners[1], f.corners[0]).normalize();
    const second = clickAt(f.point.clone().addScaledVector(edge, radius * 0.01));
    const result = { placed: [first && { face: first.face, bary: first.bary }, second && { face: second.face }] };
    if (params.get('face2') !== null) {
      const f2 = facePoint(Number(params.get('face2')), (params.get('bary2') || '0.3333,0.3333,0.3334').split(',').map(Number));
      document.getElementById('design-k').value = params.get('k') || '1';
      setMode('singular');
      lookAt(f2.point, f2.normal);
      const third = clickAt(f2.point);
      result.placed.push(third && { face: third.face, bary: third.bary });
    }
    setMode('view');
    fitCamera();
    result.constraints = constraintText();
    return result;
  }
  function loopTest() {
    const vertices = (params.get('vertices') || '').split(',').filter(x => x !== '').map(Number);
    setMode('loop');
    const clicked = [];
    vertices.forEach(v => {
      const p = vertexPosition(v);
      const normals = state.surface.normals, bv = state.bufferOfBase[v];
      const n = new THREE.Vector3(normals[3 * bv], normals[3 * bv + 1], normals[3 * bv + 2]).normalize();
      lookAt(p, n);
      const hit = clickAt(p);
      clicked.push(state.design.loop.clicked[state.design.loop.clicked.length - 1]);
      if (!hit) clicked[clicked.length - 1] = null;
    });
    closeLoop();
    setMode('view');
    fitCamera();
    return { clicked: clicked, loop: loopText() };
  }
  function hoverTest() { // the tooltip of every singularity, hovered at its projected position
    renderer.render(scene, camera);
    const tip = document.getElementById('tooltip');
    return { tooltips: (state.singularities || []).map(s => {
      const p = new THREE.Vector3().fromArray(s.position);
      lookAt(p, p.clone().sub(center).normalize());
      const q = toScreen(p);
      hover(q.x, q.y);
      return tip.style.display === 'block' ? tip.textContent : null;
    }) };
  }
  function benchTest() {
    const seconds = Number(params.get('seconds') || 5);
    return new Promise(resolve => {
      const times = [];
      let t0 = null;
      state.bench = {
        step: () => {
          const now = performance.now();
          if (t0 === null) t0 = now;
          times.push(now);
          const a = (now - t0) / 1000 * 0.8;
          const d = camera.position.distanceTo(controls.target);
          camera.position.set(center.x + d * Math.cos(a) * 0.9, center.y + d * Math.sin(a) * 0.9, center.z + d * 0.43);
          controls.target.copy(center);
          controls.update();
          state.dirty = true;
          if (now - t0 >= seconds * 1000) {
            state.bench = null;
            const dt = [];
            for (let i = 1; i < times.length; ++i) dt.push(times[i] - times[i - 1]);
            dt.sort((x, y) => x - y);
            resolve({ frames: dt.length, seconds: (now - t0) / 1000, fps: dt.length / ((now - t0) / 1000),
              median_frame_ms: dt[dt.length >> 1], max_frame_ms: dt[dt.length - 1] });
          }
        }
      };
    });
  }
  function timings() {
    return { scripts_loaded_ms: Math.round(state.loadedMs), surface_decoded_ms: Math.round(state.surfaceBuiltMs),
      scene_built_ms: Math.round(state.builtMs), first_frame_ms: Math.round(state.firstFrameMs || 0),
      faces: state.manifest.faces, buffer_vertices: state.manifest.buffer_vertices,
      webgl: (() => { const gl = renderer.getContext(); const ext = gl.getExtension('WEBGL_debug_renderer_info');
        return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER); })() };
  }
  V.timings = timings;
  function pickTimer() {
    const t = performance.now();
    const rect = renderer.domElement.getBoundingClientRect();
    const q = toScreen(facePoint(0, [1 / 3, 1 / 3, 1 / 3]).point);
    const hit = pick(q.x, q.y);
    return { pick_ms: performance.now() - t, hit: !!hit };
  }
  function runTest() {
    const test = params.get('test');
    if (!test) return;
    ({ renderer, scene, camera, controls, center, radius } = V.three());
    // toggle=a,b: click the layer checkboxes, as a user does
    (params.get('toggle') || '').split(',').filter(x => x).forEach(name => {
      const box = document.getElementById('layer-' + name);
      if (box) box.click();
    });
    const done = result => {
      renderer.render(scene, camera);
      state.dirty = true;
      output(result, 'RESY_TEST_DONE');
    };
    try {
      if (test === 'render') requestAnimationFrame(() => requestAnimationFrame(() => done(Object.assign(timings(), { layers: Object.keys(state.layers) }))));
      else if (test === 'place-element') done(placeTest());
      else if (test === 'draw-loop') done(loopTest());
      else if (test === 'hover') requestAnimationFrame(() => done(hoverTest()));
      else if (test === 'frame') V.showFrame(params.get('sequence') || 'frame', Number(params.get('index') || 1)).then(ok => done({ shown: ok }));
      else if (test === 'recompute') { const placed = placeTest(); V.recompute().then(r => { const j = Object.assign({}, r.json); delete j.buffers; done({ placed: placed, status: r.status, response: j }); }); }
      else if (test === 'bench') {
        state.onFirstFrame = () => {
          const first = timings(), picked = pickTimer();
          benchTest().then(b => done(Object.assign(first, picked, b)));
        };
      } else output({ error: 'unknown test ' + test }, 'RESY_TEST_FAILED: unknown test');
    } catch (e) {
      output({ error: e.message, stack: e.stack }, 'RESY_TEST_FAILED: ' + e.message);
    }
  }
  V.runTest = runTest;
})();
