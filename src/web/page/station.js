// The live station page: the chart and the SUMO net from /api/chart and /api/net, the vessels
// of the truth from the WebSocket /ws (every step's picture; /api/state polled if the socket
// fails), and the instructor's helm orders to POST /api/vessels/{id}/helm with the run's token.
// OpenLayers' full build (ol.js, from npm, served by vwsim) provides the global `ol`.
'use strict';

const token = new URLSearchParams(location.search).get('token') || '';
const TRAIL_POINTS = 120;          // per vessel
const SPEED_VECTOR_S = 60;         // the speed arrow shows where the vessel is in a minute
const HULL_MAX_RESOLUTION = 3;     // m per pixel: below, hulls are drawn at their true size
const LABEL_MAX_VESSELS = 200;     // more vessels: labelled only below LABEL_MAX_RESOLUTION
const LABEL_MAX_RESOLUTION = 5;    // m per pixel

const colours = { pilot: '#1b5e20', external: '#d32f2f', scheduled: '#ef6c00' };

// ---- chart -------------------------------------------------------------------------------

function depthFill(feature) {
  const d = feature.get('DRVAL1');
  if (d === undefined || d === null) return '#e9f4fb';
  if (d < 2) return '#a9d3ef';
  if (d < 5) return '#c2e0f4';
  if (d < 10) return '#d9edf9';
  return '#f1f8fd';
}

const stroke = (color, width, lineDash) => new ol.style.Stroke({ color, width, lineDash });
const fill = (color) => new ol.style.Fill({ color });

function chartStyle(feature, resolution) {
  switch (feature.get('layer')) {
    case 'land': return new ol.style.Style({ fill: fill('#efe4c0'), stroke: stroke('#b8a77a', 1) });
    case 'depth_area': return new ol.style.Style({ fill: fill(depthFill(feature)) });
    case 'depth_contour': return new ol.style.Style({ stroke: stroke('#7fa9c9', 0.7) });
    case 'coastline': return new ol.style.Style({ stroke: stroke('#6b5b3a', 1.2) });
    case 'shoreline_construction':
      return new ol.style.Style({ fill: fill('#9a9a9a'), stroke: stroke('#555', 1) });
    case 'bridge':
      return new ol.style.Style({ fill: fill('rgba(160,40,40,0.5)'), stroke: stroke('#a02828', 1.5) });
    case 'overhead': return new ol.style.Style({ stroke: stroke('#a0208a', 1, [6, 4]) });
    case 'fairway': return new ol.style.Style({ stroke: stroke('#7b3fa0', 1, [10, 6]) });
    case 'hazard': return new ol.style.Style({ stroke: stroke('#333', 1, [2, 3]) });
    case 'aid': {
      const c = String(feature.get('COLOUR') || '');
      const color = c.startsWith('3') ? '#d32f2f' : c.startsWith('4') ? '#2e7d32' : '#f9a825';
      // Small diamonds: not to be taken for vessels.
      return new ol.style.Style({
        image: new ol.style.RegularShape({ points: 4, radius: 3, fill: fill(color), stroke: stroke('#222', 0.5) }),
      });
    }
    case 'berth':
      return new ol.style.Style({
        image: new ol.style.RegularShape({ points: 4, radius: 3, angle: Math.PI / 4, fill: fill('#555') }),
      });
    case 'sounding':
      if (resolution > 8) return null;
      return new ol.style.Style({
        text: new ol.style.Text({ text: String(feature.get('DEPTH')), font: '9px sans-serif', fill: fill('#456') }),
      });
    default: return null;  // navigable_water and the rest: not drawn
  }
}

const laneStyle = new ol.style.Style({ stroke: stroke('rgba(30,100,170,0.55)', 1.2, [4, 4]) });

const chartSource = new ol.source.Vector();
const netSource = new ol.source.Vector();
// The vessels of the latest state, one feature each (its geometry is where it is drawn), kept
// from state to state; the vessel layer below draws them. No spatial index: every one moves.
const vesselSource = new ol.source.Vector({ useSpatialIndex: false });
const geojson = new ol.format.GeoJSON({ featureProjection: 'EPSG:3857' });

// ---- vessels -----------------------------------------------------------------------------

