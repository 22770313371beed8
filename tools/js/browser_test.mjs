// Opens a d2k report and a d2k view folder in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core) from a local http server on 127.0.0.1, and checks what a person
// would see: the plots and renders drawn, the links working, the 3D scene drawn, the robot
// moving with the time slider and with play, the torque and path error strip in step with it,
// joint sliders posing the design and saving it as .l (read back by d2k check and d2k view,
// with --d2k) and PNG, and the page opened from file:// saying how to serve it. Saves
// screenshots to the artifacts folder.
// usage: node browser_test.mjs --report RUN_DIR/report.html --view VIEW_DIR --artifacts DIR
//                              [--plots N] [--chromium PATH] [--d2k D2K_BINARY]
// Exit status 0 when every check passes; the last line is "N passed, M failed".
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
if (!args.report || !args.view || !args.artifacts) {
  console.error('usage: node browser_test.mjs --report REPORT.html --view VIEW_DIR --artifacts DIR [--plots N]');
  process.exit(2);
}
fs.mkdirSync(args.artifacts, { recursive: true });
args.d2k = args.d2k || process.env.D2K_BINARY;

// ---- checks and their tally
let passed = 0, failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed++; else failed++;
  console.log((ok ? 'ok     ' : 'FAILED ') + name + (detail ? ' (' + detail + ')' : ''));
  return ok;
}

// ---- a PNG decoder for screenshots (8-bit RGB or RGBA, not interlaced: what Chromium writes)
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos), type = buf.toString('latin1', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error('unsupported PNG (bit depth or interlace)');
      channels = { 2: 3, 6: 4 }[body[9]];
      if (!channels) throw new Error('unsupported PNG colour type ' + body[9]);
    } else if (type === 'IDAT') idat.push(body);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, out = Buffer.alloc(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = out.subarray(y * stride, (y + 1) * stride), prev = y ? out.subarray((y - 1) * stride, y * stride) : null;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? row[x - channels] : 0, b = prev ? prev[x] : 0, c = prev && x >= channels ? prev[x - channels] : 0;
      let v = src[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      row[x] = v & 255;
    }
  }
  return { width, height, channels, data: out };
}

// distinct colours (quantized to 5 bits a channel) and the share of pixels unlike the most common one
function colourStats(png) {
  const counts = new Map();
  for (let i = 0; i < png.data.length; i += png.channels) {
    const key = (png.data[i] >> 3) << 10 | (png.data[i + 1] >> 3) << 5 | (png.data[i + 2] >> 3);
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const total = png.width * png.height, top = Math.max(...counts.values());
  return { colours: counts.size, other: 1 - top / total };
}

// share of pixels whose colour differs by more than 24 (sum over RGB) between two screenshots
function changed(a, b) {
  if (a.width !== b.width || a.height !== b.height) return 1;
  let n = 0;
  for (let i = 0; i < a.data.length; i += a.channels) {
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 24) n++;
  }
  return n / (a.width * a.height);
}

// ---- a static file server for the two folders, on loopback only
const posedDir = fs.mkdtempSync(path.join(os.tmpdir(), 'd2k-posed-'));  // d2k view of a saved pose
const mounts = { '/report/': path.dirname(path.resolve(args.report)), '/view/': path.resolve(args.view), '/posed/': posedDir };
const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.xml': 'application/xml',
  '.csv': 'text/csv', '.json': 'application/json', '.png': 'image/png', '.l': 'text/plain', '.wasm': 'application/wasm' };
const server = http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
  for (const [prefix, root] of Object.entries(mounts)) {
    if (!url.startsWith(prefix)) continue;
    const file = path.resolve(root, '.' + url.slice(prefix.length - 1));
    if ((file === root || file.startsWith(root + path.sep)) && fs.existsSync(file) && fs.statSync(file).isFile()) {
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      fs.createReadStream(file).pipe(res);
      return;
    }
  }
  res.writeHead(404).end('not found');
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const base = 'http://127.0.0.1:' + server.address().port;

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'd2k-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: args.chromium || '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],  // WebGL in software, without a GPU
});
const shot = (name) => path.join(args.artifacts, name);

