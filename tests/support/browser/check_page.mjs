// Opens one gwsweep HTML page in headless Chromium and checks it (docs/visualisation.md, "How the
// browser tests work"). Prints exactly one JSON line on stdout:
//   {"ok": bool, "errors": [...], "checks": [...], "testInfo": ..., "screenshot": path, "ms": n}
// and exits 0 when ok, 1 otherwise (2 for bad arguments).
//
//   node check_page.mjs PAGE.html --checks CHECKS.json --screenshot OUT.png [--timeout-ms N]
// (--timeout-ms: how long after the page has loaded it may take to set gwsweepReady; 20000)
//
// The page fails on: any console message of type error (or an "assert"), any uncaught page
// error, any request other than the page itself (its file:// URL), data: or blob: URLs, and a
// page that does not set window.gwsweepReady = true before the deadline (the failure then
// reports what the page had done: window.gwsweepState and the document's text).
//
// CHECKS.json is a list of checks, each reported with its measured value:
//   {"kind": "count", "selector": "svg .mark-rect path", "min": 1, "max": 10}
//   {"kind": "canvas", "selector": "canvas#gws", "minPixels": 1000}   // non-background pixels
//   {"kind": "testInfo"}   // returns window.gwsweepTestInfo (the C++ test compares it)
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const chromiumPath = process.env.GWSWEEP_CHROMIUM || '/usr/bin/chromium';

function parseArguments(argv) {
  const args = { page: null, checks: [], screenshot: null, timeoutMs: 20000 };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === '--checks') args.checks = JSON.parse(readFileSync(argv[++i], 'utf8'));
    else if (a === '--screenshot') args.screenshot = argv[++i];
    else if (a === '--timeout-ms') args.timeoutMs = Number(argv[++i]);
    else if (args.page === null) args.page = a;
    else throw new Error(`unexpected argument ${a}`);
  }
  if (args.page === null) throw new Error('usage: check_page.mjs PAGE.html [--checks F] [--screenshot F]');
  return args;
}

// Counts the pixels of a canvas that differ from its corner pixel (the background). A WebGL
// canvas must have preserveDrawingBuffer: true, or toDataURL may read a cleared buffer.
async function canvasPixels(page, selector) {
  return page.evaluate(async (sel) => {
    const canvas = document.querySelector(sel);
    if (!canvas) return { error: `no element matches ${sel}` };
    const image = new Image();
    image.src = canvas.toDataURL('image/png');
    await image.decode();
    const copy = document.createElement('canvas');
    copy.width = image.width;
    copy.height = image.height;
    const context = copy.getContext('2d');
    context.drawImage(image, 0, 0);
    const data = context.getImageData(0, 0, copy.width, copy.height).data;
    const bg = [data[0], data[1], data[2], data[3]];
    let differing = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) +
          Math.abs(data[i + 2] - bg[2]) + Math.abs(data[i + 3] - bg[3]) > 24) ++differing;
    }
    return { width: copy.width, height: copy.height, pixels: differing };
  }, selector);
}

async function runCheck(page, check) {
  if (check.kind === 'count') {
    const count = await page.evaluate((s) => document.querySelectorAll(s).length, check.selector);
    const ok = count >= (check.min ?? 1) && (check.max === undefined || count <= check.max);
    return { ...check, value: count, ok };
  }
  if (check.kind === 'canvas') {
    const r = await canvasPixels(page, check.selector);
    const ok = r.error === undefined && r.pixels >= (check.minPixels ?? 1);
    return { ...check, value: r, ok };
  }
  if (check.kind === 'testInfo') return { ...check, ok: true };
  return { ...check, ok: false, value: `unknown check kind ${check.kind}` };
}

async function main() {
  const started = Date.now();
  const args = parseArguments(process.argv.slice(2));
  const pageUrl = pathToFileURL(path.resolve(args.page)).href;
  const errors = [];
  // Software WebGL: headless Chromium on a machine without a GPU draws through SwiftShader
  // only when allowed explicitly (docs/visualisation.md).
  const browser = await puppeteer.launch({
    executablePath: chromiumPath,
    timeout: 120000,  // a busy machine can take long to start it
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--disable-gpu-sandbox', '--no-first-run', '--no-default-browser-check',
           '--disable-background-networking', '--disable-component-update',
           '--disable-domain-reliability', '--disable-sync', '--metrics-recording-only'],
  });
  let result;
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 800 });
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'assert') errors.push(`console ${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} (${r.failure()?.errorText})`));
    await page.setRequestInterception(true);
    page.on('request', (r) => {
      const url = r.url();
      if (url === pageUrl || url.startsWith('data:') || url.startsWith('blob:')) {
        r.continue();
      } else {
        errors.push(`request leaves the page: ${url}`);
        r.abort('blockedbyclient');
      }
    });
    const loadStarted = Date.now();  // readyMs: from navigation to ready, without the launch
    // Loading gets its own generous limit: on a busy machine it can take seconds, and only the
    // wait for the page's own signal below is what --timeout-ms bounds.
    await page.goto(pageUrl, { waitUntil: 'load', timeout: 120000 });
    // Poll for the page's own signal, so the checks never race the drawing.
    const deadline = Date.now() + args.timeoutMs;
    let ready = false;
    while (!ready && Date.now() < deadline && errors.length === 0) {
      ready = await page.evaluate(() => window.gwsweepReady === true);
      if (!ready) await new Promise((r) => setTimeout(r, 50));
    }
    if (!ready && errors.length === 0) {
      const state = await page.evaluate(() => ({
        gwsweepState: window.gwsweepState ?? null,
        text: document.body ? document.body.innerText.slice(0, 2000) : '',
      }));
      errors.push(`window.gwsweepReady not set within ${args.timeoutMs} ms: ${JSON.stringify(state)}`);
    }
    const readyMs = Date.now() - loadStarted;
    const checks = [];
    if (ready) for (const c of args.checks) checks.push(await runCheck(page, c));
    const testInfo = ready ? await page.evaluate(() => window.gwsweepTestInfo ?? null) : null;
    if (args.screenshot) await page.screenshot({ path: args.screenshot, fullPage: true });
    const ok = ready && errors.length === 0 && checks.every((c) => c.ok);
    result = { ok, errors, checks, testInfo, screenshot: args.screenshot, readyMs, ms: Date.now() - started };
  } finally {
    await browser.close();
  }
  printAndExit(result, result.ok ? 0 : 1);
}

// Writing to a pipe is asynchronous in Node: exiting right after write() cuts a line longer than
// the pipe's buffer (64 KiB; a report's testInfo with its GWS vertices is longer), so exit only
// once the line is out.
function printAndExit(result, status) {
  process.stdout.write(JSON.stringify(result) + '\n', () => process.exit(status));
}

main().catch((e) => {
  printAndExit({ ok: false, errors: [`check_page: ${e.message}`], checks: [] }, 2);
});
