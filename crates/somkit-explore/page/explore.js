// The map explorer's script: it reads the page data that somkit wrote into the
// `som-data` element, draws the map, the scatter and the tables, and answers the mouse.
// Every number it shows was computed in Rust; here it is only counted, cut and drawn.
"use strict";
(() => {
  const SVG_NS = "http://www.w3.org/2000/svg";
  const D = JSON.parse(document.getElementById("som-data").textContent);
  const $ = (id) => document.getElementById(id);

  // ---------------------------------------------------------------- data

  /** A packed array: base64 of little-endian bytes (every browser here is little-endian). */
  function unpack(p) {
    const text = atob(p.data);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
    if (p.type === "u8") return bytes;
    if (p.type === "u32") return new Uint32Array(bytes.buffer, 0, p.len);
    if (p.type === "f32") return new Float32Array(bytes.buffer, 0, p.len);
    throw new Error("unknown array type " + p.type);
  }

  const rows = D.grid.rows;
  const cols = D.grid.cols;
  const hex = D.grid.hexagonal;
  const torus = D.grid.toroidal;
  const U = rows * cols;
  const N = D.samples;
  const dim = D.dim;
  const bmu = unpack(D.bmu);
  const dist = unpack(D.distance);
  const umatrix = unpack(D.umatrix);
  const codebook = unpack(D.codebook.q);
  const labelOf = D.labels ? unpack(D.labels.index) : null;
  const classes = D.labels ? D.labels.classes : [];
  const pixels = D.images ? unpack(D.images.pixels) : null;
  const samplesXY = unpack(D.projection.samples);
  const unitsXY = unpack(D.projection.units);
  const merges = unpack(D.ward);
  const sequential = (() => {
    const t = unpack(D.palette.sequential);
    const out = [];
    for (let i = 0; i < 256; i++) out.push(rgbHex(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
    return out;
  })();
  const categorical = D.palette.categorical;

  function rgbHex(r, g, b) {
    return "#" + [r, g, b].map((v) => v.toString(16).padStart(2, "0")).join("");
  }

  /** The sequential entry of `v` on lo..hi, as `palette::sequential_index` computes it. */
  function sequentialIndex(v, lo, hi) {
    const t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
    return Math.min(255, Math.max(0, Math.floor(t * 255 + 0.5)));
  }

  // ------------------------------------------------------ per-unit facts

  const hits = new Uint32Array(U);
  const distanceSum = new Float64Array(U);
  for (let i = 0; i < N; i++) {
    hits[bmu[i]]++;
    distanceSum[bmu[i]] += dist[i];
  }
  // The samples of unit u are members[start[u] .. start[u + 1]], nearest first.
  const start = new Uint32Array(U + 1);
  for (let u = 0; u < U; u++) start[u + 1] = start[u] + hits[u];
  const members = new Uint32Array(N);
  {
    const next = start.slice(0, U);
    for (let i = 0; i < N; i++) members[next[bmu[i]]++] = i;
    for (let u = 0; u < U; u++) {
      if (hits[u] > 1) members.subarray(start[u], start[u + 1]).sort((a, b) => dist[a] - dist[b] || a - b);
    }
  }
  const samplesOf = (u) => members.subarray(start[u], start[u + 1]);

  /** Label counts of a unit's samples, most frequent first (ties to the lower class). */
  function labelCounts(u) {
    if (!labelOf) return [];
    const counts = new Map();
    for (const i of samplesOf(u)) counts.set(labelOf[i], (counts.get(labelOf[i]) || 0) + 1);
    return [...counts].sort((a, b) => b[1] - a[1] || a[0] - b[0]);
  }
  const majority = new Int32Array(U).fill(-1);
  if (labelOf) for (let u = 0; u < U; u++) if (hits[u] > 0) majority[u] = labelCounts(u)[0][0];

  // ------------------------------------------------------------ clusters

  let k = D.clusters.k;
  let cluster = cut(k);

  /** The Ward tree's partition into k clusters: its first U − k merges, numbered by
   * first appearance (as `WardTree::cut` does). */
  function cut(count) {
    const parent = new Int32Array(U);
    for (let u = 0; u < U; u++) parent[u] = u;
    for (let m = 0; m < U - count; m++) parent[merges[2 * m + 1]] = merges[2 * m];
    for (let u = 0; u < U; u++) parent[u] = parent[parent[u]];
    const ids = new Map();
    const out = new Uint32Array(U);
    for (let u = 0; u < U; u++) {
      if (!ids.has(parent[u])) ids.set(parent[u], ids.size);
      out[u] = ids.get(parent[u]);
    }
    return out;
  }

  // ------------------------------------------------------------ geometry

  const R = 1 / Math.sqrt(3); // hexagon circumradius: neighbours 1 apart
  const ROW = hex ? Math.sqrt(3) / 2 : 1;
  const rowOf = (u) => Math.floor(u / cols);
  const colOf = (u) => u % cols;

  function centre(u) {
    const r = rowOf(u);
    return [colOf(u) + (hex && r % 2 === 1 ? 0.5 : 0), r * ROW];
  }

  /** Corners in order; edge e runs from corner e to corner e + 1. */
  function corners(u) {
    const [x, y] = centre(u);
    if (!hex) return [[x - 0.5, y - 0.5], [x + 0.5, y - 0.5], [x + 0.5, y + 0.5], [x - 0.5, y + 0.5]];
    const out = [];
    for (let i = 0; i < 6; i++) {
      const a = ((-90 + 60 * i) * Math.PI) / 180;
      out.push([x + R * Math.cos(a), y + R * Math.sin(a)]);
    }
    return out;
  }

  // (row, column) steps across each edge: squares top, right, bottom, left; hexagons
  // north-east, east, south-east, south-west, west, north-west (even and odd rows).
  const SQUARE_STEPS = [[-1, 0], [0, 1], [1, 0], [0, -1]];
  const HEX_EVEN = [[-1, 0], [0, 1], [1, 0], [1, -1], [0, -1], [-1, -1]];
  const HEX_ODD = [[-1, 1], [0, 1], [1, 1], [1, 0], [0, -1], [-1, 0]];

  /** The unit on the other side of edge e of unit u (wrapping on a torus), or -1. */
  function across(u, e) {
    const r = rowOf(u);
    const steps = hex ? (r % 2 === 1 ? HEX_ODD : HEX_EVEN) : SQUARE_STEPS;
    let r2 = r + steps[e][0];
    let c2 = colOf(u) + steps[e][1];
    if (torus) {
      r2 = (r2 + rows) % rows;
      c2 = (c2 + cols) % cols;
    } else if (r2 < 0 || r2 >= rows || c2 < 0 || c2 >= cols) {
      return -1;
    }
    return r2 * cols + c2;
  }

  // ---------------------------------------------------------------- map

  const svg = $("map");
  const box = hex
    ? [-0.5, -R, cols + 0.5, (rows - 1) * ROW + 2 * R]
    : [-0.5, -0.5, cols, rows];
  svg.setAttribute("viewBox", box.map((v) => v.toFixed(4)).join(" "));
  const cellGroup = document.createElementNS(SVG_NS, "g");
  cellGroup.id = "cells";
  cellGroup.setAttribute("shape-rendering", "crispEdges"); // no seams between cells
  svg.appendChild(cellGroup);
  const cells = [];
  for (let u = 0; u < U; u++) {
    let el;
    if (hex) {
      el = document.createElementNS(SVG_NS, "polygon");
      el.setAttribute("points", corners(u).map((p) => p[0].toFixed(4) + "," + p[1].toFixed(4)).join(" "));
    } else {
      el = document.createElementNS(SVG_NS, "rect");
      el.setAttribute("x", colOf(u) - 0.5);
      el.setAttribute("y", rowOf(u) - 0.5);
      el.setAttribute("width", 1);
      el.setAttribute("height", 1);
    }
    el.setAttribute("class", "cell");
    el.dataset.u = u;
    cellGroup.appendChild(el);
    cells.push(el);
  }
  const overlay = (tag, id, width) => {
    const el = document.createElementNS(SVG_NS, tag);
    el.id = id;
    el.setAttribute("class", "overlay");
    if (width) el.setAttribute("stroke-width", width);
    svg.appendChild(el);
    return el;
  };
  const bordersPath = overlay("path", "borders", 0.14);
  const selectionPath = overlay("path", "selection", 0.16);
  const hoverPath = overlay("path", "hover", 0.1);
  const brushRect = document.createElementNS(SVG_NS, "rect");
  brushRect.id = "brush";
  brushRect.setAttribute("stroke-width", 0.06);
  brushRect.setAttribute("visibility", "hidden");
  svg.appendChild(brushRect);

  const outline = (units) =>
    units.map((u) => "M" + corners(u).map((p) => p[0].toFixed(3) + " " + p[1].toFixed(3)).join("L") + "Z").join("");

  function drawBorders() {
    if (!$("boundaries").checked) {
      bordersPath.setAttribute("d", "");
      return;
    }
    let d = "";
    for (let u = 0; u < U; u++) {
      const c = corners(u);
      for (let e = 0; e < c.length; e++) {
        const v = across(u, e);
        if (v >= 0 && cluster[v] !== cluster[u]) {
          const a = c[e];
          const b = c[(e + 1) % c.length];
          d += "M" + a[0].toFixed(3) + " " + a[1].toFixed(3) + "L" + b[0].toFixed(3) + " " + b[1].toFixed(3);
        }
      }
    }
    bordersPath.setAttribute("d", d);
  }

  // -------------------------------------------------------------- colours

  const modes = [
    ["umatrix", "U-matrix"],
    ["hits", "hits"],
    ["plane", "component plane"],
    ["cluster", "cluster"],
  ];
  if (labelOf) modes.push(["label", "majority label"]);
  for (const [id, name] of modes) $("colour-by").add(new Option(name, id));
  D.features.forEach((name, f) => $("feature").add(new Option(name, f)));
  let unitColour = new Array(U);

  function range(values) {
    let lo = Infinity;
    let hi = -Infinity;
    for (const v of values) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    return [lo, hi];
  }
  const umatrixRange = range(umatrix);
  const hitsRange = [0, range(hits)[1]];

  /** Colours of every unit in the current mode, and the colour bar or legend. */
  function colourUnits() {
    const mode = $("colour-by").value;
    $("feature-control").hidden = mode !== "plane";
    if (mode === "umatrix" || mode === "hits") {
      const values = mode === "umatrix" ? umatrix : hits;
      const [lo, hi] = mode === "umatrix" ? umatrixRange : hitsRange;
      for (let u = 0; u < U; u++) unitColour[u] = sequential[sequentialIndex(values[u], lo, hi)];
      colourBar(mode === "umatrix" ? "U-matrix" : "hits", lo, hi);
    } else if (mode === "plane") {
      const f = Number($("feature").value);
      for (let u = 0; u < U; u++) unitColour[u] = sequential[codebook[u * dim + f]];
      colourBar(D.features[f], D.codebook.lo[f], D.codebook.hi[f]);
    } else if (mode === "cluster") {
      for (let u = 0; u < U; u++) unitColour[u] = categorical[cluster[u] % categorical.length];
      legend([...Array(Math.min(k, 40)).keys()].map((c) => ["cluster " + c, categorical[c % categorical.length]]), k);
    } else {
      for (let u = 0; u < U; u++) unitColour[u] = majority[u] < 0 ? D.palette.empty : categorical[majority[u] % categorical.length];
      const items = classes.slice(0, 40).map((name, c) => [name, categorical[c % categorical.length]]);
      items.push(["no samples", D.palette.empty]);
      legend(items, classes.length + 1);
    }
    for (let u = 0; u < U; u++) cells[u].setAttribute("fill", unitColour[u]);
    drawScatter();
  }

  function colourBar(name, lo, hi) {
    const bar = $("colour-bar");
    bar.textContent = "";
    const canvas = document.createElement("canvas");
    canvas.width = 256;
    canvas.height = 1;
    const ctx = canvas.getContext("2d");
    for (let i = 0; i < 256; i++) {
      ctx.fillStyle = sequential[i];
      ctx.fillRect(i, 0, 1, 1);
    }
    bar.append(name + ": " + format(lo), canvas, format(hi));
  }

  function legend(items, total) {
    const bar = $("colour-bar");
    bar.textContent = "";
    for (const [name, colour] of items) {
      const item = document.createElement("span");
      item.className = "legend-item";
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = colour;
      item.append(swatch, name);
      bar.append(item);
    }
    if (total > items.length) bar.append("… " + (total - items.length) + " more");
  }

  function format(v) {
    if (v === null || v === undefined || Number.isNaN(v)) return "—";
    if (Number.isInteger(v)) return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : v.toPrecision(4);
  }

  // ------------------------------------------------------------ selection

  const selection = { units: new Set(), samples: new Uint8Array(N), count: 0 };

  function select(units, samples, title) {
    selection.units = new Set(units);
    selection.samples.fill(0);
    for (const i of samples) selection.samples[i] = 1;
    selection.count = samples.length;
    selectionPath.setAttribute("d", outline([...selection.units]));
    listSamples(samples, title);
    drawScatter();
  }

  function selectUnits(units, title) {
    const samples = [];
    for (const u of units) for (const i of samplesOf(u)) samples.push(i);
    select(units, samples, title);
  }

  function selectSamples(samples, title) {
    const units = [...new Set(Array.from(samples, (i) => bmu[i]))].sort((a, b) => a - b);
    select(units, samples, title);
  }

  function clearSelection() {
    select([], [], "Samples");
  }

  const LIST_LIMIT = 500;

  function listSamples(samples, title) {
    $("samples-title").textContent = title;
    const list = $("sample-list");
    list.textContent = "";
    if (samples.length === 0) return;
    const table = document.createElement("table");
    const head = table.insertRow();
    for (const h of ["row", "unit", "label", "distance"].concat(pixels ? ["image"] : [])) {
      const th = document.createElement("th");
      th.textContent = h;
      head.appendChild(th);
    }
    for (const i of samples.slice(0, LIST_LIMIT)) {
      const tr = table.insertRow();
      tr.dataset.row = i;
      tr.insertCell().textContent = i;
      tr.insertCell().textContent = bmu[i];
      tr.insertCell().textContent = labelOf ? classes[labelOf[i]] : "";
      const d = tr.insertCell();
      d.className = "num";
      d.textContent = format(dist[i]);
      if (pixels) tr.insertCell().appendChild(image((p) => pixels[i * dim + p], 2));
    }
    list.appendChild(table);
    if (samples.length > LIST_LIMIT) {
      const more = document.createElement("p");
      more.className = "hint";
      more.textContent = "The first " + LIST_LIMIT + " of " + samples.length + " samples.";
      list.appendChild(more);
    }
  }

  /** A canvas of one image; value(p) is the byte of value p (pixel by pixel, channels
   * innermost). */
  function image(value, scale) {
    const { width, height, channels } = D.images;
    const canvas = document.createElement("canvas");
    canvas.width = width;
    canvas.height = height;
    const side = Math.max(width, height);
    const zoom = Math.max(scale, Math.round((28 * scale) / side));
    canvas.style.width = width * zoom + "px";
    canvas.style.height = height * zoom + "px";
    const ctx = canvas.getContext("2d");
    const img = ctx.createImageData(width, height);
    for (let p = 0; p < width * height; p++) {
      for (let c = 0; c < 3; c++) img.data[4 * p + c] = value(channels === 3 ? 3 * p + c : p);
      img.data[4 * p + 3] = 255;
    }
    ctx.putImageData(img, 0, 0);
    return canvas;
  }

  /** The codebook vector of unit u as an image, on the samples' grey range. */
  function prototype(u) {
    const { lo, hi } = D.images;
    return image((p) => {
      const f = p;
      const v = D.codebook.lo[f] + (codebook[u * dim + f] / 255) * (D.codebook.hi[f] - D.codebook.lo[f]);
      return hi > lo ? Math.min(255, Math.max(0, Math.floor(((v - lo) / (hi - lo)) * 255 + 0.5))) : 0;
    }, 4);
  }

  // ---------------------------------------------------------------- hover

  let hovered = -1;

  function showUnit(u) {
    const info = $("hover-info");
    info.textContent = "";
    hoverPath.setAttribute("d", u < 0 ? "" : outline([u]));
    if (u < 0) return;
    const dl = document.createElement("dl");
    const row = (name, value, id) => {
      const dt = document.createElement("dt");
      dt.textContent = name;
      const dd = document.createElement("dd");
      dd.textContent = value;
      if (id) dd.id = id;
      dl.append(dt, dd);
    };
    row("unit", u + " (row " + rowOf(u) + ", column " + colOf(u) + ")", "hover-unit");
    row("hits", String(hits[u]), "hover-hits");
    row("mean distance", hits[u] ? format(distanceSum[u] / hits[u]) : "—", "hover-distance");
    row("U-matrix", format(umatrix[u]));
    row("cluster", cluster[u] + " of " + k);
    if (labelOf) {
      const counts = labelCounts(u);
      row("labels", counts.length ? counts.map(([c, n]) => classes[c] + ": " + n).join(", ") : "—", "hover-labels");
    }
    info.appendChild(dl);
    if (pixels) info.appendChild(prototype(u));
  }

  // ---------------------------------------------------- map mouse events

  let mapDrag = null;

  function svgPoint(ev) {
    const pt = svg.createSVGPoint();
    pt.x = ev.clientX;
    pt.y = ev.clientY;
    return pt.matrixTransform(svg.getScreenCTM().inverse());
  }

  const unitOf = (target) => (target && target.dataset && target.dataset.u !== undefined ? Number(target.dataset.u) : -1);

  svg.addEventListener("mousemove", (ev) => {
    const t0 = performance.now();
    if (mapDrag) {
      const p = svgPoint(ev);
      mapDrag.end = p;
      mapDrag.moved = mapDrag.moved || Math.hypot(ev.clientX - mapDrag.x, ev.clientY - mapDrag.y) > 3;
      const x = Math.min(mapDrag.start.x, p.x);
      const y = Math.min(mapDrag.start.y, p.y);
      brushRect.setAttribute("x", x);
      brushRect.setAttribute("y", y);
      brushRect.setAttribute("width", Math.abs(p.x - mapDrag.start.x));
      brushRect.setAttribute("height", Math.abs(p.y - mapDrag.start.y));
      brushRect.setAttribute("visibility", mapDrag.moved ? "visible" : "hidden");
      return;
    }
    const u = unitOf(ev.target);
    if (u !== hovered) {
      hovered = u;
      showUnit(u);
    }
    const now = performance.now();
    api.lastHover = { unit: u, handlerMs: now - t0, sinceEventMs: now - ev.timeStamp };
  });
  svg.addEventListener("mouseleave", () => {
    if (!mapDrag) {
      hovered = -1;
      showUnit(-1);
      $("hover-info").textContent = "Hover a cell.";
    }
  });
  svg.addEventListener("mousedown", (ev) => {
    if (ev.button !== 0) return;
    ev.preventDefault();
    const p = svgPoint(ev);
    mapDrag = { start: p, end: p, x: ev.clientX, y: ev.clientY, moved: false, unit: unitOf(ev.target) };
  });
  window.addEventListener("mouseup", (ev) => {
    if (!mapDrag) return;
    const drag = mapDrag;
    mapDrag = null;
    brushRect.setAttribute("visibility", "hidden");
    if (!drag.moved) {
      const u = unitOf(ev.target) >= 0 ? unitOf(ev.target) : drag.unit;
      if (u >= 0) selectUnits([u], "Unit " + u + " (row " + rowOf(u) + ", column " + colOf(u) + "): " + hits[u] + " samples");
      return;
    }
    const [x0, x1] = [Math.min(drag.start.x, drag.end.x), Math.max(drag.start.x, drag.end.x)];
    const [y0, y1] = [Math.min(drag.start.y, drag.end.y), Math.max(drag.start.y, drag.end.y)];
    const units = [];
    for (let u = 0; u < U; u++) {
      const [cx, cy] = centre(u);
      if (cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1) units.push(u);
    }
    selectUnits(units, units.length + " cells: " + units.reduce((s, u) => s + hits[u], 0) + " samples");
  });

  // -------------------------------------------------------------- scatter

  const canvas = $("scatter");
  const ctx = canvas.getContext("2d");
  const W = canvas.width;
  const H = canvas.height;
  const PAD = 12;
  const transform = (() => {
    const xs = [];
    const ys = [];
    for (const xy of [samplesXY, unitsXY]) {
      const [xlo, xhi] = range(xy.filter((_, i) => i % 2 === 0));
      const [ylo, yhi] = range(xy.filter((_, i) => i % 2 === 1));
      xs.push(xlo, xhi);
      ys.push(ylo, yhi);
    }
    const [xmin, xmax] = range(xs);
    const [ymin, ymax] = range(ys);
    return {
      xmin,
      ymin,
      sx: (W - 2 * PAD) / (xmax > xmin ? xmax - xmin : 1),
      sy: (H - 2 * PAD) / (ymax > ymin ? ymax - ymin : 1),
      pad: PAD,
      height: H,
    };
  })();
  const screenX = (x) => transform.pad + (x - transform.xmin) * transform.sx;
  const screenY = (y) => transform.height - transform.pad - (y - transform.ymin) * transform.sy;
  const px = new Float32Array(N);
  const py = new Float32Array(N);
  for (let i = 0; i < N; i++) {
    px[i] = screenX(samplesXY[2 * i]);
    py[i] = screenY(samplesXY[2 * i + 1]);
  }
  if (D.projection.axes < 2) $("scatter-title").textContent = "Samples on their first principal component";

  let scatterDrag = null;

  function drawScatter() {
    ctx.clearRect(0, 0, W, H);
    if ($("show-grid").checked) drawUnitGrid();
    const any = selection.count > 0;
    const size = N > 5000 ? 2 : 3;
    for (let i = 0; i < N; i++) {
      if (any && selection.samples[i]) continue;
      ctx.fillStyle = any ? "#cfcfcf" : unitColour[bmu[i]];
      ctx.fillRect(px[i] - size / 2, py[i] - size / 2, size, size);
    }
    if (any) {
      for (let i = 0; i < N; i++) {
        if (!selection.samples[i]) continue;
        ctx.fillStyle = "#d62728";
        ctx.fillRect(px[i] - 2, py[i] - 2, 4, 4);
      }
    }
    if (scatterDrag && scatterDrag.moved) {
      ctx.strokeStyle = "#d62728";
      ctx.fillStyle = "rgba(214, 39, 40, 0.1)";
      const [x, y, w, h] = dragRect(scatterDrag);
      ctx.fillRect(x, y, w, h);
      ctx.strokeRect(x, y, w, h);
    }
  }

  /** The map's grid drawn through its codebook vectors' projections. */
  function drawUnitGrid() {
    ctx.strokeStyle = "rgba(0, 0, 0, 0.18)";
    ctx.lineWidth = 1;
    ctx.beginPath();
    const forward = hex ? [1, 2, 3] : [1, 2];
    for (let u = 0; u < U; u++) {
      for (const e of forward) {
        const v = torus ? -1 : across(u, e);
        if (v < 0) continue;
        ctx.moveTo(screenX(unitsXY[2 * u]), screenY(unitsXY[2 * u + 1]));
        ctx.lineTo(screenX(unitsXY[2 * v]), screenY(unitsXY[2 * v + 1]));
      }
    }
    ctx.stroke();
  }

  function canvasPoint(ev) {
    const r = canvas.getBoundingClientRect();
    return [((ev.clientX - r.left) * W) / r.width, ((ev.clientY - r.top) * H) / r.height];
  }

  function dragRect(drag) {
    return [
      Math.min(drag.x0, drag.x1),
      Math.min(drag.y0, drag.y1),
      Math.abs(drag.x1 - drag.x0),
      Math.abs(drag.y1 - drag.y0),
    ];
  }

  canvas.addEventListener("mousedown", (ev) => {
    if (ev.button !== 0) return;
    ev.preventDefault();
    const [x, y] = canvasPoint(ev);
    scatterDrag = { x0: x, y0: y, x1: x, y1: y, moved: false };
  });
  canvas.addEventListener("mousemove", (ev) => {
    if (!scatterDrag) return;
    [scatterDrag.x1, scatterDrag.y1] = canvasPoint(ev);
    scatterDrag.moved = scatterDrag.moved || Math.hypot(scatterDrag.x1 - scatterDrag.x0, scatterDrag.y1 - scatterDrag.y0) > 3;
    drawScatter();
  });
  window.addEventListener("mouseup", () => {
    if (!scatterDrag) return;
    const drag = scatterDrag;
    scatterDrag = null;
    if (!drag.moved) {
      drawScatter();
      return;
    }
    const [x, y, w, h] = dragRect(drag);
    api.lastBrush = [x, y, w, h];
    const samples = [];
    for (let i = 0; i < N; i++) if (px[i] >= x && px[i] <= x + w && py[i] >= y && py[i] <= y + h) samples.push(i);
    selectSamples(samples, samples.length + " samples in " + new Set(samples.map((i) => bmu[i])).size + " cells");
  });

  // ----------------------------------------------------- measures, history

  function drawMeasures() {
    const table = $("measures");
    const head = table.insertRow();
    for (const h of ["measure", "value", ""]) {
      const th = document.createElement("th");
      th.textContent = h;
      head.appendChild(th);
    }
    for (const m of D.measures) {
      const tr = table.insertRow();
      tr.dataset.measure = m.name;
      tr.insertCell().textContent = m.name;
      const v = tr.insertCell();
      v.className = "num";
      v.textContent = m.value === null ? "—" : format(m.value);
      tr.insertCell().textContent = m.note;
    }
  }

  function drawHistory() {
    const box = $("history");
    for (const curve of D.history) {
      if (curve.points.length === 0) continue;
      const figure = document.createElement("figure");
      const caption = document.createElement("figcaption");
      caption.textContent = curve.name + " by epoch";
      const chart = document.createElementNS(SVG_NS, "svg");
      chart.setAttribute("viewBox", "0 0 300 130");
      const [x0, x1] = range(curve.points.map((p) => p[0]));
      const [y0, y1] = range(curve.points.map((p) => p[1]));
      const sx = (x) => 40 + ((x - x0) / (x1 > x0 ? x1 - x0 : 1)) * 250;
      const sy = (y) => 110 - ((y - y0) / (y1 > y0 ? y1 - y0 : 1)) * 100;
      const line = document.createElementNS(SVG_NS, "polyline");
      line.setAttribute("points", curve.points.map((p) => sx(p[0]).toFixed(1) + "," + sy(p[1]).toFixed(1)).join(" "));
      chart.appendChild(line);
      const label = (x, y, text, anchor) => {
        const t = document.createElementNS(SVG_NS, "text");
        t.setAttribute("x", x);
        t.setAttribute("y", y);
        t.setAttribute("text-anchor", anchor);
        t.textContent = text;
        chart.appendChild(t);
      };
      label(36, 14, format(y1), "end");
      label(36, 112, format(y0), "end");
      label(40, 126, format(x0), "start");
      label(290, 126, format(x1), "end");
      figure.append(caption, chart);
      box.appendChild(figure);
    }
  }

  // ----------------------------------------------------------------- start

  $("title").textContent = D.title;
  $("summary").textContent =
    rows + " × " + cols + " " + (hex ? "hexagonal" : "rectangular") + (torus ? " toroidal" : "") + " map (" + U +
    " units); " + N + " samples of dimension " + dim + (labelOf ? ", " + classes.length + " classes" : "") +
    "; clusters: grid-restricted Ward, opened at k = " + D.clusters.k + " (lowest Davies–Bouldin index).";
  const slider = $("k");
  slider.max = D.clusters.max_k;
  slider.value = k;
  $("k-value").textContent = k;
  slider.addEventListener("input", () => {
    k = Number(slider.value);
    $("k-value").textContent = k;
    cluster = cut(k);
    drawBorders();
    if ($("colour-by").value === "cluster") colourUnits();
  });
  $("boundaries").addEventListener("change", drawBorders);
  $("colour-by").addEventListener("change", colourUnits);
  $("feature").addEventListener("change", colourUnits);
  $("show-grid").addEventListener("change", drawScatter);
  $("clear").addEventListener("click", clearSelection);

  /** What the page's tests read: never needed by a reader of the page. */
  const api = {
    units: U,
    samples: N,
    lastHover: null,
    lastBrush: null,
    scatterTransform: transform,
    clusters: () => Array.from(cluster),
    selection: () => ({
      units: [...selection.units].sort((a, b) => a - b),
      samples: Array.from(selection.samples.keys()).filter((i) => selection.samples[i]),
    }),
    ready: false,
  };
  window.somExplore = api;

  colourUnits();
  drawBorders();
  drawMeasures();
  drawHistory();
  api.ready = true;
})();
