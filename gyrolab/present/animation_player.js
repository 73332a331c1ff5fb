function (root) {
  // The gyrolab motion player (gyrolab/present/animation.py writes it inline after its data).  Everything lives in
  // this closure: several players on one page share nothing, and nothing is left on window.
  "use strict";
  var D = JSON.parse(root.querySelector("script.gl-anim-data").textContent);
  var N = D.n, K = D.k;
  var cv3 = root.querySelector("canvas.gl-anim-3d"), cv2 = root.querySelector("canvas.gl-anim-2d");
  var btnPlay = root.querySelector('button[data-act="play"]');
  var range = root.querySelector('input[type="range"]'), out = root.querySelector("output");
  var nojs = root.querySelector(".gl-anim-nojs");
  if (nojs) nojs.parentNode.removeChild(nojs);

  function decode(ch) {
    var bin = atob(ch.b64), n = bin.length / 2, a = new Float64Array(n), s = (ch.hi - ch.lo) / 65535;
    for (var i = 0; i < n; i++) {
      var q = bin.charCodeAt(2 * i) | (bin.charCodeAt(2 * i + 1) << 8);
      if (q > 32767) q -= 65536;
      a[i] = ch.lo + (q + 32768) * s;
    }
    return a;
  }
  var X = decode(D.x), Y = decode(D.y);
  if (X.length !== N || Y.length !== N) throw new Error("gyrolab animation: " + X.length + " frames in the data, " + N + " expected");

  // --- numbers as a Ukrainian reader writes them ---------------------------------------------------------
  function num(x, digits) {
    var s = Math.abs(x) < Math.pow(10, -digits) / 2 ? (0).toFixed(digits) : x.toFixed(digits);
    return s.replace("-", D.minus).replace(".", D.decimal);
  }
  function timeText(i) {
    var t = D.t0 + i * D.dt, s = "t = " + num(t, D.tdigits) + " с";
    if (D.minutes) s += " (" + num(t / 60, 1) + " хв)";
    return s;
  }

  // --- vectors ----------------------------------------------------------------------------------------
  function add(a, b, k) { return [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]]; }
  function mul(a, k) { return [a[0] * k, a[1] * k, a[2] * k]; }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function unit(a) { var r = Math.hypot(a[0], a[1], a[2]); return [a[0] / r, a[1] / r, a[2] / r]; }
  function rotX(a, v) { var c = Math.cos(a), s = Math.sin(a); return [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]]; }
  function rotY(b, v) { var c = Math.cos(b), s = Math.sin(b); return [c * v[0] + s * v[2], v[1], -s * v[0] + c * v[2]]; }

  // The frame of the gimbal gyroscope: outer gimbal Rx(α), inner gimbal Rx(α)Ry(β); a vector of a frame in fixed axes.
  function outerFrame(a, v) { return rotX(a, v); }
  function innerFrame(a, b, v) { return rotX(a, rotY(b, v)); }

  // The main axis of frame i, magnified, in the model's fixed axes.
  function axisAt(i) {
    var x = K[0] * X[i], y = K[1] * Y[i];
    if (D.kind === "rotor") return unit(add(add(D.e0, D.u, Math.tan(x)), D.v, Math.tan(y)));
    if (D.kind === "gimbal") return innerFrame(x, D.beta0 + y, [0, 0, 1]);
    return [Math.cos(y) * Math.sin(x), Math.cos(y) * Math.cos(x), Math.sin(y)];
  }
  var TIP = D.kind === "compass" ? 0.85 : 1.0;
  var tips = [];
  for (var i = 0; i < N; i++) tips.push(mul(axisAt(i), TIP));

  // --- the player's colours: every colour it draws with, and nothing else (tests/test_contrast.py measures each:
  // 3:1 against the paper, or the horizon it is drawn over -- WCAG 2.1, 1.4.11 -- and the trace's marks apart in
  // grayscale). The body's and the horizon's fills are outlined by their rims; the grid is a guide the ticks repeat.
  var INK = {
    paper: "#fff", horizon: "rgba(120,170,110,0.18)", body: "rgba(214,170,70,0.45)", grid: "#e4e4e4",
    text: "#333", textDark: "#222", textAxis: "#555", textMeridian: "#444", textMoment: "#b34700",
    rod: "#222", support: "#555", rim: "#7a5a10", reference: "#888", axes: "#888", moment: "#e66100",
    base: "#777", bearing: "#555", outerFrame: "#4d4d4d", innerFrame: "#2e7d32",
    horizonRim: "#6a8f5f", meridian: "#444", vertical: "#777", equilibrium: "#444", south: "#3d4f66",
    ghost: "#808080", trace: "#1a5fb4", point: "#c01c28", start: "#333", target: "#333", zero: "#888", frame: "#777"
  };
  // the whole path, dashed: apart from the travelled trace (blue, solid) in grayscale too
  var GHOST_DASH = [4, 3];

  // --- the 3D view: a fixed orthographic camera that the reader may turn ---------------------------------
  var cam = { rotor: { az: -0.6, el: 0.55 }, gimbal: { az: 0.8, el: 0.5 }, compass: { az: -0.35, el: 0.8 } }[D.kind];
  var W = D.world;
  function project(p, box) {
    var X1 = W[0][0] * p[0] + W[0][1] * p[1] + W[0][2] * p[2];
    var Y1 = W[1][0] * p[0] + W[1][1] * p[1] + W[1][2] * p[2];
    var Z1 = W[2][0] * p[0] + W[2][1] * p[1] + W[2][2] * p[2];
    var ca = Math.cos(cam.az), sa = Math.sin(cam.az), ce = Math.cos(cam.el), se = Math.sin(cam.el);
    var x = X1 * ca - Y1 * sa, y = X1 * sa + Y1 * ca;
    return [box.cx + box.s * x, box.cy - box.s * (y * se + Z1 * ce), -y * ce + Z1 * se];
  }
  function path(ctx, pts, box, close) {
    ctx.beginPath();
    for (var j = 0; j < pts.length; j++) {
      var q = project(pts[j], box);
      if (j === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
    }
    if (close) ctx.closePath();
  }
  function line(ctx, a, b, box, color, width, dash) {
    ctx.save(); ctx.strokeStyle = color; ctx.lineWidth = width; ctx.setLineDash(dash || []);
    path(ctx, [a, b], box); ctx.stroke(); ctx.restore();
  }
  function label(ctx, p, text, box, color, align) {
    var q = project(p, box);
    ctx.save(); ctx.fillStyle = color || INK.text; ctx.font = "13px system-ui, sans-serif";
    ctx.textAlign = align || "center"; ctx.textBaseline = "middle";
    ctx.fillText(text, Math.min(Math.max(q[0], 14), box.w - 14), Math.min(Math.max(q[1], 10), box.h - 10));
    ctx.restore();
  }
  function arrow(ctx, from, to, box, color, width) {
    line(ctx, from, to, box, color, width);
    var a = project(from, box), b = project(to, box), ang = Math.atan2(b[1] - a[1], b[0] - a[0]);
    if (Math.hypot(b[0] - a[0], b[1] - a[1]) < 4) return;
    ctx.save(); ctx.fillStyle = color; ctx.beginPath(); ctx.moveTo(b[0], b[1]);
    ctx.lineTo(b[0] - 9 * Math.cos(ang - 0.4), b[1] - 9 * Math.sin(ang - 0.4));
    ctx.lineTo(b[0] - 9 * Math.cos(ang + 0.4), b[1] - 9 * Math.sin(ang + 0.4));
    ctx.closePath(); ctx.fill(); ctx.restore();
  }
  function circle(centre, e1, e2, r, n) {
    var pts = [];
    for (var j = 0; j <= n; j++) { var a = 2 * Math.PI * j / n; pts.push(add(add(centre, e1, r * Math.cos(a)), e2, r * Math.sin(a))); }
    return pts;
  }
  function perpendiculars(d) {
    var ref = Math.abs(d[0]) < 0.8 ? [1, 0, 0] : [0, 1, 0], p = unit(cross(d, ref));
    return [p, cross(d, p)];
  }
  function disc(ctx, centre, d, r, box, fill, stroke) {
    var pq = perpendiculars(d);
    ctx.save(); ctx.fillStyle = fill; ctx.strokeStyle = stroke; ctx.lineWidth = 1.5;
    path(ctx, circle(centre, pq[0], pq[1], r, 48), box, true); ctx.fill(); ctx.stroke();
    // a second rim: the disc's thickness
    path(ctx, circle(add(centre, d, 0.05), pq[0], pq[1], r, 48), box, true); ctx.stroke(); ctx.restore();
  }
  function polyline(ctx, pts, upto, box, color, width, dash) {
    if (upto < 1) return;
    ctx.save(); ctx.strokeStyle = color; ctx.lineWidth = width; ctx.lineJoin = "round"; ctx.setLineDash(dash || []);
    ctx.beginPath();
    for (var j = 0; j <= upto; j++) {
      var q = project(pts[j], box);
      if (j === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
    }
    ctx.stroke(); ctx.restore();
  }
  function dot(ctx, p, box, r, color, open) {
    var q = project(p, box);
    ctx.save(); ctx.beginPath(); ctx.arc(q[0], q[1], r, 0, 2 * Math.PI);
    if (open) { ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.stroke(); } else { ctx.fillStyle = color; ctx.fill(); }
    ctx.restore();
  }

  var ICON_PLAY = btnPlay.innerHTML, ICON_PAUSE = root.querySelector("template.gl-anim-pause").innerHTML;

  function drawRotor(ctx, box, i) {
    var d = axisAt(i), c = mul(d, D.centre), hanging = D.centre > 0;
    line(ctx, [0, 0, 0], D.e0, box, INK.reference, 1, [5, 4]);
    // the axis: the part behind the disc first, the disc, then the part in front
    var tail = hanging ? [0, 0, 0] : mul(d, -0.55), head = d;
    var parts = [[tail, c], [c, head]];
    parts.sort(function (p, q) { return project(p[0], box)[2] + project(p[1], box)[2] - project(q[0], box)[2] - project(q[1], box)[2]; });
    line(ctx, parts[0][0], parts[0][1], box, INK.rod, 3);
    disc(ctx, c, d, hanging ? 0.3 : 0.45, box, INK.body, INK.rim);
    line(ctx, parts[1][0], parts[1][1], box, INK.rod, 3);
    if (hanging) {
      ctx.save(); var s = project([0, 0, 0], box); ctx.fillStyle = INK.support;
      ctx.fillRect(s[0] - 16, s[1] - 6, 32, 5); ctx.restore();
    }
    dot(ctx, [0, 0, 0], box, 3.5, INK.rod);
  }
  function drawGimbal(ctx, box, i) {
    var a = K[0] * X[i], b = D.beta0 + K[1] * Y[i];
    var x1 = outerFrame(a, [1, 0, 0]), y1 = outerFrame(a, [0, 1, 0]);
    var y2 = innerFrame(a, b, [0, 1, 0]), z2 = innerFrame(a, b, [0, 0, 1]);
    // the base: two posts on the outer axis ξ
    line(ctx, [-1.3, 0, -1.1], [-1.3, 0, 0], box, INK.base, 4); line(ctx, [1.3, 0, -1.1], [1.3, 0, 0], box, INK.base, 4);
    line(ctx, [-1.3, 0, -1.1], [1.3, 0, -1.1], box, INK.base, 4);
    line(ctx, [-1.3, 0, 0], [-1.0, 0, 0], box, INK.bearing, 3); line(ctx, [1.0, 0, 0], [1.3, 0, 0], box, INK.bearing, 3);
    ctx.save(); ctx.strokeStyle = INK.outerFrame; ctx.lineWidth = 4; path(ctx, circle([0, 0, 0], x1, y1, 1.0, 72), box); ctx.stroke(); ctx.restore();
    line(ctx, mul(y1, 0.78), y1, box, INK.outerFrame, 3); line(ctx, mul(y1, -0.78), mul(y1, -1), box, INK.outerFrame, 3);
    ctx.save(); ctx.strokeStyle = INK.innerFrame; ctx.lineWidth = 3.5; path(ctx, circle([0, 0, 0], y2, z2, 0.78, 72), box); ctx.stroke(); ctx.restore();
    disc(ctx, [0, 0, 0], z2, 0.45, box, INK.body, INK.rim);
    line(ctx, mul(z2, -0.78), mul(z2, 1.0), box, INK.rod, 3);
    line(ctx, [0, 0, 0], innerFrame(0, D.beta0, [0, 0, 1]), box, INK.reference, 1, [5, 4]);
    label(ctx, mul(y1, -1.12), "зовнішня рамка", box, INK.outerFrame);
    label(ctx, add(mul(z2, -0.62), y2, 0.62), "внутрішня рамка", box, INK.innerFrame);
  }
  function drawCompass(ctx, box, i) {
    var d = axisAt(i);
    ctx.save(); ctx.fillStyle = INK.horizon; ctx.strokeStyle = INK.horizonRim; ctx.lineWidth = 1.2;
    path(ctx, circle([0, 0, 0], [1, 0, 0], [0, 1, 0], 1.0, 72), box, true); ctx.fill(); ctx.stroke(); ctx.restore();
    for (var j = 0; j < 36; j++) {
      var a = j * Math.PI / 18, r0 = j % 9 === 0 ? 0.88 : 0.95;
      line(ctx, [r0 * Math.sin(a), r0 * Math.cos(a), 0], [Math.sin(a), Math.cos(a), 0], box, INK.horizonRim, 1);
    }
    line(ctx, [0, -1.0, 0], [0, 1.0, 0], box, INK.meridian, 1.5, [7, 4]);
    label(ctx, [0, 1.22, 0], "Пн", box, INK.textDark); label(ctx, [0, -1.16, 0], "Пд", box, INK.textDark);
    label(ctx, [1.16, 0, 0], "Сх", box, INK.textDark); label(ctx, [-1.16, 0, 0], "Зх", box, INK.textDark);
    label(ctx, [0.06, -0.62, 0], "меридіан", box, INK.textMeridian, "left");
    line(ctx, [0, 0, 0], [0, 0, 0.7], box, INK.vertical, 1, [3, 3]);
    if (D.marker) {
      var mx = K[0] * D.marker[0], my = K[1] * D.marker[1];
      dot(ctx, mul([Math.cos(my) * Math.sin(mx), Math.cos(my) * Math.cos(mx), Math.sin(my)], TIP), box, 4, INK.equilibrium, true);
    }
    line(ctx, mul(d, -TIP), [0, 0, 0], box, INK.south, 5);
    line(ctx, [0, 0, 0], mul(d, TIP), box, INK.point, 5);
    dot(ctx, [0, 0, 0], box, 5, INK.rod);
  }
  function wrap(ctx, text, width) {
    var lines = [""];
    text.split(" ").forEach(function (wd) {
      var next = lines[lines.length - 1] ? lines[lines.length - 1] + " " + wd : wd;
      if (ctx.measureText(next).width > width && lines[lines.length - 1]) lines.push(wd); else lines[lines.length - 1] = next;
    });
    return lines;
  }
  function draw3d(i) {
    var ctx = cv3.getContext("2d"), box = sizes.b3;
    ctx.setTransform(sizes.dpr, 0, 0, sizes.dpr, 0, 0);
    ctx.fillStyle = INK.paper; ctx.fillRect(0, 0, box.w, box.h);
    if (D.kind !== "compass") {
      for (var j = 0; j < D.axes.length; j++) {
        arrow(ctx, [0, 0, 0], mul(D.axes[j][0], 1.3), box, INK.axes, 1);
        label(ctx, mul(D.axes[j][0], 1.42), D.axes[j][1], box, INK.textAxis);
      }
    }
    for (var k = 0; k < D.arrows.length; k++) {
      arrow(ctx, [0, 0, 0], mul(D.arrows[k][0], 0.8), box, INK.moment, 2.5);
      label(ctx, mul(D.arrows[k][0], 0.92), D.arrows[k][1], box, INK.textMoment);
    }
    polyline(ctx, tips, N - 1, box, INK.ghost, 1.2, GHOST_DASH);
    if (D.kind === "rotor") drawRotor(ctx, box, i); else if (D.kind === "gimbal") drawGimbal(ctx, box, i); else drawCompass(ctx, box, i);
    polyline(ctx, tips, i, box, INK.trace, 2);
    dot(ctx, tips[i], box, 4.5, INK.point);
    // what the picture magnifies, at its foot (wrapped to the canvas)
    ctx.save(); ctx.fillStyle = INK.text; ctx.font = "12px system-ui, sans-serif"; ctx.textBaseline = "bottom";
    var lines = wrap(ctx, D.notes[0], box.w - 16);
    for (var m = 0; m < lines.length; m++) ctx.fillText(lines[m], 8, box.h - 6 - 15 * (lines.length - 1 - m));
    ctx.restore();
  }

  // --- the trace in true angles ------------------------------------------------------------------------
  function niceStep(span, n) {
    var raw = span / n, p = Math.pow(10, Math.floor(Math.log10(raw))), m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }
  var fx = D.xunit[0], fy = D.yunit[0];
  var bounds = (function () {
    var x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (var j = 0; j < N; j++) { x0 = Math.min(x0, X[j] * fx); x1 = Math.max(x1, X[j] * fx); y0 = Math.min(y0, Y[j] * fy); y1 = Math.max(y1, Y[j] * fy); }
    if (D.marker) { x0 = Math.min(x0, D.marker[0] * fx); x1 = Math.max(x1, D.marker[0] * fx); y0 = Math.min(y0, D.marker[1] * fy); y1 = Math.max(y1, D.marker[1] * fy); }
    x0 = Math.min(x0, 0); x1 = Math.max(x1, 0); y0 = Math.min(y0, 0); y1 = Math.max(y1, 0);
    var sx = (x1 - x0) || 1, sy = (y1 - y0) || 1;
    return [x0 - 0.06 * sx, x1 + 0.06 * sx, y0 - 0.08 * sy, y1 + 0.08 * sy];
  })();
  function draw2d(i) {
    var ctx = cv2.getContext("2d"), w = sizes.b2.w, h = sizes.b2.h;
    ctx.setTransform(sizes.dpr, 0, 0, sizes.dpr, 0, 0);
    ctx.fillStyle = INK.paper; ctx.fillRect(0, 0, w, h);
    ctx.font = "12px system-ui, sans-serif";
    var title = wrap(ctx, "Слід вершини у справжніх кутах" + (D.equal ? "" : " (осі в різних масштабах)"), w - 12);
    var L = 58, R = 12, T = 12 + 15 * title.length, B = 44, pw = w - L - R, ph = h - T - B;
    var b = bounds.slice(), sx = pw / (b[1] - b[0]), sy = ph / (b[3] - b[2]);
    if (D.equal) {
      var s = Math.min(sx, sy), cx = (b[0] + b[1]) / 2, cy = (b[2] + b[3]) / 2;
      b = [cx - pw / s / 2, cx + pw / s / 2, cy - ph / s / 2, cy + ph / s / 2]; sx = sy = s;
    }
    function px(x) { return L + (x - b[0]) * sx; }
    function py(y) { return T + (b[3] - y) * sy; }
    ctx.font = "11px system-ui, sans-serif"; ctx.fillStyle = INK.text; ctx.strokeStyle = INK.grid; ctx.lineWidth = 1;
    var stx = niceStep(b[1] - b[0], Math.max(2, Math.round(pw / 70))), sty = niceStep(b[3] - b[2], Math.max(2, Math.round(ph / 45)));
    var dx = Math.max(0, -Math.floor(Math.log10(stx) + 1e-9)), dy = Math.max(0, -Math.floor(Math.log10(sty) + 1e-9));
    ctx.textAlign = "center"; ctx.textBaseline = "top";
    for (var gx = Math.ceil(b[0] / stx) * stx; gx <= b[1]; gx += stx) {
      ctx.beginPath(); ctx.moveTo(px(gx), T); ctx.lineTo(px(gx), T + ph); ctx.stroke(); ctx.fillText(num(gx, dx), px(gx), T + ph + 3);
    }
    ctx.textAlign = "right"; ctx.textBaseline = "middle";
    for (var gy = Math.ceil(b[2] / sty) * sty; gy <= b[3]; gy += sty) {
      ctx.beginPath(); ctx.moveTo(L, py(gy)); ctx.lineTo(L + pw, py(gy)); ctx.stroke(); ctx.fillText(num(gy, dy), L - 4, py(gy));
    }
    ctx.strokeStyle = INK.zero;
    ctx.beginPath(); ctx.moveTo(px(0), T); ctx.lineTo(px(0), T + ph); ctx.moveTo(L, py(0)); ctx.lineTo(L + pw, py(0)); ctx.stroke();
    ctx.strokeStyle = INK.frame; ctx.strokeRect(L, T, pw, ph);
    ctx.save(); ctx.beginPath(); ctx.rect(L, T, pw, ph); ctx.clip();
    function trace(upto, color, width, dash) {
      ctx.strokeStyle = color; ctx.lineWidth = width; ctx.lineJoin = "round"; ctx.setLineDash(dash || []); ctx.beginPath();
      for (var j = 0; j <= upto; j++) { var u = px(X[j] * fx), v = py(Y[j] * fy); if (j === 0) ctx.moveTo(u, v); else ctx.lineTo(u, v); }
      ctx.stroke();
    }
    trace(N - 1, INK.ghost, 1.2, GHOST_DASH); trace(i, INK.trace, 1.8);
    ctx.setLineDash([]);
    ctx.beginPath(); ctx.arc(px(X[0] * fx), py(Y[0] * fy), 4, 0, 2 * Math.PI); ctx.strokeStyle = INK.start; ctx.lineWidth = 1.5; ctx.stroke();
    if (D.marker) {
      var mx = px(D.marker[0] * fx), my = py(D.marker[1] * fy);
      ctx.strokeStyle = INK.target; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(mx - 6, my); ctx.lineTo(mx + 6, my); ctx.moveTo(mx, my - 6); ctx.lineTo(mx, my + 6); ctx.stroke();
      ctx.fillStyle = INK.text; ctx.textAlign = "left"; ctx.textBaseline = "bottom"; ctx.fillText(D.markerLabel, mx + 6, my - 3);
    }
    ctx.beginPath(); ctx.arc(px(X[i] * fx), py(Y[i] * fy), 4.5, 0, 2 * Math.PI); ctx.fillStyle = INK.point; ctx.fill();
    ctx.restore();
    ctx.fillStyle = INK.textDark; ctx.font = "12px system-ui, sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "bottom";
    ctx.fillText(D.xlabel + ", " + D.xunit[1], L + pw / 2, h - 4);
    ctx.textBaseline = "top"; ctx.textAlign = "left";
    for (var m = 0; m < title.length; m++) ctx.fillText(title[m], 6, 5 + 15 * m);
    var ytext = D.ylabel + ", " + D.yunit[1], size = 12;
    while (size > 9 && ctx.measureText(ytext).width > ph) { size -= 1; ctx.font = size + "px system-ui, sans-serif"; }
    ctx.save(); ctx.translate(12, T + ph / 2); ctx.rotate(-Math.PI / 2); ctx.textAlign = "center"; ctx.textBaseline = "top";
    ctx.fillText(ytext, 0, 0); ctx.restore();
  }

  // --- layout: side by side when there is room, one under the other on a phone ---------------------------
  var sizes = { dpr: 1, b3: null, b2: null, width: -1 };
  function layout() {
    var width = root.clientWidth - 16;
    if (width <= 0 || width === sizes.width) return false;
    sizes.width = width; sizes.dpr = window.devicePixelRatio || 1;
    var side = width >= 600, w = side ? Math.floor((width - 10) / 2) : width, h3 = Math.round(Math.min(w * 0.9, 400)), h2 = side ? h3 : Math.round(Math.min(w * 0.8, 360));
    var s = Math.min(w, h3) / 2 / 1.55;
    sizes.b3 = { w: w, h: h3, cx: w / 2, cy: h3 / 2 - 0.03 * h3, s: s };
    sizes.b2 = { w: w, h: h2 };
    [[cv3, w, h3], [cv2, w, h2]].forEach(function (c) {
      c[0].style.width = c[1] + "px"; c[0].style.height = c[2] + "px";
      c[0].width = Math.round(c[1] * sizes.dpr); c[0].height = Math.round(c[2] * sizes.dpr);
    });
    return true;
  }

  // --- playing ----------------------------------------------------------------------------------------
  var frame = 0, playing = false, pos = 0, last = 0, touched = false;
  function show(i) {
    frame = Math.max(0, Math.min(N - 1, i));
    range.value = String(frame);
    var text = timeText(frame);
    out.textContent = text; range.setAttribute("aria-valuetext", text);
    if (sizes.b3) { draw3d(frame); draw2d(frame); }
  }
  function setPlaying(on) {
    playing = on;
    btnPlay.innerHTML = on ? ICON_PAUSE : ICON_PLAY;
    btnPlay.setAttribute("aria-label", on ? "Пауза" : "Відтворити");
    if (on) { if (frame >= N - 1) show(0); pos = frame; last = 0; requestAnimationFrame(tick); }
  }
  function tick(now) {
    if (!playing) return;
    if (last) pos += (now - last) / D.playMs * (N - 1);
    last = now;
    var i = Math.floor(pos);
    if (i >= N - 1) { show(N - 1); setPlaying(false); return; }
    if (i !== frame) show(i);
    requestAnimationFrame(tick);
  }
  function act(name) {
    touched = true;
    if (name === "play") setPlaying(!playing);
    else { setPlaying(false); show(name === "restart" ? 0 : name === "end" ? N - 1 : frame + (name === "forward" ? 1 : -1)); }
  }
  root.querySelectorAll("button[data-act]").forEach(function (b) {
    b.addEventListener("click", function () { act(b.getAttribute("data-act")); });
  });
  range.addEventListener("input", function () { touched = true; setPlaying(false); show(parseInt(range.value, 10)); });
  root.addEventListener("keydown", function (e) {
    var tag = e.target.tagName;
    if (tag === "INPUT" || (tag === "BUTTON" && (e.key === " " || e.key === "Enter"))) return;
    var keys = { " ": "play", "k": "play", "ArrowRight": "forward", "ArrowLeft": "back", "Home": "restart", "End": "end" };
    if (!(e.key in keys) || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault(); act(keys[e.key]);
  });
  // drag the 3D view to turn it
  var drag = null;
  cv3.addEventListener("pointerdown", function (e) { drag = [e.clientX, e.clientY, cam.az, cam.el]; cv3.setPointerCapture(e.pointerId); });
  cv3.addEventListener("pointermove", function (e) {
    if (!drag) return;
    cam.az = drag[2] + (e.clientX - drag[0]) * 0.01;
    cam.el = Math.max(-1.5, Math.min(1.5, drag[3] + (e.clientY - drag[1]) * 0.01));
    draw3d(frame);
  });
  cv3.addEventListener("pointerup", function () { drag = null; });
  cv3.addEventListener("pointercancel", function () { drag = null; });

  function relayout() { if (layout()) show(frame); }
  if (typeof ResizeObserver === "function") new ResizeObserver(relayout).observe(root);
  window.addEventListener("resize", relayout);
  relayout(); show(0);

  // a printed page shows the whole motion: stopped on the last frame, the trace complete
  function toPrint() { setPlaying(false); show(N - 1); }
  window.addEventListener("beforeprint", toPrint);
  if (window.matchMedia) {
    var printing = window.matchMedia("print");
    if (printing.addEventListener) printing.addEventListener("change", function (e) { if (e.matches) toPrint(); });
  }

  // play once when the player comes into view, unless the reader asks for reduced motion or has used it already
  var reduced = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  if (D.autoplay && !reduced && typeof IntersectionObserver === "function") {
    var started = false;
    new IntersectionObserver(function (entries) {
      entries.forEach(function (en) {
        if (en.isIntersecting && !started && !touched) { started = true; setPlaying(true); }
        else if (!en.isIntersecting && playing) setPlaying(false);
      });
    }, { threshold: 0.5 }).observe(root);
  }
}
