// The page script of the foundation's own browser test (tests/viz/html_page_browser_test.cpp):
// one three.js cube in a WebGL canvas and, when Vega is on the page, one Vega-Lite bar chart.
// It shows the page contract every gwsweep page follows: read the data block, draw, expose what
// was drawn in window.gwsweepTestInfo, then set window.gwsweepReady = true.
import * as THREE from 'three';
import { expressionInterpreter } from 'vega-interpreter';

const data = JSON.parse(document.getElementById('gwsweep-data').textContent);
window.gwsweepState = 'drawing';

const canvas = document.getElementById('smoke-canvas');
// preserveDrawingBuffer: the browser test reads the pixels back after the frame.
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setSize(320, 240, false);
renderer.setClearColor(0xffffff, 1);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(50, 320 / 240, 0.1, 100);
camera.position.set(2, 2, 3);
camera.lookAt(0, 0, 0);
const cube = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1),
                            new THREE.MeshBasicMaterial({ color: 0x3060c0 }));
scene.add(cube);
renderer.render(scene, camera);

async function drawChart() {
  if (typeof vegaEmbed === 'undefined') return false;
  const spec = {
    $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
    data: { values: data.bars },
    mark: 'bar',
    encoding: { x: { field: 'label', type: 'nominal' }, y: { field: 'value', type: 'quantitative' } },
  };
  // ast + expr: Vega evaluates its expressions without eval, which the page's policy forbids.
  await vegaEmbed('#smoke-chart', spec,
                  { renderer: 'svg', actions: false, ast: true, expr: expressionInterpreter });
  return true;
}

drawChart().then((charted) => {
  window.gwsweepTestInfo = { title: data.title, revision: THREE.REVISION, charted };
  window.gwsweepReady = true;
});
