// The radar video of the station page (sensor_layers.js) drawn off the page's main thread: this
// worker owns the overlay's canvas (transferred to it) and, live, the radar's WebSocket
// /ws/radar/ID, so a revolution goes from the socket to the screen while the main thread is
// busy drawing the map. A pushed revolution is its header and its opacities with their runs of
// nothing counted (radar_picture.h): amber at each opacity, put on the canvas in one pass; a
// replay's revolution is a PNG fetched by its URL. After each drawing the main thread gets the header, the opacities (what the
// overlay shows, for its queries) and the times by stage.
//   from the page: {canvas} once; {watch: URL} (null: none); {png: URL, radar} (a replay's)
//   to the page:   {header} as a revolution comes; {drawn: header, opacity, stages}; {closed}
'use strict';

const RECONNECT_MS = 2000;
const FRAME_WAIT_MS = 1000;  // the longest a drawing waits for an animation frame (onScreen)
const AMBER = [255, 200, 40];

let canvas = null;
let context = null;
let socket = null;
let pngAsked = 0;  // a replay's answers to an older question are dropped

// Puts a pushed revolution's pixels on the canvas (size × size; the frame is on the screen at
// this worker's next animation frame) in one pass over its bytes: a byte 1…255 is one pixel's
// opacity, amber; a 0 is followed by n, that many pixels of nothing (radar_picture.h). Returns
// the opacities, for the page's queries.
function drawPacked(packed, size) {
  if (canvas.width !== size || canvas.height !== size) {
    canvas.width = size;
    canvas.height = size;
  }
  const image = context.createImageData(size, size);  // all nothing: only echoes are written
  const rgba = new Uint32Array(image.data.buffer);
  const opacity = new Uint8Array(size * size);
  // Little-endian RGBA: red in the lowest byte.
  const rgb = AMBER[0] | (AMBER[1] << 8) | (AMBER[2] << 16);
  let i = 0;
  for (let k = 0; k < packed.length && i < opacity.length; ++k) {
    const a = packed[k];
    if (a) {
      rgba[i] = (rgb | (a << 24)) >>> 0;
      opacity[i++] = a;
    } else {
      i += packed[++k];
    }
  }
  context.putImageData(image, 0, 0);
  return i === opacity.length ? opacity : null;
}

// When the drawing is on the screen: this worker's next animation frame (its canvas's frame is
// committed with it), or now where workers have none. A page whose frames are held (hidden, or
// a busy headless browser) still gets its report, after FRAME_WAIT_MS at the latest.
function onScreen(done) {
  if (typeof self.requestAnimationFrame !== 'function') return done();
  let called = false;
  const once = () => {
    if (called) return;
    called = true;
    done();
  };
  self.requestAnimationFrame(once);
  setTimeout(once, FRAME_WAIT_MS);
}

function report(header, opacity, stages) {
  onScreen(() => {
    stages.shown = Date.now() - header.completed_unix_ms;
    self.postMessage({ drawn: header, opacity, stages }, [opacity.buffer]);
  });
}

// A pushed revolution: its header, then its pixels.
function showPushed(buffer) {
  const seen = Date.now();
  const headerBytes = new DataView(buffer).getUint32(0, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, headerBytes)));
  self.postMessage({ header });
  const opacity = drawPacked(new Uint8Array(buffer, 4 + headerBytes), header.image_px);
  if (!opacity) return;  // cut short: the next revolution replaces it
  const t0 = header.completed_unix_ms;
  report(header, opacity, { ready: header.ready_unix_ms - t0, seen: seen - t0, drawn: Date.now() - t0 });
}

function watch(url) {
  const s = new WebSocket(url);
  s.binaryType = 'arraybuffer';
  s.onmessage = (m) => { if (s === socket) showPushed(m.data); };
  s.onclose = () => {
    // The run may be over; if not, watch again.
    if (s !== socket) return;
    self.postMessage({ closed: true });
    setTimeout(() => { if (s === socket) socket = watch(url); }, RECONNECT_MS);
  };
  return s;
}

async function showPng(url, header) {
  const asked = ++pngAsked;
  const t0 = Date.now();
  const r = await fetch(url);
  if (asked !== pngAsked) return;
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  const bitmap = await createImageBitmap(await r.blob());
  if (asked !== pngAsked) return;
  const size = bitmap.width;
  if (canvas.width !== size || canvas.height !== size) {
    canvas.width = size;
    canvas.height = size;
  }
  context.clearRect(0, 0, size, size);
  context.drawImage(bitmap, 0, 0);
  const rgba = context.getImageData(0, 0, size, size).data;
  const opacity = new Uint8Array(size * size);
  for (let i = 0; i < opacity.length; ++i) opacity[i] = rgba[4 * i + 3];
  self.postMessage({ header });
  // A replay's revolution completed long ago: its stages count from the request.
  report({ ...header, completed_unix_ms: t0 }, opacity, { seen: Date.now() - t0, drawn: Date.now() - t0 });
}

self.onmessage = (m) => {
  const q = m.data;
  if (q.canvas) {
    canvas = q.canvas;
    context = canvas.getContext('2d');
  }
  if ('watch' in q) {
    const old = socket;
    socket = null;
    if (old) old.close();
    pngAsked += 1;
    if (canvas) canvas.width = canvas.width;  // cleared
    if (q.watch) socket = watch(q.watch);
  }
  // Refused, cut short or not a PNG: never drawn, so the main thread asks again (PNG_RETRY_MS).
  if (q.png) showPng(q.png, q.radar).catch(() => { /* asked again, or the server has gone */ });
};
