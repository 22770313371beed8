// The strip under the 3D view. It plots each joint's torque as a share of its motor's rating
// (the actuator's force range, the motor's peak torque through its gearing; above 100 % the
// joint saturates) and the path error of each end effector, over the trajectory's time. A
// cursor marks the frame shown; a click or a drag picks the frame.

const COLOURS = ['#4e79a7', '#f28e2b', '#59a14f', '#e15759', '#b07aa1', '#76b7b2', '#edc948', '#ff9da7', '#9c755f', '#bab0ac'];
const LEFT = 64, RIGHT = 250, TOP = 8, GAP = 18, BOTTOM = 16;  // margins in CSS pixels

// the largest finite value of a series, or 0
function peakOf(values) {
  let peak = 0;
  for (const v of values) if (Number.isFinite(v) && v > peak) peak = v;
  return peak;
}

// series from the trajectory: torque shares per rated actuator, path error per end effector
function seriesOf(traj, actuators) {
  const col = (name) => traj.columns.indexOf(name);
  const torque = [];
  for (const a of actuators) {
    const c = col('f:' + a.name);
    if (c < 0 || !(a.rating > 0)) continue;
    const values = traj.rows.map((r) => Math.abs(r[c]) / a.rating);
    torque.push({ label: a.joint, values, peak: peakOf(values) });
  }
  const error = [];
  for (let k = 0; col('err' + k + '.pos') >= 0; k++) {
    const c = col('err' + k + '.pos');
    const values = traj.rows.map((r) => 1000 * r[c]);  // mm
    error.push({ label: 'end effector ' + k, values, peak: peakOf(values) });
  }
  return { torque, error };
}

// a nice upper bound for an axis: 1, 2 or 5 times a power of ten at or above v
function niceTop(v) {
  if (!(v > 0)) return 1;
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 2, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}

