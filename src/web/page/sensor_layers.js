// The sensors on the live station page (docs/web-station.md): the AIS picture of a chosen shore
// station beside the truth (each target where its last report put it, its age, lost ones grey,
// a line to where the truth has the vessel now), and the radar video of a chosen radar as a PPI
// overlay at its place (the latest complete revolution, drawn by vwsim north up and pushed over
// the radar's WebSocket /ws/radar/ID as soon as it is complete, put on the screen by
// radar_worker.js off the main thread), with range rings, plots and tracks. Loaded after
// station.js: it uses its `map`, `lastState` and `vesselLayer`.
'use strict';

(() => {
  const AIS_POLL_MS = 1000;
  const RADAR_POLL_MS = 250;  // plots, tracks and the rings (revolutions come over the socket)
  const PNG_RETRY_MS = 3000;  // a replay's revolution not drawn by then is asked for again
  const RING_COUNT = 4;

  const stroke = (color, width, lineDash) => new ol.style.Stroke({ color, width, lineDash });
  const fill = (color) => new ol.style.Fill({ color });

  // ---- AIS ------------------------------------------------------------------------------

  const aisSource = new ol.source.Vector();
  let aisStation = '';
  let aisTargets = [];

  // The symbol of a target by what sent it: a square for a vessel, a circle with a cross for a
  // base station (type 4), a diamond with a dot for an aid to navigation (type 21; dashed when
  // virtual). Made once per kind and state.
  const symbols = new Map();
  function aisSymbol(t) {
    const kind = t.kind || 'vessel';
    const key = `${kind}:${t.lost}:${t.virtual}`;
    if (symbols.has(key)) return symbols.get(key);
    const lostGrey = '#9e9e9e';
    let images;
    if (kind === 'base_station') {
      const color = t.lost ? lostGrey : '#00695c';
      images = [
        new ol.style.Circle({ radius: 6, fill: fill('rgba(255,255,255,0.6)'), stroke: stroke(color, 2) }),
        new ol.style.RegularShape({ points: 4, radius: 6, radius2: 0, angle: 0, stroke: stroke(color, 1.5) }),
      ];
    } else if (kind === 'aid') {
      const color = t.lost ? lostGrey : '#a0208a';
      images = [
        new ol.style.RegularShape({
          points: 4, radius: 8, angle: 0, fill: fill('rgba(255,255,255,0.6)'),
          stroke: stroke(color, 2, t.virtual ? [3, 2] : undefined),
        }),
        new ol.style.Circle({ radius: 2, fill: fill(color) }),
      ];
    } else {
      const color = t.lost ? lostGrey : '#1565c0';
      images = [new ol.style.RegularShape({
        points: 4, radius: 7, angle: Math.PI / 4, fill: fill('rgba(255,255,255,0.1)'),
        stroke: stroke(color, t.lost ? 1 : 2),
      })];
    }
    const symbol = { kind, color: t.lost ? lostGrey : images[0].getStroke().getColor(), images };
    symbols.set(key, symbol);
    return symbol;
  }

  function aisStyle(feature) {
    if (feature.get('kind') === 'offset') {
      return new ol.style.Style({ stroke: stroke('rgba(25,90,200,0.8)', 1, [2, 2]) });
    }
    const t = feature.get('target');
    const symbol = aisSymbol(t);
    return symbol.images.map((image, i) => new ol.style.Style({
      image,
      text: i > 0 ? undefined : new ol.style.Text({
        text: `${t.name || t.mmsi} ${t.age_s.toFixed(0)} s${t.lost ? ' lost' : ''}`,
        font: '10px sans-serif', offsetX: 10, offsetY: 10, textAlign: 'left',
        fill: fill(symbol.color), stroke: stroke('rgba(255,255,255,0.85)', 3),
      }),
    }));
  }

  function truthOf(vesselId) {
    // station.js's latest picture of the truth
    return (typeof lastState !== 'undefined' && lastState)
      ? lastState.vessels.find((v) => v.id === vesselId) : null;
  }

  // Whether the page shows a replay (vwsim view), from GET /api/info at the start: window.vwReplay
  // (replay.js) is there in a live page too.
  let replay = false;

  // A replay (vwsim view, replay.js) asks for the sensors at the slider's time.
  function replayQuery(separator) {
    const t = window.vwReplay && window.vwReplay.timeS();
    return t === null || t === undefined ? '' : `${separator}t_s=${t}`;
  }

  let aisUtc = null;
  function showAis(answer) {
    aisTargets = answer.targets;
    aisUtc = answer.utc_s;
    const features = [];
    for (const t of answer.targets) {
      const p = ol.proj.fromLonLat([t.lon_deg, t.lat_deg]);
      const f = new ol.Feature({ geometry: new ol.geom.Point(p), kind: 'target', target: t });
      f.setId('ais:' + t.mmsi);
      features.push(f);
      const v = truthOf(t.vessel_id);
      if (v) {
        features.push(new ol.Feature({
          geometry: new ol.geom.LineString([p, ol.proj.fromLonLat([v.lon_deg, v.lat_deg])]),
          kind: 'offset',
        }));
      }
    }
    aisSource.clear(true);
    aisSource.addFeatures(features);
  }

  let aisAsked = 0;  // answers to an older question are dropped (a replay's slider moves on)
  async function fetchAis() {
    if (!aisStation) return;
    const asked = ++aisAsked;
    try {
      const r = await fetch('/api/ais?station=' + encodeURIComponent(aisStation) + replayQuery('&'));
      if (r.ok) {
        const answer = await r.json();
        if (asked === aisAsked) showAis(answer);
      }
    } catch (e) { /* the run is over: keep the last picture */ }
  }

  async function pollAis() {
    await fetchAis();
    setTimeout(pollAis, AIS_POLL_MS);
  }

  // ---- radar ----------------------------------------------------------------------------

  const ringSource = new ol.source.Vector();
  const processingSource = new ol.source.Vector();
  let radarId = '';
  let shownRevolution = -1;
  let requestedRevolution = -1;
  let requestedAtMs = 0;
  let ringsFor = '';
  const latenciesMs = [];  // revolution complete (server clock) → on the screen
  const stagesMs = [];     // the same, by stage: message ready, received, drawn, on the screen

  function ringStyle(feature) {
    return new ol.style.Style({
      stroke: stroke('rgba(255,200,40,0.8)', 1),
      text: new ol.style.Text({
        text: feature.get('label'), placement: 'point', font: '10px sans-serif',
        fill: fill('#8a5a00'), stroke: stroke('rgba(255,255,255,0.8)', 3),
      }),
      geometry: feature.get('kind') === 'ring' ? undefined : feature.getGeometry(),
    });
  }

  function drawRings(radar) {
    const key = `${radar.id}:${radar.lat_deg.toFixed(5)}:${radar.lon_deg.toFixed(5)}`;
    if (key === ringsFor) return;
    ringsFor = key;
    ringSource.clear(true);
    for (let k = 1; k <= RING_COUNT; ++k) {
      const radius = radar.max_range_m * k / RING_COUNT;
      const circle = ol.geom.Polygon.circular([radar.lon_deg, radar.lat_deg], radius, 128)
        .transform('EPSG:4326', 'EPSG:3857');
      const ring = new ol.Feature({ geometry: new ol.geom.LineString(circle.getCoordinates()[0]), kind: 'ring', label: '' });
      ring.setId('ring:' + k);
      ringSource.addFeature(ring);
      // The ring's range, at its north.
      const north = circle.getCoordinates()[0].reduce((a, b) => (b[1] > a[1] ? b : a));
      ringSource.addFeature(new ol.Feature({
        geometry: new ol.geom.Point(north), kind: 'label', label: `${(radius / 1852).toFixed(1)} NM`,
      }));
    }
  }

  // North up, the antenna in the centre: in Web Mercator the range is 1/cos(latitude) as long.
  function extentOf(radar) {
    const c = ol.proj.fromLonLat([radar.lon_deg, radar.lat_deg]);
    const r = radar.max_range_m / Math.cos(radar.lat_deg * Math.PI / 180);
    return [c[0] - r, c[1] - r, c[0] + r, c[1] + r];
  }

  function processingStyle(feature) {
    if (feature.get('kind') === 'plot') {
      return new ol.style.Style({
        image: new ol.style.RegularShape({ points: 4, radius: 4, radius2: 0, angle: Math.PI / 4, stroke: stroke('#ff6f00', 1.5) }),
      });
    }
    const t = feature.get('track');
    const color = t.confirmed ? '#e65100' : '#bcaaa4';
    return new ol.style.Style({
      image: new ol.style.Circle({ radius: 6, stroke: stroke(color, 1.5) }),
      text: new ol.style.Text({
        text: String(t.number), font: '9px sans-serif', offsetX: -10, offsetY: -8,
        fill: fill(color), stroke: stroke('rgba(255,255,255,0.8)', 3),
      }),
    });
  }

  let processingShown = '';
  function showProcessing(radar) {
    // Polled 10 times a second: redrawn only when they changed.
    const key = JSON.stringify([radar.plots, radar.tracks]);
    if (key === processingShown) return;
    processingShown = key;
    const features = [];
    for (const p of radar.plots) {
      features.push(new ol.Feature({ geometry: new ol.geom.Point(ol.proj.fromLonLat([p.lon_deg, p.lat_deg])), kind: 'plot' }));
    }
    for (const t of radar.tracks) {
      const f = new ol.Feature({ geometry: new ol.geom.Point(ol.proj.fromLonLat([t.lon_deg, t.lat_deg])), kind: 'track', track: t });
      f.setId('track:' + t.number);
      features.push(f);
    }
    processingSource.clear(true);
    processingSource.addFeatures(features);
  }

  // The video: a canvas of the revolution's image (north up, the antenna in its centre) that
  // radar_worker.js owns and draws on, off the main thread, as soon as a revolution comes; the
  // layer only places it at the radar's extent (a CSS transform, as the vessels' canvas moves).
  const videoElement = document.createElement('div');
  videoElement.className = 'vw-radar-video';
  videoElement.style.cssText = 'position:absolute;left:0;top:0;width:100%;height:100%;overflow:hidden;pointer-events:none;opacity:0.75';
  const videoCanvas = document.createElement('canvas');
  // Cells stay cells (no smoothing between them), as the CAT240 video has them.
  videoCanvas.style.cssText = 'position:absolute;left:0;top:0;transform-origin:0 0;image-rendering:pixelated';
  videoElement.append(videoCanvas);
  const videoWorker = new Worker('/radar_worker.js');
  const offscreen = videoCanvas.transferControlToOffscreen();
  videoWorker.postMessage({ canvas: offscreen }, [offscreen]);
  let videoPlace = null;  // {extent, size}: where the canvas's image is, null: none shown
  let shownVideo = null;  // {header, opacity}: what the canvas shows, for videoAt

  function renderVideo(frameState) {
    if (!videoPlace) {
      videoCanvas.style.display = 'none';
      return videoElement;
    }
    // The image's pixel (i, j) at map coordinates (x0 + i r, y1 - j r): one CSS matrix from the
    // map's coordinate-to-pixel transform (pan, zoom and rotation alike).
    const m = frameState.coordinateToPixelTransform;
    const [x0, , x1, y1] = videoPlace.extent;
    const r = (x1 - x0) / videoPlace.size;
    const e = m[0] * x0 + m[2] * y1 + m[4], f = m[1] * x0 + m[3] * y1 + m[5];
    videoCanvas.style.display = '';
    videoCanvas.style.transform = `matrix(${m[0] * r},${m[1] * r},${-m[2] * r},${-m[3] * r},${e},${f})`;
    return videoElement;
  }
  const radarLayer = new ol.layer.Layer({ render: renderVideo });

  function placeVideo(header) {
    const extent = extentOf(header);
    const p = videoPlace;
    if (p && p.size === header.image_px && p.extent.every((x, i) => x === extent[i])) return;
    videoPlace = { extent, size: header.image_px };
    radarLayer.changed();
  }

  videoWorker.onmessage = (m) => {
    const q = m.data;
    if (q.header && q.header.id === radarId) placeVideo(q.header);
    if (q.drawn && q.drawn.id === radarId) {
      shownVideo = { header: q.drawn, opacity: q.opacity };
      shownRevolution = q.drawn.revolution;
      if (!replay) {
        latenciesMs.push(q.stages.shown);
        stagesMs.push(q.stages);
        if (latenciesMs.length > 1000) { latenciesMs.shift(); stagesMs.shift(); }
      }
    }
  };

  function clearVideo() {
    videoPlace = shownVideo = null;
    radarLayer.changed();
  }

  // The RGBA the canvas has at map coordinates (null outside its image or with none).
  function videoRgbaAt(coordinate) {
    if (!shownVideo || !videoPlace) return null;
    const [x0, , x1, y1] = videoPlace.extent;
    const size = videoPlace.size;
    const i = Math.floor((coordinate[0] - x0) / (x1 - x0) * size);
    const j = Math.floor((y1 - coordinate[1]) / (x1 - x0) * size);
    if (i < 0 || j < 0 || i >= size || j >= size) return null;
    const a = shownVideo.opacity[j * size + i];
    return a ? [255, 200, 40, a] : null;
  }

  async function pollRadar() {
    if (radarId) {
      try {
        const r = await fetch('/api/radar/' + encodeURIComponent(radarId) + replayQuery('?'));
        if (r.ok) {
          const radar = await r.json();
          drawRings(radar);
          showProcessing(radar);
          if (replay) {
            // A replay has no push: the revolution complete at the slider's time, by its URL;
            // asked again when no answer drew it (refused, lost, or dropped for a newer question).
            const unanswered = radar.revolution === requestedRevolution &&
              shownRevolution !== requestedRevolution && Date.now() - requestedAtMs > PNG_RETRY_MS;
            if (radar.video && radar.revolution >= 0 &&
                (radar.revolution !== requestedRevolution || unanswered)) {
              requestedRevolution = radar.revolution;
              requestedAtMs = Date.now();
              videoWorker.postMessage({
                png: `/api/radar/${encodeURIComponent(radar.id)}/video.png?revolution=${radar.revolution}`,
                radar,
              });
            } else if (radar.revolution < 0 && requestedRevolution >= 0) {
              // The slider moved back before the first revolution.
              requestedRevolution = shownRevolution = -1;
              videoWorker.postMessage({ watch: null });
              clearVideo();
            }
          }
        }
      } catch (e) { /* the run is over */ }
    }
    setTimeout(pollRadar, RADAR_POLL_MS);
  }

  function chooseRadar(id) {
    radarId = id;
    shownRevolution = requestedRevolution = -1;
    ringsFor = processingShown = '';
    ringSource.clear(true);
    processingSource.clear(true);
    clearVideo();
    // Live, the worker watches the radar's socket; a replay asks by the slider's time.
    const live = id && !replay;
    videoWorker.postMessage({ watch: live ? `ws://${location.host}/ws/radar/${encodeURIComponent(id)}` : null });
  }

  function chooseAisStation(name) {
    aisStation = name;
    aisTargets = [];
    aisSource.clear(true);
  }

  // ---- the panel ------------------------------------------------------------------------

  function selector(label, id, names, onchange) {
    const l = document.createElement('label');
    l.textContent = label + ' ';
    const s = document.createElement('select');
    s.id = id;
    for (const n of ['', ...names]) {
      const o = document.createElement('option');
      o.value = n;
      o.textContent = n || 'off';
      s.append(o);
    }
    s.onchange = () => onchange(s.value);
    l.append(s);
    return l;
  }

  // The options of a selector from a list of names; the first one is chosen when none is.
  function offer(id, names, choose, chosen, preferred = names) {
    const s = document.getElementById(id);
    const have = [...s.options].map((o) => o.value).slice(1);
    if (have.join('\n') !== names.join('\n')) {
      s.replaceChildren(...['', ...names].map((n) => {
        const o = document.createElement('option');
        o.value = n;
        o.textContent = n || 'off';
        return o;
      }));
      s.value = chosen;
    }
    if (!chosen && preferred.length && !s.dataset.touched) { s.value = preferred[0]; choose(preferred[0]); }
  }

  let refreshes = 0;
  // Radars appear with their first spokes or plots (ship radars with their ships): asked again.
  async function refreshLists() {
    try {
      const [ais, radars] = await Promise.all([
        fetch('/api/ais').then((r) => r.json()), fetch('/api/radar').then((r) => r.json()),
      ]);
      offer('ais-station', ais.stations.map((s) => s.name), chooseAisStation, aisStation);
      const withVideo = radars.radars.filter((r) => r.video).map((r) => r.id);
      const others = radars.radars.filter((r) => !r.video).map((r) => r.id);
      // A radar with video first; one without (processing in model mode) when no other comes.
      refreshes += 1;
      offer('radar-id', [...withVideo, ...others], chooseRadar, radarId,
        withVideo.length || refreshes < 4 ? withVideo : others);
    } catch (e) { /* the run is over */ }
    setTimeout(refreshLists, 3000);
  }

  async function start() {
    const section = document.createElement('section');
    section.id = 'sensor-panel';
    const h = document.createElement('h2');
    h.textContent = 'Sensors';
    section.append(h);
    section.append(selector('AIS as received at', 'ais-station', [], chooseAisStation));
    section.append(document.createElement('br'));
    section.append(selector('Radar', 'radar-id', [], chooseRadar));
    for (const id of ['ais-station', 'radar-id']) {
      section.querySelector('#' + id).addEventListener('change', (e) => { e.target.dataset.touched = '1'; });
    }
    const legend = document.createElement('p');
    legend.textContent = 'AIS: squares at the last report, age in s, grey when lost, dotted to ' +
      'the truth; circled crosses: base stations, diamonds: aids to navigation (dashed: ' +
      'virtual). Radar: amber video of the last revolution, rings every ¼ of the range, ' +
      'crosses: plots, circles: tracks.';
    section.append(legend);
    const aside = document.querySelector('aside');
    aside.insertBefore(section, document.getElementById('legend'));
    // The video above the chart and below the vessels of the truth; the rest on top.
    const layers = map.getLayers();
    layers.insertAt(layers.getArray().indexOf(vesselLayer), radarLayer);
    layers.push(new ol.layer.Vector({ source: ringSource, style: ringStyle }));
    layers.push(new ol.layer.Vector({ source: processingSource, style: processingStyle }));
    layers.push(new ol.layer.Vector({ source: aisSource, style: aisStyle }));
    replay = Boolean((await (await fetch('/api/info')).json()).replay);
    await refreshLists();
    pollAis();
    pollRadar();
    window.vwSensors.ready = true;
  }

  // For scripts and tests: what the page shows.
  window.vwSensors = {
    ready: false,
    aisStation: () => aisStation,
    aisTargets: () => aisTargets,
    aisUtc: () => aisUtc,
    // The symbol a target is drawn with: its kind and colour (null: not drawn).
    aisSymbolOf: (mmsi) => {
      const f = aisSource.getFeatureById('ais:' + mmsi);
      if (!f) return null;
      const s = aisSymbol(f.get('target'));
      return { kind: s.kind, color: s.color, shapes: s.images.length };
    },
    aisFeatureCount: () => aisSource.getFeatures().filter((f) => f.get('kind') === 'target').length,
    aisPositionOf: (mmsi) => {
      const f = aisSource.getFeatureById('ais:' + mmsi);
      return f ? ol.proj.toLonLat(f.getGeometry().getCoordinates()) : null;
    },
    chooseAisStation: (name) => { chooseAisStation(name); document.getElementById('ais-station').value = name; },
    // A replay's slider moved: the AIS picture of the new time at once (the radar's poll is fast).
    refresh: () => fetchAis(),
    radarIds: () => [...document.getElementById('radar-id').options].map((o) => o.value).filter((v) => v),
    radarId: () => radarId,
    chooseRadar: (id) => { chooseRadar(id); document.getElementById('radar-id').value = id; },
    shownRevolution: () => shownRevolution,
    latenciesMs: () => latenciesMs.slice(),
    latencyStagesMs: () => stagesMs.slice(),
    ringCount: () => ringSource.getFeatures().filter((f) => f.get('kind') === 'ring').length,
    trackCount: () => processingSource.getFeatures().filter((f) => f.get('kind') === 'track').length,
    plotCount: () => processingSource.getFeatures().filter((f) => f.get('kind') === 'plot').length,
    // The overlay's RGBA at a place, from what its canvas shows (null where it draws nothing).
    videoAt: (lonDeg, latDeg) => videoRgbaAt(ol.proj.fromLonLat([lonDeg, latDeg])),
    // The strongest video (alpha) within radiusPx of a place.
    videoNear: (lonDeg, latDeg, radiusPx) => {
      const c = map.getPixelFromCoordinate(ol.proj.fromLonLat([lonDeg, latDeg]));
      let best = 0;
      for (let dx = -radiusPx; dx <= radiusPx; ++dx) {
        for (let dy = -radiusPx; dy <= radiusPx; ++dy) {
          const d = videoRgbaAt(map.getCoordinateFromPixel([c[0] + dx, c[1] + dy]));
          if (d && d[3] > best) best = d[3];
        }
      }
      return best;
    },
    pixelOf: (lonDeg, latDeg) => map.getPixelFromCoordinate(ol.proj.fromLonLat([lonDeg, latDeg])),
    // The whole range of the chosen radar on the screen.
    fitRadar: (radar) => {
      map.getView().fit(extentOf(radar), { padding: [10, 10, 10, 10] });
      map.renderSync();
    },
  };

  start().catch((e) => { console.error('sensor layers: ' + e); });
})();
