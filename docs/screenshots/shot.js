// How docs/screenshots/*.png were made: Rerun's web viewer (rerun-sdk 0.41's own, served by
// `.venv/bin/rerun --serve-web <recording.rrd>`) in headless Chromium (Debian's chromium, its
// SwiftShader software WebGL), driven by playwright-core 1.64.1 (npm), screenshot at 1600x1000.
//   node shot.js <out.png> <time>   (types <time> into the time panel's field; the viewer moves its
//   cursor near there: the time it shows is in the picture)
const { chromium } = require('playwright-core');
(async () => {
  const out = process.argv[2], t = process.argv[3] || '0.9';
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: [
    '--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
  const page = await browser.newPage({ viewport: { width: 1600, height: 1000 } });
  await page.goto('http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9876%2Fproxy');
  await page.waitForTimeout(20000);
  await page.mouse.dblclick(390, 864);  // the time field beside the timeline's name
  await page.keyboard.press('Control+A');
  await page.keyboard.type(t);
  await page.keyboard.press('Enter');
  await page.mouse.move(1590, 990);  // away from the 3D view: no hover tooltip
  await page.waitForTimeout(6000);
  await page.screenshot({ path: out });
  await browser.close();
})();
