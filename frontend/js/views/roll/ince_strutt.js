// ince_strutt: the damped Mathieu chart with the ship's operating point.

import { h, fmt, field, selectField, markField, numVal, inputValue, isNum } from "../../core/ui.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv } from "../../core/plots.js";
import { arr, inp, r3, speedField, warningsCard, qtyTable, rollCase, badge, numValOf, readNumsInto, readSpeedInto, rollAnalysis, fillNums } from "./common.js";

// ---------- Ince–Strutt chart ----------

export function buildInceStrutt(shared) {
  const { geo } = shared;
  const L = geo.L;
  const dampF = selectField({ label: "Chart damping", name: "is_damping", id: "rl-is-damping", field: "params.zeta|params.c",
    options: [["ship", "the ship's ζ (from its damping)"], ["zeta", "given ζ: c = 2ζ√δ"], ["c", "given c (constant)"], ["none", "undamped"]], value: "ship" });
  // ζ, c and the grid are built from the kind's params schema (bounds, defaults); the damping
  // choice (it maps onto zeta|c) and the ship (params.ship, nested, copied from the simulation card) are the view's.
  const schema = shared.schemas.ince_strutt;
  const zetaF = schemaField(schema, "zeta", { id: "rl-is-zeta", label: "ζ" });
  const cF = schemaField(schema, "c", { id: "rl-is-c", label: "c" });
  // The schema's default for both is null ("the ship's ζ" / no c, the "Chart damping" choice):
  // the values a "given ζ" or "given c" starts from are the view's.
  inp(zetaF).value = "0.05";
  inp(cF).value = "0.1";
  const dminF = schemaField(schema, "delta_min", { id: "rl-is-dmin", label: "δ from" });
  const dmaxF = schemaField(schema, "delta_max", { id: "rl-is-dmax", label: "δ to" });
  const emaxF = schemaField(schema, "eps_max", { id: "rl-is-emax", label: "ε to" });
  const ndF = schemaField(schema, "n_delta", { id: "rl-is-nd", label: "δ points" });
  const neF = schemaField(schema, "n_eps", { id: "rl-is-ne", label: "ε points" });
  const grid = [dminF, dmaxF, emaxF, ndF, neF];
  const gridHint = h("div", { class: "hint rl-wide", id: "rl-is-grid-hint" });
  const shipOn = h("input", { type: "checkbox", id: "rl-is-ship-on", checked: true });
  const speed = speedField({ id: "rl-is-speed", fieldName: "params.ship.speed_mps", mps: 0, L, unit: geo.model ? "mps" : "kn" });
  const headingF = field({ label: "Heading β", unit: "deg", name: "heading_deg", id: "rl-is-heading", field: "params.ship.heading_deg", value: "180", min: -360, max: 360 });
  const hF = field({ label: "Wave height H", unit: "m", name: "wave_height_m", id: "rl-is-wave-h", field: "params.ship.wave_height_m", min: 0, value: isNum(L) ? inputValue(r3(0.0239 * L)) : "" });
  const lamF = field({ label: "Wave length λ", unit: "m", name: "wave_length_m", id: "rl-is-wave-len", field: "params.ship.wave_length_m", min: 0, placeholder: "water-line length" });
  const srcF = selectField({ label: "Speed, heading and wave", name: "ship_src", id: "rl-is-ship-src", options: [["sim", "as in the simulation card"], ["own", "given here"]], value: "sim" });
  const srcHint = h("div", { class: "hint", id: "rl-is-ship-src-hint" });
  srcF.append(srcHint);
  const ownRow = h("div", { class: "row four" }, speed.el, headingF, hF, lamF);
  const shipSet = h("fieldset", { class: "sub-fieldset inner", id: "rl-is-ship", "data-field": "params.ship" },
    h("legend", {}, h("label", {}, shipOn, "Mark the ship on a regular wave (ship card loading and damping)")),
    h("div", { class: "collapsible" }, h("div", { class: "row" }, srcF), ownRow));
  const submit = h("button", { type: "submit", class: "btn primary", id: "rl-is-submit" }, "Compute chart");
  const form = h("form", { class: "form compact rl-form", id: "rl-is-form", novalidate: true },
    h("div", { class: "row four" }, dampF, zetaF, cF, h("div", {})),
    h("div", { class: "row five" }, dminF, dmaxF, emaxF, ndF, neF),
    gridHint,
    shipSet,
    h("div", { class: "actions" }, submit, h("span", { class: "hint" }, "x'' + c x' + (δ + ε cos t) x = 0; unstable where a Floquet multiplier has |μ| > 1.")),
    h("div", { class: "form-error", role: "alert", hidden: true }));

  const simWave = () => {
    const v = (id) => ((shared.sim && shared.sim.form.querySelector(`#${id}`)) || {}).value;
    return { type: v("rl-sim-wave-type"), speed: v("rl-sim-speed"), unit: v("rl-sim-speed-unit"), heading: v("rl-sim-heading"), H: v("rl-sim-wave-h"), lam: v("rl-sim-wave-len") };
  };
  const syncSrc = () => {
    const own = inp(srcF).value === "own";
    ownRow.hidden = !own;
    if (own) {
      srcHint.textContent = "";
      return;
    }
    const w = simWave();
    srcHint.textContent = w.type === "regular"
      ? `${w.speed || 0} ${w.unit === "kn" ? "kn" : "m/s"}, β ${w.heading}°, H ${w.H} m, λ ${w.lam} m (from the simulation card)`
      : "The simulation card's sea is not a regular wave: choose one there, or give the wave here.";
  };
  function copySim() {
    const w = simWave();
    speed.set(numValOf(w.speed, w.unit));
    inp(headingF).value = w.heading;
    inp(hF).value = w.H;
    inp(lamF).value = w.lam;
  }
  inp(srcF).addEventListener("change", () => {
    if (inp(srcF).value === "own") copySim();
    syncSrc();
  });
  if (shared.sim) {
    // Follow the simulation card (built before this one), including its preset button.
    shared.sim.form.addEventListener("input", () => syncSrc());
    shared.sim.form.addEventListener("change", () => syncSrc());
    shared.sim.form.addEventListener("click", () => setTimeout(syncSrc, 0));
  }
  const sync = () => {
    syncSrc();
    const m = inp(dampF).value;
    zetaF.hidden = m !== "zeta";
    cF.hidden = m !== "c";
    shipSet.classList.toggle("off", !shipOn.checked);
    const shipOpt = inp(dampF).querySelector('option[value="ship"]');
    shipOpt.disabled = !shipOn.checked;
    if (!shipOn.checked && m === "ship") {
      inp(dampF).value = "zeta";
      sync();
      return;
    }
    const nd = numVal(inp(ndF));
    const ne = numVal(inp(neF));
    gridHint.textContent = isNum(nd) && isNum(ne) ? `${fmt(nd * ne)} grid points${nd * ne > 40000 ? " — more than the 40,000 allowed" : ""}` : "";
  };
  inp(dampF).addEventListener("change", sync);
  shipOn.addEventListener("change", sync);
  [ndF, neF].forEach((f) => inp(f).addEventListener("input", sync));

  // The ship's roll case goes under params.ship, and only when the ship is marked.
  function collect(params) {
    let ok = true;
    const m = inp(dampF).value;
    // only the damping field the choice shows is read
    if (!readSchemaFields(params, [...grid, ...(m === "zeta" ? [zetaF] : m === "c" ? [cF] : [])])) ok = false;
    if (m === "none") params.zeta = 0;
    if (shipOn.checked && inp(srcF).value === "sim") {
      if (simWave().type !== "regular") {
        markField(srcF, "The simulation card's sea is not a regular wave: choose a regular wave there, or give the wave here.");
        ok = false;
      } else copySim();
    }
    if (shipOn.checked) {
      const base = rollCase(shared);
      if (!base) ok = false;
      const s = { ...(base || {}) };
      if (!readSpeedInto(speed, s)) ok = false;
      if (!readNumsInto(s, [[headingF, "heading_deg", "Heading"], [hF, "wave_height_m", "Wave height"], [lamF, "wave_length_m", "Wave length"]])) ok = false;
      params.ship = s;
      // "the ship's ζ": zeta 0 and no c lets the job take it from the ship's damping.
      if (m === "ship") delete params.zeta;
      if (m === "none") params.c = 0;
      if (m === "none") delete params.zeta;
    }
    return ok;
  }
  function fill(p) {
    inp(dampF).value = p.c === 0 && p.ship ? "none" : isNum(p.c) ? "c" : isNum(p.zeta) && p.zeta > 0 ? "zeta" : p.ship ? "ship" : "none";
    if (isNum(p.c)) inp(cF).value = inputValue(p.c);
    if (isNum(p.zeta) && p.zeta > 0) inp(zetaF).value = inputValue(p.zeta);
    fillSchemaFields(p, grid);
    shipOn.checked = !!p.ship;
    if (p.ship) {
      inp(srcF).value = "own";
      speed.set(p.ship.speed_mps ?? 0);
      fillNums(p.ship, [[headingF, "heading_deg", 180], [hF, "wave_height_m"], [lamF, "wave_length_m"]]);
    }
    sync();
  }
  function resolve(f) {
    const sim = inp(srcF).value === "sim";
    if (sim && /^params\.ship\.(speed_mps|heading_deg|wave_height_m|wave_length_m)/.test(f)) return srcF;
    if (/^params\.ship\.speed_mps/.test(f)) return speed.el;
    return null;
  }
  const a = rollAnalysis({
    shared, shipCase: false, prefix: "rl-is", title: "Ince–Strutt chart", kind: "ince_strutt", usesDamping: true, form, submit, collect, fill, resolve, render: renderInceStrutt,
    sub: "Stability chart of the damped Mathieu equation (Floquet multipliers) with the ship's operating point δ = (ωφ/ωe)², ε = hδ on a regular wave.",
    empty: ["No chart yet", "Press “Compute chart”. With “Mark the ship”, the ship's GM variation on the wave, ωφ, ωe and ζ place it on the chart."],
  });
  sync();
  return a;
}

