// How long a gwsweep HTML page takes to open: loads PAGE in headless Chromium RUNS times (a new
// tab each time, the browser started once) and prints, per run, the milliseconds from the start
// of navigation until the page has drawn everything (its window.gwsweepTestInfo.readyMs, taken
// when window.gwsweepReady is set), then the median. Optionally saves screenshots of elements.
// With several pages (a before and an after), each run opens every page in turn, so that they
// share the browser and the machine's load alike, and the median is printed per page.
//
//   node bench/tools/report_open_time.mjs PAGE.html [PAGE2.html...] [--runs 5] [--shot 'CSS SELECTOR=OUT.png']...
//
// Needs puppeteer-core (bash scripts/install-node-deps.sh) and /usr/bin/chromium (or
// GWSWEEP_CHROMIUM). A measurement, not a test: results/report.md records its numbers.
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import path from 'node:path';

const require = createRequire(new URL('../../tests/support/browser/package.json', import.meta.url));
const puppeteer = require('puppeteer-core');

const args = process.argv.slice(2);
const pages = [];
let runs = 5;
const shots = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--runs') runs = Number(args[++i]);
  else if (args[i] === '--shot') {
    const s = args[++i];
    const at = s.lastIndexOf('=');
    shots.push({ selector: s.slice(0, at), file: s.slice(at + 1) });
  } else pages.push(args[i]);
}
if (!pages.length) throw new Error('usage: report_open_time.mjs PAGE.html... [--runs N] [--shot SELECTOR=OUT.png]');

const browser = await puppeteer.launch({
  executablePath: process.env.GWSWEEP_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--no-first-run', '--disable-background-networking'],
});
const times = pages.map(() => []);
const median = (list) => [...list].sort((a, b) => a - b)[Math.floor(list.length / 2)];
try {
  for (let r = 0; r < runs; ++r) {
    for (const [k, page] of pages.entries()) {
      const url = pathToFileURL(path.resolve(page)).href;
      const tab = await browser.newPage();
      await tab.setViewport({ width: 1280, height: 900, deviceScaleFactor: 1 });
      const errors = [];
      tab.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
      tab.on('pageerror', (e) => errors.push(e.message));
      await tab.goto(url, { waitUntil: 'load' });
      await tab.waitForFunction(() => window.gwsweepReady === true || window.gwsweepState === 'failed',
                                { timeout: 60000, polling: 20 });
      if (errors.length) throw new Error(`${page}: page errors: ${errors.join('; ')}`);
      const { readyMs: ms, chartsMs } = await tab.evaluate(() => window.gwsweepTestInfo);
      times[k].push(ms);
      // chartsMs: the report's charts alone (its GWS pictures are drawn after them).
      const charts = chartsMs === undefined ? '' : ` (charts after ${chartsMs.toFixed(0)} ms)`;
      const which = pages.length > 1 ? `${page} ` : '';
      console.log(`${which}run ${r + 1}: ready after ${ms.toFixed(0)} ms${charts}`);
      if (r === runs - 1 && k === pages.length - 1) {
        for (const s of shots) {
          const element = await tab.$(s.selector);
          if (!element) throw new Error(`no element matches ${s.selector}`);
          await element.screenshot({ path: s.file });
          console.log(`saved ${s.file} (${s.selector})`);
        }
      }
      await tab.close();
    }
  }
} finally {
  await browser.close();
}
for (const [k, page] of pages.entries()) {
  const which = pages.length > 1 ? `${page}: ` : '';
  console.log(`${which}median of ${runs}: ${median(times[k]).toFixed(0)} ms`);
}