let selectedId = null;
let lastState = null;
const trails = new Map();  // id → [coordinates], with .box: their extent

// Metres on the ground to Web Mercator units at a latitude.
const mercator = (metres, latDeg) => metres / Math.cos(latDeg * Math.PI / 180);

function offset(p, bearingDeg, metres, latDeg) {
  const b = bearingDeg * Math.PI / 180;
  const m = mercator(metres, latDeg);
  return [p[0] + m * Math.sin(b), p[1] + m * Math.cos(b)];
}

function hullOutline(v, p) {
  const l = v.length_m || 20, b = v.beam_m || 5;
  const h = v.heading_deg * Math.PI / 180;
  const s = mercator(1, v.lat_deg);
  // Bow point, shoulders at 70 % forward, square stern; x starboard, y ahead.
  const shape = [[0, l / 2], [b / 2, 0.2 * l], [b / 2, -l / 2], [-b / 2, -l / 2], [-b / 2, 0.2 * l], [0, l / 2]];
  return shape.map(([x, y]) => [
    p[0] + s * (x * Math.cos(h) + y * Math.sin(h)),
    p[1] + s * (-x * Math.sin(h) + y * Math.cos(h)),
  ]);
}

// All vessels are drawn by one layer on a canvas of its own, in batches: one path per colour
// for the trails, the heading lines, the speed vectors and the symbols, each filled or stroked
// once, only those on the screen. The canvas is larger than the screen by CACHE_MARGIN on each
// side and drawn again only when the state, the selection, the zoom, the rotation or the size
// changed, or when the view left it: a pan only moves it. A style object per vessel and frame
// (OpenLayers' vector layer) cost 200 ms a frame for 1,000 vessels in a software-rendered
// browser (docs/performance.md).
const vesselElement = document.createElement('div');
vesselElement.className = 'vw-vessels';
vesselElement.style.cssText = 'position:absolute;left:0;top:0;width:100%;height:100%;overflow:hidden;pointer-events:none';
const vesselCanvas = document.createElement('canvas');
vesselCanvas.style.cssText = 'position:absolute;left:0;top:0;transform-origin:0 0';
vesselElement.append(vesselCanvas);
const vesselContext = vesselCanvas.getContext('2d');
const CACHE_MARGIN = 0.25;  // of the screen's width and height, each side
let vesselsVersion = 0;  // counts the changes of what the layer shows
let vesselCache = null;  // what the canvas holds: {version, resolution, rotation, w, h, ratio, origin}
let vesselsOnScreen = [];  // [{id, p, reach}] as last drawn, for clicks

const SYMBOL_RADIUS_PX = 7, SELECTED_RADIUS_PX = 9, ARROW_RADIUS_PX = 4, HEADING_PX = 40;
const TRAIL_DOT_PX = 5;  // a trail's dots at least this far apart on the screen