try {
  // ---- the report
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  const reportName = path.basename(args.report);
  const response = await page.goto(base + '/report/' + reportName, { waitUntil: 'load' });
  check('report loads over http', response && response.ok(), response ? 'status ' + response.status() : 'no response');
  check('report is self-contained (fetches nothing else)', requests.length === 1, requests.join(', '));
  await page.screenshot({ path: shot('report-page.png'), fullPage: true });
  const plots = page.locator('svg.plot');
  const nplots = await plots.count();
  if (args.plots) check('report has ' + args.plots + ' plots', nplots === Number(args.plots), 'found ' + nplots);
  else check('report has plots', nplots > 0, 'found ' + nplots);
  let plotsDrawn = 0;
  for (let i = 0; i < nplots; i++) {
    const png = await plots.nth(i).screenshot({ path: i < 3 ? shot('report-plot-' + i + '.png') : undefined });
    const s = colourStats(decodePng(png));
    if (s.colours >= 8 && s.other > 0.02) plotsDrawn++;
    else console.log('  plot ' + i + ': ' + s.colours + ' colours, ' + (100 * s.other).toFixed(1) + '% non-background');
  }
  check('every plot is drawn (not uniform)', plotsDrawn === nplots, plotsDrawn + ' of ' + nplots);
  const verdict = page.locator('#verdict');
  const verdictBox = (await verdict.count()) ? await verdict.boundingBox() : null;
  const verdictText = verdictBox ? await verdict.innerText() : '';
  check('verdict box at the top says feasible or not', verdictBox !== null && verdictBox.y < 300 &&
        /^(Feasible|Not feasible|No verdict yet)/.test(verdictText), verdictBox ? 'y ' + verdictBox.y + ': ' + verdictText.slice(0, 60) : 'none');
  if (verdictBox) await verdict.screenshot({ path: shot('report-verdict.png') });
  const images = page.locator('img.render');
  const nimages = await images.count();
  const decoded = await page.$$eval('img.render', (imgs) => imgs.filter((i) => i.complete && i.naturalWidth > 0).length);
  check('renders embedded and decoded', nimages > 0 && decoded === nimages, decoded + ' of ' + nimages);
  if (nimages > 0) {
    const s = colourStats(decodePng(await images.first().screenshot({ path: shot('report-render-0.png') })));
    check('first render shows a picture', s.colours > 50, s.colours + ' colours');
    await page.locator('article.design').first().screenshot({ path: shot('report-design-0.png') });
  }
  const hrefs = await page.$$eval('a[href]', (as) => as.map((a) => a.getAttribute('href')));
  let good = 0;
  for (const href of hrefs) {
    const r = await page.request.get(new URL(href, page.url()).href);
    if (r.ok() && !/^[a-z]+:/i.test(href)) good++;
    else console.log('  link ' + href + ': status ' + r.status());
  }
  check('links are relative and resolve', hrefs.length > 0 && good === hrefs.length, good + ' of ' + hrefs.length);
  check('report has no script errors', errors.length === 0, errors.join('; '));

  // ---- the viewer
  const view = await context.newPage();
  const viewErrors = [];
  view.on('pageerror', (e) => viewErrors.push(String(e)));
  view.on('console', (m) => { if (m.type() === 'error') viewErrors.push(m.text()); });
  await view.goto(base + '/view/index.html?paused', { waitUntil: 'load' });
  await view.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: 120000 });
  const state = await view.evaluate(() => ({ state: document.body.dataset.state, error: window.d2kViewer.error,
    frames: window.d2kViewer.frames }));
  check('viewer loads the model in MuJoCo WASM', state.state === 'ready', state.error || '');
  const canvas = view.locator('#scene canvas');
  // runs an action and waits until the page has drawn again (it draws only on changes)
  const drawn = async (action) => {
    const n = await view.evaluate(() => window.d2kViewer.rendered);
    await action();
    await view.waitForFunction((k) => window.d2kViewer.rendered > k, n, { timeout: 30000 });
  };
  let start = null;
  if (state.state === 'ready') {
    await view.waitForFunction(() => window.d2kViewer.rendered > 0, null, { timeout: 30000 });
    start = decodePng(await canvas.screenshot({ path: shot('viewer-start.png') }));
    await view.screenshot({ path: shot('viewer-page.png') });
    await drawn(() => view.evaluate(() => window.d2kViewer.showRobot(false)));
    const empty = decodePng(await canvas.screenshot());
    await drawn(() => view.evaluate(() => window.d2kViewer.showRobot(true)));
    const robotShare = changed(start, empty);
    check('3D canvas draws the robot', robotShare > 0.003, (100 * robotShare).toFixed(2) + '% of the canvas is robot');
    check('3D canvas is not uniform', colourStats(start).colours > 50, colourStats(start).colours + ' colours');
  }
  if (state.state === 'ready' && check('trajectory has frames', state.frames > 1, state.frames + ' frames')) {
    // the slider: the last frame against the first
    await drawn(() => view.locator('#time').fill(String(state.frames - 1)));
    const endFrame = await view.evaluate(() => window.d2kViewer.frame);
    const end = decodePng(await canvas.screenshot({ path: shot('viewer-end.png') }));
    const moved = changed(start, end);
    check('moving the slider moves the robot', endFrame === state.frames - 1 && moved > 0.002,
      'frame ' + endFrame + ', ' + (100 * moved).toFixed(2) + '% of pixels changed');
    await drawn(() => view.locator('#time').fill(String(Math.floor(state.frames / 2))));
    await canvas.screenshot({ path: shot('viewer-middle.png') });
    await view.screenshot({ path: shot('viewer-page.png') });
    // play: the frame advances by itself
    const before = await view.evaluate(() => window.d2kViewer.frame);
    await view.locator('#play').click();
    // wait for the first frame change rather than a fixed time: under load a software-rendered
    // page can take seconds to draw its next animation frame
    await view.waitForFunction((b) => window.d2kViewer.frame !== b, before, { timeout: 15000 }).catch(() => {});
    const after = await view.evaluate(() => window.d2kViewer.frame);
    await view.locator('#play').click();
    check('play advances the trajectory', after > before, 'frame ' + before + ' to ' + after);
  }
  if (state.state === 'ready' && state.frames > 1) await stripChecks(view, drawn, state.frames);
  if (state.state === 'ready') await poseChecks(view, drawn, canvas);
  check('viewer has no script errors', viewErrors.length === 0, viewErrors.join('; '));
  await fileUrlChecks();
} catch (e) {
  check('browser session', false, String(e && e.stack ? e.stack : e));
} finally {
  await context.close();
  server.close();
  fs.rmSync(profile, { recursive: true, force: true });
  fs.rmSync(posedDir, { recursive: true, force: true });
}

