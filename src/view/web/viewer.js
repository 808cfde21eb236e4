// The ompl_mgs plan view: reads the data of <script id="plan-data"> (format in docs/viewer.md) and draws it with
// three.js, loaded from the page's own <script type="text/plain"> copies (no network).
// window.mgsView tells a test how it went: state 'loading' | 'ready' | 'failed', errors, stats.

const mgsView = (window.mgsView = { state: 'loading', errors: [], stats: {} });
const $ = (id) => document.getElementById(id);

function showError(message) {
  mgsView.errors.push(String(message));
  mgsView.state = 'failed';
  const status = $('status');
  status.textContent = 'the plan view could not be drawn';
  status.className = 'failed';
  const box = $('error');
  box.style.display = 'block';
  box.textContent = 'The plan view could not be drawn:\n' + mgsView.errors.join('\n');
}
window.addEventListener('error', (e) => showError(e.message || String(e.error)));
window.addEventListener('unhandledrejection', (e) => showError(e.reason && e.reason.message ? e.reason.message : e.reason));

// Options in the address's #fragment, for links and screenshots: frame=N|mid|end, field=on, edges=on,
// attractors=all, colour=expanded_by|tag|order, expanded=all.
const OPTIONS = Object.fromEntries(new URLSearchParams(location.hash.slice(1)));

// --- data -------------------------------------------------------------------------------------------------

function bytes(base64) {
  const text = atob(base64 || '');
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
  return out;
}
const floats = (b) => new Float32Array(bytes(b).buffer);
const uint32s = (b) => new Uint32Array(bytes(b).buffer);
const uint16s = (b) => new Uint16Array(bytes(b).buffer);

function readData() {
  let data;
  try {
    data = JSON.parse($('plan-data').textContent);
  } catch (e) {
    throw new Error('the page holds no readable plan data (' + e.message + ')');
  }
  if (!data || data.format !== 'ompl_mgs.plan_view') throw new Error('the page data is not an ompl_mgs plan view');
  if (data.version !== 1) throw new Error('plan view format version ' + data.version + ', this page reads version 1');
  return data;
}

// --- colours ----------------------------------------------------------------------------------------------

// Sub-graph colours: the anchor (0) blue, then distinct hues.
const PALETTE = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22',
                 '#17becf', '#393b79', '#ad494a', '#637939', '#8c6d31', '#843c39', '#7b4173'];
const tagColour = (tag) => PALETTE[tag % PALETTE.length];
// Order: dark purple (early) to yellow (late), a viridis-like ramp.
const RAMP = [[0.27, 0.00, 0.33], [0.23, 0.32, 0.55], [0.13, 0.57, 0.55], [0.37, 0.79, 0.38], [0.99, 0.91, 0.14]];
function ramp(t) {
  const x = Math.min(Math.max(t, 0), 1) * (RAMP.length - 1);
  const i = Math.min(Math.floor(x), RAMP.length - 2);
  const f = x - i;
  return RAMP[i].map((c, k) => c + f * (RAMP[i + 1][k] - c));
}

// --- page --------------------------------------------------------------------------------------------------

function fillPanel(data) {
  const q = data.query;
  const sceneName = (q.scene || '(no scene)').split('/').pop();
  document.title = q.planner + ' on ' + sceneName + ' - ompl_mgs plan view';
  $('title').textContent = q.planner + ' on ' + sceneName;
  $('query').textContent = 'robot ' + q.robot + ', group ' + q.group + (q.request ? ', request ' + q.request.split('/').pop() : '');
  const status = $('status');
  status.textContent = q.solved ? 'path found: ' + q.status : 'no path: ' + q.status;
  status.className = q.solved ? 'solved' : 'failed';
  const notes = $('notes');
  for (const n of data.notes) {
    if (n === status.textContent) continue;  // "no path: ..." is the status line already
    const li = document.createElement('li');
    li.textContent = n;
    if (n.startsWith('no path')) li.className = 'nopath';
    notes.appendChild(li);
  }
  const table = $('counters');
  for (const [k, v] of Object.entries(data.counters)) {
    const row = table.insertRow();
    row.insertCell().textContent = k;
    row.insertCell().textContent = v;
  }
}

