// Drives the Actuation panel of one 3D view in headless Chromium (Debian's, WebGL on
// SwiftShader) and reports on stdout as JSON what a test needs to judge it: after each step of
// a plan, the panel's state and readouts (full precision), the drawn stage's pose, the solve
// time; between the first and last step, which canvas pixels changed and whether the key
// did; every URL the page asked for and any page error.
//   [OPEN_OTHERS=N] node actuation-check.mjs PAGE.html MODEL.glb PLAN.json [WIDTH]
// A plan is [{"model": "large", "set": {"leg1": 5, "leg2.chamber1": 3}}, ...]: a key is an
// actuator's name (a chamber's slider) or a TCA's name (its all-chambers slider).
import { readFileSync } from 'node:fs';
import { chromium } from '../../web/node_modules/playwright-core/index.mjs';

const [page, model, planFile, width] = process.argv.slice(2);
const plan = JSON.parse(readFileSync(planFile, 'utf8'));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const result = { requests: [], errors: [], steps: [] };
try {
  const tab = await browser.newPage({ viewport: { width: Number(width || 1200), height: 900 } });
  tab.on('request', (r) => result.requests.push(r.url()));
  tab.on('pageerror', (e) => result.errors.push(String(e)));
  tab.on('console', (m) => { if (m.type() === 'error') result.errors.push(m.text()); });
  await tab.goto('file://' + page);
  // With OPEN_OTHERS=N, N other 3D views are opened first, their panels solving too: a page
  // with several live views.
  const others = await tab.locator(`.viewer3d:not([data-id="${model}"])`).all();
  const opening = others.slice(0, Number(process.env.OPEN_OTHERS || 0));
  for (const other of opening) {
    await other.scrollIntoViewIfNeeded();
    await other.locator('button').first().click();
    await tab.waitForFunction((el) => el.dataset.actuation && el.dataset.actuation !== 'loading', await other.elementHandle(), { timeout: 60000 });
  }
  result.opened = opening.length;
  const sel = `.viewer3d[data-id="${model}"]`;
  const box = tab.locator(sel);
  await box.scrollIntoViewIfNeeded();
  await box.locator('button').first().click();
  await tab.waitForFunction((s) => { const a = document.querySelector(s).dataset.actuation; return a && a !== 'loading'; }, sel, { timeout: 60000 });
  result.initial = await box.getAttribute('data-actuation');
  result.status = await box.locator('.actuation .status').textContent();
  result.sliders = await box.locator('.actuation input[type=range]').evaluateAll((xs) => xs.map((x) => x.dataset.actuator || 'all:' + x.dataset.all));
  result.documentWidth = await tab.evaluate(() => document.documentElement.scrollWidth);
  result.panelWidth = await box.locator('.actuation').evaluate((e) => e.getBoundingClientRect().right).catch(() => null);
  result.viewReady = await box.getAttribute('data-ready');
  if (!plan.length) throw 'done';  // only the panel's first state was asked for
  const pixels = () => box.evaluate((el) => {
    const c = el.querySelector('canvas');
    const copy = document.createElement('canvas');
    copy.width = c.width, copy.height = c.height;
    const g = copy.getContext('2d');
    g.drawImage(c, 0, 0);
    return { width: c.width, height: c.height, data: Array.from(g.getImageData(0, 0, c.width, c.height).data) };
  });
  // The key as the page shows it, the box scrolled to the top of the window each time, so
  // that both shots are taken at one place.
  const key = async () => {
    await box.evaluate((el) => el.scrollIntoView({ block: 'start' }));
    const r = await box.locator('.key').boundingBox();
    return tab.screenshot({ clip: r });
  };
  let first = null, firstKey = null;
  for (const step of plan) {
    const before = Number((await box.getAttribute('data-solves')) || 0);
    await box.evaluate((el, step) => {
      if (step.model) {
        const r = el.querySelector(`.actuation input[value="${step.model}"]`);
        r.checked = true;
        r.dispatchEvent(new Event('change', { bubbles: true }));
      }
      for (const [name, value] of Object.entries(step.set || {})) {
        const input = el.querySelector(`.actuation input[data-actuator="${name}"]`) || el.querySelector(`.actuation input[data-all="${name}"]`);
        if (!input) throw new Error('no slider ' + name);
        input.value = String(value);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }
    }, step);
    await tab.waitForFunction(([s, n]) => Number(document.querySelector(s).dataset.solves || 0) > n && document.querySelector(s).dataset.inputToPaintMs, [sel, before], { timeout: 60000 });
    await tab.waitForTimeout(50);  // the frame after the solve
    const state = await box.evaluate((el) => {
      const read = {};
      for (const dd of el.querySelectorAll('.actuation dd')) read[dd.dataset.key] = dd.dataset.value ? JSON.parse(dd.dataset.value) : null;
      return {
        state: el.querySelector('.actuation .status').dataset.state,
        status: el.querySelector('.actuation .status').textContent,
        readouts: read,
        pose: el.factViewer.stagePose(),
        solveMs: Number(el.dataset.solveMs),
        inputToPaintMs: Number(el.dataset.inputToPaintMs),
        moving: el.factViewer.movingScreenBox(),
        stage: el.factViewer.stageScreenBox(),
      };
    });
    result.steps.push(state);
    if (step.copy) {
      await box.locator('.actuation button.copy').click();
      result.sceneEntry = await box.locator('.actuation textarea').inputValue();
    }
    if (!first) {
      first = await pixels();
      firstKey = await key();
    }
  }
  if (!first) throw new Error('an empty plan');
  const last = await pixels();
  const lastKey = await key();
  result.keyUnchanged = Buffer.compare(firstKey, lastKey) === 0;
  // Changed pixels and their bounding box, in canvas pixels.
  let changed = 0, x0 = Infinity, y0 = Infinity, x1 = -1, y1 = -1;
  for (let i = 0; i < first.data.length; i += 4) {
    const d = Math.abs(first.data[i] - last.data[i]) + Math.abs(first.data[i + 1] - last.data[i + 1]) + Math.abs(first.data[i + 2] - last.data[i + 2]);
    if (d > 30) {
      ++changed;
      const p = i / 4, x = p % first.width, y = Math.floor(p / first.width);
      x0 = Math.min(x0, x), y0 = Math.min(y0, y), x1 = Math.max(x1, x), y1 = Math.max(y1, y);
    }
  }
  result.canvas = { width: first.width, height: first.height, changed, box: changed ? [x0, y0, x1, y1] : null };
} catch (e) {
  if (e !== 'done') result.errors.push(String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));