// the strip under the 3D view: torque shares and path error drawn, the saturating joint named,
// the cursor following the slider, a click on the strip picking the frame
async function stripChecks(view, drawn, frames) {
  const strip = view.locator('#strip canvas');
  await drawn(() => view.evaluate(() => window.d2kViewer.setFrame(0)));
  const s0 = await view.evaluate(() => window.d2kViewer.strip && window.d2kViewer.strip.cursor());
  const first = decodePng(await strip.screenshot({ path: shot('viewer-strip-start.png') }));
  check('strip plots curves', colourStats(first).colours >= 8 && colourStats(first).other > 0.02,
    colourStats(first).colours + ' colours, ' + (100 * colourStats(first).other).toFixed(1) + '% drawn');
  const legend = await view.$$eval('#strip-legend div', (ds) => ds.map((d) => ({ text: d.textContent, sat: d.className === 'sat',
    joint: d.dataset.joint, peak: Number(d.dataset.peak) })));
  const joints = await view.evaluate(() => Object.keys(window.d2kViewer.joints()).length);
  const rated = legend.filter((e) => e.joint);
  check('strip has a torque curve per actuated joint and the path error', rated.length === joints &&
    legend.some((e) => /^path error peak/.test(e.text)), rated.length + ' torque curves for ' + joints + ' joints');
  const saturating = rated.filter((e) => e.sat);
  check('strip marks the joint over its rating', saturating.length > 0 && saturating.every((e) => e.peak > 1) &&
    rated.filter((e) => !e.sat).every((e) => e.peak <= 1), saturating.map((e) => e.text).join(', ') || 'none');
  await drawn(() => view.locator('#time').fill(String(frames - 1)));
  const s1 = await view.evaluate(() => window.d2kViewer.strip.cursor());
  const last = decodePng(await strip.screenshot({ path: shot('viewer-strip-end.png') }));
  check('strip cursor follows the slider', s1 > s0 + 100 && changed(first, last) > 0.001,
    'cursor x ' + s0.toFixed(0) + ' to ' + s1.toFixed(0) + ', ' + (100 * changed(first, last)).toFixed(2) + '% changed');
  // a click halfway along the time axis picks a frame near the middle
  const box = await strip.boundingBox();
  const mid = (s0 + s1) / 2;
  await drawn(() => view.mouse.click(box.x + mid, box.y + box.height / 2));
  const picked = await view.evaluate(() => window.d2kViewer.frame);
  check('a click on the strip picks the frame', Math.abs(picked - (frames - 1) / 2) < frames / 20,
    'frame ' + picked + ' of ' + frames);
}

