// The web station's page in headless chromium (docs/web-station.md, "Benchmark"):
// 1. frames per second with 1,000 vessels updated at 1 Hz (requestAnimationFrame callbacks in
//    5 s), still and while the view pans every frame (the map redrawn at every frame), side by
//    side with 10 vessels as the baseline; the fleet comes from `vw_web_bench serve`;
// 2. the time from a radar revolution's end (the server's clock) to its drawing on the screen,
//    on `vwsim run` of the Chesapeake radar scenario at real time (tests/web/web_sensors_run.py).
// usage: NODE_PATH=build/web/npm/node_modules node web_page_bench.js VW_WEB_BENCH VWSIM SOURCE_DIR
'use strict';
const { spawnSync } = require('child_process');
const os = require('os');
const path = require('path');
const { serve, launchChromium } = require('../web/browser_session.js');

const [webBench, vwsim, source] = process.argv.slice(2);

async function framesIn(page, ms, pan) {
  return page.evaluate((duration, panning) => new Promise((done) => {
    const view = window.vwStation && map.getView();
    const c0 = view.getCenter();
    let frames = 0;
    const t0 = performance.now();
    const tick = (now) => {
      frames += 1;
      if (panning) view.setCenter([c0[0] + 2000 * Math.sin((now - t0) / 500), c0[1]]);
      if (now - t0 < duration) requestAnimationFrame(tick);
      else { view.setCenter(c0); done(frames * 1000 / (now - t0)); }
    };
    requestAnimationFrame(tick);
  }), ms, pan);
}

async function fleetFps(vessels) {
  const s = serve(webBench, ['serve', String(vessels), '1', '60'], /web station at (\S+)/);
  const url = await s.url;
  const browser = await launchChromium();
  try {
    const page = await browser.newPage();
    await page.goto(url.split('/?')[0] + '/', { waitUntil: 'load' });
    await page.waitForFunction((n) => window.vwStation && window.vwStation.ready &&
      window.vwStation.vesselFeatureCount() === n, { timeout: 60000 }, vessels);
    await page.evaluate((n) => window.vwStation.centreOn(`v${100000 + Math.floor(n / 2)}`, 20), vessels);
    const still = await framesIn(page, 5000, false);
    const panning = await framesIn(page, 5000, true);
    return { still, panning };
  } finally {
    await browser.close();
    s.run.kill();
  }
}

async function radarLatency() {
  const scenario = path.join(os.tmpdir(), `vw_web_page_bench_${process.pid}.json`);
  spawnSync('/usr/bin/python3', [path.join(source, 'tests/web/web_sensors_run.py'), source, scenario, '90']);
  const out = path.join(os.tmpdir(), `vw_web_page_bench_${process.pid}`);
  const s = serve(vwsim, ['run', scenario, '--web', '0', '--real-time', '1', '--out', out, '--quiet'],
    /web station at (\S+)/);
  const url = await s.url;
  const browser = await launchChromium();
  try {
    const page = await browser.newPage();
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.vwSensors && window.vwSensors.ready, { timeout: 60000 });
    await new Promise((r) => setTimeout(r, 40000));
    const stages = await page.evaluate(() => window.vwSensors.latencyStagesMs());
    const median = (k) => percentile(stages.map((x) => x[k]), 0.5);
    if (stages.length) {
      console.log(`  by stage (median ms after the revolution's end): seen by the poll ${median('seen')}, ` +
        `PNG loaded ${median('loaded')}, drawn ${median('shown')}`);
    }
    return await page.evaluate(() => window.vwSensors.latenciesMs());
  } finally {
    await browser.close();
    s.run.kill();
  }
}

const percentile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};

async function main() {
  console.log('page frames per second (requestAnimationFrame, headless chromium, no GPU)');
  console.log('vessels   still   panning');
  for (const n of [10, 1000]) {
    const f = await fleetFps(n);
    console.log(`${String(n).padStart(7)} ${f.still.toFixed(1).padStart(7)} ${f.panning.toFixed(1).padStart(9)}`);
  }
  const lat = await radarLatency();
  if (lat.length) {
    console.log(`radar revolution end -> on screen: ${lat.length} revolutions, median ${percentile(lat, 0.5)} ms, ` +
      `95 % ${percentile(lat, 0.95)} ms, max ${Math.max(...lat)} ms`);
  } else {
    console.log('radar revolution end -> on screen: no revolution shown');
  }
}

main().catch((e) => { console.error(e); process.exit(1); });
