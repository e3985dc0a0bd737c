// The GWS panel of gwsweep's pages, shared by `gwsweep plot gws` (web/src/gws_view.js) and the
// report's pictures of chosen samples (web/src/report_view.js): per grasp (a scene of
// viz/gws_page.cpp's data), the hull (translucent faces and their edges), the origin, the Q_eps
// ball (wireframe), the axes with units, and per disturbance the balancing wrench -w (red) with
// the ray from the origin to its exit point and its Q_w; every panel of a page shares one scale
// (`extent`). Optionally the object view beside it: contacts, inward normals and friction cones.
// Drag to rotate, scroll to zoom, hover for values.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// JSON has no infinity: the C++ writer writes the string "inf" (viz/json_writer.hpp).
const num = (v) => (v === 'inf' ? Infinity : v === '-inf' ? -Infinity : v);
const fmt = (v) => (Number.isFinite(v) ? Number(v.toPrecision(6)).toString() : '\u221e');

const PANEL = 460;
const OBJECT_PANEL = 320;

// The axis drawn upwards is fz when it is free, else the third one (as viz/gws_svg.cpp).
function pictureAxes(grasp) {
  const j = grasp.axes.findIndex((a) => a.name === 'fz');
  if (j < 0) return [0, 1, 2];
  const others = [0, 1, 2].filter((i) => i !== j);
  return [others[0], others[1], j];
}

// Scene coordinates (free axes) to three.js world (y up, right-handed).
function toWorld(p, order) {
  return new THREE.Vector3(p[order[0]], p[order[2]], -p[order[1]]);
}
function fromWorld(v, order) {
  const p = [0, 0, 0];
  p[order[0]] = v.x;
  p[order[2]] = v.y;
  p[order[1]] = -v.z;
  return p;
}

function textSprite(text, color, size) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const font = '28px sans-serif';
  ctx.font = font;
  canvas.width = Math.ceil(ctx.measureText(text).width) + 8;
  canvas.height = 36;
  ctx.font = font;
  ctx.fillStyle = color;
  ctx.fillText(text, 4, 28);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
  sprite.scale.set((size * canvas.width) / canvas.height, size, 1);
  sprite.renderOrder = 10;
  return sprite;
}

// One WebGL renderer for every panel of a page, drawing into an offscreen canvas: each panel
// is rendered there and copied onto its own 2-D canvas. A WebGL context per panel costs a
// software-rendered context (SwiftShader, where there is no GPU) and its own compiled shaders
// each; one shared context compiles them once. Created on the first panel.
let sharedRenderer = null;
function renderer() {
  if (sharedRenderer === null) {
    // preserveDrawingBuffer: the frame is copied out after render() returns.
    sharedRenderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    sharedRenderer.setPixelRatio(1);
    sharedRenderer.setClearColor(0xffffff, 1);
  }
  return sharedRenderer;
}

function makeView(parent, width, height) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  parent.appendChild(canvas);
  const picture = canvas.getContext('2d');
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 1.6));
  const light = new THREE.DirectionalLight(0xffffff, 1.5);
  light.position.set(1, 2, 3);
  scene.add(light);
  const camera = new THREE.PerspectiveCamera(35, width / height, 1e-4, 1e6);
  // The controls listen on the panel's own canvas; once the panel is drawn, each change draws it
  // again (drawGwsPanel: placing the camera is a change too, and must not draw a half scene).
  const controls = new OrbitControls(camera, canvas);
  const size = new THREE.Vector2();
  const render = () => {
    const r = renderer();
    r.getSize(size);
    if (size.x !== width || size.y !== height) r.setSize(width, height, false);
    r.render(scene, camera);
    picture.clearRect(0, 0, width, height);
    picture.drawImage(r.domElement, 0, 0);
  };
  return { canvas, scene, camera, controls, render, pickables: [] };
}

function placeCamera(view, distance) {
  const az = (-55 * Math.PI) / 180;
  const el = (22 * Math.PI) / 180;
  // The SVG's viewing direction (viz/gws_svg.cpp), in three.js's axes (y up, z = -second axis).
  view.camera.position.set(distance * Math.cos(el) * Math.cos(az), distance * Math.sin(el),
                           -distance * Math.cos(el) * Math.sin(az));
  view.camera.lookAt(0, 0, 0);
  view.controls.target.set(0, 0, 0);
  view.controls.update();
}

function addLine(scene, points, color, dashed) {
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  const material = dashed
    ? new THREE.LineDashedMaterial({ color, dashSize: dashed, gapSize: dashed * 0.7 })
    : new THREE.LineBasicMaterial({ color });
  const line = new THREE.Line(geometry, material);
  if (dashed) line.computeLineDistances();
  scene.add(line);
  return line;
}

function addPoint(view, position, color, radius, info) {
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 12),
                              new THREE.MeshLambertMaterial({ color }));
  mesh.position.copy(position);
  mesh.userData.info = info;
  view.scene.add(mesh);
  view.pickables.push(mesh);
  return mesh;
}

