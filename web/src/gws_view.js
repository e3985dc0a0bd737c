// The interactive GWS page of `gwsweep plot gws` (viz/gws_page.cpp writes its data): one panel
// per grasp (web/src/gws_draw.js), all with one shared scale.
//
// Page contract (docs/visualisation.md): window.gwsweepTestInfo says what was drawn (the hull's
// vertices as put into the WebGL buffers), window.gwsweepReady = true once every panel is drawn.
import { drawGwsPanel } from 'gwsweep/gws_draw.js';

window.gwsweepState = 'reading data';
const data = JSON.parse(document.getElementById('gwsweep-data').textContent);
const tooltip = document.getElementById('gws-tooltip');
const panels = document.getElementById('gws-panels');
const testInfo = { extent: data.extent, grasps: [], canvases: 0 };
window.gwsweepState = 'drawing';
for (const grasp of data.grasps) {
  const { info, canvases } = drawGwsPanel(panels, grasp, data.extent,
                                          { objectView: data.objectView, tooltip });
  testInfo.grasps.push(info);
  testInfo.canvases += canvases;
}
window.gwsweepTestInfo = testInfo;
window.gwsweepState = 'drawn';
window.gwsweepReady = true;
