// susceptibility_map: roll amplitude over speed x wave per wave height (a fanned-out job).

import { h, fmt, field, selectField, markField, inputValue, isNum } from "../../core/ui.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv } from "../../core/plots.js";
import { fnToMps, mpsToFn, waveLength, waveOmega, KNOT } from "../../core/units.js";
import { arr, num, inp, r3, parseList, warningsCard, rollAnalysis } from "./common.js";

// ---------- susceptibility map ----------

export function buildSusceptibility(shared) {
  const { geo } = shared;
  const L = geo.L;
  const unit0 = geo.model ? "mps" : "kn";
  const fnList = [0, 0.04, 0.08, 0.12, 0.16, 0.2];
  const speeds0 = unit0 === "kn" ? [0, 4, 8, 12, 16, 20] : fnList.map((f) => r3(fnToMps(f, L || 1)));
  // The scalars (heading, wave axis, duration, step, φ₀, heel step) are built from the kind's params
  // schema (units, bounds, defaults, choices); the unit toggle and the three lists are the view's.
  const schema = shared.schemas.susceptibility_map;
  const headingF = schemaField(schema, "heading_deg", { id: "rl-sm-heading", label: "Wave heading β", hint: "180 head, 0 following seas" });
  const unitF = selectField({ label: "Speeds in", name: "speed_unit", id: "rl-sm-speed-unit", options: [["kn", "knots"], ["mps", "m/s"]], value: unit0 });
  const speedsF = field({ label: "Speeds", name: "speeds", id: "rl-sm-speeds", field: "params.speeds_mps", type: "text", value: speeds0.join(", "), inputAttrs: { autocomplete: "off", spellcheck: "false" }, hint: " " });
  const heightsF = field({ label: "Wave heights H", unit: "m", name: "heights", id: "rl-sm-heights", field: "params.heights_m", type: "text",
    value: isNum(L) ? [0.012, 0.024, 0.036].map((f) => inputValue(r3(f * L))).join(", ") : "", inputAttrs: { autocomplete: "off", spellcheck: "false" }, hint: "Crest to trough; at most 10." });
  const xAxisF = schemaField(schema, "x_axis", { id: "rl-sm-xaxis", label: "Waves given as", choices: { lambda_over_L: "λ/L [–]", omega_radps: "ω [rad/s]" } });
  const xF = field({ label: "Wave lengths / frequencies", name: "x_values", id: "rl-sm-x", field: "params.x_values", type: "text", value: "0.6, 0.8, 1, 1.2, 1.4", inputAttrs: { autocomplete: "off", spellcheck: "false" }, hint: " " });
  const durF = schemaField(schema, "duration_s", { id: "rl-sm-duration", label: "Duration (optional)", placeholder: "40 Tφ" });
  const dtF = schemaField(schema, "dt_s", { id: "rl-sm-dt", label: "Time step (optional)", placeholder: "Tφ/60" });
  const phi0F = schemaField(schema, "initial_roll_deg", { id: "rl-sm-phi0", label: "Initial roll φ₀" });
  const stepF = schemaField(schema, "heel_step_deg", { id: "rl-sm-heel-step", label: "Heel step of the GZ tables" });
  const fields = [headingF, xAxisF, durF, dtF, phi0F, stepF];
  const countHint = h("div", { class: "hint rl-wide", id: "rl-sm-count" });
  const submit = h("button", { type: "submit", class: "btn primary", id: "rl-sm-submit" }, "Compute map");
  const form = h("form", { class: "form compact rl-form", id: "rl-sm-form", novalidate: true },
    h("div", { class: "row four" }, headingF, unitF, speedsF, heightsF),
    h("div", { class: "row four" }, xAxisF, xF, h("div", {}), h("div", {})),
    h("div", { class: "row four" }, durF, dtF, phi0F, stepF),
    countHint,
    h("div", { class: "actions" }, submit, h("span", { class: "hint" }, "1-DOF roll on each regular wave at every speed; the amplitude is the largest |roll| in the last quarter of each record.")),
    h("div", { class: "form-error", role: "alert", hidden: true }));
  const toMps = (v, u = inp(unitF).value) => (u === "kn" ? v * KNOT : v);
  const lists = () => ({ s: parseList(inp(speedsF).value, "Speeds"), hh: parseList(inp(heightsF).value, "Wave heights"), x: parseList(inp(xF).value, "Wave values") });
  const sync = () => {
    const { s, hh, x } = lists();
    const xAx = inp(xAxisF).value;
    const sh = speedsF.querySelector(".hint");
    sh.textContent = s.err ? "Comma-separated, increasing." : (isNum(L) ? `Fn ${s.list.map((v) => fmt(mpsToFn(toMps(v), L), { sig: 2 })).join(", ")}` : "");
    const xh = xF.querySelector(".hint");
    if (x.err || !x.list.length || !isNum(L)) xh.textContent = "Comma-separated, increasing.";
    else if (xAx === "lambda_over_L") xh.textContent = `λ = ${x.list.map((v) => fmt(v * L, { sig: 3 })).join(", ")} m`;
    else xh.textContent = `λ/L = ${x.list.map((w) => fmt(waveLength(w) / L, { sig: 3 })).join(", ")}`;
    if (!s.err && !hh.err && !x.err) {
      const n = s.list.length * hh.list.length * x.list.length;
      countHint.textContent = `${n} simulations in ${hh.list.length * x.list.length} parts (one restoring table per height and wave)${n > 2000 ? " — more than the 2,000 allowed" : ""}.`;
    } else countHint.textContent = "";
  };
  [speedsF, heightsF, xF].forEach((f) => inp(f).addEventListener("input", sync));
  let lastUnit = inp(unitF).value;
  inp(unitF).addEventListener("change", () => {
    const u = inp(unitF).value;
    const r = parseList(inp(speedsF).value, "Speeds");
    if (!r.err) inp(speedsF).value = r.list.map((v) => inputValue(Number((toMps(v, lastUnit) / (u === "kn" ? KNOT : 1)).toPrecision(4)))).join(", ");
    lastUnit = u;
    sync();
  });
  let lastX = inp(xAxisF).value;
  inp(xAxisF).addEventListener("change", () => {
    const m = inp(xAxisF).value;
    const r = parseList(inp(xF).value, "x");
    if (m !== lastX && !r.err && isNum(L) && r.list.every((v) => v > 0)) {
      // λ/L and ω run opposite ways: keep the list increasing.
      const conv = m === "omega_radps" ? (v) => waveOmega(v * L) : (w) => waveLength(w) / L;
      inp(xF).value = r.list.map((v) => inputValue(r3(conv(v)))).reverse().join(", ");
    }
    lastX = m;
    sync();
  });

  function collect(params) {
    let ok = readSchemaFields(params, fields);
    const { s, hh, x } = lists();
    for (const [r, f, k, conv] of [[s, speedsF, "speeds_mps", (v) => Number(toMps(v).toPrecision(10))], [hh, heightsF, "heights_m", (v) => v], [x, xF, "x_values", (v) => v]]) {
      if (r.err) {
        markField(f, r.err);
        ok = false;
      } else if (r.list.length) params[k] = r.list.map(conv);
    }
    return ok;
  }
  function fill(p) {
    const u = inp(unitF).value;
    if (Array.isArray(p.speeds_mps)) inp(speedsF).value = p.speeds_mps.map((v) => inputValue(Number((v / (u === "kn" ? KNOT : 1)).toPrecision(4)))).join(", ");
    if (Array.isArray(p.heights_m)) inp(heightsF).value = p.heights_m.map(inputValue).join(", ");
    fillSchemaFields(p, fields);
    lastX = inp(xAxisF).value;
    if (Array.isArray(p.x_values)) inp(xF).value = p.x_values.map(inputValue).join(", ");
    sync();
  }
  const a = rollAnalysis({
    shared, prefix: "rl-sm", title: "Susceptibility map", kind: "susceptibility_map", usesDamping: true, form, submit, collect, fill, render: (res, job) => renderSusceptibility(res, job, shared, inp(unitF).value),
    sub: "Steady roll amplitude of the 1-DOF model over ship speed × wave length (or frequency) per wave height — where parametric roll builds up (seed 001 Figs. 18, 30–31).",
    empty: ["No map yet", "Set the speeds, wave heights and wave lengths and press “Compute map”. The work is split over the workers (one part per height and wave); the progress bar counts the parts."],
  });
  sync();
  return a;
}

