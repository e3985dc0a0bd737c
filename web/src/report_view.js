// The page script of `gwsweep report` (viz/report_page.cpp, docs/report.md): reads the report's
// data block (viz/report_data.hpp, report_data_json) and draws its sections with Vega-Lite
// through vega-embed, as SVG so the browser tests can count the marks. It follows the page
// contract of viz/html_page.hpp: draw, expose what was drawn in window.gwsweepTestInfo, then set
// window.gwsweepReady = true.
//
// Numbers in the data block: finite doubles as JSON numbers, +inf as the string "inf",
// undefined statistics as null. Nothing infinite or undefined is ever put on a numeric axis.

import { expressionInterpreter } from 'vega-interpreter';

const data = JSON.parse(document.getElementById('gwsweep-data').textContent);
window.gwsweepState = 'drawing';

const VEGA_LITE = 'https://vega.github.io/schema/vega-lite/v6.json';  // a name, never fetched
const charts = [];  // {id, kind, metric, axis, marks} of every chart drawn, for the tests

// A plottable number, or null ("inf", "-inf", null, anything else).
function finite(v) {
  return typeof v === 'number' && Number.isFinite(v) ? v : null;
}

// 4 significant digits, as `gwsweep summarize` prints on a terminal; "inf" stays "inf".
function fmt(v) {
  if (v === null || v === undefined) return '-';
  if (typeof v === 'string') return v;
  if (Number.isInteger(v) && Math.abs(v) < 1e6) return String(v);
  return Number(v.toPrecision(4)).toString();
}

function interval(ci) {
  return ci ? `[${fmt(ci[0])}, ${fmt(ci[1])}]` : '';
}

function axisLabel(column) {
  return column.startsWith('grid_') ? column.slice(5) : column;
}

// "mu=0.3, marker_sigma=0" for a group key; "all rows" without a sweep.
function groupLabel(key) {
  const parts = Object.entries(key).map(([c, v]) => `${axisLabel(c)}=${fmt(v)}`);
  return parts.length ? parts.join(', ') : 'all rows';
}