function renderInceStrutt(res, job) {
  const p = (job && job.params) || {};
  const nodes = [];
  const plots = [];
  const op = res.operating_point || null;
  const dmp = res.damping || {};
  if (op) {
    nodes.push(h("section", { class: `card verdict ${op.unstable === true ? "fail" : op.unstable === false ? "pass" : "na"}`, id: "rl-is-verdict" },
      h("strong", {}, op.unstable === true ? "Operating point unstable: parametric roll can build up" : op.unstable === false ? "Operating point stable" : "No operating point"),
      h("span", { class: "muted" }, isNum(op.delta) ? ` · δ ${fmt(op.delta, { sig: 3 })}, ε ${fmt(op.eps, { sig: 3 })}, c ${fmt(op.c, { sig: 3 })} · h = ΔGM/GM ${fmt(op.h, { sig: 3 })} · ωe/ωφ ${fmt(op.omega_e_radps / op.omega_phi_radps, { sig: 3 })}` : "")));
  }
  const wc = warningsCard("rl-is-warnings", op ? op.warnings : [], "Of the ship's operating point.");
  if (wc) nodes.push(wc);
  const card = plotCard({ id: "rl-is-plot", title: "Ince–Strutt chart", height: 460,
    subtitle: `Shaded: unstable (max |μ| > 1). Damping ${dmp.form === "c constant" ? `c = ${fmt(dmp.c, { sig: 3 })}` : `c = 2ζ√δ, ζ = ${fmt(dmp.zeta, { sig: 3 })}`}. Dotted: the tongues' roots δ = n²/4 (n = 1: ωe = 2ωφ, the principal parametric resonance; n = 2: ωe = ωφ).` });
  nodes.push(card.card);
  plots.push(card.plotEl);
  if (op) {
    const rows = [
      ["gm_calm_m", "GM in calm water", op.gm_calm_m, "m"],
      ["gm_mean_m", "Mean GM on the wave", op.gm_mean_m, "m"],
      ["delta_gm_m", "ΔGM (half the range)", op.delta_gm_m, "m"],
      ["h", "h = ΔGM / GM", op.h, "–"],
      ["wave_length_m", "Wave length λ", op.wave_length_m, "m"],
      ["omega_phi_radps", "ωφ", op.omega_phi_radps, "rad/s"],
      ["omega_e_radps", "ωe", op.omega_e_radps, "rad/s"],
      ["ratio", "ωe / ωφ", isNum(op.omega_e_radps) && isNum(op.omega_phi_radps) ? op.omega_e_radps / op.omega_phi_radps : null, "–"],
      ["zeta", "ζ (Ikeda/given, at the reference amplitude)", op.zeta, "–"],
      ["delta", "δ = (ωφ/ωe)²", op.delta, "–"],
      ["eps", "ε = hδ", op.eps, "–"],
      ["c", "c = 2ζωφ/ωe", op.c, "–"],
      ["unstable", "Mathieu (Floquet)", badge(op.unstable), ""],
    ];
    nodes.push(h("section", { class: "card", id: "rl-is-op-card" }, h("h3", {}, "The ship's operating point"), qtyTable("rl-is-op", rows)));
  }
  return { nodes, plots, ready: drawInceStrutt(card, res, op, p) };
}

