// A small line plot on a canvas: a time series with auto-scaled axes.

export class Plot {
  constructor(canvas, { label, unit, color, span = 20, empty = "" }) {
    this.canvas = canvas;
    this.empty = empty; // shown while there is no data
    this.label = label;
    this.unit = unit;
    this.color = color;
    this.span = span; // seconds of simulated time shown
    this.t = [];
    this.v = [];
  }

  clear() {
    this.t.length = 0;
    this.v.length = 0;
  }

  push(t, v) {
    if (!Number.isFinite(v)) return;
    if (this.t.length && t <= this.t[this.t.length - 1]) return;
    this.t.push(t);
    this.v.push(v);
    if (this.t.length > 4000) {
      this.t.splice(0, 1000);
      this.v.splice(0, 1000);
    }
  }

  draw() {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth, h = c.clientHeight;
    if (c.width !== Math.round(w * dpr)) { c.width = Math.round(w * dpr); c.height = Math.round(h * dpr); }
    const g = c.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    const pad = { l: 46, r: 18, t: 22, b: 22 };
    const pw = w - pad.l - pad.r, ph = h - pad.t - pad.b;
    const tEnd = Math.max(this.span, this.t.at(-1) ?? 0);
    const tStart = tEnd - this.span;
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < this.t.length; i++) {
      if (this.t[i] < tStart) continue;
      lo = Math.min(lo, this.v[i]);
      hi = Math.max(hi, this.v[i]);
    }
    if (!Number.isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-9) { hi += 0.5; lo -= 0.5; }
    const [y0, y1, step] = niceRange(lo, hi);
    const X = (t) => pad.l + ((t - tStart) / this.span) * pw;
    const Y = (v) => pad.t + (1 - (v - y0) / (y1 - y0)) * ph;
    g.font = "11px system-ui, sans-serif";
    g.fillStyle = "#8a94a6";
    g.strokeStyle = "#2a3140";
    g.lineWidth = 1;
    g.textAlign = "right";
    g.textBaseline = "middle";
    for (let v = y0; v <= y1 + step / 2; v += step) {
      const y = Math.round(Y(v)) + 0.5;
      g.beginPath(); g.moveTo(pad.l, y); g.lineTo(pad.l + pw, y); g.stroke();
      g.fillText(fmt(v, step), pad.l - 6, y);
    }
    g.textAlign = "center";
    g.textBaseline = "top";
    const tStep = this.span / 4;
    for (let t = Math.ceil(tStart / tStep) * tStep; t <= tEnd + 1e-9; t += tStep) {
      const x = Math.round(X(t)) + 0.5;
      g.beginPath(); g.moveTo(x, pad.t); g.lineTo(x, pad.t + ph); g.stroke();
      g.fillText(`${t.toFixed(0)} s`, x, pad.t + ph + 5);
    }
    // The title from the left edge, in a smaller font if the canvas is narrow.
    g.textAlign = "left";
    g.fillStyle = "#c9d1e0";
    const title = `${this.label}${this.unit ? ` (${this.unit})` : ""}`;
    let px = 12;
    do g.font = `600 ${px}px system-ui, sans-serif`; while (g.measureText(title).width > w - 16 && --px > 8);
    g.fillText(title, 8, 4);
    this.titleFits = g.measureText(title).width <= w - 16;
    if (!this.t.length && this.empty) {
      g.textAlign = "center";
      g.fillStyle = "#8a94a6";
      g.font = "12px system-ui, sans-serif";
      g.fillText(this.empty, pad.l + pw / 2, pad.t + ph / 2 - 6);
    }
    g.save();
    g.beginPath(); g.rect(pad.l, pad.t, pw, ph); g.clip();
    g.strokeStyle = this.color;
    g.lineWidth = 1.6;
    g.beginPath();
    let started = false;
    for (let i = 0; i < this.t.length; i++) {
      if (this.t[i] < tStart - 1) continue;
      const x = X(this.t[i]), y = Y(this.v[i]);
      if (started) g.lineTo(x, y); else { g.moveTo(x, y); started = true; }
    }
    g.stroke();
    g.restore();
  }
}

function niceRange(lo, hi) {
  const raw = (hi - lo) / 4;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((k) => k * mag).find((s) => s >= raw);
  return [Math.floor(lo / step) * step, Math.ceil(hi / step) * step, step];
}

function fmt(v, step) {
  let digits = 0; // fewest decimals that show the tick step exactly (0.25: 2)
  while (digits < 4 && Math.abs(step * 10 ** digits - Math.round(step * 10 ** digits)) > 1e-6) digits++;
  return (Math.abs(v) < step / 1e6 ? 0 : v).toFixed(digits);
}