function element(tag, attributes = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function table(headers, rows, className = 'numbers') {
  const t = element('table', { class: className });
  const head = t.createTHead().insertRow();
  for (const h of headers) head.appendChild(element('th', {}, h));
  const body = t.createTBody();
  for (const r of rows) {
    const tr = body.insertRow();
    for (const cell of r) tr.appendChild(element('td', {}, String(cell)));
  }
  return t;
}

function section(id) {
  return document.getElementById(id);
}

function note(parent, text) {
  parent.appendChild(element('p', { class: 'note' }, text));
}

// Adds a chart container to `parent` and queues its drawing.
const pending = [];
function chart(parent, info, spec) {
  const id = `chart-${charts.length}`;
  const div = element('div', { id, class: 'chart', 'data-chart': info.kind });
  if (info.metric) div.setAttribute('data-metric', info.metric);
  if (info.axis) div.setAttribute('data-axis', info.axis);
  parent.appendChild(div);
  charts.push({ id, ...info });
  pending.push(vegaEmbed(`#${id}`, { $schema: VEGA_LITE, ...spec },
                         // ast + expr: Vega evaluates its expressions without eval, which the
                         // page's Content-Security-Policy forbids.
                         { renderer: 'svg', actions: false, tooltip: true, ast: true,
                           expr: expressionInterpreter }));
}

function drawSettings() {
  const s = section('settings');
  s.appendChild(table(['setting', 'value'], data.settings.map((x) => [x.label, x.value]), 'settings'));
  if (data.study_toml) {
    const details = element('details');
    details.appendChild(element('summary', {}, 'the study file, as recorded in the result file'));
    details.appendChild(element('pre', {}, data.study_toml));
    s.appendChild(details);
  }
  const b = data.bootstrap;
  note(s, `Intervals: bootstrap, ${b.resamples} resamples, seed ${b.seed}, ` +
          `${b.level * 100}% percentile (BCa in the tooltips).`);
}

function metricOf(group, name) {
  return group.metrics.find((m) => m.metric === name);
}

function drawFractions() {
  const s = section('fractions');
  const f = data.fractions;
  if (!f.groups.length) {
    note(s, 'No force_closure or q_w_* column: no fractions.');
    return;
  }
  const names = f.groups[0].metrics.map((m) => m.metric);
  const values = [];
  const rows = [];
  for (const g of f.groups) {
    const label = groupLabel(g.key);
    const row = [label, g.count];
    for (const name of names) {
      const m = metricOf(g, name);
      const ci = m.mean_ci;
      values.push({ group: label, quantity: name, fraction: m.mean,
                    lo: ci.percentile[0], hi: ci.percentile[1],
                    bca: interval(ci.bca) });
      row.push(`${fmt(m.mean)} ${interval(ci.percentile)}`);
    }
    rows.push(row);
  }
  chart(s, { kind: 'fractions', marks: values.length }, {
    title: 'Force-closure and resisted fractions per grid point (95% bootstrap CI)',
    width: Math.max(360, 14 * f.groups.length * Math.min(names.length, 4)),
    height: 240,
    data: { values },
    encoding: {
      x: { field: 'group', type: 'nominal', sort: null, title: 'grid point',
           axis: { labelAngle: -40 } },
      xOffset: { field: 'quantity', type: 'nominal', sort: null },
      color: { field: 'quantity', type: 'nominal', sort: null, title: 'fraction' },
    },
    layer: [
      { mark: { type: 'rule', strokeWidth: 2 },
        encoding: { y: { field: 'lo', type: 'quantitative', scale: { domain: [0, 1] } },
                    y2: { field: 'hi' } } },
      { mark: { type: 'point', filled: true, size: 40 },
        encoding: { y: { field: 'fraction', type: 'quantitative', title: 'fraction' },
                    tooltip: [{ field: 'group' }, { field: 'quantity' },
                              { field: 'fraction', format: '.4' }, { field: 'lo', format: '.4' },
                              { field: 'hi', format: '.4' }, { field: 'bca', title: 'BCa' }] } },
    ],
  });
  s.appendChild(table(['grid point', 'rows', ...names.map((n) => `${n} [95% CI]`)], rows));
}

function drawDistributions() {
  const s = section('distributions');
  for (const h of data.histograms) {
    const box = element('div', { class: 'cell' });
    s.appendChild(box);
    const scaleText = h.scale === 'resistance'
      ? `resistance 1/${h.metric} (1/N): Q_w is heavy tailed, its inverse is not`
      : `${h.metric} (N)`;
    if (!h.edges.length) {
      note(box, `${h.metric}: no finite value to bin (${h.infinite} of ${h.total} rows infinite).`);
      continue;
    }
    const values = h.counts.map((count, k) => ({ start: h.edges[k], end: h.edges[k + 1], count }));
    chart(box, { kind: 'histogram', metric: h.metric, marks: values.length }, {
      title: { text: `${h.metric}: all ${h.total} rows`, subtitle: scaleText },
      width: 320, height: 180,
      data: { values },
      mark: { type: 'rect', tooltip: true },
      encoding: {
        x: { field: 'start', type: 'quantitative', title: h.scale === 'resistance' ? `1/${h.metric} (1/N)` : `${h.metric} (N)` },
        x2: { field: 'end' },
        y: { field: 'count', type: 'quantitative', title: 'rows' },
      },
    });
    const outside = [];
    if (h.infinite) outside.push(`${h.infinite} not resisted (${h.metric} = inf)`);
    if (h.zero) outside.push(`${h.zero} with ${h.metric} = 0`);
    note(box, outside.length ? `Not binned: ${outside.join(', ')}.` : 'Every row is binned.');
  }
}

function drawSensitivity() {
  const s = section('sensitivity');
  if (!data.axes.length) {
    note(s, 'The study sweeps nothing: no sensitivity curves.');
    return;
  }
  data.by_axis.forEach((entry) => {
    const axis = entry.axis;
    for (const metric of data.metrics) {
      const values = [];
      for (const g of entry.summary.groups) {
        const m = metricOf(g, metric);
        const x = g.key[axis];
        for (const [statistic, value, ci] of [['mean', m.mean, m.mean_ci], ['median', m.median, m.median_ci]]) {
          const v = finite(value);
          if (v === null) continue;  // an undefined mean or an infinite median: not a number to draw
          const lo = ci ? finite(ci.percentile[0]) : null;
          const hi = ci ? finite(ci.percentile[1]) : null;
          values.push({ x, statistic, value: v, lo: lo ?? v, hi: hi ?? v, n: m.count, n_fin: m.finite,
                        bca: ci ? interval(ci.bca) : '' });
        }
      }
      const logAxis = metric.startsWith('q_w_') && values.every((r) => r.lo > 0);
      const box = element('div', { class: 'cell' });
      s.appendChild(box);
      chart(box, { kind: 'sensitivity', metric, axis, marks: values.length }, {
        title: { text: `${metric} against ${axisLabel(axis)}`,
                 subtitle: `summarize --by ${axis}: mean (finite values) and median, 95% percentile band` +
                           (logAxis ? '; log axis' : '') },
        width: 320, height: 200,
        data: { values },
        encoding: {
          x: { field: 'x', type: 'quantitative', title: axisLabel(axis) },
          color: { field: 'statistic', type: 'nominal', title: null },
        },
        layer: [
          { mark: { type: 'area', opacity: 0.25 },
            encoding: { y: { field: 'lo', type: 'quantitative', title: metric,
                             scale: logAxis ? { type: 'log' } : { zero: false } },
                        y2: { field: 'hi' } } },
          { mark: { type: 'line', point: false }, encoding: { y: { field: 'value', type: 'quantitative' } } },
          { mark: { type: 'point', filled: true },
            encoding: { y: { field: 'value', type: 'quantitative' },
                        tooltip: [{ field: 'x', title: axisLabel(axis) }, { field: 'statistic' },
                                  { field: 'value', format: '.4' }, { field: 'lo', format: '.4' },
                                  { field: 'hi', format: '.4' }, { field: 'bca', title: 'BCa' },
                                  { field: 'n' }, { field: 'n_fin' }] } },
        ],
      });
      const undrawn = entry.summary.groups.filter((g) => finite(metricOf(g, metric).median) === null).length;
      if (undrawn) note(box, `${undrawn} group(s) with an infinite median (more than half not resisted): not drawn.`);
    }
  });
}

function gridLabel(report, index) {
  const p = report.grid_points[index];
  const parts = report.grid_columns.map((c, k) => `${axisLabel(c)}=${fmt(p.values[k])}`);
  return parts.length ? parts.join(', ') : `grid point ${p.grid_point}`;
}

function drawAnalyses() {
  const s = section('analyses');
  const report = data.analyses;
  if (!report) {
    note(s, 'The study has no [analysis] section (docs/analyses.md): nothing to show here.');
    return;
  }
  note(s, `Trial bootstrap ${report.resamples} resamples, ${report.permutations} permutations, ` +
          `seed ${report.seed}, ${report.level * 100}% intervals (gwsweep analyze's defaults for this study).`);
  report.names.forEach((name, a) => {
    const box = element('div', { class: 'analysis', 'data-analysis': name });
    s.appendChild(box);
    const rows = report.rows.filter((r) => r.analysis === a);
    if (report.kinds[a] === 'spread') {
      box.appendChild(element('h3', {}, `${name}: contact spread (mm)`));
      box.appendChild(table(['grid point', 'group', 'trials', 'rows', 'rms 3-D', 'sd x', 'sd y', 'sd z'],
        rows.map((r) => [gridLabel(report, r.grid_index), r.group.join(', ') || 'all',
                         r.trials, r.observations, fmt(r.rms_3d), ...r.rms_axis.map(fmt)])));
      return;
    }
    const c = report.compares[a - (report.names.length - report.compares.length)];
    box.appendChild(element('h3', {}, `${name}: ${c.statistic} of ${c.metric}, B - A with A = ${c.a}, B = ${c.b}`));
    const values = rows.filter((r) => r.defined && finite(r.difference) !== null).map((r) => ({
      grid: gridLabel(report, r.grid_index), group: r.group.join(', ') || 'all',
      difference: r.difference, lo: finite(r.ci[0]) ?? r.difference, hi: finite(r.ci[1]) ?? r.difference,
      p: r.p_value, verdict: r.verdict,
    }));
    chart(box, { kind: 'compare', metric: c.metric, marks: values.length }, {
      title: { text: `${name}: B - A with its 95% trial-bootstrap interval`,
               subtitle: "'+': the interval is above 0, '-': below, '.': it contains 0" },
      width: Math.max(360, 24 * report.grid_points.length), height: 200,
      data: { values },
      encoding: {
        x: { field: 'grid', type: 'nominal', sort: null, title: 'grid point', axis: { labelAngle: -40 } },
        xOffset: { field: 'group', type: 'nominal' },
        color: { field: 'group', type: 'nominal', title: c.by.join(', ') || null },
      },
      layer: [
        { mark: { type: 'rule' }, encoding: { y: { field: 'lo', type: 'quantitative', title: `B - A (${c.statistic})` }, y2: { field: 'hi' } } },
        { mark: { type: 'point', filled: true },
          encoding: { y: { field: 'difference', type: 'quantitative' },
                      tooltip: [{ field: 'grid' }, { field: 'group' }, { field: 'difference', format: '.4' },
                                { field: 'lo', format: '.4' }, { field: 'hi', format: '.4' },
                                { field: 'p', format: '.4' }, { field: 'verdict' }] } },
        { data: { values: [{ zero: 0 }] }, mark: { type: 'rule', strokeDash: [4, 4], color: '#555' },
          encoding: { y: { field: 'zero', type: 'quantitative' } } },
      ],
    });
    box.appendChild(table(['grid point', 'group', 'trials A', 'trials B', 'A', 'B', 'B - A', '95% CI', 'p', 'verdict'],
      rows.map((r) => [gridLabel(report, r.grid_index), r.group.join(', ') || 'all', r.trials_a, r.trials_b,
                       fmt(r.estimate_a), fmt(r.estimate_b), fmt(r.difference),
                       r.defined ? interval(r.ci) : r.reason, r.defined ? fmt(r.p_value) : '', r.verdict])));
  });
  const details = element('details', { open: '' });
  details.appendChild(element('summary', {}, 'the verdicts as gwsweep analyze --verdicts prints them'));
  details.appendChild(element('pre', { class: 'verdicts' }, report.verdicts_text));
  s.appendChild(details);
}

// The chosen samples (nominal, best, worst) and, below the table, their GWS pictures.
function drawSamples() {
  const s = section('samples');
  if (!data.samples.length) {
    note(s, 'The file has no sample column: no samples to picture.');
    return;
  }
  s.appendChild(table(['role', 'sample', 'grid point', 'q_eps', 'chosen as', 'picture'],
    data.samples.map((x) => [x.role, x.sample, x.grid_point, fmt(x.q_eps), x.why,
                             x.picture === null ? `not drawn: ${x.not_drawn}` : 'below'])));
  if (!data.samples.some((x) => x.picture !== null)) return;
  note(s, 'The grasp wrench space of each, rebuilt from its row of the file (contacts, friction, ' +
          'the recorded evaluation settings and disturbances), as gwsweep plot gws --results ' +
          'draws it; all panels share one scale. Drag to rotate, scroll to zoom, hover for values.');
  s.appendChild(element('div', { id: 'gws-panels' }));
}

// The pictures: the panels of gwsweep plot gws (web/src/gws_draw.js, bundled with the parts of
// three.js it uses into one minified module), one shared scale, each scene computed by the
// program from the sample's row. Order of work: the module is imported as soon as the charts
// are queued, so that the browser compiles it while Vega lays the charts out; the panels are
// drawn only after the last chart, each in a frame of its own, so that they never hold the
// charts up and the charts are on screen while the pictures are drawn.
const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));