function drawInceStrutt(card, res, op) {
  const delta = arr(res.delta);
  const eps = arr(res.eps);
  const z = arr(res.unstable).map((row) => arr(row).map((v) => (v ? 1 : 0)));
  const traces = [{
    type: "heatmap", x: delta, y: eps, z, zmin: 0, zmax: 1, showscale: false, name: "unstable",
    colorscale: [[0, "#ffffff"], [0.5, "#ffffff"], [0.5, "#f2b3ad"], [1, "#f2b3ad"]],
    hovertemplate: "δ = %{x:.3f}<br>ε = %{y:.3f}<br>%{customdata}<extra></extra>",
    customdata: z.map((row) => row.map((v) => (v ? "unstable" : "stable"))),
  }, {
    type: "contour", x: delta, y: eps, z, showscale: false, hoverinfo: "skip", name: "transition curves", showlegend: true, csv: false,
    contours: { coloring: "none", start: 0.5, end: 0.5, size: 1 }, line: { color: COLORS.crest, width: 1.4 },
  }, {
    x: [null], y: [null], type: "scatter", mode: "markers", name: "unstable (|μ| > 1)", marker: { symbol: "square", size: 12, color: "#f2b3ad" }, hoverinfo: "skip", csv: false,
  }];
  const shapes = [];
  const annotations = [];
  const dMax = delta.length ? delta[delta.length - 1] : 1;
  const dMin = delta.length ? delta[0] : 0;
  for (const [n, label] of [[1, "ωe = 2ωφ"], [2, "ωe = ωφ"], [3, "ωe = 2ωφ/3"]]) {
    const d0 = (n * n) / 4;
    if (d0 < dMin || d0 > dMax) continue;
    shapes.push({ type: "line", xref: "x", yref: "paper", x0: d0, x1: d0, y0: 0, y1: 1, line: { color: COLORS.muted, width: 1, dash: "dot" } });
    annotations.push({ xref: "x", yref: "paper", x: d0, y: 1, yanchor: "bottom", showarrow: false, text: `δ = ${n * n}/4: ${label}`, font: { size: 10.5, color: COLORS.muted } });
  }
  if (op && isNum(op.delta) && isNum(op.eps)) {
    const off = op.delta > dMax || op.delta < dMin || op.eps > (eps.length ? eps[eps.length - 1] : 1);
    traces.push({
      x: [op.delta], y: [op.eps], type: "scatter", mode: "markers+text", name: `ship: ${op.unstable ? "unstable" : "stable"}`,
      text: ["ship"], textposition: "top right", textfont: { size: 12, color: COLORS.ink },
      marker: { symbol: "star", size: 16, color: op.unstable ? COLORS.crest : COLORS.trough, line: { color: COLORS.ink, width: 1 } },
      hovertemplate: `ship<br>δ = %{x:.4f}<br>ε = %{y:.4f}<br>c = ${fmt(op.c, { sig: 3 })}<br>h = ${fmt(op.h, { sig: 3 })}<extra></extra>`,
    });
    if (off) {
      annotations.push({ xref: "paper", yref: "paper", x: 0.99, y: 0.98, xanchor: "right", yanchor: "top", showarrow: false, bgcolor: "rgba(255,247,224,0.95)",
        text: `the ship (δ ${fmt(op.delta, { sig: 3 })}, ε ${fmt(op.eps, { sig: 3 })}) is off the chart: widen δ or ε`, font: { size: 11.5, color: "#8a5a00" } });
    }
  }
  const layout = baseLayout({
    margin: { l: 64, r: 20, t: 34, b: 50 },
    xaxis: { title: axisTitle("δ = (ωφ/ωe)² [–]"), range: [dMin, dMax], zeroline: false },
    yaxis: { title: axisTitle("ε = hδ [–]"), range: [0, eps.length ? eps[eps.length - 1] : 1], zeroline: false },
    shapes,
    annotations,
    legend: { orientation: "h", x: 0, y: -0.16, yanchor: "top" },
  });
  card.setCsv(() => ({
    filename: "ince_strutt.csv",
    text: toCsv(["eps", "delta", "unstable"], eps.flatMap((e, i) => delta.map((d, j) => [e, d, z[i] ? z[i][j] : ""]))),
  }));
  return renderPlot(card.plotEl, traces, layout);
}