// The corners of a RegularShape-like triangle of radius r pointing along angle a (from up,
// clockwise on the screen).
function triangle(ctx, x, y, r, a) {
  for (let k = 0; k < 3; ++k) {
    const t = a + k * 2 * Math.PI / 3;
    const px = x + r * Math.sin(t), py = y - r * Math.cos(t);
    if (k === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  }
  ctx.closePath();
}

function batch(map, key) {
  let b = map.get(key);
  if (!b) { b = []; map.set(key, b); }
  return b;
}

const applyTransform = (m, c) => [m[0] * c[0] + m[2] * c[1] + m[4], m[1] * c[0] + m[3] * c[1] + m[5]];

function renderVessels(frameState) {
  const ratio = frameState.pixelRatio;
  const [w, h] = frameState.size;
  const vs = frameState.viewState;
  const m = frameState.coordinateToPixelTransform;
  const c = vesselCache;
  if (c && c.version === vesselsVersion && c.resolution === vs.resolution && c.rotation === vs.rotation &&
      c.w === w && c.h === h && c.ratio === ratio) {
    const [ox, oy] = applyTransform(m, c.origin);
    if (ox <= 0.5 && oy <= 0.5 && ox + c.cw >= w - 0.5 && oy + c.ch >= h - 0.5) {
      vesselCanvas.style.transform = `translate(${ox}px,${oy}px)`;
      return vesselElement;
    }
  }
  drawVessels(frameState);
  return vesselElement;
}

function drawVessels(frameState) {
  const ratio = frameState.pixelRatio;
  const [w, h] = frameState.size;
  const vs = frameState.viewState;
  const mw = Math.round(CACHE_MARGIN * w), mh = Math.round(CACHE_MARGIN * h);
  const cw = w + 2 * mw, ch = h + 2 * mh;
  if (vesselCanvas.width !== Math.round(cw * ratio) || vesselCanvas.height !== Math.round(ch * ratio)) {
    vesselCanvas.width = Math.round(cw * ratio);
    vesselCanvas.height = Math.round(ch * ratio);
    vesselCanvas.style.width = `${cw}px`;
    vesselCanvas.style.height = `${ch}px`;
  }
  const ctx = vesselContext;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, vesselCanvas.width, vesselCanvas.height);
  // Drawn in the screen's pixels, the canvas's origin mw, mh up and left of the screen's.
  ctx.setTransform(ratio, 0, 0, ratio, ratio * mw, ratio * mh);
  const m = frameState.coordinateToPixelTransform;
  const px = (c) => applyTransform(m, c);
  const toMap = frameState.pixelToCoordinateTransform;
  const extent = ol.extent.boundingExtent([[-mw, -mh], [w + mw, -mh], [w + mw, h + mh], [-mw, h + mh]]
    .map((q) => applyTransform(toMap, q)));
  vesselCache = {
    version: vesselsVersion, resolution: vs.resolution, rotation: vs.rotation, w, h, ratio, cw, ch,
    origin: applyTransform(toMap, [-mw, -mh]),
  };
  vesselCanvas.style.transform = `translate(${-mw}px,${-mh}px)`;
  const resolution = vs.resolution;
  // A vessel a heading line's length beyond the canvas still reaches into it.
  const pad = HEADING_PX * vs.resolution;
  const inView = (c) => c[0] > extent[0] - pad && c[0] < extent[2] + pad && c[1] > extent[1] - pad &&
    c[1] < extent[3] + pad;
  const hulls = resolution < HULL_MAX_RESOLUTION;
  const labelled = !lastState || lastState.vessels.length <= LABEL_MAX_VESSELS ||
    resolution <= LABEL_MAX_RESOLUTION;

  // Trails: dots (squares on whole pixels: no smoothing to compute), one path per colour, a dot
  // only where the trail moved TRAIL_DOT_PX on the screen since the last one.
  const trailPaths = new Map();
  const features = vesselSource.getFeatures();
  for (const f of features) {
    const v = f.get('vessel');
    const trail = trails.get(v.id);
    if (!trail || trail.length < 2) continue;
    const b = trail.box;
    if (b[2] < extent[0] || b[0] > extent[2] || b[3] < extent[1] || b[1] > extent[3]) continue;
    batch(trailPaths, colours[v.control] || '#333').push(trail);
  }
  for (const [colour, list] of trailPaths) {
    ctx.beginPath();
    for (const trail of list) {
      let lx = Infinity, ly = Infinity;
      for (let i = trail.length - 1; i >= 0; --i) {
        const [x, y] = px(trail[i]);
        if (Math.abs(x - lx) + Math.abs(y - ly) < TRAIL_DOT_PX) continue;
        ctx.rect(Math.round(x) - 1, Math.round(y) - 1, 2, 2);
        lx = x; ly = y;
      }
    }
    ctx.fillStyle = colour + '80';
    ctx.fill();
  }

  // Heading lines, speed vectors and symbols of the vessels on the screen, by colour.
  const drawn = [];
  const byColour = new Map();
  let selectedOne = null;
  for (const f of features) {
    const v = f.get('vessel');
    const p = f.getGeometry().getCoordinates();
    if (!inView(p)) continue;
    const colour = colours[v.control] || '#333';
    const [x, y] = px(p);
    // Heading line: a fixed length on screen, from true north as truth.csv.
    const [hx, hy] = px(offset(p, v.heading_deg, HEADING_PX * resolution * Math.cos(v.lat_deg * Math.PI / 180), v.lat_deg));
    const item = { v, p, x, y, hx, hy, colour };
    if (v.sog_mps > 0.05) {
      // Speed vector over ground: where the vessel is in SPEED_VECTOR_S.
      [item.sx, item.sy] = px(offset(p, v.cog_deg, v.sog_mps * SPEED_VECTOR_S, v.lat_deg));
    }
    if (v.id === selectedId) selectedOne = item; else batch(byColour, colour).push(item);
    let reach = SYMBOL_RADIUS_PX + 6;
    if (hulls) reach = Math.max(reach, 0.5 * (v.length_m || 20) / (resolution / Math.cos(v.lat_deg * Math.PI / 180)) + 6);
    drawn.push({ id: v.id, p, reach });
  }
  if (selectedOne) batch(byColour, selectedOne.colour);  // its colour's lines are drawn with it

  const drawLines = (colour, list) => {
    ctx.setLineDash([]);
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = colour;
    ctx.beginPath();
    for (const it of list) { ctx.moveTo(it.x, it.y); ctx.lineTo(it.hx, it.hy); }
    ctx.stroke();
    const moving = list.filter((it) => it.sx !== undefined);
    if (!moving.length) return;
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    for (const it of moving) { ctx.moveTo(it.x, it.y); ctx.lineTo(it.sx, it.sy); }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = colour;
    ctx.beginPath();
    for (const it of moving) triangle(ctx, it.sx, it.sy, ARROW_RADIUS_PX, Math.atan2(it.sx - it.x, it.y - it.sy));
    ctx.fill();
  };
  const drawSymbols = (colour, list, selected) => {
    ctx.setLineDash([]);
    ctx.beginPath();
    for (const it of list) {
      if (hulls) {
        hullOutline(it.v, it.p).forEach((c, i) => {
          const [x, y] = px(c);
          if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
        });
        ctx.closePath();
      } else {
        triangle(ctx, it.x, it.y, selected ? SELECTED_RADIUS_PX : SYMBOL_RADIUS_PX, Math.atan2(it.hx - it.x, it.y - it.hy));
      }
    }
    ctx.fillStyle = hulls ? colour + '99' : colour;
    ctx.fill();
    ctx.lineWidth = selected ? 2 : hulls ? 1 : 1.2;
    ctx.strokeStyle = selected ? '#000' : hulls ? colour : '#fff';
    ctx.stroke();
  };
  for (const [colour, list] of byColour) {
    drawLines(colour, selectedOne && selectedOne.colour === colour ? [...list, selectedOne] : list);
  }
  for (const [colour, list] of byColour) drawSymbols(colour, list, false);
  if (selectedOne) drawSymbols(selectedOne.colour, [selectedOne], true);

  // Labels of a crowded picture would cover each other (and cost most of a frame): the
  // selected vessel's always, the others' when few are shown or when zoomed in.
  const labels = [];
  if (labelled) for (const list of byColour.values()) labels.push(...list);
  if (selectedOne) labels.push(selectedOne);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'middle';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  ctx.strokeStyle = 'rgba(255,255,255,0.85)';
  ctx.fillStyle = '#102030';
  for (const it of labels) {
    ctx.font = it === selectedOne ? 'bold 11px sans-serif' : '10px sans-serif';
    const lines = [`${it.v.id} ${it.v.type}`, `${it.v.speed_mps.toFixed(1)} m/s`];
    lines.forEach((text, i) => {
      const ty = it.y - 10 + (i - 0.5) * 12;
      ctx.strokeText(text, it.x + 10, ty);
      ctx.fillText(text, it.x + 10, ty);
    });
  }
  ctx.lineJoin = 'miter';
  vesselsOnScreen = drawn;
  return vesselCanvas;
}

