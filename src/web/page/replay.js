// `vwsim view RUN_DIR`: the finished run with a time slider. The same page as the live station
// (station.js draws every state); here the states come from GET /api/state?t_s= instead of the
// WebSocket, and nothing can be ordered (the server refuses every POST of a replay). The sensors
// (sensor_layers.js) ask the same API as live with the slider's time (timeS()): the AIS picture
// from the stations' logs, the radar revolution complete at that time from the pcaps.
'use strict';

window.vwReplay = (() => {
  let times = [];
  let index = 0;
  let playing = null;   // interval id while playing
  let shown = -1;       // the index on the screen

  async function seek(k) {
    index = Math.max(0, Math.min(times.length - 1, k));
    document.getElementById('replay-slider').value = String(index);
    const state = await (await fetch(`/api/state?t_s=${times[index]}`)).json();
    if (index !== shown + 1) trails.clear();  // a jump: trails start again from here
    shown = index;
    showState(state);
    document.getElementById('replay-time').textContent = `${state.t_s.toFixed(1)} s`;
    if (window.vwSensors && window.vwSensors.refresh) window.vwSensors.refresh();  // sensor_layers.js
    return state;
  }

  function play() {
    const button = document.getElementById('replay-play');
    if (playing) {
      clearInterval(playing);
      playing = null;
      button.textContent = 'Play';
      return;
    }
    button.textContent = 'Stop';
    const stepsPerTick = () => Number(document.getElementById('replay-speed').value);
    playing = setInterval(() => {
      if (index >= times.length - 1) { play(); return; }
      seek(index + stepsPerTick());
    }, 200);
  }

  function start(info) {
    times = info.replay.times_s;
    const bar = document.createElement('span');
    bar.id = 'replay-bar';
    bar.innerHTML = '<button id="replay-play">Play</button> '
      + `<input id="replay-slider" type="range" min="0" max="${times.length - 1}" step="1" value="0"> `
      + '<span id="replay-time">–</span> '
      + '<label>steps per tick <select id="replay-speed"><option>1</option><option>5</option>'
      + '<option>25</option><option>100</option></select></label>';
    document.querySelector('header').append(bar);
    document.getElementById('replay-slider').oninput = (e) => seek(Number(e.target.value));
    document.getElementById('replay-play').onclick = play;
    const status = document.getElementById('connection');
    status.textContent = 'replay';
    status.className = 'good';
    document.getElementById('mode').textContent = 'read-only replay';
    return seek(0);
  }

  // For scripts and tests: show the logged time at or before t_s.
  function seekTime(tS) {
    let k = 0;
    while (k + 1 < times.length && times[k + 1] <= tS + 1e-9) ++k;
    return seek(k);
  }

  // The time on the screen (null before the first state): the sensors are asked for it.
  const timeS = () => (shown >= 0 ? times[shown] : null);

  return { start, seek, seekTime, timeS, times: () => times };
})();