export function makeStrip(canvas, legend, traj, actuators, onPick) {
  const times = traj.rows.map((r) => r[0]);
  const t1 = times[times.length - 1] || 1;
  const { torque, error } = seriesOf(traj, actuators);
  const torqueTop = Math.max(1.25, 1.05 * Math.max(0, ...torque.map((s) => s.peak)));
  const errorTop = niceTop(Math.max(0, ...error.map((s) => s.peak)));
  const layer = document.createElement('canvas');  // axes and curves, drawn once per size
  let width = 0, height = 0, dpr = 1, cursorX = 0;

  const x = (t) => LEFT + (width - LEFT - RIGHT) * t / t1;
  const panels = () => {
    const h = height - TOP - BOTTOM - GAP;
    return [{ y0: TOP, h: 0.6 * h }, { y0: TOP + 0.6 * h + GAP, h: 0.4 * h }];
  };

  function curve(c, values, y, colour) {
    c.strokeStyle = colour;
    c.lineWidth = 1.5;
    c.beginPath();
    let pen = false;
    values.forEach((v, i) => {
      if (!Number.isFinite(v)) { pen = false; return; }
      if (pen) c.lineTo(x(times[i]), y(v)); else c.moveTo(x(times[i]), y(v));
      pen = true;
    });
    c.stroke();
  }

  function axis(c, p, top, label, ticks) {
    c.strokeStyle = '#4a535d';
    c.strokeRect(LEFT, p.y0, width - LEFT - RIGHT, p.h);
    c.fillStyle = '#aab4be';
    c.textAlign = 'right';
    c.textBaseline = 'middle';
    for (const v of ticks) c.fillText(label(v), LEFT - 6, p.y0 + p.h * (1 - v / top));
  }

  function drawLayer() {
    width = canvas.clientWidth;
    height = canvas.clientHeight;
    dpr = window.devicePixelRatio || 1;
    canvas.width = layer.width = Math.round(width * dpr);
    canvas.height = layer.height = Math.round(height * dpr);
    const c = layer.getContext('2d');
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    c.clearRect(0, 0, width, height);
    c.font = '11px "DejaVu Sans", Helvetica, Arial, sans-serif';
    const [tp, ep] = panels();
    // torque: the band above the rating is where a joint saturates
    const ty = (v) => tp.y0 + tp.h * (1 - Math.min(v, torqueTop) / torqueTop);
    c.fillStyle = 'rgba(225, 87, 89, 0.16)';
    c.fillRect(LEFT, tp.y0, width - LEFT - RIGHT, ty(1) - tp.y0);
    c.strokeStyle = '#e15759';
    c.setLineDash([5, 4]);
    c.beginPath();
    c.moveTo(LEFT, ty(1));
    c.lineTo(width - RIGHT, ty(1));
    c.stroke();
    c.setLineDash([]);
    axis(c, tp, torqueTop, (v) => Math.round(100 * v) + ' %', [0, 0.5, 1]);
    torque.forEach((s, i) => curve(c, s.values, ty, COLOURS[i % COLOURS.length]));
    // path error
    const ey = (v) => ep.y0 + ep.h * (1 - Math.min(v, errorTop) / errorTop);
    axis(c, ep, errorTop, (v) => v + ' mm', [0, errorTop]);
    error.forEach((s) => curve(c, s.values, ey, '#59c1e8'));
    c.fillStyle = '#aab4be';
    c.textAlign = 'left';
    c.textBaseline = 'top';
    c.fillText('torque / rating', LEFT + 6, tp.y0 + 3);
    c.fillText('path error', LEFT + 6, ep.y0 + 3);
    c.textBaseline = 'alphabetic';
    c.fillText('0 s', LEFT, height - 3);
    c.textAlign = 'right';
    c.fillText(t1.toFixed(2) + ' s', width - RIGHT, height - 3);
  }

  // the legend names each curve with its peak; a saturating joint is marked
  legend.textContent = '';
  const entry = (colour, text, saturated) => {
    const div = document.createElement('div');
    const swatch = document.createElement('span');
    swatch.style.cssText = 'display:inline-block;width:14px;height:3px;vertical-align:middle;margin-right:5px;background:' + colour;
    div.append(swatch, text);
    if (saturated) div.className = 'sat';
    legend.append(div);
    return div;
  };
  torque.forEach((s, i) => {
    const div = entry(COLOURS[i % COLOURS.length], s.label + ' peak ' + Math.round(100 * s.peak) + ' %', s.peak > 1);
    div.dataset.joint = s.label;
    div.dataset.peak = String(s.peak);
  });
  error.forEach((s) => entry('#59c1e8', 'path error peak ' + s.peak.toFixed(1) + ' mm', false));
  if (!torque.length && !error.length) legend.textContent = 'no torques or path errors in this trajectory';

  // the frame's cursor over the curves
  function draw(frame) {
    if (canvas.clientWidth !== width || canvas.clientHeight !== height) drawLayer();
    const c = canvas.getContext('2d');
    c.setTransform(1, 0, 0, 1, 0, 0);
    c.clearRect(0, 0, canvas.width, canvas.height);
    c.drawImage(layer, 0, 0);
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    cursorX = x(times[frame]);
    c.strokeStyle = '#f0f3f6';
    c.lineWidth = 1;
    c.beginPath();
    c.moveTo(cursorX, TOP);
    c.lineTo(cursorX, height - BOTTOM);
    c.stroke();
  }

  // a click or drag picks the last frame at or before that time
  const pick = (e) => {
    const rect = canvas.getBoundingClientRect();
    const t = (e.clientX - rect.left - LEFT) / (width - LEFT - RIGHT) * t1;
    let i = 0;
    while (i + 1 < times.length && times[i + 1] <= t) i++;
    onPick(i);
  };
  canvas.addEventListener('pointerdown', (e) => { canvas.setPointerCapture(e.pointerId); pick(e); });
  canvas.addEventListener('pointermove', (e) => { if (e.buttons & 1) pick(e); });

  return {
    draw,
    cursor: () => cursorX,
    peaks: Object.fromEntries(torque.map((s) => [s.label, s.peak])),
    errorPeak: Math.max(0, ...error.map((s) => s.peak)),
  };
}