function renderSusceptibility(res, job, shared, unit) {
  const nodes = [];
  const plots = [];
  const L = shared.geo.L;
  const speeds = arr(res.speeds_mps);
  const heights = arr(res.heights_m);
  const xs = arr(res.x_values);
  const xAx = res.x_axis === "omega_radps" ? "omega_radps" : "lambda_over_L";
  const amp = arr(res.roll_amplitude_deg);
  const mx = arr(res.max_roll_deg);
  const cap = arr(res.capsized);
  const ratio = arr(res.omega_e_over_omega_phi);
  const k = unit === "kn" ? KNOT : 1;
  const uLabel = unit === "kn" ? "kn" : "m/s";
  const sp = speeds.map((v) => Number((v / k).toPrecision(6)));
  const at = (a3, ih, js, ix) => num(arr(arr(a3[ih])[js])[ix]);
  const nCap = cap.flat(2).filter((v) => v === true).length;
  const all = amp.flat(2).filter(isNum);
  const worst = all.length ? Math.max(...all) : null;
  nodes.push(h("section", { class: `card verdict ${nCap ? "fail" : "na"}`, id: "rl-sm-banner" },
    h("strong", {}, nCap ? `${nCap} capsize${nCap === 1 ? "" : "s"} (at H = ${heights.filter((_, ih) => arr(cap[ih]).flat().includes(true)).map((H) => fmt(H)).join(", ")} m)` : `Largest steady amplitude ${fmt(worst, { sig: 3 })}°`),
    h("span", { class: "muted" }, ` · ${speeds.length} speeds × ${xs.length} waves × ${heights.length} heights · β ${fmt(res.heading_deg ?? 180, { sig: 3 })}°${isNum(res.omega_phi_radps) ? ` · ωφ ${fmt(res.omega_phi_radps, { sig: 4 })} rad/s (Tφ ${fmt((2 * Math.PI) / res.omega_phi_radps, { sig: 4 })} s)` : ""}`)));
  const wc = warningsCard("rl-sm-warnings", res.warnings, "Of the model and of individual waves.");
  if (wc) nodes.push(wc);

  const hSel = h("select", { id: "rl-sm-height-sel", "aria-label": "wave height of the map" }, heights.map((H, i) => h("option", { value: String(i), selected: i === Math.floor((heights.length - 1) / 2) }, `H = ${fmt(H)} m`)));
  const mapCard = plotCard({ id: "rl-sm-map-plot", title: "Roll amplitude over speed and wave", height: 440, extraButtons: [h("label", { class: "inline rl-inline" }, "height ", hSel)],
    subtitle: "Steady roll amplitude (largest |roll| in the last quarter of each record; the largest roll where it capsized). ✕: capsized. Lines: ωe/ωφ = 2 (principal parametric resonance) and 1." });
  nodes.push(mapCard.card);
  plots.push(mapCard.plotEl);

  // Line plot: amplitude against wave height at one (speed, wave); default the worst cell.
  let best = { js: 0, ix: 0, v: -1 };
  const ihMid = Math.floor((heights.length - 1) / 2);
  speeds.forEach((_, js) => xs.forEach((__, ix) => {
    const v = at(amp, ihMid, js, ix);
    if (isNum(v) && v > best.v) best = { js, ix, v };
  }));
  const xLabel = (x) => (xAx === "lambda_over_L" ? `λ/L = ${fmt(x, { sig: 3 })}` : `ω = ${fmt(x, { sig: 3 })} rad/s`);
  const sSel = h("select", { id: "rl-sm-speed-sel", "aria-label": "speed of the line plot" }, sp.map((v, i) => h("option", { value: String(i), selected: i === best.js }, `${fmt(v, { sig: 3 })} ${uLabel}`)));
  const xSel = h("select", { id: "rl-sm-x-sel", "aria-label": "wave of the line plot" }, xs.map((x, i) => h("option", { value: String(i), selected: i === best.ix }, xLabel(x))));
  const lineCard = plotCard({ id: "rl-sm-height-plot", title: "Roll amplitude against wave height", height: 340, extraButtons: [sSel, xSel],
    subtitle: "At one speed and wave (as seed 001 Fig. 18, which plots it against the wave amplitude a = H/2). ✕: capsized." });
  nodes.push(lineCard.card);
  plots.push(lineCard.plotEl);

  const xTitle = xAx === "lambda_over_L" ? "Wave length / ship length λ/L [–]" : "Wave frequency ω [rad/s]";
  function drawMap() {
    const ih = Number(hSel.value);
    const z = speeds.map((_, js) => xs.map((__, ix) => at(amp, ih, js, ix)));
    const custom = speeds.map((_, js) => xs.map((__, ix) => [fmt(at(mx, ih, js, ix), { sig: 3 }), fmt(num(arr(ratio[js])[ix]), { sig: 3 }), at(cap, ih, js, ix) ? "capsized" : ""]));
    const zMax = Math.max(1, ...amp.flat(2).filter(isNum));
    const traces = [{
      type: "heatmap", x: xs, y: sp, z, zmin: 0, zmax: zMax, colorscale: "YlOrRd", reversescale: true, name: "roll amplitude", hoverongaps: false, customdata: custom,
      colorbar: { title: { text: "roll amplitude [deg]", side: "right" }, thickness: 14, outlinewidth: 0 },
      hovertemplate: `${xAx === "lambda_over_L" ? "λ/L = %{x:.3f}" : "ω = %{x:.3f} rad/s"}<br>V = %{y:.3g} ${uLabel}<br>amplitude = %{z:.3g}°<br>max = %{customdata[0]}°<br>ωe/ωφ = %{customdata[1]}<br>%{customdata[2]}<extra></extra>`,
    }];
    if (ratio.length && xs.length > 1 && speeds.length > 1) {
      const rz = speeds.map((_, js) => xs.map((__, ix) => num(arr(ratio[js])[ix])));
      for (const level of [2, 1]) {
        traces.push({
          type: "contour", x: xs, y: sp, z: rz, showscale: false, hoverinfo: "skip", name: `ωe/ωφ = ${level}`, showlegend: true,
          contours: { coloring: "none", start: level, end: level, size: 1, showlabels: true, labelfont: { size: 10, color: COLORS.ink } },
          line: { color: level === 2 ? COLORS.ink : COLORS.muted, width: 1.6, dash: level === 2 ? "solid" : "dot" }, csv: false,
        });
      }
    }
    const cx = [];
    const cy = [];
    speeds.forEach((_, js) => xs.forEach((x, ix) => {
      if (at(cap, ih, js, ix) === true) {
        cx.push(x);
        cy.push(sp[js]);
      }
    }));
    if (cx.length) traces.push({ x: cx, y: cy, type: "scatter", mode: "markers", name: "capsized", marker: { symbol: "x-thin", size: 13, color: COLORS.ink, line: { width: 2.5, color: COLORS.ink } }, hovertemplate: "capsized<extra></extra>" });
    const layout = baseLayout({
      margin: { l: 64, r: 20, t: 34, b: 50 },
      xaxis: { title: axisTitle(xTitle) },
      yaxis: { title: axisTitle(`Ship speed V [${uLabel}]`) },
      legend: { orientation: "h", x: 0, y: 1.02, yanchor: "bottom" },
    });
    mapCard.setCsv(() => ({
      filename: `susceptibility_H${fmt(heights[ih])}m.csv`,
      text: toCsv(["height_m", `speed_${unit === "kn" ? "kn" : "mps"}`, xAx, "wave_length_m", "roll_amplitude_deg", "max_roll_deg", "capsized", "omega_e_over_omega_phi"],
        speeds.flatMap((_, js) => xs.map((x, ix) => [heights[ih], sp[js], x, arr(res.wave_length_m)[ix], at(amp, ih, js, ix), at(mx, ih, js, ix), at(cap, ih, js, ix), num(arr(ratio[js])[ix])]))),
    }));
    return renderPlot(mapCard.plotEl, traces, layout);
  }
  function drawLine() {
    const js = Number(sSel.value);
    const ix = Number(xSel.value);
    const y = heights.map((_, ih) => at(amp, ih, js, ix));
    const c = heights.map((_, ih) => at(cap, ih, js, ix) === true);
    const traces = [{
      x: heights, y, type: "scatter", mode: "lines+markers", name: `${fmt(sp[js], { sig: 3 })} ${uLabel}, ${xLabel(xs[ix])}`,
      line: { color: COLORS.main, width: 2 }, marker: { size: 8, color: COLORS.main },
      hovertemplate: "H = %{x:.3g} m (a = %{customdata:.3g} m)<br>amplitude = %{y:.3g}°<extra></extra>", customdata: heights.map((H) => H / 2),
    }];
    const ci = heights.map((_, i) => i).filter((i) => c[i]);
    if (ci.length) traces.push({ x: ci.map((i) => heights[i]), y: ci.map((i) => y[i]), type: "scatter", mode: "markers", name: "capsized", marker: { symbol: "x-thin", size: 14, line: { width: 3, color: COLORS.crest } }, hovertemplate: "capsized<extra></extra>", csv: false });
    const layout = baseLayout({
      margin: { l: 64, r: 20, t: 30, b: 50 },
      xaxis: { title: axisTitle("Wave height H [m]"), rangemode: "tozero" },
      yaxis: { title: axisTitle("Roll amplitude [deg]"), rangemode: "tozero" },
    });
    lineCard.setCsv(() => ({ filename: "susceptibility_vs_height.csv", text: toCsv(["height_m", "roll_amplitude_deg", "capsized"], heights.map((H, i) => [H, y[i], c[i]])) }));
    return renderPlot(lineCard.plotEl, traces, layout);
  }
  hSel.addEventListener("change", drawMap);
  sSel.addEventListener("change", drawLine);
  xSel.addEventListener("change", drawLine);
  void L;
  return { nodes, plots, ready: Promise.all([drawMap(), drawLine()]) };
}
