// What the web station's browser tests and its page benchmark share, written once: the list of
// failed checks, distances on the sphere, a vwsim (or bench) process that serves the station and
// prints its URL, Debian's chromium driven by puppeteer-core, and a page that may reach only
// 127.0.0.1 (every other request is blocked and listed: the page must work with no network).
'use strict';
const { spawn } = require('child_process');
const path = require('path');
const puppeteer = require('puppeteer-core');

// check(ok, message) records and prints a failed check; finish() ends the test with them.
function makeChecks(label) {
  const failures = [];
  const check = (ok, message) => {
    if (!ok) { failures.push(message); console.log('FAIL:', message); }
  };
  const finish = () => {
    console.log(failures.length ? `${failures.length} failed checks` : `${label}: all checks passed`);
    process.exit(failures.length ? 1 : 0);
  };
  return { failures, check, finish };
}

// Distance in metres between two (lat, lon) in degrees, on the sphere (fine at 1 m).
function metres(lat1, lon1, lat2, lon2) {
  const R = 6371008.8, k = Math.PI / 180;
  const dn = (lat2 - lat1) * k * R, de = (lon2 - lon1) * k * R * Math.cos(lat1 * k);
  return Math.hypot(dn, de);
}

// PROGRAM ARGS…, and the first match of urlPattern's group 1 on its output: the URL it serves.
function serve(program, args, urlPattern, timeoutS = 120) {
  const run = spawn(program, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  const name = `${path.basename(program)} ${args[0]}`;
  let stderr = '';
  const url = new Promise((resolve, reject) => {
    const look = (d) => {
      stderr += d;
      const m = urlPattern.exec(stderr);
      if (m) resolve(m[1]);
    };
    run.stdout.on('data', look);
    run.stderr.on('data', look);
    run.on('exit', (code) => reject(new Error(`${name} ended (${code}) before serving:\n${stderr}`)));
    setTimeout(() => reject(new Error(`no URL from ${name} in ${timeoutS} s:\n${stderr}`)), timeoutS * 1000);
  });
  const ended = new Promise((resolve) => run.on('exit', (code) => resolve(code)));
  return { run, url, ended, stderr: () => stderr };
}

function launchChromium() {
  return puppeteer.launch({
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: [...(process.getuid && process.getuid() === 0 ? ['--no-sandbox'] : []),
      '--disable-gpu', '--window-size=1400,900'],
    defaultViewport: { width: 1400, height: 900 },
  });
}

// A new page of browser that reaches only 127.0.0.1 (and data:/blob: URLs): `blocked` lists the
// requests it refused, `errors` the page's errors and console errors that expectedError (a
// RegExp, optional) does not match. Once serverEnding() is called (the run is let go to its end),
// the refused connections of the page's polls after the server has gone are no errors.
// `refuseOnce`: the first request whose URL matches it is answered 503 (a server too busy), as
// `refused` records; the page must ask again.
async function offlinePage(browser, expectedError, refuseOnce) {
  const page = await browser.newPage();
  const blocked = [];
  const errors = [];
  const refused = [];
  let ending = false;
  const serverEnding = () => { ending = true; };
  await page.setRequestInterception(true);
  page.on('request', (q) => {
    const u = new URL(q.url());
    if (refuseOnce && refuseOnce.test(q.url()) && refused.length === 0) {
      refused.push(q.url());
      return q.respond({ status: 503, contentType: 'text/plain', body: 'busy' });
    }
    if ((u.protocol === 'http:' || u.protocol === 'ws:') && u.hostname === '127.0.0.1') return q.continue();
    if (u.protocol === 'data:' || u.protocol === 'blob:') return q.continue();
    blocked.push(q.url());
    return q.abort();
  });
  page.on('console', (m) => {
    if (m.type() !== 'error' || (expectedError && expectedError.test(m.text()))) return;
    if (ending && /ERR_CONNECTION_REFUSED/.test(m.text())) return;
    errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  return { page, blocked, errors, refused, serverEnding };
}

const waitFor = (page, fn, arg, timeoutMs = 60000) =>
  page.waitForFunction(fn, { timeout: timeoutMs, polling: 100 }, arg);

module.exports = { makeChecks, metres, serve, launchChromium, offlinePage, waitFor };
