// How long a gwsweep HTML page takes to open: loads PAGE in headless Chromium RUNS times (a new
// tab each time, the browser started once) and prints, per run, the milliseconds from the start
// of navigation until the page has drawn everything (its window.gwsweepTestInfo.readyMs, taken
// when window.gwsweepReady is set), then the median. Optionally saves screenshots of elements.
//
//   node bench/tools/report_open_time.mjs PAGE.html [--runs 5] [--shot 'CSS SELECTOR=OUT.png']...
//
// Needs puppeteer-core (bash scripts/install-node-deps.sh) and /usr/bin/chromium (or
// GWSWEEP_CHROMIUM). A measurement, not a test: results/report.md records its numbers.
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import path from 'node:path';

const require = createRequire(new URL('../../tests/support/browser/package.json', import.meta.url));
const puppeteer = require('puppeteer-core');

const args = process.argv.slice(2);
let page = null;
let runs = 5;
const shots = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--runs') runs = Number(args[++i]);
  else if (args[i] === '--shot') {
    const s = args[++i];
    const at = s.lastIndexOf('=');
    shots.push({ selector: s.slice(0, at), file: s.slice(at + 1) });
  } else page = args[i];
}
if (!page) throw new Error('usage: report_open_time.mjs PAGE.html [--runs N] [--shot SELECTOR=OUT.png]');
const url = pathToFileURL(path.resolve(page)).href;

const browser = await puppeteer.launch({
  executablePath: process.env.GWSWEEP_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--no-first-run', '--disable-background-networking'],
});
const times = [];
try {
  for (let r = 0; r < runs; ++r) {
    const tab = await browser.newPage();
    await tab.setViewport({ width: 1280, height: 900, deviceScaleFactor: 1 });
    const errors = [];
    tab.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    tab.on('pageerror', (e) => errors.push(e.message));
    await tab.goto(url, { waitUntil: 'load' });
    await tab.waitForFunction(() => window.gwsweepReady === true || window.gwsweepState === 'failed',
                              { timeout: 60000, polling: 20 });
    if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
    const { readyMs: ms, chartsMs } = await tab.evaluate(() => window.gwsweepTestInfo);
    times.push(ms);
    // chartsMs: the report's charts alone (its GWS pictures are drawn after them).
    const charts = chartsMs === undefined ? '' : ` (charts after ${chartsMs.toFixed(0)} ms)`;
    console.log(`run ${r + 1}: ready after ${ms.toFixed(0)} ms${charts}`);
    if (r === runs - 1) {
      for (const s of shots) {
        const element = await tab.$(s.selector);
        if (!element) throw new Error(`no element matches ${s.selector}`);
        await element.screenshot({ path: s.file });
        console.log(`saved ${s.file} (${s.selector})`);
      }
    }
    await tab.close();
  }
} finally {
  await browser.close();
}
times.sort((a, b) => a - b);
console.log(`median of ${runs}: ${times[Math.floor(times.length / 2)].toFixed(0)} ms`);