const vesselLayer = new ol.layer.Layer({ render: renderVessels });
const vesselsChanged = () => { vesselsVersion += 1; vesselLayer.changed(); };

// The vessel drawn nearest to a pixel, within its symbol (or hull) and a few pixels more.
function vesselAt(pixel) {
  let best = null, bestD = Infinity;
  for (const d of vesselsOnScreen) {
    const q = map.getPixelFromCoordinate(d.p);
    const dist = Math.hypot(q[0] - pixel[0], q[1] - pixel[1]);
    if (dist <= d.reach && dist < bestD) { best = d.id; bestD = dist; }
  }
  return best;
}

function showState(state) {
  document.getElementById('sim-time').textContent = state.t_s.toFixed(0);
  document.getElementById('utc').textContent = new Date(state.utc_s * 1000).toISOString().replace('.000', '') ;
  document.getElementById('vessel-count').textContent = state.vessels.length;
  document.getElementById('paused-flag').textContent = state.paused ? 'paused' : `${state.factor}×`;
  const factor = document.getElementById('factor');
  if (!lastState && [...factor.options].some((o) => Number(o.value) === state.factor)) {
    factor.value = String(state.factor);
  }
  const seen = new Set();
  for (const v of state.vessels) {
    seen.add(v.id);
    const p = ol.proj.fromLonLat([v.lon_deg, v.lat_deg]);
    let f = vesselSource.getFeatureById(v.id);
    if (!f) {
      f = new ol.Feature({ geometry: new ol.geom.Point(p) });
      f.setId(v.id);
      vesselSource.addFeature(f);
    } else {
      f.getGeometry().setCoordinates(p);
    }
    f.set('vessel', v);
    let trail = trails.get(v.id);
    if (!trail) { trail = []; trails.set(v.id, trail); }
    trail.push(p);
    if (trail.length > TRAIL_POINTS) trail.shift();
    trail.box = ol.extent.boundingExtent(trail);
  }
  for (const f of vesselSource.getFeatures()) {
    if (!seen.has(f.getId())) {
      vesselSource.removeFeature(f);
      trails.delete(f.getId());
    }
  }
  lastState = state;
  vesselsChanged();
  showSelected();
}

