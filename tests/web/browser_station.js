// The web station in a real browser (docs/web-station.md): Debian's chromium, headless, driven by
// puppeteer-core, on `vwsim run SCENARIO --web 0`. Every request that does not go to the
// station on 127.0.0.1 is blocked and counted: the page must work with no network.
// - the page draws the chart and the net, and one vessel feature for every vessel of its state,
//   each where the state puts it (within 1 m), and the state at that t is the truth's (1 m);
// - a click on a vessel selects it; "Take the helm" and a rudder order from the panel change its
//   control and its rudder in the run; "Hand back" returns it to the pilot;
// - without the token the page is read-only (no helm panel, no instructor panel);
// - a wind change sent from the instructor panel is queued and shown applied;
// - screenshots are written to OUT/.
// usage: node browser_station.js VWSIM OUT_DIR SCENARIO [MIN_CHART_FEATURES]
'use strict';
const fs = require('fs');
const path = require('path');
const { makeChecks, metres, serve, launchChromium, offlinePage, waitFor } = require('./browser_session.js');

const [vwsim, out, scenario, minChartArg] = process.argv.slice(2);
const minChart = Number(minChartArg || 0);
const { check, finish } = makeChecks('browser station');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function startRun() {
  fs.rmSync(out, { recursive: true, force: true });
  fs.mkdirSync(out, { recursive: true });
  return serve(vwsim, ['run', scenario, '--web', '0', '--real-time', '4', '--duration', '900',
    '--out', path.join(out, 'run')], /web station at (\S+)/);
}

function truthAt(file, t) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const head = lines[0].split(',');
  const rows = new Map();
  for (const line of lines.slice(1)) {
    const f = line.split(',');
    if (Math.abs(Number(f[0]) - t) > 1e-6) continue;
    const r = Object.fromEntries(head.map((h, i) => [h, f[i]]));
    rows.set(r.id, r);
  }
  return rows;
}

