// `vwsim view RUN_DIR` of a run with AIS and a radar (docs/web-station.md, "View a finished
// run", "The sensors") in Debian's chromium, headless, driven by puppeteer-core; every request
// that does not go to 127.0.0.1 is blocked.
// - the run: the Chesapeake radar scenario with two AIS shore stations (annapolis receives;
//   kent is a base station, type 4) and an aid to navigation (type 21), written to a folder;
// - at two times of the slider (forward, then back): the page's AIS picture of annapolis holds
//   exactly the targets the station's log has by then, each where libais (python3-ais, on its
//   own: decode_ais_log.py) decodes its last report (1 m), with the age from the log's c:; the
//   base station and the aid are drawn with their own symbols;
// - the radar overlay shows the revolution complete at the slider's time, as counted in the
//   pcap here (the packets before the next video summary), with echoes at the vessels in range
//   and nothing beyond the range; the radar's tracks are drawn;
// - no errors in the page; a screenshot in OUT/.
// usage: node browser_view_sensors.js VWSIM OUT_DIR SOURCE_DIR
'use strict';
const { spawnSync } = require('child_process');
const fs = require('fs');
const path = require('path');
const { makeChecks, metres, serve, launchChromium, offlinePage, waitFor } = require('./browser_session.js');

const [vwsim, out, source] = process.argv.slice(2);
const { check, finish } = makeChecks('browser view sensors');

const KENT_BASE_MMSI = 3669001;
// Its fixed slots (from a hash of the MMSI) put its first type 21 at 9 s: within the short run.
const AID_MMSI = 993669018;
const AID = { lat_deg: 38.975, lon_deg: -76.41 };
const DURATION_S = 40;

function writeScenario(file) {
  const made = spawnSync('/usr/bin/python3', [path.join(__dirname, 'web_sensors_run.py'), source, file, String(DURATION_S)]);
  if (made.status !== 0) throw new Error('cannot write the scenario: ' + made.stderr);
  const s = JSON.parse(fs.readFileSync(file, 'utf8'));
  s.shore_stations.kent = {
    position: { lat_deg: 38.9823, lon_deg: -76.3334 }, antenna_height_m: 25,
    ais: { base_station_mmsi: KENT_BASE_MMSI, output: { udp: false, log_file: 'ais_kent.log' } },
  };
  s.ais = { aids_to_navigation: [{ mmsi: AID_MMSI, name: 'REPLAY TEST BUOY', aid_type: 24, position: AID }] };
  const site = s.radar.sites.find((r) => r.id === 'western_shore');
  site.pcap = 'radar_western_shore.pcap';
  fs.writeFileSync(file, JSON.stringify(s, null, 1));
}

