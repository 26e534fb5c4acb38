// swarmhh-view's replay: draws one run (the data block the page carries) at
// a time t: the map (dirt frame, gaps, pillars, robots with heading, LED and
// heuristic, gripper links, falls), the timeline, the team's cleaned area
// and the heuristic usage under it, and one robot's panel. The page's script
// interface, for tests: window.replay = {duration, time(), setTime(t),
// play(), pause(), selectRobot(k), errors}.
(function () {
  "use strict";
  var errors = [];
  window.addEventListener("error", function (e) { errors.push(String(e.message)); });
  var D = JSON.parse(document.getElementById("replay-data").textContent);
  var T = D.trace;
  var W = D.arena.width_m, H = D.arena.height_m;
  var map = document.getElementById("map"), ctx = map.getContext("2d");
  var scale = Math.min(map.width / W, map.height / H);
  var LED = { 0: null, 1: "#e0201b", 2: "#21b43a", 3: "#2a62e8", 4: "#f2d21b", 5: "#ffffff" };
  var PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                 "#bcbd22", "#17becf", "#000000"];
  var hids = Object.keys(D.heuristics).map(Number).sort(function (a, b) { return a - b; });
  var hcolour = {}, hname = {};
  hids.forEach(function (id, k) { hcolour[id] = PALETTE[k % PALETTE.length]; hname[id] = D.heuristics[String(id)]; });
  var byName = {};
  hids.forEach(function (id) { byName[hname[id]] = id; });
  var now = 0, playing = false, selected = 0, last = null;

  function px(x) { return x * scale; }
  function py(y) { return (H - y) * scale; }
  // The last entry of rows ([t, ...]) at or before t, or null.
  function at(rows, t) {
    var lo = 0, hi = rows.length - 1, best = -1;
    while (lo <= hi) { var mid = (lo + hi) >> 1; if (rows[mid][0] <= t + 1e-9) { best = mid; lo = mid + 1; } else hi = mid - 1; }
    return best < 0 ? null : rows[best];
  }
  // A pose interpolated between the 1 s samples.
  function pose(rows, t) {
    var a = at(rows, t); if (!a) return rows.length ? rows[0] : null;
    var i = rows.indexOf(a); var b = rows[i + 1];
    if (!b || b[0] <= a[0]) return a;
    var f = (t - a[0]) / (b[0] - a[0]);
    var dh = Math.atan2(Math.sin(b[3] - a[3]), Math.cos(b[3] - a[3]));
    return [t, a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), a[3] + f * dh];
  }
  var dirtImages = [];
  if (T) {
    T.dirt.forEach(function (fr) {
      var bytes = atob(fr.data), c = document.createElement("canvas");
      c.width = fr.w; c.height = fr.h;
      var g = c.getContext("2d"), img = g.createImageData(fr.w, fr.h);
      for (var y = 0; y < fr.h; y++) for (var x = 0; x < fr.w; x++) {
        var d = bytes.charCodeAt(y * fr.w + x) / 255, o = ((fr.h - 1 - y) * fr.w + x) * 4;
        img.data[o] = Math.round(240 - d * (240 - 140)); img.data[o + 1] = Math.round(236 - d * (236 - 95));
        img.data[o + 2] = Math.round(226 - d * (226 - 50)); img.data[o + 3] = 255;
      }
      g.putImageData(img, 0, 0);
      dirtImages.push({ t: fr.t_s, canvas: c, w: fr.w * fr.cell_m, h: fr.h * fr.cell_m });
    });
  }
  var only = null;  // "dirt" or "robots": draw that layer alone (#only=..., for tests)
  function drawMap(t) {
    ctx.fillStyle = only === "robots" ? "#ffffff" : "#b58a55"; ctx.fillRect(0, 0, map.width, map.height);
    if (only !== "robots") drawGround(t);
    if (only !== "dirt") drawRobots(t);
  }
  function drawGround(t) {
    var di = null;
    for (var k = 0; k < dirtImages.length; k++) if (dirtImages[k].t <= t + 1e-9) di = dirtImages[k];
    if (di) { ctx.imageSmoothingEnabled = false; ctx.drawImage(di.canvas, 0, py(di.h), px(di.w), px(di.h)); }
    ctx.fillStyle = "#000";
    D.gaps.forEach(function (g) {
      if (D.gap_orientation === "vertical") ctx.fillRect(px(g[0]), 0, px(g[1] - g[0]), px(H));
      else ctx.fillRect(0, py(g[1]), px(W), px(g[1] - g[0]));
    });
    if (T) {
      var obs = at(T.obstacles.map(function (o) { return [o.t_s, o.centres]; }), t);
      if (obs) obs[1].forEach(function (c) {
        ctx.beginPath(); ctx.arc(px(c[0]), py(c[1]), px(T.obstacle_radius_m), 0, 2 * Math.PI);
        ctx.fillStyle = "#8d8d8d"; ctx.fill(); ctx.strokeStyle = "#555"; ctx.stroke();
      });
    }
  }
  function drawRobots(t) {
    if (T) {
      var s = at(T.samples, t);
      if (s) s.links.forEach(function (l) {
        var a = pose(D.poses[l[0] - 1], t), b = pose(D.poses[l[1] - 1], t);
        if (!a || !b) return;
        ctx.beginPath(); ctx.moveTo(px(a[1]), py(a[2])); ctx.lineTo(px(b[1]), py(b[2]));
        ctx.strokeStyle = "#222"; ctx.lineWidth = 5; ctx.stroke(); ctx.lineWidth = 1;
      });
    }
    var r = D.robot_radius_m;
    for (var i = 0; i < D.robots; i++) {
      var p = pose(D.poses[i], t); if (!p) continue;
      var fell = D.falls.filter(function (f) { return f.robot === i + 1 && f.time_s <= t; })[0];
      if (fell) {
        ctx.strokeStyle = "#e00"; ctx.lineWidth = 3; var q = px(r);
        ctx.beginPath(); ctx.moveTo(px(p[1]) - q, py(p[2]) - q); ctx.lineTo(px(p[1]) + q, py(p[2]) + q);
        ctx.moveTo(px(p[1]) + q, py(p[2]) - q); ctx.lineTo(px(p[1]) - q, py(p[2]) + q); ctx.stroke(); ctx.lineWidth = 1;
        continue;
      }
      var led = at(D.leds[i], t), h = at(D.heur[i], t);
      ctx.beginPath(); ctx.arc(px(p[1]), py(p[2]), px(r), 0, 2 * Math.PI);
      var fill = led ? LED[led[1]] : null;
      ctx.fillStyle = fill || "rgba(255,255,255,0.6)"; ctx.fill();
      ctx.lineWidth = 3; ctx.strokeStyle = h ? hcolour[h[1]] : "#000"; ctx.stroke(); ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(px(p[1]), py(p[2]));
      ctx.lineTo(px(p[1] + 1.6 * r * Math.cos(p[3])), py(p[2] + 1.6 * r * Math.sin(p[3])));
      ctx.strokeStyle = "#000"; ctx.lineWidth = 2; ctx.stroke(); ctx.lineWidth = 1;
      ctx.fillStyle = "#000"; ctx.font = "11px sans-serif";
      ctx.fillText(String(i + 1), px(p[1]) + px(r) + 2, py(p[2]) - px(r));
      if (i === selected) {
        ctx.beginPath(); ctx.arc(px(p[1]), py(p[2]), px(r) + 5, 0, 2 * Math.PI);
        ctx.setLineDash([3, 3]); ctx.strokeStyle = "#000"; ctx.stroke(); ctx.setLineDash([]);
      }
    }
  }
  function plotLine(canvas, rows, label, colour, t) {
    var g = canvas.getContext("2d"), w = canvas.width, h = canvas.height, m = 30;
    g.clearRect(0, 0, w, h);
    var ymax = 1e-9; rows.forEach(function (r) { ymax = Math.max(ymax, r[1]); });
    g.strokeStyle = colour; g.lineWidth = 2; g.beginPath();
    rows.forEach(function (r, k) {
      var x = m + (w - 2 * m) * r[0] / D.seconds, y = h - m / 2 - (h - m) * r[1] / ymax;
      if (k === 0) g.moveTo(x, y); else g.lineTo(x, y);
    });
    g.stroke(); g.lineWidth = 1;
    g.fillStyle = "#000"; g.font = "11px sans-serif";
    g.fillText(label + " (max " + ymax.toFixed(1) + ")", m, 12);
    var cx = m + (w - 2 * m) * t / D.seconds;
    g.strokeStyle = "#d00"; g.beginPath(); g.moveTo(cx, 0); g.lineTo(cx, h); g.stroke();
  }
  function plotUsage(canvas, t) {
    var g = canvas.getContext("2d"), w = canvas.width, h = canvas.height, m = 30;
    g.clearRect(0, 0, w, h);
    var prev = 0;
    D.usage.forEach(function (u) {
      var x0 = m + (w - 2 * m) * prev / D.seconds, x1 = m + (w - 2 * m) * u[0] / D.seconds, y = h - m / 2;
      var seg = (h - m) / Math.max(1, u[1].length);
      u[1].slice().sort().forEach(function (name) {
        g.fillStyle = byName[name] !== undefined ? hcolour[byName[name]] : "#ccc";
        g.fillRect(x0, y - seg, Math.max(1, x1 - x0), seg); y -= seg;
      });
      prev = u[0];
    });
    g.fillStyle = "#000"; g.font = "11px sans-serif";
    g.fillText("heuristic usage per interval (robots running each at the interval's end)", m, 12);
    var cx = m + (w - 2 * m) * t / D.seconds;
    g.strokeStyle = "#d00"; g.beginPath(); g.moveTo(cx, 0); g.lineTo(cx, h); g.stroke();
  }
  function legend() {
    var el = document.getElementById("legend"), html = "<b>heuristic (ring)</b>";
    hids.forEach(function (id) {
      html += '<div><span class="sw" style="background:' + hcolour[id] + '"></span>' + hname[id] + "</div>";
    });
    html += "<b>LED (fill)</b>";
    [1, 2, 3, 4, 5].forEach(function (c) {
      html += '<div><span class="sw" style="background:' + LED[c] + '"></span>' + D.led_names[c] + "</div>";
    });
    html += '<div>robots (1..' + D.robots + ') click to select; red cross: fell; black bar: gripper link</div>';
    el.innerHTML = html;
  }
  function panel(t) {
    var i = selected, el = document.getElementById("robot");
    var h = at(D.heur[i], t), rw = at(D.rewards[i], t), ms = at(D.msgs[i], t);
    var html = "<b>robot " + (i + 1) + "</b> at " + t.toFixed(1) + " s: " + (h ? hname[h[1]] + (h[2] ? " (locked)" : "") : "-") +
      "<br>last interval reward f: " + (rw ? rw[1].toFixed(4) + " m/s" : "-") +
      "<br>messages sent in the last interval: " + (ms ? ms[1] : "-");
    var fell = D.falls.filter(function (f) { return f.robot === i + 1; })[0];
    if (fell) html += "<br><b>fell at " + fell.time_s.toFixed(1) + " s</b>";
    html += "<br><br><b>heuristic history</b><table>";
    var prevH = null;
    D.heur[i].forEach(function (e) {
      var key = e[1] + "/" + e[2];
      if (e[0] <= t && key !== prevH) html += "<tr><td>" + e[0].toFixed(1) + " s</td><td>" + hname[e[1]] + (e[2] ? " (locked)" : "") + "</td></tr>";
      if (e[0] <= t) prevH = key;
    });
    html += "</table><br><b>reward per interval</b><table>";
    D.rewards[i].forEach(function (e) { if (e[0] <= t) html += "<tr><td>" + e[0].toFixed(0) + " s</td><td>" + e[1].toFixed(4) + "</td></tr>"; });
    html += "</table>";
    el.innerHTML = html;
  }
  function draw() {
    drawMap(now);
    plotLine(document.getElementById("cleaned"), D.team, "team cleaned area [m\u00b2]", "#2a62e8", now);
    plotUsage(document.getElementById("usage"), now);
    panel(now);
    document.getElementById("clock").textContent = now.toFixed(1) + " / " + D.seconds + " s";
    document.getElementById("scrub").value = String(Math.round(1000 * now / D.seconds));
  }
  function setTime(t) { now = Math.max(0, Math.min(D.seconds, Number(t))); draw(); if (typeof status === "function") status(); }
  function frame(ts) {
    if (!playing) { last = null; return; }
    if (last !== null) {
      now += (ts - last) / 1000 * Number(document.getElementById("speed").value);
      if (now >= D.seconds) { now = D.seconds; playing = false; document.getElementById("play").textContent = "play"; }
    }
    last = ts; draw();
    if (playing) requestAnimationFrame(frame);
  }
  function play() { if (!playing) { playing = true; document.getElementById("play").textContent = "pause"; requestAnimationFrame(frame); } }
  function pause() { playing = false; document.getElementById("play").textContent = "play"; }
  document.getElementById("title").textContent = "swarmhh replay: " + D.title;
  document.getElementById("play").addEventListener("click", function () { if (playing) pause(); else play(); });
  document.getElementById("scrub").addEventListener("input", function (e) { pause(); setTime(D.seconds * Number(e.target.value) / 1000); });
  map.addEventListener("click", function (e) {
    var rect = map.getBoundingClientRect(), x = (e.clientX - rect.left) / scale, y = H - (e.clientY - rect.top) / scale;
    var best = -1, bd = 1e9;
    for (var i = 0; i < D.robots; i++) {
      var p = pose(D.poses[i], now); if (!p) continue;
      var d = Math.hypot(p[1] - x, p[2] - y); if (d < bd) { bd = d; best = i; }
    }
    if (best >= 0 && bd < 1.5) { selected = best; draw(); }
  });
  if (!T) document.getElementById("note").textContent =
    "This run has no replay.json (swarmhh-sim --replay-trace): no dirt map, pillars or gripper links are shown.";
  legend();
  // #t=SECONDS[&robot=K]: open at that time (and robot), through the same interface.
  var hash = {};
  location.hash.replace(/^#/, "").split("&").forEach(function (kv) { var p = kv.split("="); if (p[0]) hash[p[0]] = p[1]; });
  if (hash.only === "dirt" || hash.only === "robots") only = hash.only;
  if (hash.robot !== undefined) selected = Math.max(0, Math.min(D.robots - 1, Number(hash.robot) - 1));
  setTime(hash.t !== undefined ? Number(hash.t) : 0);
  // The state a test reads from the DOM (chromium --dump-dom): the time shown and every script error.
  function status() {
    document.body.setAttribute("data-replay-time", now.toFixed(3));
    document.body.setAttribute("data-replay-errors", String(errors.length));
    document.body.setAttribute("data-replay-error-text", errors.join(" | "));
  }
  window.addEventListener("error", status);
  window.replay = { duration: D.seconds, time: function () { return now; }, setTime: setTime, play: play, pause: pause,
                    selectRobot: function (k) { selected = k; draw(); }, errors: errors, ready: true };
})();
