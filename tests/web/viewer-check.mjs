// Opens a gallery page in headless Chromium (Debian's, WebGL on SwiftShader), opens the 3D
// viewer of each figure named, and reports on stdout as JSON what a test needs to judge
// them: the colours on each canvas, how much of it an orbit by mouse and a family switch
// change, any page errors, and every URL the page asked for.
//   node viewer-check.mjs PAGE.html MODEL.glb...
import { chromium } from '../../web/node_modules/playwright-core/index.mjs';

const [page, ...models] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const result = { requests: [], errors: [], viewers: {} };
try {
  const tab = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  tab.on('request', (r) => result.requests.push(r.url()));
  tab.on('pageerror', (e) => result.errors.push(String(e)));
  tab.on('console', (m) => { if (m.type() === 'error') result.errors.push(m.text()); });
  await tab.goto('file://' + page);
  for (const model of models) result.viewers[model] = await check(tab, model);
} catch (e) {
  result.errors.push(String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));

async function check(tab, model) {
  const result = {};
  const box = tab.locator(`.viewer3d[data-id="${model}"]`);
  await box.scrollIntoViewIfNeeded();
  await box.locator('button').click();
  await tab.waitForFunction((id) => document.querySelector(`.viewer3d[data-id="${id}"]`).dataset.ready, model, { timeout: 60000 });
  result.ready = await box.getAttribute('data-ready');
  // Pixels of the canvas, classed by colour (8-bit sRGB as drawn).
  const census = () => box.evaluate((el) => {
    const c = el.querySelector('canvas');
    const copy = document.createElement('canvas');
    copy.width = c.width, copy.height = c.height;
    const g = copy.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    const n = { pixels: c.width * c.height, drawn: 0, red: 0, blue: 0, green: 0, grey: 0, purple: 0 };
    let hash = [];
    for (let i = 0; i < px.length; i += 4) {
      const r = px[i], gr = px[i + 1], b = px[i + 2];
      if (r < 245 || gr < 245 || b < 245) n.drawn++;
      if (r > gr + 70 && r > b + 70) n.red++;
      else if (b > r + 60 && b > gr + 25) n.blue++;
      else if (gr > r + 40 && gr > b - 10) n.green++;
      else if (r > gr + 45 && b > gr + 20) n.purple++;  // reddish purple: the third motion's colour
      else if (Math.abs(r - gr) < 12 && Math.abs(gr - b) < 12 && r < 235) n.grey++;
      hash.push(r, gr, b);
    }
    return { n, pixels: hash };
  });
  if (process.env.SHOT) await box.screenshot({ path: process.env.SHOT });  // for a person to look at
  const before = await census();
  result.before = before.n;
  // A scripted orbit: drag across the canvas with the left button.
  await box.locator('canvas').scrollIntoViewIfNeeded();
  const area = await box.locator('canvas').boundingBox();
  await tab.mouse.move(area.x + area.width / 2, area.y + area.height / 2);
  await tab.mouse.down();
  await tab.mouse.move(area.x + area.width / 2 + 160, area.y + area.height / 2 + 20, { steps: 8 });
  await tab.mouse.up();
  const after = await census();
  result.after = after.n;
  const changed = (a, b) => {
    let k = 0;
    for (let i = 0; i < a.length; i += 3) if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) k++;
    return k / (a.length / 3);
  };
  result.orbitChanged = changed(before.pixels, after.pixels);
  result.families = await box.locator('.families input').evaluateAll((ticks) => ticks.map((t) => t.dataset.family));
  await box.locator('.families input[data-family="mechanism"]').uncheck();
  const hidden = await census();
  result.withoutMechanism = hidden.n;
  result.toggleChanged = changed(after.pixels, hidden.pixels);
  return result;
}
