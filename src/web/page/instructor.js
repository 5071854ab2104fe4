// The instructor's panel beyond the helm (docs/web-station.md): events now (POST /api/events,
// the scenario's event keys) and a vessel of a library type on a route (POST /api/vessels), with
// the run's answers from GET /api/instructor. Shown only with the run's token; uses the globals
// of station.js (token, map, netSource, selectedId).
'use strict';

window.vwInstructor = (() => {
  const templates = {
    sensor_failure: () => ({ sensor_failure: { vessel: selectedId || 'VESSEL_ID', sensor: 'gps', mode: 'dropout', duration_s: 60 } }),
    wind: () => ({ weather: { wind: { speed_mps: 15, towards_deg: 90 }, ramp_s: 30 } }),
    current: () => ({ weather: { current: { speed_mps: 1.0, towards_deg: 180 } } }),
    rain_cell: () => ({ weather: { rain_cells: [{ x_m: 0, y_m: 0, radius_m: 2000, rate_mm_h: 16 }] } }),
    radar_failure: () => ({ radar_failure: { radar: 'RADAR_ID', duration_s: 120 } }),
  };
  let picking = null;  // 'add-from' or 'add-to' while a lane is being picked on the chart

  const el = (id) => document.getElementById(id);

  async function post(path, body) {
    const r = await fetch(path, {
      method: 'POST',
      headers: { 'Content-Type': 'application/json', Authorization: 'Bearer ' + token },
      body,
    });
    const answer = await r.json().catch(() => ({}));
    return { ok: r.ok, answer };
  }

  async function sendEvent() {
    const { ok, answer } = await post('/api/events', el('event-json').value);
    el('event-message').className = ok ? 'ok' : '';
    el('event-message').textContent = ok ? `queued as ${answer.json_path}` : (answer.error || 'refused');
  }

  async function sendVessel() {
    const body = { type: el('add-type').value, from: el('add-from').value, to: el('add-to').value };
    if (el('add-id').value) body.id = el('add-id').value;
    const { ok, answer } = await post('/api/vessels', JSON.stringify(body));
    el('vessel-message').className = ok ? 'ok' : '';
    el('vessel-message').textContent = ok ? `${answer.id} queued` : (answer.error || 'refused');
  }

  async function refresh() {
    const r = await fetch('/api/instructor').catch(() => null);
    if (!r || !r.ok) return;
    const desk = await r.json();
    const types = el('add-type');
    if (!types.options.length) {
      for (const t of desk.vessel_types) types.add(new Option(t, t));
    }
    el('instructor-log').replaceChildren(...desk.log.slice(-8).map((e) => {
      const li = document.createElement('li');
      li.textContent = `${e.json_path || e.id} t=${e.t_s !== undefined ? Number(e.t_s).toFixed(0) : '?'} s: ${e.status}`;
      return li;
    }));
  }

  function build() {
    const section = document.createElement('section');
    section.id = 'instructor-panel';
    section.innerHTML = `
      <h2>Instructor: event now</h2>
      <label>Kind <select id="event-kind">
        <option value="sensor_failure">sensor failure</option><option value="wind">wind change</option>
        <option value="current">current change</option><option value="rain_cell">rain cell</option>
        <option value="radar_failure">radar failure</option></select></label>
      <textarea id="event-json" rows="6" spellcheck="false"></textarea>
      <div class="row"><button id="send-event">Send event</button></div>
      <p id="event-message" class="message"></p>
      <h2>Instructor: add a vessel</h2>
      <label>Type <select id="add-type"></select></label>
      <label>From edge <input id="add-from"> <button id="pick-from">pick</button></label>
      <label>To edge <input id="add-to"> <button id="pick-to">pick</button></label>
      <label>Id <input id="add-id" placeholder="web.N"></label>
      <div class="row"><button id="send-vessel">Add the vessel</button></div>
      <p id="vessel-message" class="message"></p>
      <h2>What the run did</h2>
      <ol id="instructor-log"></ol>`;
    document.querySelector('aside').insertBefore(section, el('legend'));
    const fillTemplate = () => {
      el('event-json').value = JSON.stringify(templates[el('event-kind').value](), null, 1);
    };
    el('event-kind').onchange = fillTemplate;
    fillTemplate();
    el('send-event').onclick = sendEvent;
    el('send-vessel').onclick = sendVessel;
    el('pick-from').onclick = () => { picking = 'add-from'; };
    el('pick-to').onclick = () => { picking = 'add-to'; };
    // A click on a lane of the net while picking names its edge.
    map.on('singleclick', (e) => {
      if (!picking) return;
      const lane = map.forEachFeatureAtPixel(e.pixel, (f) => f, {
        layerFilter: (l) => l.getSource() === netSource, hitTolerance: 6,
      });
      if (lane && lane.get('edge')) el(picking).value = lane.get('edge');
      picking = null;
    });
    refresh();
    setInterval(refresh, 2000);
  }

  return { build, refresh };
})();