// The log as libais decodes it: the messages with a position, in order.
function decodedLog(file) {
  const r = spawnSync('/usr/bin/python3', [path.join(__dirname, 'decode_ais_log.py'), file], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error('decode_ais_log.py: ' + r.stderr);
  return r.stdout.trim().split('\n').filter((l) => l).map((l) => JSON.parse(l));
}

// Each MMSI's last report received at or before utcS.
function expectedPicture(log, utcS) {
  const last = new Map();
  for (const m of log) if (m.c <= utcS + 1e-6) last.set(m.mmsi, m);
  return last;
}

// The pcap's packets: time stamps and whether each is a CAT240 video summary (classic pcap,
// little-endian, Ethernet/IPv4/UDP as the run writes it).
function pcapPackets(file) {
  const b = fs.readFileSync(file);
  const packets = [];
  let at = 24;
  while (at + 16 <= b.length) {
    const t = b.readUInt32LE(at) + b.readUInt32LE(at + 4) * 1e-6;
    const len = b.readUInt32LE(at + 8);
    const udp = at + 16 + 14 + 20 + 8;
    // CAT 240, LEN, FSPEC (1 or 2 octets: FX), I240/010 (2 octets), I240/000: 1 summary.
    const fspec = b[udp + 3] & 1 ? 2 : 1;
    const summary = b[udp] === 240 && (b[udp + 3] & 0xc0) === 0xc0 && b[udp + 3 + fspec + 2] === 1;
    packets.push({ t, summary });
    at += 16 + len;
  }
  return packets;
}

// The revolution whose last packet (the one before the next summary) went out by utcS.
function completeRevolution(packets, utcS) {
  let k = -1, revolution = -1;
  for (let i = 0; i < packets.length; ++i) {
    if (!packets[i].summary) continue;
    revolution += 1;
    if (revolution > 0 && packets[i - 1].t <= utcS + 1e-6) k = revolution - 1;
  }
  return k;
}

async function checkAt(page, tS, log, packets, label) {
  const shownT = await page.evaluate(async (t) => (await window.vwReplay.seekTime(t)).t_s, tS);
  const state = await page.evaluate(() => window.vwStation.lastState());
  await waitFor(page, (u) => window.vwSensors.aisUtc() === u, state.utc_s, 20000).catch(() => {});
  check(await page.evaluate(() => window.vwSensors.aisUtc()) === state.utc_s,
    `${label}: the AIS picture is of the slider's time (${shownT} s)`);
  const expected = expectedPicture(log, state.utc_s);
  const shown = await page.evaluate(() => window.vwSensors.aisTargets().map((t) => ({
    ...t, p: window.vwSensors.aisPositionOf(t.mmsi), symbol: window.vwSensors.aisSymbolOf(t.mmsi),
  })));
  check(shown.length === expected.size && expected.size > 0,
    `${label}: the page shows the ${expected.size} targets of the log by then (${shown.length})`);
  for (const t of shown) {
    const m = expected.get(t.mmsi);
    check(m && t.p && metres(m.lat_deg, m.lon_deg, t.p[1], t.p[0]) < 1,
      `${label}: ${t.mmsi} drawn within 1 m of its last report in the log`);
    check(m && Math.abs(t.age_s - (state.utc_s - m.c)) < 1e-6,
      `${label}: ${t.mmsi}'s age ${t.age_s} s is since its report at c:${m && m.c}`);
    const kind = m && m.type === 4 ? 'base_station' : m && m.type === 21 ? 'aid' : 'vessel';
    check(t.symbol && t.symbol.kind === kind, `${label}: ${t.mmsi} drawn as ${kind} (${JSON.stringify(t.symbol)})`);
  }
  return { state, shown };
}

async function main() {
  fs.rmSync(out, { recursive: true, force: true });
  fs.mkdirSync(out, { recursive: true });
  const scenario = path.join(out, 'sensors.json');
  writeScenario(scenario);
  const runDir = path.join(out, 'run');
  const made = spawnSync(vwsim, ['run', scenario, '--quiet', '--out', runDir], { encoding: 'utf8' });
  if (made.status !== 0) throw new Error(`the run to view: ${made.stderr}`);
  const log = decodedLog(path.join(runDir, 'ais_annapolis.log'));
  check(log.some((m) => m.type === 4 && m.mmsi === KENT_BASE_MMSI), 'the log has kent\'s base station reports');
  check(log.some((m) => m.type === 21 && m.mmsi === AID_MMSI), 'the log has the aid\'s reports');
  const pcap = fs.readdirSync(runDir).find((f) => f.endsWith('.pcap') && !f.startsWith('plots_'));
  check(pcap, `the run wrote a CAT240 pcap (${fs.readdirSync(runDir).join(', ')})`);
  const packets = pcapPackets(path.join(runDir, pcap));

  const served = serve(vwsim, ['view', runDir, '--web', '0'], /read-only at (\S+)/, 60);
  const base = await served.url;
  const browser = await launchChromium();
  try {
    // The first revolution's PNG is refused: the overlay must still come (asked again).
    const { page, blocked, errors, refused } = await offlinePage(browser, /status of 503/, /video\.png/);
    await page.goto(base, { waitUntil: 'load' });
    await waitFor(page, () => window.vwStation && window.vwStation.ready && window.vwSensors &&
      window.vwSensors.ready).catch((e) => {
      throw new Error(`the replay page is not ready: ${e.message}; ${errors.join(' | ')}; ${served.stderr()}`);
    });
    check(await page.evaluate(() => window.vwSensors.aisStation()) === 'annapolis',
      'the first AIS station is chosen');
    await page.evaluate(() => window.vwSensors.chooseAisStation('annapolis'));
    check(await page.evaluate(() => window.vwSensors.radarId()) === 'western_shore',
      'the radar with video is chosen');

    // Late in the run, then back to early: the picture starts again from the log.
    const late = await checkAt(page, 33, log, packets, 'at 33 s');
    const kinds = new Set(late.shown.map((t) => t.symbol && t.symbol.kind));
    check(kinds.has('base_station') && kinds.has('aid') && kinds.has('vessel'),
      `a base station, an aid and vessels are shown (${[...kinds].join(', ')})`);
    const aid = late.shown.find((t) => t.mmsi === AID_MMSI);
    check(aid && aid.name === 'REPLAY TEST BUOY', `the aid's name from its type 21 (${aid && aid.name})`);

    // The radar: the revolution complete at the slider's time, drawn.
    const expectedRevolution = completeRevolution(packets, late.state.utc_s);
    check(expectedRevolution >= 3, `revolutions complete by 33 s in the pcap: ${expectedRevolution + 1}`);
    const radar = await (await fetch(`${base}api/radar/western_shore?t_s=${late.state.t_s}`)).json();
    check(radar.revolution === expectedRevolution,
      `the API's revolution at ${late.state.t_s} s is the pcap's (${radar.revolution} vs ${expectedRevolution})`);
    await page.evaluate((rd) => window.vwSensors.fitRadar(rd), radar);
    await waitFor(page, (k) => window.vwSensors.shownRevolution() === k, expectedRevolution, 30000).catch(() => {});
    const shown = await page.evaluate(() => window.vwSensors.shownRevolution());
    check(shown === expectedRevolution,
      `the overlay shows revolution ${expectedRevolution} (shows ${shown}; refused: ${refused.join(', ')})`);
    check(refused.length === 1, `a revolution's PNG was refused once (${refused.join(', ')})`);
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => resolve())));
    const seen = await page.evaluate(() => window.vwStation.lastState().vessels.map((v) => ({
      id: v.id, lat: v.lat_deg, lon: v.lon_deg, alpha: window.vwSensors.videoNear(v.lon_deg, v.lat_deg, 3),
    })));
    const inRange = seen.filter((v) => {
      const d = metres(radar.lat_deg, radar.lon_deg, v.lat, v.lon);
      return d < 0.9 * radar.max_range_m && d > 500;
    });
    check(inRange.length > 0, 'vessels within the radar\'s range');
    for (const v of inRange) check(v.alpha >= 128, `echo at ${v.id} (alpha ${v.alpha})`);
    const beyond = await page.evaluate((rd) => {
      const east = rd.lon_deg + 1.05 * rd.max_range_m / (111320 * Math.cos(rd.lat_deg * Math.PI / 180));
      return window.vwSensors.videoNear(east, rd.lat_deg, 2);
    }, radar);
    check(beyond === 0, `no video beyond the range (alpha ${beyond})`);
    await waitFor(page, () => window.vwSensors.trackCount() > 0, null, 10000).catch(() => {});
    check(await page.evaluate(() => window.vwSensors.trackCount()) > 0, 'the radar\'s tracks are drawn');
    await page.screenshot({ path: path.join(out, 'view-sensors.png') });

    const early = await checkAt(page, 12, log, packets, 'back at 12 s');
    const earlyRevolution = completeRevolution(packets, early.state.utc_s);
    await waitFor(page, (k) => window.vwSensors.shownRevolution() === k, earlyRevolution, 30000).catch(() => {});
    check(await page.evaluate(() => window.vwSensors.shownRevolution()) === earlyRevolution,
      `back at 12 s the overlay shows revolution ${earlyRevolution}`);

    check(blocked.length === 0, `no request left the machine: ${blocked.join(', ')}`);
    check(errors.length === 0, `no errors in the page: ${errors.join(' | ')}`);
  } finally {
    await browser.close();
    served.run.kill('SIGTERM');
  }
}

main().then(finish, (e) => { console.log('FAIL:', e); process.exit(1); });
