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
const trailSource = new ol.source.Vector();
const vesselSource = new ol.source.Vector();
const geojson = new ol.format.GeoJSON({ featureProjection: 'EPSG:3857' });

// ---- vessels -----------------------------------------------------------------------------

let selectedId = null;
let lastState = null;
const trails = new Map();  // id → [coordinates]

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

// A RegularShape draws its own canvas when made: one per colour, size and whole degree of
// rotation, made once, keeps 1,000 vessels' frames cheap.
const shapes = new Map();
function shape(options) {
  const key = JSON.stringify([options.points, options.radius, Math.round(options.rotation * 180 / Math.PI),
    options.fill && options.fill.getColor(), options.stroke && [options.stroke.getColor(), options.stroke.getWidth()]]);
  let s = shapes.get(key);
  if (!s) {
    s = new ol.style.RegularShape({ ...options, rotation: Math.round(options.rotation * 180 / Math.PI) * Math.PI / 180 });
    shapes.set(key, s);
  }
  return s;
}

function vesselStyle(feature, resolution) {
  const v = feature.get('vessel');
  const color = colours[v.control] || '#333';
  const selected = v.id === selectedId;
  const p = feature.getGeometry().getCoordinates();
  const styles = [];
  if (resolution < HULL_MAX_RESOLUTION) {
    styles.push(new ol.style.Style({
      geometry: new ol.geom.Polygon([hullOutline(v, p)]),
      fill: fill(color + '99'),
      stroke: stroke(selected ? '#000' : color, selected ? 2 : 1),
    }));
  } else {
    // A triangle pointing along the heading (true north up: the map's rotation is 0).
    styles.push(new ol.style.Style({
      image: shape({
        points: 3, radius: selected ? 9 : 7, rotation: v.heading_deg * Math.PI / 180,
        fill: fill(color), stroke: stroke(selected ? '#000' : '#fff', selected ? 2 : 1.2),
      }),
    }));
  }
  // Heading line: a fixed length on screen (40 px), from true north as truth.csv.
  const headingM = 40 * resolution * Math.cos(v.lat_deg * Math.PI / 180);
  styles.push(new ol.style.Style({
    geometry: new ol.geom.LineString([p, offset(p, v.heading_deg, headingM, v.lat_deg)]),
    stroke: stroke(color, 1.5),
  }));
  // Speed vector over ground: where the vessel is in SPEED_VECTOR_S.
  if (v.sog_mps > 0.05) {
    const end = offset(p, v.cog_deg, v.sog_mps * SPEED_VECTOR_S, v.lat_deg);
    styles.push(new ol.style.Style({ geometry: new ol.geom.LineString([p, end]), stroke: stroke(color, 1, [3, 3]) }));
    styles.push(new ol.style.Style({
      geometry: new ol.geom.Point(end),
      image: shape({ points: 3, radius: 4, rotation: v.cog_deg * Math.PI / 180, fill: fill(color) }),
    }));
  }
  // Labels of a crowded picture would cover each other (and cost most of a frame): the
  // selected vessel's always, the others' when few are shown or when zoomed in.
  if (!selected && lastState && lastState.vessels.length > LABEL_MAX_VESSELS &&
      resolution > LABEL_MAX_RESOLUTION) {
    return styles;
  }
  styles.push(new ol.style.Style({
    text: new ol.style.Text({
      text: `${v.id} ${v.type}\n${v.speed_mps.toFixed(1)} m/s`,
      font: selected ? 'bold 11px sans-serif' : '10px sans-serif',
      offsetX: 10, offsetY: -10, textAlign: 'left',
      fill: fill('#102030'), stroke: stroke('rgba(255,255,255,0.85)', 3),
    }),
  }));
  return styles;
}

const trailStyle = (feature) => new ol.style.Style({
  stroke: stroke((colours[feature.get('control')] || '#333') + '80', 1.5, [1, 4]),
});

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
    const trail = trails.get(v.id) || [];
    trail.push(p);
    if (trail.length > TRAIL_POINTS) trail.shift();
    trails.set(v.id, trail);
    let t = trailSource.getFeatureById(v.id);
    if (!t) {
      t = new ol.Feature({ geometry: new ol.geom.LineString(trail) });
      t.setId(v.id);
      trailSource.addFeature(t);
    } else {
      t.getGeometry().setCoordinates(trail);
    }
    t.set('control', v.control);
  }
  for (const f of vesselSource.getFeatures()) {
    if (!seen.has(f.getId())) {
      vesselSource.removeFeature(f);
      const t = trailSource.getFeatureById(f.getId());
      if (t) trailSource.removeFeature(t);
      trails.delete(f.getId());
    }
  }
  lastState = state;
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
  vesselSource.changed();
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
    new ol.layer.Vector({ source: trailSource, style: trailStyle }),
    new ol.layer.Vector({ source: vesselSource, style: vesselStyle }),
  ],
  view: new ol.View({ center: [0, 0], zoom: 2 }),
});

map.on('singleclick', (e) => {
  const hit = map.forEachFeatureAtPixel(e.pixel, (f) => f, {
    layerFilter: (l) => l.getSource() === vesselSource, hitTolerance: 6,
  });
  select(hit ? hit.getId() : null);
});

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
