// auvnav report: the page of one comparison. Reads the JSON that `auvnav report` put in
// #report-data (summary.json, summary.csv, episodes.csv, tracks/) and draws the tables, the task
// grid and a 3-D replay (three.js r111). World coordinates are NED; the scene's are x north,
// y up, z east (right-handed), so a yaw about "down" is a rotation of -yaw about y.
(function () {
  'use strict';

  const errors = [];
  window.addEventListener('error', (e) => errors.push(String(e.message || e)));
  const consoleError = console.error.bind(console);
  console.error = (...args) => {
    errors.push(args.map(String).join(' '));
    consoleError(...args);
  };

  const data = JSON.parse(document.getElementById('report-data').textContent);
  const controllers = data.summary.map((r) => r.controller);
  const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
    '#7f7f7f', '#bcbd22', '#17becf'];
  const colourOf = (c) => palette[controllers.indexOf(c) % palette.length];
  const statuses = ['success', 'collision', 'timeout', 'diverged', 'controller_error'];
  const $ = (id) => document.getElementById(id);
  const el = (tag, props = {}, children = []) => {
    const e = document.createElement(tag);
    Object.assign(e, props);
    for (const c of children) e.append(c);
    return e;
  };

  // episodes by task, then controller
  const byTask = new Map();
  for (const e of data.episodes) {
    if (!byTask.has(e.task)) byTask.set(e.task, new Map());
    byTask.get(e.task).set(e.controller, e);
  }
  const tasks = [...byTask.keys()].sort((a, b) => a - b);

  // ---- header ---------------------------------------------------------------------------
  function drawAbout() {
    const a = data.about;
    if (a.kind === 'training') return;  // drawTraining heads the page
    const m = a.machine || {};
    $('title').textContent = 'auvnav comparison: ' + (a.suite || '');
    const rows = [
      ['command', a.command], ['commit', a.commit || 'not recorded'], ['suite', a.suite],
      ['seed', a.seed], ['tasks', a.episodes + (a.shard && a.shard !== '0/1' ? ' (shard ' + a.shard + ')' : '')],
      ['threads', a.threads], ['wall time', a.wall_seconds !== undefined ? a.wall_seconds.toFixed(1) + ' s' : ''],
      ['machine', m.host ? m.host + ', ' + m.cpu + ', ' + m.hardware_threads + ' hardware threads, finished ' + m.finished : 'not recorded'],
    ];
    for (const [k, v] of rows) $('about').append(el('dt', { textContent: k }), el('dd', { textContent: String(v === undefined ? '' : v) }));
  }

  // ---- summary table --------------------------------------------------------------------
  const pct = (v) => (100 * v).toFixed(0) + ' %';
  const summaryColumns = [
    ['controller', (r) => r.controller, (r) => r.controller],
    ['episodes', (r) => r.episodes, (r) => String(r.episodes)],
    ['success [95 % CI]', (r) => r.success_rate,
      (r) => pct(r.success_rate) + ' [' + (100 * r.success_ci_low).toFixed(0) + ', ' + (100 * r.success_ci_high).toFixed(0) + ']'],
    ['collisions', (r) => r.collision_rate, (r) => pct(r.collision_rate)],
    ['timeouts', (r) => r.timeout_rate, (r) => pct(r.timeout_rate)],
    ['clearance (m)', (r) => r.min_clearance_median_m, (r) => Number(r.min_clearance_median_m).toFixed(2)],
    ['path (m)', (r) => r.path_length_median_m, (r) => Number(r.path_length_median_m).toFixed(1)],
    ['path ratio', (r) => r.path_ratio_median, (r) => Number(r.path_ratio_median).toFixed(2)],
    ['us / step', (r) => r.controller_us_per_step_median, (r) => Number(r.controller_us_per_step_median).toFixed(1)],
  ];
  let summaryOrder = { column: 2, descending: true };
  function drawSummary() {
    const table = $('summary');
    table.textContent = '';
    const head = el('tr');
    summaryColumns.forEach(([name], i) => {
      const th = el('th', { textContent: name + (summaryOrder.column === i ? (summaryOrder.descending ? ' \u25be' : ' \u25b4') : '') });
      th.addEventListener('click', () => {
        summaryOrder = { column: i, descending: summaryOrder.column === i ? !summaryOrder.descending : i !== 0 };
        drawSummary();
      });
      head.append(th);
    });
    table.append(head);
    const key = summaryColumns[summaryOrder.column][1];
    const rows = [...data.summary].sort((a, b) => {
      const x = key(a), y = key(b);
      const c = typeof x === 'number' ? x - y : String(x).localeCompare(String(y));
      return summaryOrder.descending ? -c : c;
    });
    for (const r of rows) {
      const tr = el('tr');
      tr.dataset.controller = r.controller;
      for (const [name, value, text] of summaryColumns) {
        const td = el('td', { textContent: text(r) });
        td.dataset.value = String(value(r));
        td.dataset.column = name;
        tr.append(td);
      }
      table.append(tr);
    }
  }

  // ---- paired matrix --------------------------------------------------------------------
  const solved = (task, c) => { const e = byTask.get(task).get(c); return e && e.status === 'success'; };
  function drawPaired() {
    const table = $('paired');
    const head = el('tr', {}, [el('th', { textContent: 'solved \\ not solved' })]);
    for (const c of controllers) head.append(el('th', { textContent: c }));
    table.append(head);
    for (const a of controllers) {
      const tr = el('tr', {}, [el('td', { textContent: a })]);
      for (const b of controllers) {
        if (a === b) { tr.append(el('td', { textContent: '' })); continue; }
        const n = tasks.filter((t) => solved(t, a) && byTask.get(t).has(b) && !solved(t, b)).length;
        const td = el('td', { textContent: String(n), className: n ? 'count' : 'zero' });
        td.dataset.solved = a;
        td.dataset.failed = b;
        if (n) td.addEventListener('click', () => { setFilter({ solved: a, failed: b }); $('grid-box').scrollIntoView(); });
        tr.append(td);
      }
      table.append(tr);
    }
  }

  // ---- task grid and filters ------------------------------------------------------------
  const filter = { status: '', controller: '', solved: '', failed: '' };
  function fillSelect(id, options, first) {
    const s = $(id);
    s.append(el('option', { value: '', textContent: first }));
    for (const o of options) s.append(el('option', { value: o, textContent: o }));
    s.addEventListener('change', () => { filter[id.replace('filter-', '')] = s.value; drawGrid(); });
  }
  function setFilter(f) {
    Object.assign(filter, { status: '', controller: '', solved: '', failed: '' }, f);
    for (const k of Object.keys(filter)) $('filter-' + k).value = filter[k];
    drawGrid();
  }
  function passes(task) {
    const row = byTask.get(task);
    if (filter.status) {
      const of = filter.controller ? [filter.controller] : controllers;
      if (!of.some((c) => row.has(c) && row.get(c).status === filter.status)) return false;
    }
    if (filter.solved && !solved(task, filter.solved)) return false;
    if (filter.failed && (!row.has(filter.failed) || solved(task, filter.failed))) return false;
    return true;
  }
  let chosenTask = null;
  function drawGrid() {
    const table = $('grid');
    table.textContent = '';
    const head = el('tr', {}, [el('th', { textContent: 'task' })]);
    for (const c of controllers) head.append(el('th', { textContent: c, title: c }));
    table.append(head);
    const shown = tasks.filter(passes);
    for (const t of shown) {
      const tr = el('tr', { className: t === chosenTask ? 'chosen' : '' });
      tr.dataset.task = String(t);
      tr.append(el('td', { textContent: String(t), className: 'task' }));
      for (const c of controllers) {
        const e = byTask.get(t).get(c);
        const td = el('td', { className: 'status-' + (e ? e.status : 'none') });
        td.title = 'task ' + t + ', ' + c + ': ' + (e ? e.status + ', ' + e.targets_reached + '/' + e.targets + ' targets, clearance ' + Number(e.min_clearance_m).toFixed(2) + ' m' : 'not flown');
        tr.append(td);
      }
      tr.addEventListener('click', () => selectTask(t));
      table.append(tr);
    }
    $('filter-count').textContent = shown.length + ' of ' + tasks.length + ' tasks';
  }

  // ---- 3-D replay -----------------------------------------------------------------------
  const view = $('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  const width = view.clientWidth || 760, height = view.clientHeight || 520;
  renderer.setSize(width, height);
  renderer.setClearColor(0xdfe8ef, 1);
  view.append(renderer.domElement);
  const camera = new THREE.PerspectiveCamera(45, width / height, 0.1, 5000);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  let world = new THREE.Group();
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(30, 80, 50);
  scene.add(sun);
  scene.add(world);

  const v3 = (n, e, d) => new THREE.Vector3(n, -d, e);
  const decode = (text) => {
    const bytes = Uint8Array.from(atob(text), (ch) => ch.charCodeAt(0));
    return new Float32Array(bytes.buffer);
  };
  const mat = (colour, opacity = 1) => new THREE.MeshLambertMaterial({ color: colour, transparent: opacity < 1, opacity });
  // Structures are drawn see-through, so that a wall across the workspace hides no track.
  const structure = (colour) => new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity: 0.55, depthWrite: false });

  let replay = null;  // what the chosen task draws: tracks, vehicles, moving spheres, duration

  function addStatic(scene_) {
    const g = world;
    const [lo, hi] = scene_.bounds;
    const box = new THREE.Box3(v3(lo[0], lo[1], hi[2]), v3(hi[0], hi[1], lo[2]));
    g.add(new THREE.Box3Helper(box, 0x7090a0));
    for (const [x, y, z, r] of scene_.spheres || []) {
      const m = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 24, 16), mat(0x8a8f96));
      m.position.copy(v3(x, y, z));
      g.add(m);
    }
    for (const b of scene_.boxes || []) {
      const [hx, hy, hz] = b.half_extents;
      const m = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * hx, 2 * hz, 2 * hy), structure(0x8d7b68));
      m.position.copy(v3(...b.center));
      m.rotation.y = -(b.yaw || 0);
      g.add(m);
    }
    for (const c of scene_.cylinders || []) {
      const m = new THREE.Mesh(new THREE.CylinderBufferGeometry(c.radius, c.radius, 2 * c.half_length, 24), structure(0x7a8a99));
      m.position.copy(v3(...c.center));
      m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), v3(...c.axis).normalize());
      g.add(m);
    }
    const voxels = scene_.voxels || [];
    if (voxels.length) {
      const mesh = new THREE.InstancedMesh(new THREE.BoxBufferGeometry(1, 1, 1), structure(0x6d7d6a), voxels.length);
      const m4 = new THREE.Matrix4();
      voxels.forEach(([x, y, z, edge], i) => {
        m4.makeScale(edge, edge, edge).setPosition(v3(x, y, z));
        mesh.setMatrixAt(i, m4);
      });
      mesh.instanceMatrix.needsUpdate = true;
      mesh.frustumCulled = false;  // its bounds are the one unit cube's, not the instances'
      g.add(mesh);
    }
    if (scene_.seabed) g.add(seabedMesh(scene_.seabed));
    for (const [x, y, z, r] of scene_.targets || []) {
      const m = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 20, 14), mat(0x2e9d4a, 0.35));
      m.position.copy(v3(x, y, z));
      g.add(m);
    }
    if (scene_.start) {
      const m = new THREE.Mesh(new THREE.OctahedronBufferGeometry(0.8), mat(0x17324d));
      m.position.copy(v3(...scene_.start));
      g.add(m);
    }
    return box;
  }

  function seabedMesh(bed) {
    const rows = bed.depth.length, cols = bed.depth[0].length;
    const positions = [], index = [];
    for (let i = 0; i < rows; ++i)
      for (let j = 0; j < cols; ++j) {
        const d = bed.depth[i][j];
        const p = v3(bed.x0 + i * bed.cell, bed.y0 + j * bed.cell, d === null ? 0 : d);
        positions.push(p.x, p.y, p.z);
      }
    const at = (i, j) => i * cols + j;
    for (let i = 0; i + 1 < rows; ++i)
      for (let j = 0; j + 1 < cols; ++j) {
        if ([bed.depth[i][j], bed.depth[i + 1][j], bed.depth[i][j + 1], bed.depth[i + 1][j + 1]].includes(null)) continue;
        index.push(at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
      }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    geometry.setIndex(index);
    geometry.computeVertexNormals();
    const material = new THREE.MeshLambertMaterial({ color: 0xc8b48a, side: THREE.DoubleSide });
    return new THREE.Mesh(geometry, material);
  }

  function addTracks(file) {
    const out = [];
    for (const t of file.tracks) {
      const cols = {};
      for (const k of ['t', 'x', 'y', 'z', 'yaw', 'pitch', 'clearance']) cols[k] = decode(t[k]);
      const points = [];
      for (let i = 0; i < t.samples; ++i) points.push(v3(cols.x[i], cols.y[i], cols.z[i]));
      const colour = colourOf(t.controller);
      // A tube rather than a line: WebGL draws lines one pixel wide whatever is asked.
      const line = points.length > 1
        ? new THREE.Mesh(new THREE.TubeBufferGeometry(new THREE.CatmullRomCurve3(points), Math.min(4 * points.length, 4000), 0.12, 6), mat(colour))
        : new THREE.Object3D();
      world.add(line);
      const vehicle = new THREE.Mesh(new THREE.CylinderBufferGeometry(0.27, 0.27, 1.6, 12), mat(colour));
      vehicle.geometry.rotateZ(Math.PI / 2);  // the hull along x
      world.add(vehicle);
      let contact = null;
      if (t.contact) {
        contact = new THREE.Mesh(new THREE.SphereBufferGeometry(0.6, 16, 12), mat(0xff1744));
        contact.position.copy(v3(...t.contact));
        world.add(contact);
      }
      out.push({ controller: t.controller, status: t.status, cols, samples: t.samples, line, vehicle, contact });
    }
    return out;
  }

  function addMoving(scene_) {
    return (scene_.moving || []).map((m) => {
      const mesh = new THREE.Mesh(new THREE.SphereBufferGeometry(m.radius, 20, 14), mat(0xb04a2e, 0.85));
      world.add(mesh);
      return { mesh, t: m.track.t, xyz: m.track.xyz };
    });
  }

  // Linear interpolation of sampled values at time `time` (clamped to the samples).
  function sampleAt(times, n, time) {
    if (n === 0) return { i: 0, f: 0 };
    if (time <= times[0]) return { i: 0, f: 0 };
    if (time >= times[n - 1]) return { i: n - 1, f: 0 };
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (times[mid] <= time) lo = mid; else hi = mid; }
    return { i: lo, f: (time - times[lo]) / (times[hi] - times[lo]) };
  }

  function setTime(time) {
    if (!replay) return;
    replay.time = Math.max(0, Math.min(replay.duration, time));
    for (const tr of replay.tracks) {
      const { i, f } = sampleAt(tr.cols.t, tr.samples, replay.time);
      const j = Math.min(i + 1, tr.samples - 1);
      const lerp = (a) => a[i] + f * (a[j] - a[i]);
      tr.vehicle.position.copy(v3(lerp(tr.cols.x), lerp(tr.cols.y), lerp(tr.cols.z)));
      tr.vehicle.rotation.set(0, -lerp(tr.cols.yaw), lerp(tr.cols.pitch), 'YZX');
      tr.vehicle.visible = tr.line.visible;
    }
    for (const m of replay.moving) {
      const { i, f } = sampleAt(m.t, m.t.length, replay.time);
      const j = Math.min(i + 1, m.t.length - 1);
      const p = [0, 1, 2].map((k) => m.xyz[i][k] + f * (m.xyz[j][k] - m.xyz[i][k]));
      m.mesh.position.copy(v3(...p));
    }
    $('time').value = String(Math.round(1000 * replay.time / (replay.duration || 1)));
    $('clock').textContent = replay.time.toFixed(1) + ' s of ' + replay.duration.toFixed(1) + ' s';
    drawClearance();
    render();
  }

  function render() { controls.update(); renderer.render(scene, camera); }

  function drawClearance() {
    const canvas = $('clearance');
    const g = canvas.getContext('2d');
    g.clearRect(0, 0, canvas.width, canvas.height);
    if (!replay) return;
    const left = 36, bottom = 22, w = canvas.width - left - 8, h = canvas.height - bottom - 8;
    let top = 1;
    for (const tr of replay.tracks) for (let i = 0; i < tr.samples; ++i) top = Math.max(top, Math.min(10, tr.cols.clearance[i]));
    const lowest = Math.min(0, ...replay.tracks.map((tr) => Math.max(-1, Math.min(...tr.cols.clearance))));
    const x = (t) => left + w * t / (replay.duration || 1);
    const y = (c) => 8 + h * (1 - (Math.min(c, top) - lowest) / (top - lowest));
    g.strokeStyle = '#999'; g.lineWidth = 1;
    g.strokeRect(left, 8, w, h);
    g.fillStyle = '#444'; g.font = '11px sans-serif';
    g.fillText(top.toFixed(0) + ' m', 2, 14);
    g.fillText('0', 24, y(0) + 4);
    g.fillText(replay.duration.toFixed(0) + ' s', left + w - 24, canvas.height - 6);
    g.strokeStyle = '#c62828'; g.beginPath(); g.moveTo(left, y(0)); g.lineTo(left + w, y(0)); g.stroke();
    for (const tr of replay.tracks) {
      if (!tr.line.visible) continue;
      g.strokeStyle = colourOf(tr.controller); g.lineWidth = 1.5; g.beginPath();
      for (let i = 0; i < tr.samples; ++i) {
        const px = x(tr.cols.t[i]), py = y(tr.cols.clearance[i]);
        if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
      }
      g.stroke();
    }
    g.strokeStyle = '#17324d'; g.lineWidth = 1; g.beginPath();
    g.moveTo(x(replay.time), 8); g.lineTo(x(replay.time), 8 + h); g.stroke();
  }

  function clearWorld() {
    scene.remove(world);
    world.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
    world = new THREE.Group();
    scene.add(world);
  }

  function selectTask(task) {
    chosenTask = task;
    for (const tr of $('grid').querySelectorAll('tr')) tr.classList.toggle('chosen', tr.dataset.task === String(task));
    const file = data.tracks[String(task)];
    clearWorld();
    $('legend').textContent = '';
    const rows = byTask.get(task);
    $('replay-title').textContent = 'Replay of task ' + task + (file ? ' (' + file.mission + ')' : '');
    if (!file) {
      replay = null;
      $('replay-note').textContent = 'No tracks recorded for this task: auvnav compare --trajectories all (or --report) records every task.';
      drawClearance();
      render();
      return;
    }
    $('replay-note').textContent = 'Drag to orbit, right-drag to pan, wheel to zoom. Red balls mark contacts.';
    const box = addStatic(file.scene);
    const tracks = addTracks(file);
    const moving = addMoving(file.scene);
    const duration = Math.max(1e-3, ...tracks.map((t) => t.samples ? t.cols.t[t.samples - 1] : 0));
    replay = { task, tracks, moving, duration, time: duration, box };
    for (const tr of tracks) {
      const e = rows.get(tr.controller);
      const box_ = el('input', { type: 'checkbox', checked: true });
      box_.addEventListener('change', () => { tr.line.visible = box_.checked; if (tr.contact) tr.contact.visible = box_.checked; setTime(replay.time); });
      const swatch = el('span', { className: 'swatch' });
      swatch.style.background = colourOf(tr.controller);
      $('legend').append(el('label', {}, [box_, swatch, tr.controller + ': ' + tr.status + (e ? ', ' + e.targets_reached + '/' + e.targets + ' targets' : '')]));
    }
    // Framed on what happened (the tracks, the start, the targets), not the whole workspace.
    const seen = new THREE.Box3();
    for (const tr of tracks)
      for (let i = 0; i < tr.samples; ++i) seen.expandByPoint(v3(tr.cols.x[i], tr.cols.y[i], tr.cols.z[i]));
    for (const [x, y, z] of file.scene.targets || []) seen.expandByPoint(v3(x, y, z));
    if (file.scene.start) seen.expandByPoint(v3(...file.scene.start));
    if (seen.isEmpty()) seen.copy(box);
    const centre = seen.getCenter(new THREE.Vector3());
    const size = Math.max(10, seen.getSize(new THREE.Vector3()).length());
    controls.target.copy(centre);
    camera.position.copy(centre.clone().add(new THREE.Vector3(-0.35 * size, 0.75 * size, -0.3 * size)));
    camera.near = size / 500; camera.far = size * 20; camera.updateProjectionMatrix();
    setTime(duration);
  }

  // ---- play -----------------------------------------------------------------------------
  let playing = false, last = 0;
  function tick(now) {
    if (!playing || !replay) return;
    const dt = (now - last) / 1000;
    last = now;
    const next = replay.time + dt * Number($('speed').value);
    setTime(next >= replay.duration ? replay.duration : next);
    if (next >= replay.duration) { playing = false; $('play').textContent = 'play'; return; }
    requestAnimationFrame(tick);
  }
  $('play').addEventListener('click', () => {
    if (!replay) return;
    playing = !playing;
    $('play').textContent = playing ? 'pause' : 'play';
    if (playing) {
      if (replay.time >= replay.duration) setTime(0);
      last = performance.now();
      requestAnimationFrame(tick);
    }
  });
  $('time').addEventListener('input', () => { if (replay) setTime(replay.duration * Number($('time').value) / 1000); });
  controls.addEventListener('change', () => renderer.render(scene, camera));

  // ---- a training run: its curves --------------------------------------------------------
  // One chart: the rows' y against x, axes at their ranges, the nearest row read out on hover.
  function chart(title, xs, ys, xName) {
    const canvas = el('canvas', { width: 380, height: 210 });
    const caption = el('figcaption', { textContent: title });
    const ok = ys.map((y, i) => [xs[i], y]).filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y));
    const g = canvas.getContext('2d');
    const left = 46, top = 8, w = canvas.width - left - 8, h = canvas.height - top - 24;
    const lo = (a) => Math.min(...a), hi = (a) => Math.max(...a);
    const x0 = lo(ok.map((p) => p[0])), x1 = hi(ok.map((p) => p[0]));
    let y0 = lo(ok.map((p) => p[1])), y1 = hi(ok.map((p) => p[1]));
    if (y1 === y0) { y0 -= 1; y1 += 1; }
    const px = (x) => left + w * (x - x0) / ((x1 - x0) || 1), py = (y) => top + h * (1 - (y - y0) / (y1 - y0));
    const draw = (mark) => {
      g.clearRect(0, 0, canvas.width, canvas.height);
      g.strokeStyle = '#999'; g.strokeRect(left, top, w, h);
      g.fillStyle = '#444'; g.font = '11px sans-serif';
      g.fillText(y1.toPrecision(3), 2, top + 10); g.fillText(y0.toPrecision(3), 2, top + h);
      g.fillText(String(x0), left, canvas.height - 6);
      g.fillText(String(x1) + ' ' + xName, left + w - 90, canvas.height - 6);
      g.strokeStyle = '#1f77b4'; g.lineWidth = 1.5; g.beginPath();
      ok.forEach(([x, y], i) => (i ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y))));
      g.stroke();
      if (mark) { g.fillStyle = '#d62728'; g.beginPath(); g.arc(px(mark[0]), py(mark[1]), 3, 0, 7); g.fill(); }
    };
    draw(null);
    canvas.addEventListener('mousemove', (e) => {
      const x = x0 + ((e.offsetX - left) / w) * (x1 - x0);
      let best = ok[0];
      for (const p of ok) if (Math.abs(p[0] - x) < Math.abs(best[0] - x)) best = p;
      if (!best) return;
      caption.textContent = title + ': ' + best[1].toPrecision(4) + ' at ' + xName + ' ' + best[0];
      draw(best);
    });
    canvas.addEventListener('mouseleave', () => { caption.textContent = title; draw(null); });
    $('curves').append(el('figure', {}, [canvas, caption]));
    return { title, points: ok.length };
  }

  function drawTraining() {
    for (const id of ['summary-section', 'paired-section', 'tasks-section', 'replay-section']) $(id).hidden = true;
    $('training').hidden = false;
    $('title').textContent = 'auvnav training run: ' + data.about.folder;
    $('about').append(el('dt', { textContent: 'folder' }), el('dd', { textContent: data.about.folder }));
    const charts = [];
    // Each column against the file's first (env_steps or updates), wall time left out.
    const curves = (rows, columns, skip) => {
      if (!rows.length) return;
      const xName = columns[0];
      const xs = rows.map((r) => r[xName]);
      for (const k of columns.slice(1)) if (!skip.includes(k)) charts.push(chart(k, xs, rows.map((r) => r[k]), xName));
    };
    const ev = data.eval.map((r) => Object.assign({}, r, { success_rate: r.successes / r.episodes, collision_rate: r.collisions / r.episodes }));
    const evColumns = data.eval_columns.length ? [data.eval_columns[0], 'success_rate', 'collision_rate', ...data.eval_columns.slice(1)] : [];
    curves(ev, evColumns, ['wall_s', 'episodes', 'successes', 'collisions', 'timeouts']);
    curves(data.train, data.train_columns, ['wall_s']);
    return charts;
  }

  // ---- the page's own check (report.html#selftest), read by the test suite ---------------
  function canvasDigest() {
    render();
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let hash = 2166136261, drawn = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      if (Math.abs(pixels[i] - 0xdf) + Math.abs(pixels[i + 1] - 0xe8) + Math.abs(pixels[i + 2] - 0xef) > 12) ++drawn;
      hash = Math.imul(hash ^ pixels[i] ^ (pixels[i + 1] << 8) ^ (pixels[i + 2] << 16), 16777619) >>> 0;
    }
    return { hash, drawn, pixels: w * h };
  }
  function selftest() {
    const out = { errors, controllers, tasks: tasks.length, table: [], views: [], moving: null };
    if (training) {
      out.curves = training.map((c) => c.points);
      out.curve_titles = training.map((c) => c.title);
      out.drawn = [...$('curves').querySelectorAll('canvas')].map((c) => {
        const p = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 3; i < p.length; i += 4) if (p[i]) ++n;
        return n;
      });
      $('selftest').textContent = JSON.stringify(out);
      return;
    }
    for (const tr of $('summary').querySelectorAll('tr')) {
      if (!tr.dataset.controller) continue;
      const row = { controller: tr.dataset.controller };
      for (const td of tr.querySelectorAll('td')) row[td.dataset.column] = td.dataset.value;
      out.table.push(row);
    }
    const recorded = tasks.filter((t) => data.tracks[String(t)]);
    for (const t of recorded.slice(0, 2)) {
      selectTask(t);
      out.views.push(Object.assign({ task: t, tracks: replay.tracks.length }, canvasDigest()));
    }
    const withMoving = recorded.find((t) => (data.tracks[String(t)].scene.moving || []).length);
    if (withMoving !== undefined) {
      selectTask(withMoving);
      setTime(0);
      const a = replay.moving[0].mesh.position.clone();
      const pixelsA = canvasDigest().hash;
      setTime(replay.duration / 2);
      const b = replay.moving[0].mesh.position.clone();
      out.moving = { task: withMoving, moved: a.distanceTo(b), hash_changed: pixelsA !== canvasDigest().hash };
    }
    $('selftest').textContent = JSON.stringify(out);
  }

  window.auvnavReport = { selectTask, setTime, setFilter, data, selftest };
  const training = data.about.kind === 'training' ? drawTraining() : null;

  drawAbout();
  drawSummary();
  drawPaired();
  fillSelect('filter-status', statuses, 'any');
  fillSelect('filter-controller', controllers, 'any controller');
  fillSelect('filter-solved', controllers, 'anyone');
  fillSelect('filter-failed', controllers, 'anyone');
  $('filter-clear').addEventListener('click', () => setFilter({}));
  drawGrid();
  const firstRecorded = tasks.find((t) => data.tracks[String(t)]);
  if (!training) selectTask(firstRecorded !== undefined ? firstRecorded : tasks[0]);
  if (location.hash === '#selftest') selftest();
})();