async function main() {
  const r = startRun();
  const url = await r.url;
  const base = url.split('/?')[0];
  const browser = await launchChromium();
  const posts = [];
  try {
    // The refused order (HTTP 400) is expected; any other error is the page's.
    const { page, blocked, errors: consoleErrors, serverEnding } = await offlinePage(browser, /status of 400/);
    page.on('response', (a) => {
      if (a.request().method() === 'POST') posts.push(`${a.url()} ${a.status()}`);
    });

    // Read-only without the token.
    await page.goto(base + '/', { waitUntil: 'load' });
    await waitFor(page, () => window.vwStation && window.vwStation.ready);
    check(await page.$eval('#mode', (e) => e.textContent) === 'read-only', 'without the token: read-only');
    check(await page.$('#instructor-panel') === null, 'without the token: no instructor panel');

    await page.goto(url, { waitUntil: 'load' });
    await waitFor(page, () => window.vwStation && window.vwStation.ready &&
      window.vwStation.vesselFeatureCount() > 0 && window.vwStation.lastState().t_s >= 5);
    check(await page.$eval('#mode', (e) => e.textContent) === 'instructor', 'with the token: instructor');
    const counts = await page.evaluate(() => ({
      chart: window.vwStation.chartFeatureCount(), net: window.vwStation.netFeatureCount(),
    }));
    check(counts.net > 0, `the SUMO net is drawn: ${counts.net} lanes`);
    check(counts.chart >= minChart, `the chart is drawn: ${counts.chart} features (at least ${minChart})`);

    // The page's own features against its state, and the API's state at the same t.
    const drawn = await page.evaluate(() => {
      const s = window.vwStation.lastState();
      return {
        t_s: s.t_s,
        state: s.vessels,
        features: s.vessels.map((v) => {
          const p = window.vwStation.positionOf(v.id);
          return { id: v.id, lon: p && p[0], lat: p && p[1] };
        }),
        count: window.vwStation.vesselFeatureCount(),
      };
    });
    check(drawn.count === drawn.state.length, `one feature per vessel: ${drawn.count} vs ${drawn.state.length}`);
    drawn.features.forEach((f, i) => {
      const v = drawn.state[i];
      check(f.lat !== undefined && metres(v.lat_deg, v.lon_deg, f.lat, f.lon) < 1,
        `${v.id} drawn where the state says (${JSON.stringify(f)} vs ${v.lat_deg},${v.lon_deg})`);
    });
    await page.screenshot({ path: path.join(out, 'overview.png') });

    // Click a vessel as a user would: centre on it, zoomed in to see its hull.
    const vid = drawn.state.find((v) => v.control === 'pilot').id;
    await page.evaluate((id) => window.vwStation.centreOn(id, 1.5), vid);
    const pixel = await page.evaluate((id) => window.vwStation.pixelOf(id), vid);
    const box = await (await page.$('#map')).boundingBox();
    await page.mouse.click(box.x + pixel[0], box.y + pixel[1]);
    await waitFor(page, (id) => window.vwStation.selectedId() === id, vid, 10000);
    check(await page.$eval('#helm-panel', (e) => !e.hidden), 'the helm panel shows for the selected vessel');

    // Take the helm from the panel, then a rudder order.
    await page.click('#take-helm');
    await waitFor(page, (id) => {
      const v = window.vwStation.lastState().vessels.find((x) => x.id === id);
      return v && v.control === 'external';
    }, vid, 30000).catch(async (e) => {
      await page.screenshot({ path: path.join(out, 'failed-take-over.png') });
      throw new Error(`${vid} not taken over (posts: ${posts.join(', ')}): panel says '${
        await page.$eval('#helm-message', (m) => m.textContent)}' (${e.message})`);
    });
    await page.$eval('#rudder-deg', (e) => { e.value = '15'; });
    await page.click('#send-rudder');
    const turning = await waitFor(page, (id) => {
      const v = window.vwStation.lastState().vessels.find((x) => x.id === id);
      return v && v.rudder_deg > 14.9 && v.rot_degps > 0 && v;
    }, vid, 60000).then((h) => h.jsonValue()).catch(() => null);
    check(turning !== null, `${vid}: rudder 15 deg to starboard, turning to starboard`);
    // An order out of range: the panel shows the run's refusal.
    await page.$eval('#rudder-deg', (e) => { e.value = '99'; });
    await page.click('#send-rudder');
    await waitFor(page, () => /rejected: must be a number from/.test(
      document.getElementById('helm-message').textContent), null, 10000).catch(() => {});
    check(/vw\.rudder_deg=99 rejected: must be a number from/.test(
      await page.$eval('#helm-message', (e) => e.textContent)), 'the refusal is shown on the panel');
    await page.screenshot({ path: path.join(out, 'helm.png') });
    await page.evaluate(() => window.vwStation.fit());
    await sleep(500);
    await page.screenshot({ path: path.join(out, 'web-station.png') });

    // Pause: the picture's time stands still; resume: it goes on.
    await page.click('#pause');
    await waitFor(page, () => window.vwStation.lastState().paused, null, 10000);
    const pausedAt = await page.evaluate(() => window.vwStation.lastState().t_s);
    await sleep(1500);
    check(await page.evaluate(() => window.vwStation.lastState().t_s) === pausedAt,
      `paused at t=${pausedAt}: the time stands still`);
    await page.click('#resume');
    await waitFor(page, (t) => window.vwStation.lastState().t_s > t + 1, pausedAt, 10000)
      .catch(() => check(false, 'resumed: the time goes on'));

    // An event from the instructor panel: the wind template, sent as it is.
    await page.select('#event-kind', 'wind');
    await page.click('#send-event');
    await waitFor(page, () => /queued as \/events\/0/.test(
      document.getElementById('event-message').textContent), null, 10000)
      .catch(() => check(false, 'the wind change from the panel is queued as /events/0'));
    await waitFor(page, () => [...document.querySelectorAll('#instructor-log li')]
      .some((li) => /\/events\/0 .*applied/.test(li.textContent)), null, 10000)
      .catch(() => check(false, 'the panel shows the wind change applied'));

    await page.click('#hand-back');
    await waitFor(page, (id) => {
      const v = window.vwStation.lastState().vessels.find((x) => x.id === id);
      return v && v.control === 'pilot';
    }, vid, 30000).catch(() => check(false, `${vid} back under its pilot`));

    // The rest of the run as fast as it goes.
    serverEnding();
    await page.select('#factor', '1000');
    const code = await r.ended;
    check(code === 0, `vwsim ends normally (exit ${code}): ${r.stderr().slice(-1500)}`);
    const truth = truthAt(path.join(out, 'run', 'truth.csv'), drawn.t_s);
    drawn.features.forEach((f) => {
      const row = truth.get(f.id);
      check(row && metres(Number(row.lat_deg), Number(row.lon_deg), f.lat, f.lon) < 1,
        `t=${drawn.t_s} ${f.id}: drawn within 1 m of truth.csv`);
    });
    check(blocked.length === 0, `no request left the machine: ${blocked.join(', ')}`);
    check(consoleErrors.length === 0, `no errors in the page: ${consoleErrors.join(' | ')}`);
  } finally {
    await browser.close();
    if (r.run.exitCode === null) r.run.kill();
  }
}

main().then(finish, (e) => { console.log('FAIL:', e); process.exit(1); });