// ---- the side panel ----------------------------------------------------------------------

function selected() {
  return lastState && lastState.vessels.find((v) => v.id === selectedId);
}

function showSelected() {
  const v = selected();
  document.getElementById('no-selection').hidden = !!v;
  const table = document.getElementById('vessel-state');
  table.hidden = !v;
  document.getElementById('helm-panel').hidden = !v || !token;
  if (!v) return;
  const rows = [
    ['id', v.id], ['type', v.type], ['control', v.control],
    ['lat', v.lat_deg.toFixed(6) + '°'], ['lon', v.lon_deg.toFixed(6) + '°'],
    ['heading', v.heading_deg.toFixed(1) + '° true'], ['speed', v.speed_mps.toFixed(2) + ' m/s through water'],
    ['SOG / COG', `${v.sog_mps.toFixed(2)} m/s / ${v.cog_deg.toFixed(1)}°`],
    ['rate of turn', v.rot_degps.toFixed(2) + ' °/s'], ['rudder', v.rudder_deg.toFixed(1) + '°'],
    ['engines', v.rpm.toFixed(0) + ' rpm'], ['size', `${v.length_m} × ${v.beam_m} m`],
  ];
  table.replaceChildren(...rows.map(([k, val]) => {
    const tr = document.createElement('tr');
    tr.dataset.key = k;
    const a = document.createElement('td'); a.textContent = k;
    const b = document.createElement('td'); b.textContent = val;
    tr.append(a, b);
    return tr;
  }));
}

function select(id) {
  selectedId = id;
  vesselsChanged();
  showSelected();
}

async function order(body) {
  const message = document.getElementById('helm-message');
  const id = selectedId;
  if (!id) return;
  const r = await fetch(`/api/vessels/${encodeURIComponent(id)}/helm`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Authorization: 'Bearer ' + token },
    body: JSON.stringify(body),
  });
  const answer = await r.json().catch(() => ({}));
  message.className = r.ok ? 'ok' : '';
  message.textContent = r.ok ? `${id}: ${JSON.stringify(body)} sent` : `${id}: ${answer.error || r.status}`;
}

async function pace(body) {
  const r = await fetch('/api/run', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Authorization: 'Bearer ' + token },
    body: JSON.stringify(body),
  });
  if (!r.ok) document.getElementById('paused-flag').textContent = (await r.json()).error;
}

