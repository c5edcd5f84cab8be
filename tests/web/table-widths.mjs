// Opens a gallery page in headless Chromium at a laptop's width and reports on stdout, as
// JSON, how wide each analysis table is against the room it has: a table wider than its box
// needs a scroller, and its right-hand columns are hidden until one scrolls.
//   node table-widths.mjs PAGE.html [WIDTH]
import { chromium } from '../../web/node_modules/playwright-core/index.mjs';

const [page, width = '1366'] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox'] });
const result = { errors: [], tables: [] };
try {
  const tab = await browser.newPage({ viewport: { width: Number(width), height: 900 } });
  tab.on('pageerror', (e) => result.errors.push(String(e)));
  await tab.goto('file://' + page);
  Object.assign(result, await tab.evaluate(() => ({
    viewport: window.innerWidth,
    document: document.documentElement.scrollWidth,
    tables: [...document.querySelectorAll('div.table')].map((box) => ({
      heading: box.previousElementSibling ? box.previousElementSibling.textContent : '',
      room: box.clientWidth,
      width: box.querySelector('table').scrollWidth,
      columns: [...box.querySelectorAll('tr:first-child th')].map((th) => th.textContent),
    })),
  })));
} catch (e) {
  result.errors.push(String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));