function physical(grasp, p) {
  return grasp.axes.map((a, j) => `${a.name} = ${fmt(p[j] * a.toPhysical)} ${a.physicalUnit}`).join(', ');
}

function drawGws(grasp, view, extent) {
  const order = pictureAxes(grasp);
  const s = view.scene;
  const info = { grasp: grasp.grasp, vertices: grasp.vertices, drawnVertices: [], triangles: 0,
                 disturbances: [] };
  // Hull: translucent faces (one indexed mesh) and the faces' edges.
  if (grasp.vertices.length > 0) {
    const positions = new Float32Array(grasp.vertices.length * 3);
    grasp.vertices.forEach((v, i) => toWorld(v, order).toArray(positions, 3 * i));
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(grasp.triangles.flat());
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
      color: 0x4a7fc1, transparent: true, opacity: 0.3, side: THREE.DoubleSide, depthWrite: false }));
    s.add(mesh);
    const edges = [];
    for (const face of grasp.faces)
      for (let i = 0; i < face.length; ++i)
        edges.push(toWorld(grasp.vertices[face[i]], order),
                   toWorld(grasp.vertices[face[(i + 1) % face.length]], order));
    s.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(edges),
                                 new THREE.LineBasicMaterial({ color: 0x24518a })));
    // What the GPU got, back in scene coordinates, for the test to compare with the scene.
    const drawn = geometry.getAttribute('position');
    for (let i = 0; i < drawn.count; ++i)
      info.drawnVertices.push(fromWorld(new THREE.Vector3().fromBufferAttribute(drawn, i), order));
    info.triangles = grasp.triangles.length;
    // Hover over a vertex: its coordinates.
    const points = new THREE.Points(geometry, new THREE.PointsMaterial({ color: 0x24518a, size: 3,
                                                                         sizeAttenuation: false }));
    points.userData.vertexInfo = (i) => `vertex ${i}\n${physical(grasp, grasp.vertices[i])}`;
    s.add(points);
    view.pickables.push(points);
  }
  // Axes with units, through the origin, one shared length.
  const axisColor = 0x888888;
  for (let j = 0; j < 3; ++j) {
    const a = [0, 0, 0], b = [0, 0, 0], tip = [0, 0, 0];
    a[j] = -extent;
    b[j] = extent;
    tip[j] = 1.12 * extent;
    addLine(s, [toWorld(a, order), toWorld(b, order)], axisColor);
    const label = textSprite(grasp.axes[j].label, '#333', extent * 0.07);
    label.position.copy(toWorld(tip, order));
    s.add(label);
  }
  addPoint(view, new THREE.Vector3(), 0x000000, extent * 0.012, 'origin');
  // The Q_eps ball: the largest origin-centred ball inside the hull.
  const qEps = num(grasp.qEps);
  if (qEps > 0) {
    const ball = new THREE.Mesh(new THREE.SphereGeometry(qEps, 20, 14),
                                new THREE.MeshBasicMaterial({ color: 0x2a9d4a, wireframe: true }));
    s.add(ball);
  }
  // Disturbances: -w in red, the ray to the exit point, then dashed on to -w.
  for (const d of grasp.disturbances) {
    const qW = num(d.qW);
    const b = toWorld(d.balancing, order);
    const text = `${d.name}: Q_w = ${Number.isFinite(qW) ? fmt(qW) + ' N' : '\u221e (not resisted)'}`;
    addPoint(view, b, 0xd32f2f, extent * 0.02,
             `${text}\nbalancing wrench -w: ${physical(grasp, d.balancing)}\n` +
             (d.inside ? 'inside the hull (Q_w <= 1)' : 'outside the hull') +
             (d.offSlice ? '\n(-w is off the slice: its projection is drawn)' : ''));
    const label = textSprite(text, '#b71c1c', extent * 0.06);
    label.position.copy(b).add(new THREE.Vector3(0, extent * 0.06, 0));
    s.add(label);
    if (d.exit) {
      const e = toWorld(d.exit, order);
      addLine(s, [new THREE.Vector3(), e], 0xc62828);
      addLine(s, [e, b], 0xc62828, extent * 0.03);
      addPoint(view, e, 0xffffff, extent * 0.012,
               `${d.name}: exit point -w/Q_w\n${physical(grasp, d.exit)}`);
    } else {
      addLine(s, [new THREE.Vector3(), b], 0xc62828, extent * 0.015);
    }
    info.disturbances.push({ name: d.name, exit: d.exit, inside: d.inside });
  }
  placeCamera(view, extent * 4.2);
  return info;
}

