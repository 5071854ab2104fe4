// `vwsim view RUN_DIR` in a real browser (docs/web-station.md, "View a finished run"): Debian's
// chromium, headless, driven by puppeteer-core; every request that does not go to 127.0.0.1 is
// blocked and counted.
// - a short run of the default scenario (not paced), then vwsim view of its folder;
// - the page is a read-only replay: one vessel feature per vessel of truth.csv at the first
//   logged time, each within 1 m of its row;
// - the time slider moved with the keyboard, as a user would: the page shows the logged time the
//   slider points at, the vessels move, each drawn within 1 m of truth.csv at that time;
// - no errors in the page; a screenshot in OUT/.
// usage: node browser_view.js VWSIM OUT_DIR SCENARIO
'use strict';
const { spawnSync } = require('child_process');
const fs = require('fs');
const path = require('path');
const { makeChecks, metres, serve, launchChromium, offlinePage } = require('./browser_session.js');

const [vwsim, out, scenario] = process.argv.slice(2);
const { check, finish } = makeChecks('browser view');

function truthByTime(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const head = lines[0].split(',');
  const byT = new Map();
  for (const line of lines.slice(1)) {
    const r = Object.fromEntries(head.map((h, i) => [h, line.split(',')[i]]));
    const t = Number(r.t_s);
    if (!byT.has(t)) byT.set(t, new Map());
    byT.get(t).set(r.id, r);
  }
  return byT;
}

async function drawnAgainstTruth(page, truth, label) {
  const drawn = await page.evaluate(() => {
    const s = window.vwStation.lastState();
    return {
      t_s: s.t_s,
      count: window.vwStation.vesselFeatureCount(),
      features: s.vessels.map((v) => ({ id: v.id, p: window.vwStation.positionOf(v.id) })),
    };
  });
  const rows = truth.get(drawn.t_s);
  check(rows && drawn.count === rows.size, `${label}: one feature per vessel of truth.csv at t=${drawn.t_s} (${drawn.count} vs ${rows && rows.size})`);
  for (const f of drawn.features) {
    const r = rows && rows.get(f.id);
    check(r && f.p && metres(Number(r.lat_deg), Number(r.lon_deg), f.p[1], f.p[0]) < 1,
      `${label}: ${f.id} drawn within 1 m of truth.csv at t=${drawn.t_s}`);
  }
  return drawn;
}

async function main() {
  fs.rmSync(out, { recursive: true, force: true });
  fs.mkdirSync(out, { recursive: true });
  const runDir = path.join(out, 'run');
  const made = spawnSync(vwsim, ['run', scenario, '--duration', '300', '--quiet', '--out', runDir]);
  check(made.status === 0, `the run to view: ${made.stderr}`);
  const served = serve(vwsim, ['view', runDir, '--web', '0'], /read-only at (\S+)/, 60);
  const view = served.run;
  const base = await served.url;
  const truth = truthByTime(path.join(runDir, 'truth.csv'));
  const browser = await launchChromium();
  try {
    const { page, blocked, errors } = await offlinePage(browser);
    await page.goto(base, { waitUntil: 'load' });  // the printed URL ends in /
    await page.waitForFunction(() => window.vwStation && window.vwStation.ready &&
      window.vwStation.lastState(), { timeout: 60000, polling: 100 }).catch((e) => {
      throw new Error(`the replay page is not ready: ${e.message}; page errors: ${errors.join(' | ')}; ${
        served.stderr()}`);
    });
    check(await page.$eval('#mode', (e) => e.textContent) === 'read-only replay', 'the page says read-only replay');
    check(await page.$('#instructor-panel') === null && await page.$eval('#helm-panel', (e) => e.hidden),
      'no instructor or helm panel in a replay');
    const first = await drawnAgainstTruth(page, truth, 'at the start');

    // The slider, moved with the keyboard.
    const steps = 60;
    await page.focus('#replay-slider');
    for (let i = 0; i < steps; ++i) await page.keyboard.press('ArrowRight');
    const times = await page.evaluate(() => window.vwReplay.times());
    await page.waitForFunction((t) => window.vwStation.lastState().t_s === t,
      { timeout: 20000, polling: 100 }, times[steps]).catch(() => {});
    const moved = await drawnAgainstTruth(page, truth, 'after the slider');
    check(moved.t_s === times[steps], `the slider's time is shown: t=${moved.t_s}, expected ${times[steps]}`);
    check(await page.$eval('#replay-time', (e) => e.textContent) === `${times[steps].toFixed(1)} s`,
      'the header shows the slider\'s time');
    const displaced = moved.features.filter((f) => {
      const before = first.features.find((g) => g.id === f.id);
      return before && metres(before.p[1], before.p[0], f.p[1], f.p[0]) > 5;
    });
    check(displaced.length > 0, `the vessels moved with the slider (${displaced.length} by more than 5 m)`);
    await page.evaluate(() => window.vwStation.fit());
    await page.screenshot({ path: path.join(out, 'view.png') });
    check(blocked.length === 0, `no request left the machine: ${blocked.join(', ')}`);
    check(errors.length === 0, `no errors in the page: ${errors.join(' | ')}`);
  } finally {
    await browser.close();
    view.kill('SIGTERM');
  }
}

main().then(finish, (e) => { console.log('FAIL:', e); process.exit(1); });