// joint sliders: one per joint; moving one poses the design by hand; Save .l writes the pose
// (d2k check accepts it, d2k view shows it); Save PNG writes the 3D view
async function poseChecks(view, drawn, canvas) {
  const names = await view.$$eval('#joint-sliders input', (is) => is.map((i) => i.dataset.joint));
  const joints = await view.evaluate(() => window.d2kViewer.joints());
  check('a slider per joint', names.length > 0 && names.length === Object.keys(joints).length, names.join(', '));
  if (!names.length) return;
  const before = decodePng(await canvas.screenshot());
  const slider = view.locator('#joint-sliders input').nth(1);
  const [lo, hi] = await slider.evaluate((i) => [Number(i.min), Number(i.max)]);
  const target = lo + 0.8 * (hi - lo);
  await drawn(() => slider.fill(String(target)));
  const posed = await view.evaluate(() => ({ manual: window.d2kViewer.manual, joints: window.d2kViewer.joints() }));
  const after = decodePng(await canvas.screenshot({ path: shot('viewer-posed.png') }));
  await view.screenshot({ path: shot('viewer-posed-page.png') });
  check('a joint slider moves the design', posed.manual && Math.abs(posed.joints[names[1]] - target) < (hi - lo) / 500 &&
    changed(before, after) > 0.002, names[1] + ' = ' + posed.joints[names[1]].toFixed(3) + ', ' +
    (100 * changed(before, after)).toFixed(2) + '% of pixels changed');

  const saved = path.join(args.artifacts, 'viewer-pose.l');
  const [download] = await Promise.all([view.waitForEvent('download'), view.locator('#save-l').click()]);
  await download.saveAs(saved);
  const text = fs.readFileSync(saved, 'utf8');
  const pose = Object.fromEntries([...text.matchAll(/\((\w+) (-?[0-9.e+-]+)\)/g)].filter((mt) => mt[1] in joints)
    .map((mt) => [mt[1], Number(mt[2])]));
  check('Save .l writes the design with its pose', /^\(pose /m.test(text) && names.every((n) => pose[n] === posed.joints[n]),
    Object.keys(pose).length + ' joints in ' + saved);
  if (args.d2k) {
    let out = '';
    try {
      out = execFileSync(args.d2k, ['check', saved], { encoding: 'utf8' });
    } catch (e) {
      out = String(e.stdout) + String(e.stderr);
    }
    check('d2k check accepts the saved pose', out.includes(': ok (') && out.includes('a pose of ' + names.length + ' joints'),
      out.trim());
    execFileSync(args.d2k, ['view', saved, '-o', posedDir], { encoding: 'utf8' });
    const again = await view.context().newPage();
    await again.goto(base + '/posed/index.html', { waitUntil: 'load' });
    await again.waitForFunction(() => document.body.dataset.state !== 'loading', null, { timeout: 120000 });
    const shown = await again.evaluate(() => window.d2kViewer.ready && window.d2kViewer.joints());
    check('d2k view of the saved .l shows its pose', shown && names.every((n) => Math.abs(shown[n] - pose[n]) < 1e-12),
      shown ? names[1] + ' = ' + shown[names[1]] : 'not ready');
    await again.close();
  }

  const [png] = await Promise.all([view.waitForEvent('download'), view.locator('#save-png').click()]);
  const pngFile = path.join(args.artifacts, 'viewer-saved.png');
  await png.saveAs(pngFile);
  const picture = decodePng(fs.readFileSync(pngFile));
  const size = await canvas.evaluate((c) => [c.width, c.height]);
  check('Save PNG writes the 3D view', picture.width === size[0] && picture.height === size[1] &&
    colourStats(picture).colours > 50, picture.width + 'x' + picture.height + ', ' + colourStats(picture).colours + ' colours');
}

// opened from file:// the page cannot run, and says how to serve its folder
async function fileUrlChecks() {
  const page = await context.newPage();
  const dir = path.resolve(args.view);
  await page.goto('file://' + dir + '/index.html', { waitUntil: 'load' });
  const seen = await page.evaluate(() => ({ state: document.body.dataset.state,
    visible: getComputedStyle(document.getElementById('status')).display !== 'none',
    command: (document.getElementById('serve-command') || {}).textContent || '' }));
  await page.screenshot({ path: shot('viewer-file-url.png') });
  check('opened from file:// it says how to serve the folder', seen.state === 'file' && seen.visible &&
    seen.command === "python3 -m http.server -d '" + dir + "' 8000 --bind 127.0.0.1", seen.command);
  await page.close();
}
console.log('screenshots in ' + path.resolve(args.artifacts));
console.log(passed + ' passed, ' + failed + ' failed');
process.exit(failed ? 1 : 0);
