// The replay page's script (mtac view, src/view/replay_page.cc embeds it with three.js and the
// trial's data). Everything robotic was computed by mtac: this script only places the collision
// shapes at the recorded body poses, draws the terrain mesh and runs the playback.
//
// Data (window.MTAC_REPLAY): frames, dt_s, bodies, shapes, feet, poses (base64 float32,
// frames x bodies x 7: p_GB_G then q_GB w, x, y, z), contact (base64 uint8, frames x feet),
// command and v_GB_B (base64 float32, frames x 3), expert (base64 int8), expert_names, terrain
// (nx, ny, origin, cell, base64 float32 heights and int8 vertex shifts), course, title, outcome.
// URL hash options (for tests and links): t=SECONDS (start there, paused),
// camera=follow|side|track (track: from the side, moving along x with the robot);
// filmstrip=K&from=T0&to=T1: K frames from T0 to T1 s side by side, tracked from the side, no
// controls (the report's filmstrips, rendered by headless Chromium).

const status = document.getElementById('status');
const errors = document.getElementById('errors');
window.addEventListener('error', (e) => { errors.textContent += e.message + '\n'; });
window.addEventListener('unhandledrejection', (e) => { errors.textContent += String(e.reason) + '\n'; });
// Console errors too (three.js reports shader and WebGL failures there), so tests can see them.
const consoleError = console.error.bind(console);
console.error = (...args) => { errors.textContent += args.join(' ') + '\n'; consoleError(...args); };

function decode(b64, Type) {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}