function addToggle(parent, text, checked, enabled, onChange, swatch, title) {
  const label = document.createElement('label');
  if (title) label.title = title;
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = checked && enabled;
  box.disabled = !enabled;
  box.addEventListener('change', () => onChange(box.checked));
  label.appendChild(box);
  if (swatch) {
    const s = document.createElement('span');
    s.className = 'swatch';
    s.style.background = swatch;
    label.appendChild(s);
  }
  label.appendChild(document.createTextNode(' ' + text));
  if (!enabled) label.className = 'off';
  parent.appendChild(label);
  return box;
}

// --- three.js ----------------------------------------------------------------------------------------------

async function loadThree() {
  const url = (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  const threeUrl = url($('three-module').textContent);
  const THREE = await import(threeUrl);
  // The addon imports 'three' by name; point it at the same module.
  const orbitSource = $('orbit-controls').textContent.replace(/from\s*['"]three['"]/g, "from '" + threeUrl + "'");
  const { OrbitControls } = await import(url(orbitSource));
  return { THREE, OrbitControls };
}

function makeGeometry(THREE, shape) {
  const s = shape.size;
  const alongZ = (g) => g.rotateX(Math.PI / 2);  // three.js builds round shapes along y, FCL along z
  switch (shape.kind) {
    case 'box': return new THREE.BoxGeometry(s[0], s[1], s[2]);
    case 'sphere': return new THREE.SphereGeometry(s[0], 24, 16);
    case 'ellipsoid': return new THREE.SphereGeometry(1, 24, 16).scale(s[0], s[1], s[2]);
    case 'cylinder': return alongZ(new THREE.CylinderGeometry(s[0], s[0], s[1], 24));
    case 'capsule': return alongZ(new THREE.CapsuleGeometry(s[0], s[1], 6, 20));
    case 'cone': return alongZ(new THREE.ConeGeometry(s[0], s[1], 24));
    case 'mesh': {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(floats(shape.vertices), 3));
      g.setIndex(new THREE.BufferAttribute(uint32s(shape.triangles), 1));
      g.computeVertexNormals();
      return g;
    }
    case 'bounds': {
      if (!s.every(Number.isFinite)) return null;  // planes and half-spaces: unbounded
      const g = new THREE.BoxGeometry(s[3] - s[0], s[4] - s[1], s[5] - s[2]);
      return g.translate((s[0] + s[3]) / 2, (s[1] + s[4]) / 2, (s[2] + s[5]) / 2);
    }
    default: return null;
  }
}

function setPose(object, p, at) {
  object.position.set(p[at], p[at + 1], p[at + 2]);
  object.quaternion.set(p[at + 3], p[at + 4], p[at + 5], p[at + 6]);
}

function main(data, THREE, OrbitControls) {
  const container = $('view');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    throw new Error('this browser gives no WebGL (' + e.message + '); the panel still lists the plan');
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(container.clientWidth, container.clientHeight);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#f4f5f7');
  const camera = new THREE.PerspectiveCamera(45, container.clientWidth / container.clientHeight, 0.01, 200);
  camera.up.set(0, 0, 1);  // planning frames are z-up
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  const geometries = data.shapes.map((s) => makeGeometry(THREE, s));
  const meshShape = data.shapes.map((s) => s.kind === 'mesh');
  const render = () => renderer.render(scene, camera);

  // Obstacles.
  const obstacles = new THREE.Group();
  const obstacleMaterial = new THREE.MeshStandardMaterial({ color: '#8a9bb0', roughness: 0.8, transparent: true, opacity: 0.8 });
  for (const o of data.obstacles) {
    const g = geometries[o.shape];
    if (!g) continue;
    const m = new THREE.Mesh(g, obstacleMaterial);
    setPose(m, o.pose, 0);
    m.name = o.label;
    obstacles.add(m);
  }
  scene.add(obstacles);

  // Robots: one group per link, each holding the link's shapes at their origins; a skeleton of link origins.
  const linkCount = data.links.length;
  function makeRobot(colour, opacity) {
    const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.6, transparent: opacity < 1,
                                                      opacity, depthWrite: opacity >= 1 });
    const flat = material.clone();
    flat.flatShading = true;
    const root = new THREE.Group();
    const links = data.links.map((link) => {
      const group = new THREE.Group();
      for (const s of link.shapes) {
        const g = geometries[s.shape];
        if (!g) continue;
        const m = new THREE.Mesh(g, meshShape[s.shape] ? flat : material);
        setPose(m, s.pose, 0);
        m.name = s.label;
        group.add(m);
      }
      root.add(group);
      return group;
    });
    const bones = new Float32Array(linkCount * 6);
    const skeletonGeometry = new THREE.BufferGeometry();
    skeletonGeometry.setAttribute('position', new THREE.BufferAttribute(bones, 3));
    const skeleton = new THREE.LineSegments(skeletonGeometry, new THREE.LineBasicMaterial({ color: colour }));
    root.add(skeleton);
    const robot = { root, links, material, flat, skeleton };
    robot.setPoses = (poses, frame) => {
      const base = frame * linkCount * 7;
      links.forEach((g, l) => setPose(g, poses, base + 7 * l));
      data.links.forEach((link, l) => {
        const p = link.parent < 0 ? l : link.parent;
        for (let k = 0; k < 3; ++k) {
          bones[6 * l + k] = poses[base + 7 * p + k];
          bones[6 * l + 3 + k] = poses[base + 7 * l + k];
        }
      });
      skeletonGeometry.attributes.position.needsUpdate = true;
      skeletonGeometry.computeBoundingSphere();
    };
    robot.setColour = (c) => { material.color.set(c); flat.color.set(c); skeleton.material.color.set(c); };
    return robot;
  }

  const startPoses = floats(data.poses.start);
  const goalPoses = data.poses.goal ? floats(data.poses.goal) : null;
  const pathPoses = floats(data.poses.path);
  const frames = data.poses.frames;
  const invalid = new Set(uint32s(data.poses.invalid));
  const waypoints = uint32s(data.poses.waypoints);

  const startRobot = makeRobot('#2e9d4f', frames > 0 ? 0.3 : 0.6);  // without a path the start stands alone
  startRobot.setPoses(startPoses, 0);
  scene.add(startRobot.root);
  const goalRobot = goalPoses ? makeRobot('#7a3fb8', 0.3) : null;
  if (goalRobot) {
    goalRobot.setPoses(goalPoses, 0);
    scene.add(goalRobot.root);
  }
  const pathRobot = makeRobot('#e8742a', 1.0);
  scene.add(pathRobot.root);
  pathRobot.root.visible = frames > 0;

  const extras = new THREE.Group();  // markers that follow the scene layers
  scene.add(extras);
  let trace = null;
  if (frames > 1) {
    // A tube, not a line: WebGL draws lines one pixel wide.
    const p = floats(data.poses.end_effector);
    const points = [];
    for (let f = 0; f < frames; ++f) points.push(new THREE.Vector3(p[3 * f], p[3 * f + 1], p[3 * f + 2]));
    const curve = new THREE.CatmullRomCurve3(points, false, 'catmullrom', 0);
    trace = new THREE.Mesh(new THREE.TubeGeometry(curve, Math.min(4 * frames, 4000), 0.005, 6, false),
                           new THREE.MeshStandardMaterial({ color: '#202020' }));
    extras.add(trace);
  }
  if (data.goal_target) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.025, 16, 12), new THREE.MeshStandardMaterial({ color: '#7a3fb8' }));
    m.position.fromArray(data.goal_target);
    extras.add(m);
  }

  // Search layers.
  const search = data.search;
  const n = search.count;
  const positions = floats(search.positions);
  const tags = uint16s(search.tags);
  const order = uint32s(search.order);
  const expanded = search.expanded ? bytes(search.expanded) : null;
  const expandedBy = search.expanded_by ? uint16s(search.expanded_by) : null;
  const expansion = search.expansion ? uint32s(search.expansion) : null;
  const NONE16 = 0xffff, NONE32 = 0xffffffff;
  const statePoints = new THREE.Points(new THREE.BufferGeometry(),
                                       new THREE.PointsMaterial({ size: 6, sizeAttenuation: false, vertexColors: true }));
  scene.add(statePoints);
  let colourBy = OPTIONS.colour || (expandedBy ? 'expanded_by' : search.colour_by === 'order' ? 'order' : 'tag');
  let expandedOnly = !!expanded && OPTIONS.expanded !== 'all';
  // The sub-graph a state is drawn in, and its place in the order: the expansion's when known.
  const groupOf = (i) => (colourBy === 'expanded_by' && expandedBy[i] !== NONE16 ? expandedBy[i] : tags[i]);
  const rank = (i) => (expansion && expansion[i] !== NONE32 ? expansion[i] : order[i]);
  function rebuildStates() {
    let maxOrder = 1;
    for (let i = 0; i < n; ++i) maxOrder = Math.max(maxOrder, rank(i));
    const keep = [];
    for (let i = 0; i < n; ++i) if (!expandedOnly || expanded[i]) keep.push(i);
    const p = new Float32Array(keep.length * 3);
    const c = new Float32Array(keep.length * 3);
    const colour = new THREE.Color();
    keep.forEach((i, k) => {
      p.set(positions.subarray(3 * i, 3 * i + 3), 3 * k);
      if (colourBy === 'order') colour.setRGB(...ramp(rank(i) / maxOrder), THREE.SRGBColorSpace);
      else colour.set(tagColour(groupOf(i)));
      c.set([colour.r, colour.g, colour.b], 3 * k);
    });
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setAttribute('color', new THREE.BufferAttribute(c, 3));
    statePoints.geometry.dispose();
    statePoints.geometry = g;
    mgsView.stats.statesDrawn = keep.length;
  }
  rebuildStates();

  const edgeIndex = uint32s(search.edges);
  const edgePositions = new Float32Array(edgeIndex.length * 3);
  edgeIndex.forEach((v, k) => edgePositions.set(positions.subarray(3 * v, 3 * v + 3), 3 * k));
  const edgeGeometry = new THREE.BufferGeometry();
  edgeGeometry.setAttribute('position', new THREE.BufferAttribute(edgePositions, 3));
  const edges = new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({ color: '#556070', transparent: true, opacity: 0.35 }));
  edges.visible = false;
  scene.add(edges);

  const roots = new THREE.Group();
  for (const r of search.roots) {
    const material = new THREE.MeshStandardMaterial({ color: tagColour(r.id), wireframe: !r.active });
    const m = new THREE.Mesh(new THREE.SphereGeometry(r.kind === 'start' ? 0.035 : 0.03, 16, 12), material);
    m.position.fromArray(r.position);
    m.name = 'sub-graph ' + r.id;
    roots.add(m);
  }
  scene.add(roots);

  // Attractor cells: those that became roots, and the others (many, on obstacle corners: off by default).
  const rootCells = new THREE.Group();
  const otherCells = new THREE.Group();
  if (search.attractors.length > 0) {
    const cell = new THREE.BoxGeometry(search.voxel_size, search.voxel_size, search.voxel_size);
    const outline = new THREE.EdgesGeometry(cell);
    const look = (a) => (a.root ? '#d4a017' : a.valid ? '#3c9d5d' : '#c0392b');
    const fills = new Map();
    const lines = new Map();
    for (const a of search.attractors) {
      const c = look(a);
      if (!fills.has(c)) {
        fills.set(c, new THREE.MeshBasicMaterial({ color: c, transparent: true, opacity: a.root ? 0.5 : 0.2, depthWrite: false }));
        lines.set(c, new THREE.LineBasicMaterial({ color: c }));
      }
      const group = a.root ? rootCells : otherCells;
      const m = new THREE.Mesh(cell, fills.get(c));
      m.position.fromArray(a.position);
      group.add(m);
      const frame = new THREE.LineSegments(outline, lines.get(c));
      frame.position.fromArray(a.position);
      group.add(frame);
    }
  }
  otherCells.visible = OPTIONS.attractors === 'all';
  scene.add(rootCells, otherCells);

  // The heuristic field: one horizontal slice of the BFS depths, a texture on a plane.
  const field = search.field;
  let fieldPlane = null;
  let setSlice = () => {};
  if (field) {
    const [nx, ny, nz] = field.size;
    const cells = uint16s(field.cells);
    let maxSteps = 1;
    for (const v of cells) if (!(v & 0x8000)) maxSteps = Math.max(maxSteps, v);
    const pixels = new Uint8Array(nx * ny * 4);
    const texture = new THREE.DataTexture(pixels, nx, ny, THREE.RGBAFormat);
    texture.magFilter = THREE.NearestFilter;
    texture.minFilter = THREE.NearestFilter;
    texture.colorSpace = THREE.SRGBColorSpace;
    fieldPlane = new THREE.Mesh(new THREE.PlaneGeometry(nx * field.resolution, ny * field.resolution),
                                new THREE.MeshBasicMaterial({ map: texture, transparent: true, opacity: 0.8, side: THREE.DoubleSide, depthWrite: false }));
    setSlice = (k) => {
      for (let j = 0; j < ny; ++j)
        for (let i = 0; i < nx; ++i) {
          const v = cells[i + nx * (j + ny * k)];
          const rgb = v & 0x8000 ? [0.15, 0.15, 0.18] : ramp(1 - v / maxSteps);
          pixels.set([rgb[0] * 255, rgb[1] * 255, rgb[2] * 255, 255], 4 * (i + nx * j));
        }
      texture.needsUpdate = true;
      fieldPlane.position.set(field.lower[0] + nx * field.resolution / 2, field.lower[1] + ny * field.resolution / 2,
                              field.lower[2] + (k + 0.5) * field.resolution);
      $('slice-label').textContent = 'z = ' + fieldPlane.position.z.toFixed(2) + ' m';
    };
    fieldPlane.visible = false;
    scene.add(fieldPlane);
  }

  // Panel: scene layers.
  const sceneLayers = $('scene-layers');
  const redraw = (object) => (on) => { object.visible = on; render(); };
  addToggle(sceneLayers, 'obstacles (' + data.obstacles.length + ')', true, data.obstacles.length > 0, redraw(obstacles), '#8a9bb0');
  addToggle(sceneLayers, 'robot at the start', true, true, redraw(startRobot.root), '#2e9d4f');
  addToggle(sceneLayers, 'robot at the goal', true, !!goalRobot, goalRobot ? redraw(goalRobot.root) : () => {}, '#7a3fb8');
  addToggle(sceneLayers, 'robot along the path', true, frames > 0, redraw(pathRobot.root), '#e8742a');
  addToggle(sceneLayers, 'end-effector path (' + data.query.end_effector + ')', true, !!trace, trace ? redraw(trace) : () => {}, '#202020');
  const skeletons = [startRobot, goalRobot, pathRobot].filter((r) => r);
  const noShapes = data.links.every((l) => l.shapes.length === 0);
  skeletons.forEach((r) => (r.skeleton.visible = noShapes));
  addToggle(sceneLayers, 'link skeleton', noShapes, true, (on) => { skeletons.forEach((r) => (r.skeleton.visible = on)); render(); });

  // Panel: search layers.
  const searchLayers = $('search-layers');
  addToggle(searchLayers, 'search states (' + n + ' in the graph)', true, n > 0, redraw(statePoints), null,
            'end-effector positions of the states in the planner\'s PlannerData');
  if (expanded)
    addToggle(searchLayers, 'expanded only', expandedOnly, true, (on) => { expandedOnly = on; rebuildStates(); legend(); render(); },
              null, 'expanded states known from ' + search.expanded_source);
  const colourLabel = document.createElement('label');
  colourLabel.textContent = 'colour by ';
  const select = document.createElement('select');
  const tagName = search.colour_by === 'subgraph' ? 'sub-graph' : 'tag';
  const choices = [['tag', search.colour_by === 'subgraph' ? 'sub-graph holding it now' : 'tag'],
                   ['order', expansion ? 'expansion order' : 'order of creation']];
  if (expandedBy) choices.unshift(['expanded_by', 'sub-graph that expanded it']);
  if (!choices.some(([v]) => v === colourBy)) colourBy = choices[0][0];
  for (const [value, text] of choices) {
    const o = document.createElement('option');
    o.value = value;
    o.textContent = text;
    select.appendChild(o);
  }
  select.value = colourBy;
  select.disabled = n === 0;
  select.addEventListener('change', () => { colourBy = select.value; rebuildStates(); legend(); render(); });
  colourLabel.appendChild(select);
  searchLayers.appendChild(colourLabel);
  edges.visible = OPTIONS.edges === 'on';
  addToggle(searchLayers, 'search tree edges', edges.visible, edgeIndex.length > 0, redraw(edges), '#556070');
  addToggle(searchLayers, 'sub-graph roots (' + search.roots.length + ')', true, search.roots.length > 0, redraw(roots));
  const attractorCount = search.attractors.length;
  const rootCount = search.attractors.filter((a) => a.root).length;
  addToggle(searchLayers, 'attractor cells of roots (' + rootCount + ')', true, rootCount > 0, redraw(rootCells), '#d4a017');
  addToggle(searchLayers, 'other attractor cells (' + (attractorCount - rootCount) + ')', otherCells.visible,
            attractorCount > rootCount, redraw(otherCells), '#c0392b');
  const merges = search.merges === null ? 'merges: not an MGS run' : 'merges: ' + search.merges;
  searchLayers.appendChild(Object.assign(document.createElement('div'), { textContent: merges }));
  for (const note of search.notes)  // what the planner did not record, beside the layers it concerns
    searchLayers.appendChild(Object.assign(document.createElement('div'), { textContent: note, className: 'layer-note' }));
  if (fieldPlane) fieldPlane.visible = OPTIONS.field === 'on';
  addToggle(searchLayers, 'heuristic field slice (BFS depth)', !!fieldPlane && fieldPlane.visible, !!field,
            fieldPlane ? redraw(fieldPlane) : () => {});
  if (field) {
    const sliceSlider = Object.assign(document.createElement('input'), { type: 'range', min: 0, max: field.size[2] - 1 });
    const goalLayer = Math.round((field.goal[2] - field.lower[2]) / field.resolution - 0.5);
    sliceSlider.value = Math.min(Math.max(goalLayer, 0), field.size[2] - 1);
    const label = Object.assign(document.createElement('span'), { id: 'slice-label' });
    searchLayers.appendChild(sliceSlider);
    searchLayers.appendChild(label);
    sliceSlider.addEventListener('input', () => { setSlice(Number(sliceSlider.value)); render(); });
    setSlice(Number(sliceSlider.value));
  }

  function legend() {
    const box = $('legend');
    box.textContent = '';
    const line = (colour, text) => {
      const div = document.createElement('div');
      div.innerHTML = '<span class="swatch"></span>';
      div.firstChild.style.background = colour;
      div.appendChild(document.createTextNode(text));
      box.appendChild(div);
    };
    if (n > 0 && colourBy === 'order') {
      const what = expansion ? 'expanded' : 'created';
      line('rgb(' + ramp(0).map((c) => c * 255).join(',') + ')', what + ' first');
      line('rgb(' + ramp(1).map((c) => c * 255).join(',') + ')', what + ' last');
    } else if (n > 0) {
      const counts = new Map();
      for (let i = 0; i < n; ++i)
        if (!expandedOnly || expanded[i]) counts.set(groupOf(i), (counts.get(groupOf(i)) || 0) + 1);
      const rootOf = new Map(search.roots.map((r) => [r.id, r]));
      const ids = new Set([...counts.keys(), ...rootOf.keys()]);
      for (const id of [...ids].sort((a, b) => a - b)) {
        const r = rootOf.get(id);
        let text = tagName + ' ' + id + (r ? ' (' + (r.kind === 'start' ? 'anchor' : r.kind) + ')' : '');
        text += ': ' + (counts.get(id) || 0) + (expandedOnly ? ' expanded' : ' states');
        if (r && !r.active) text += ', merged (root now in ' + r.held_by + ')';
        line(tagColour(id), text);
      }
    }
    if (attractorCount > 0) {
      line('#d4a017', 'attractor that became a root');
      line('#3c9d5d', 'attractor with a valid IK answer, not a root');
      line('#c0392b', 'attractor whose IK failed or collides');
    }
  }
  legend();

  // Timeline.
  const slider = $('frame');
  slider.max = Math.max(frames - 1, 0);
  slider.disabled = frames === 0;
  $('play').disabled = frames < 2;
  function showFrame(f) {
    if (frames === 0) {
      $('frame-label').textContent = 'no path';
      return;
    }
    pathRobot.setPoses(pathPoses, f);
    pathRobot.setColour(invalid.has(f) ? '#d0021b' : '#e8742a');
    let w = 0;
    while (w + 1 < waypoints.length && waypoints[w + 1] <= f) ++w;
    $('frame-label').textContent = 'frame ' + (f + 1) + ' / ' + frames + ', state ' + (w + 1) + ' / ' + waypoints.length +
                                   (invalid.has(f) ? ' (invalid)' : '');
    render();
  }
  slider.addEventListener('input', () => showFrame(Number(slider.value)));
  let playing = null;
  function play() {
    if (playing) {
      cancelAnimationFrame(playing);
      playing = null;
      $('play').textContent = 'Play';
      return;
    }
    if (Number(slider.value) >= frames - 1) slider.value = 0;
    $('play').textContent = 'Pause';
    const frameMs = Math.max(8000 / frames, 20);  // the whole path in about 8 s, at most 50 frames a second
    let last = performance.now();
    const step = (now) => {
      if (now - last >= frameMs) {
        last = now;
        const f = Number(slider.value) + 1;
        slider.value = f;
        showFrame(f);
        if (f >= frames - 1) { playing = null; $('play').textContent = 'Play'; return; }
      }
      playing = requestAnimationFrame(step);
    };
    playing = requestAnimationFrame(step);
  }
  $('play').addEventListener('click', play);
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
    if (e.code === 'Space') { e.preventDefault(); play(); }
    if (e.code === 'ArrowRight' || e.code === 'ArrowLeft') {
      e.preventDefault();
      slider.value = Math.min(Math.max(Number(slider.value) + (e.code === 'ArrowRight' ? 1 : -1), 0), frames - 1);
      showFrame(Number(slider.value));
    }
  });

  // Camera: frame what is drawn (the floor grid and the field plane aside).
  const box = new THREE.Box3();
  for (const o of [obstacles, startRobot.root, goalRobot && goalRobot.root, pathRobot.root, extras, roots])
    if (o) box.expandByObject(o);
  if (n > 0) {
    statePoints.geometry.computeBoundingBox();
    box.union(statePoints.geometry.boundingBox);
  }
  if (box.isEmpty()) box.setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(1, 1, 1));
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.3);
  const floorSize = Math.ceil(radius * 3);
  const grid = new THREE.GridHelper(floorSize, floorSize * 4, 0xb0b4bc, 0xd6d9de);
  grid.rotateX(Math.PI / 2);
  grid.position.set(Math.round(centre.x), Math.round(centre.y), Math.min(box.min.z, 0) - 0.001);
  scene.add(grid);
  const distance = radius / Math.sin((camera.fov * Math.PI) / 360) * 0.9;
  camera.position.copy(centre).add(new THREE.Vector3(1.3, -1.6, 1.0).normalize().multiplyScalar(distance));
  camera.near = distance / 100;
  camera.far = distance * 20;
  camera.updateProjectionMatrix();
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => {
    camera.aspect = container.clientWidth / container.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(container.clientWidth, container.clientHeight);
    render();
  });

  const first = OPTIONS.frame === 'mid' ? Math.floor(frames / 2) : OPTIONS.frame === 'end' ? frames - 1 : Number(OPTIONS.frame) || 0;
  slider.value = Math.min(Math.max(first, 0), Math.max(frames - 1, 0));
  showFrame(Number(slider.value));
  render();
  Object.assign(mgsView.stats, { frames, states: n, obstacles: data.obstacles.length, links: linkCount,
                                 triangles: renderer.info.render.triangles, drawCalls: renderer.info.render.calls });
}

try {
  const data = readData();
  fillPanel(data);
  const { THREE, OrbitControls } = await loadThree();
  main(data, THREE, OrbitControls);
  if (mgsView.state === 'loading') mgsView.state = 'ready';
} catch (e) {
  showError(e && e.message ? e.message : e);
}