async function drawPictures(gwsDraw) {
  const panels = document.getElementById('gws-panels');
  if (!panels) return [];
  const { drawGwsPanel } = await gwsDraw;
  const tooltip = document.getElementById('gws-tooltip');
  const drawn = [];
  for (const x of data.samples) {
    if (x.picture === null) continue;
    await nextFrame();
    const { info } = drawGwsPanel(panels, data.gws.grasps[x.picture], data.gws.extent, { tooltip });
    drawn.push({ role: x.role, sample: x.sample, ...info });
  }
  return drawn;
}

try {
  drawSettings();
  drawFractions();
  drawDistributions();
  drawSensitivity();
  drawAnalyses();
  drawSamples();
} catch (e) {
  console.error(`report: ${e.message}`);
  throw e;
}
const gwsDraw = document.getElementById('gws-panels') ? import('gwsweep/gws_draw.js') : null;
// An import that fails is reported once, by the drawing below, not as an unhandled rejection.
gwsDraw?.catch(() => {});
Promise.all(pending).then(async () => {
  // Milliseconds from the start of navigation: chartsMs when the last chart is drawn, readyMs
  // when the GWS pictures are drawn too (bench/tools/report_open_time.mjs reports both).
  const chartsMs = performance.now();
  const pictures = await drawPictures(gwsDraw);
  window.gwsweepTestInfo = { charts, pictures, rows: data.rows, chartsMs, readyMs: performance.now(),
    sections: ['settings', 'fractions', 'distributions', 'sensitivity', 'analyses', 'samples']
      .filter((id) => section(id).childElementCount > 0) };
  window.gwsweepState = 'ready';
  window.gwsweepReady = true;
}).catch((e) => {
  console.error(`report: drawing failed: ${e.message}`);
});