function options() {
  const o = {};
  for (const part of location.hash.replace(/^#/, '').split('&')) {
    const [k, v] = part.split('=');
    if (k) o[k] = v;
  }
  return o;
}

async function main() {
  const url = URL.createObjectURL(new Blob([document.getElementById('three-module').textContent],
                                           {type: 'text/javascript'}));
  const THREE = await import(url);
  const d = window.MTAC_REPLAY;
  const opts = options();
  if ('filmstrip' in opts) document.body.classList.add('filmstrip');
  const poses = decode(d.poses, Float32Array);
  const contact = decode(d.contact, Uint8Array);
  const command = decode(d.command, Float32Array);
  const velocity = decode(d.v_GB_B, Float32Array);
  const expert = decode(d.expert, Int8Array);
  const scan = d.scan_points > 0 ? decode(d.scan, Float32Array) : null;  // frames x points x 3
  const nb = d.bodies.length, nf = d.feet.length;

  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio);
  document.getElementById('view').appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f0);
  scene.up = new THREE.Vector3(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-3, -6, 10);
  scene.add(sun);

  // Terrain: mtac's collision mesh (vertices moved by the riser rule), coloured by height.
  const t = d.terrain;
  const heights = decode(t.heights, Float32Array);
  const sx = decode(t.shift_x, Int8Array), sy = decode(t.shift_y, Int8Array);
  const positions = new Float32Array(t.nx * t.ny * 3), colors = new Float32Array(t.nx * t.ny * 3);
  let hmin = Infinity, hmax = -Infinity;
  for (const h of heights) { hmin = Math.min(hmin, h); hmax = Math.max(hmax, h); }
  const low = new THREE.Color(0x3d6e9e), high = new THREE.Color(0xd9b36c), c = new THREE.Color();
  for (let ix = 0; ix < t.nx; ++ix) {
    for (let iy = 0; iy < t.ny; ++iy) {
      const k = ix * t.ny + iy;
      positions.set([t.origin[0] + (ix + sx[k]) * t.cell, t.origin[1] + (iy + sy[k]) * t.cell,
                     heights[k]], 3 * k);
      c.copy(low).lerp(high, hmax > hmin ? (heights[k] - hmin) / (hmax - hmin) : 0.5);
      colors.set([c.r, c.g, c.b], 3 * k);
    }
  }
  const index = [];
  for (let ix = 0; ix + 1 < t.nx; ++ix) {
    for (let iy = 0; iy + 1 < t.ny; ++iy) {
      const v00 = ix * t.ny + iy, v10 = v00 + t.ny, v01 = v00 + 1, v11 = v10 + 1;
      index.push(v00, v11, v01, v00, v10, v11);
    }
  }
  const ground = new THREE.BufferGeometry();
  ground.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  ground.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  ground.setIndex(index);
  ground.computeVertexNormals();
  scene.add(new THREE.Mesh(ground, new THREE.MeshLambertMaterial({vertexColors: true})));
  // Start and finish lines, on the highest ground across the course at their x.
  const groundAt = (x) => {
    const ix = Math.min(t.nx - 1, Math.max(0, Math.round((x - t.origin[0]) / t.cell)));
    let h = -Infinity;
    for (let iy = 0; iy < t.ny; ++iy) h = Math.max(h, heights[ix * t.ny + iy]);
    return h;
  };
  for (const [x, color] of [[d.course.start_x_m, 0x22aa44], [d.course.finish_x_m, 0xcc3322]]) {
    const width = d.course.y_max_m - d.course.y_min_m;
    const line = new THREE.Mesh(new THREE.BoxGeometry(0.08, width, 0.01),
                                new THREE.MeshBasicMaterial({color}));
    line.position.set(x, 0.5 * (d.course.y_min_m + d.course.y_max_m), groundAt(x) + 0.006);
    scene.add(line);
  }

  // The robot: one group per body holding its collision shapes (capsules along z, spheres).
  const bodyMaterial = new THREE.MeshLambertMaterial({color: 0xc0392b});
  const footMaterial = new THREE.MeshLambertMaterial({color: 0x2c3e50});
  const contactMaterial = new THREE.MeshLambertMaterial({color: 0x27ae60});
  const groups = [], feet = [];
  for (let b = 0; b < nb; ++b) {
    const g = new THREE.Group();
    scene.add(g);
    groups.push(g);
  }
  for (const s of d.shapes) {
    const geometry = s.kind === 'capsule'
        ? new THREE.CapsuleGeometry(s.radius_m, s.length_m, 4, 12).rotateX(Math.PI / 2)
        : new THREE.SphereGeometry(s.radius_m, 16, 12);
    const mesh = new THREE.Mesh(geometry, s.foot >= 0 ? footMaterial : bodyMaterial);
    mesh.position.set(s.X_BS[0], s.X_BS[1], s.X_BS[2]);
    mesh.quaternion.set(s.X_BS[4], s.X_BS[5], s.X_BS[6], s.X_BS[3]);
    groups[s.body].add(mesh);
    if (s.foot >= 0) feet[s.foot] = mesh;
  }

  // A perceptive policy's height scan: the points it measured, at the heights it read.
  let scanPoints = null;
  if (scan) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * d.scan_points), 3));
    scanPoints = new THREE.Points(geometry, new THREE.PointsMaterial({color: 0x8e44ad, size: 0.035}));
    scene.add(scanPoints);
  }

  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
  camera.up.set(0, 0, 1);
  let mode = opts.camera || 'follow';
  let azimuth = -Math.PI / 2, elevation = 0.35, distance = 4.5;
  const view = document.getElementById('view');
  let dragging = null;
  view.addEventListener('pointerdown', (e) => { dragging = [e.clientX, e.clientY]; mode = 'orbit'; });
  window.addEventListener('pointerup', () => { dragging = null; });
  window.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    azimuth -= 0.01 * (e.clientX - dragging[0]);
    elevation = Math.min(1.5, Math.max(-0.2, elevation + 0.01 * (e.clientY - dragging[1])));
    dragging = [e.clientX, e.clientY];
  });
  view.addEventListener('wheel', (e) => {
    distance = Math.min(60, Math.max(1, distance * Math.exp(0.001 * e.deltaY)));
    e.preventDefault();
  }, {passive: false});

  const sideCenter = new THREE.Vector3(0.5 * (d.course.start_x_m + d.course.finish_x_m),
                                       0.5 * (d.course.y_min_m + d.course.y_max_m), 0.5 * (hmin + hmax));
  function placeCamera(frame) {
    const o = (frame * nb) * 7;
    const base = new THREE.Vector3(poses[o], poses[o + 1], poses[o + 2]);
    if (mode === 'side') {  // the whole course from the side, fixed
      const length = d.course.finish_x_m - d.course.start_x_m + 4;
      camera.position.set(sideCenter.x, sideCenter.y - 0.62 * length, sideCenter.z + 0.12 * length);
      camera.lookAt(sideCenter);
      return;
    }
    if (mode === 'track') {  // from the side, moving along x with the robot (filmstrips)
      camera.position.set(base.x, base.y - 4.0, base.z + 0.6);
      camera.lookAt(base.x, base.y, base.z - 0.15);
      return;
    }
    const r = distance;
    camera.position.set(base.x + r * Math.cos(elevation) * Math.cos(azimuth),
                        base.y + r * Math.cos(elevation) * Math.sin(azimuth),
                        base.z + r * Math.sin(elevation));
    camera.lookAt(base);
  }

  const slider = document.getElementById('time');
  slider.max = d.frames - 1;
  const speed = document.getElementById('speed');
  const play = document.getElementById('play');
  let playing = !('t' in opts);
  let time = 't' in opts ? Math.min(Number(opts.t), (d.frames - 1) * d.dt_s) : 0;
  play.textContent = playing ? 'pause' : 'play';
  play.onclick = () => { playing = !playing; play.textContent = playing ? 'pause' : 'play'; };
  slider.oninput = () => { time = slider.value * d.dt_s; };
  document.getElementById('camera').onclick = () => {
    mode = mode === 'follow' ? 'side' : 'follow';
  };

  function show(frame) {
    for (let b = 0; b < nb; ++b) {
      const o = (frame * nb + b) * 7;
      groups[b].position.set(poses[o], poses[o + 1], poses[o + 2]);
      groups[b].quaternion.set(poses[o + 4], poses[o + 5], poses[o + 6], poses[o + 3]);
    }
    for (let f = 0; f < nf; ++f) feet[f].material = contact[frame * nf + f] ? contactMaterial : footMaterial;
    if (scanPoints) {
      const n = 3 * d.scan_points, at = scanPoints.geometry.attributes.position;
      at.array.set(scan.subarray(frame * n, frame * n + n));
      for (let k = 2; k < n; k += 3) at.array[k] += 0.01;  // just above the surface
      at.needsUpdate = true;
    }
    const e = expert[frame];
    const cmd = command.subarray(3 * frame, 3 * frame + 3), v = velocity.subarray(3 * frame, 3 * frame + 3);
    status.textContent =
        `t ${(frame * d.dt_s).toFixed(2)} s` + (e >= 0 ? ` | expert ${d.expert_names[e]}` : '') +
        ` | command v_x ${cmd[0].toFixed(2)} m/s, yaw rate ${cmd[2].toFixed(2)} rad/s` +
        ` | measured v_x ${v[0].toFixed(2)}, v_y ${v[1].toFixed(2)} m/s` +
        (frame === d.frames - 1 ? ` | outcome: ${d.outcome}` : '');
    slider.value = frame;
    placeCamera(frame);
  }

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();

  let last = performance.now();
  function tick(now) {
    const step = Math.min(0.1, (now - last) / 1000);
    last = now;
    if (playing) {
      time += step * Number(speed.value);
      if (time > (d.frames - 1) * d.dt_s) { time = (d.frames - 1) * d.dt_s; playing = false; play.textContent = 'play'; }
    }
    show(Math.min(d.frames - 1, Math.round(time / d.dt_s)));
    renderer.render(scene, camera);
    requestAnimationFrame(tick);
  }
  const labels = [];  // of the filmstrip's panels
  if ('filmstrip' in opts) {
    // Drawn again on every animation frame: a resize (the screenshot's) clears the canvas.
    const strip = () => {
      filmstrip(Number(opts.filmstrip), Number(opts.from || 0),
                Number(opts.to || (d.frames - 1) * d.dt_s));
      requestAnimationFrame(strip);
    };
    strip();
    document.body.dataset.loadMs = performance.now().toFixed(0);
    document.body.dataset.ready = '1';
    return;
  }
  show(Math.min(d.frames - 1, Math.round(time / d.dt_s)));
  renderer.render(scene, camera);
  document.body.dataset.loadMs = performance.now().toFixed(0);  // navigation to first frame
  document.body.dataset.ready = '1';
  requestAnimationFrame(tick);

  // K panels of one canvas, each a frame seen from the side, labelled with its time.
  function filmstrip(k, from, to) {
    mode = 'track';
    const w = view.clientWidth, h = view.clientHeight, panel = Math.floor(w / k);
    renderer.setScissorTest(true);
    for (let i = 0; i < k; ++i) {
      const t = k > 1 ? from + (to - from) * i / (k - 1) : from;
      const frame = Math.min(d.frames - 1, Math.max(0, Math.round(t / d.dt_s)));
      show(frame);
      camera.aspect = panel / h;
      camera.updateProjectionMatrix();
      renderer.setViewport(i * panel, 0, panel, h);
      renderer.setScissor(i * panel, 0, panel - 2, h);
      renderer.render(scene, camera);
      const label = labels[i] || (labels[i] = view.appendChild(document.createElement('div')));
      label.className = 'panel-label';
      label.style.left = `${i * panel + 6}px`;
      label.textContent = `${(frame * d.dt_s).toFixed(1)} s` +
          (expert[frame] >= 0 ? `, ${d.expert_names[expert[frame]]}` : '') +
          (frame === d.frames - 1 ? `, ${d.outcome}` : '');
    }
  }
}

main().catch((e) => { errors.textContent += String(e && e.stack || e) + '\n'; });