// The object view: contacts, inward normals, friction cones (apex at the contact, opening
// outwards, half-angle atan mu), and a sphere of radius rho about the torque reference.
function drawObject(grasp, view) {
  const s = view.scene;
  const rho = grasp.torqueScale;
  const ref = new THREE.Vector3(...grasp.reference);
  const sphere = new THREE.Mesh(new THREE.SphereGeometry(rho, 24, 16),
                                new THREE.MeshBasicMaterial({ color: 0x999999, wireframe: true,
                                                              transparent: true, opacity: 0.35 }));
  sphere.position.copy(ref);
  s.add(sphere);
  const length = 0.5 * rho;
  grasp.contacts.forEach((c, i) => {
    const p = new THREE.Vector3(...c.point);
    const n = new THREE.Vector3(...c.normal).normalize();
    addPoint(view, p, 0x1b5e20, rho * 0.05,
             `contact ${i}: (${c.point.map(fmt).join(', ')}) mm\nnormal (${c.normal.map(fmt).join(', ')}), mu = ${fmt(c.mu)}`);
    addLine(s, [p, p.clone().addScaledVector(n, length)], 0x1b5e20);
    const radius = length * c.mu;
    const cone = new THREE.Mesh(new THREE.ConeGeometry(radius, length, 24, 1, true),
                                new THREE.MeshLambertMaterial({ color: 0xf2a900, transparent: true,
                                                                opacity: 0.45, side: THREE.DoubleSide,
                                                                depthWrite: false }));
    // ConeGeometry points along +y with its apex at +length/2: turn it so the apex is at the
    // contact and it opens along -n (outside the object, where the finger pushes from).
    cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);
    cone.position.copy(p).addScaledVector(n, -length / 2);
    s.add(cone);
  });
  view.camera.up.set(0, 0, 1);
  view.camera.position.copy(ref).add(new THREE.Vector3(4.4 * rho, -3.4 * rho, 2.8 * rho));
  view.camera.lookAt(ref);
  view.controls.target.copy(ref);
  view.controls.update();
}

function hover(view, tooltip) {
  const raycaster = new THREE.Raycaster();
  view.canvas.addEventListener('pointermove', (event) => {
    const rect = view.canvas.getBoundingClientRect();
    const pointer = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1,
                                      -((event.clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(pointer, view.camera);
    raycaster.params.Points.threshold = view.camera.position.length() * 0.01;
    const hit = raycaster.intersectObjects(view.pickables, false)[0];
    if (!hit) {
      tooltip.style.display = 'none';
      return;
    }
    const text = hit.object.userData.info ?? hit.object.userData.vertexInfo?.(hit.index);
    tooltip.textContent = text;
    tooltip.style.left = `${event.clientX + 12}px`;
    tooltip.style.top = `${event.clientY + 12}px`;
    tooltip.style.display = 'block';
  });
}

// Draws one grasp's panel into `parent`: its title, facts and notes, the GWS canvas and, with
// `objectView`, the object canvas. `tooltip` is the element hovering fills. Returns what was
// drawn (the page contract's gwsweepTestInfo entry) and the number of canvases.
export function drawGwsPanel(parent, grasp, extent, { objectView = false, tooltip }) {
  const panel = document.createElement('div');
  panel.className = 'gws-panel';
  const title = document.createElement('h2');
  title.textContent = grasp.grasp;
  panel.appendChild(title);
  const facts = document.createElement('p');
  const fixed = grasp.fixed.map((f) => `${f.name} = ${fmt(f.value)}`).join(', ');
  facts.textContent = `${grasp.forceClosure ? 'force closure' : 'no force closure'}, ` +
    `Q_eps = ${fmt(num(grasp.qEps))} N; ${grasp.space}${fixed ? ' at ' + fixed : ''}; ${grasp.model}`;
  panel.appendChild(facts);
  if (grasp.disturbances.length) {
    const values = document.createElement('p');
    values.className = 'gws-values';
    values.textContent = 'Q_w: ' + grasp.disturbances.map((d) => {
      const qW = num(d.qW);
      return `${d.name} = ${Number.isFinite(qW) ? fmt(qW) + ' N' : '\u221e (not resisted)'}`;
    }).join(', ');
    panel.appendChild(values);
  }
  for (const [text, className] of [[grasp.note, 'gws-row-note'], [grasp.hullNote, 'gws-note']]) {
    if (!text) continue;
    const note = document.createElement('p');
    note.className = className;
    note.textContent = text;
    panel.appendChild(note);
  }
  const views = document.createElement('div');
  views.className = 'gws-views';
  panel.appendChild(views);
  parent.appendChild(panel);
  const gws = makeView(views, PANEL, PANEL);
  gws.canvas.className = 'gws-canvas';
  const info = drawGws(grasp, gws, extent);
  hover(gws, tooltip);
  gws.render();
  gws.controls.addEventListener('change', gws.render);
  let canvases = 1;
  if (objectView) {
    const object = makeView(views, OBJECT_PANEL, PANEL);
    object.canvas.className = 'gws-object-canvas';
    drawObject(grasp, object);
    hover(object, tooltip);
    object.render();
    object.controls.addEventListener('change', object.render);
    canvases += 1;
  }
  return { info, canvases, panel };
}