const numberOf = (id) => Number(document.getElementById(id).value);
function wirePanel() {
  // The lease of a TraCI take-over (vw.timeout_s) would hand back after 30 s without orders;
  // an instructor at the page holds the helm for up to an hour.
  document.getElementById('run-control').hidden = !token;
  document.getElementById('pause').onclick = () => pace({ paused: true });
  document.getElementById('resume').onclick = () => pace({ paused: false });
  document.getElementById('factor').onchange = () => pace({ factor: numberOf('factor') });
  document.getElementById('take-helm').onclick = () => order({ control: 'external', timeout_s: 3600 });
  document.getElementById('hand-back').onclick = () => order({ control: 'pilot' });
  document.getElementById('send-rudder').onclick = () => order({ rudder_deg: numberOf('rudder-deg') });
  document.getElementById('send-rpm').onclick = () => order({ rpm_s: numberOf('rpm'), rpm_p: numberOf('rpm') });
  document.getElementById('send-heading').onclick = () => order({ heading_deg: numberOf('heading-deg') });
  document.getElementById('send-speed').onclick = () => order({ speed_mps: numberOf('speed-mps') });
}

// ---- the map and the live feed -----------------------------------------------------------

const map = new ol.Map({
  target: 'map',
  layers: [
    // Drawn as an image, again only when the view changes: not at every step's picture.
    new ol.layer.VectorImage({ source: chartSource, style: chartStyle }),
    new ol.layer.Vector({ source: netSource, style: laneStyle }),
    vesselLayer,
  ],
  view: new ol.View({ center: [0, 0], zoom: 2 }),
});

map.on('singleclick', (e) => select(vesselAt(e.pixel)));

function connect() {
  const status = document.getElementById('connection');
  const ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onopen = () => { status.textContent = 'live'; status.className = 'good'; };
  ws.onmessage = (m) => showState(JSON.parse(m.data));
  ws.onclose = () => {
    status.textContent = 'no connection (run over?)'; status.className = 'bad';
    setTimeout(connect, 2000);
  };
}

async function start() {
  const info = await (await fetch('/api/info' + (token ? `?token=${encodeURIComponent(token)}` : ''))).json();
  document.getElementById('scenario').textContent = info.scenario;
  document.getElementById('mode').textContent = info.token_valid ? 'instructor' : 'read-only';
  const [chart, net] = await Promise.all([
    fetch('/api/chart').then((r) => r.json()), fetch('/api/net').then((r) => r.json()),
  ]);
  chartSource.addFeatures(geojson.readFeatures(chart));
  netSource.addFeatures(geojson.readFeatures(net));
  window.vwStation.fit();
  wirePanel();
  if (info.replay) {
    await window.vwReplay.start(info);  // replay.js: states from the time slider
  } else {
    if (info.token_valid) window.vwInstructor.build();  // instructor.js
    connect();
  }
  window.vwStation.ready = true;
}

// For scripts and tests: what the page itself holds.
window.vwStation = {
  ready: false,
  vesselFeatureCount: () => vesselSource.getFeatures().length,
  chartFeatureCount: () => chartSource.getFeatures().length,
  netFeatureCount: () => netSource.getFeatures().length,
  lastState: () => lastState,
  selectedId: () => selectedId,
  // The pixel of a vessel on the screen, for a click as a user would.
  pixelOf: (id) => {
    const f = vesselSource.getFeatureById(id);
    return f ? map.getPixelFromCoordinate(f.getGeometry().getCoordinates()) : null;
  },
  positionOf: (id) => {
    const f = vesselSource.getFeatureById(id);
    return f ? ol.proj.toLonLat(f.getGeometry().getCoordinates()) : null;
  },
  fit: () => {
    const extent = netSource.getFeatures().length ? netSource.getExtent() : chartSource.getExtent();
    if (extent && isFinite(extent[0])) map.getView().fit(extent, { padding: [20, 20, 20, 20] });
    map.renderSync();
  },
  centreOn: (id, resolution) => {
    const f = vesselSource.getFeatureById(id);
    if (f) map.getView().setCenter(f.getGeometry().getCoordinates());
    if (resolution) map.getView().setResolution(resolution);
    map.renderSync();
  },
};

start().catch((e) => {
  document.getElementById('connection').textContent = 'error: ' + e;
});
