// roll_decay: the form, and the result (peaks, period, fitted B1/B2, zeta against amplitude).

import { h, fmt, isNum } from "../../core/ui.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, tracesCsv } from "../../core/plots.js";
import { KNOT } from "../../core/units.js";
import { arr, speedField, warningsCard, qtyTable, summaryBox, modelInfo, readSpeedInto, rollAnalysis } from "./common.js";

// ---------- roll decay ----------

export function buildDecay(shared) {
  const { geo } = shared;
  const L = geo.L;
  const speed = speedField({ id: "rl-decay-speed", fieldName: "params.speed_mps", mps: 0, L, unit: geo.model ? "mps" : "kn" });
  // Every field but the speed (kn/m·s toggle) is built from the kind's params schema (units, bounds, defaults, choices).
  const schema = shared.schemas.roll_decay;
  const modelF = schemaField(schema, "model", { id: "rl-decay-model", label: "Model", choices: { "1dof": "1-DOF roll", "3dof": "3-DOF heave–roll–pitch" } });
  const phi0F = schemaField(schema, "initial_roll_deg", { id: "rl-decay-phi0", label: "Initial heel φ₀" });
  const durF = schemaField(schema, "duration_s", { id: "rl-decay-duration", label: "Duration (optional)", placeholder: "15 Tφ" });
  const dtF = schemaField(schema, "dt_s", { id: "rl-decay-dt", label: "Time step (optional)", placeholder: "Tφ/100" });
  const fields = [modelF, phi0F, durF, dtF];
  const submit = h("button", { type: "submit", class: "btn primary", id: "rl-decay-submit" }, "Run roll decay");
  const form = h("form", { class: "form compact rl-form", id: "rl-decay-form", novalidate: true },
    h("div", { class: "row five" }, modelF, speed.el, phi0F, durF, dtF),
    h("div", { class: "actions" }, submit, h("span", { class: "hint" }, "Released from rest at φ₀ in calm water at the speed; the period and damping are read back from the record (Himeno 1981; ITTC 7.5-02-07-04.5).")),
    h("div", { class: "form-error", role: "alert", hidden: true }));

  function collect(params) {
    const ok = readSpeedInto(speed, params);
    return readSchemaFields(params, fields) && ok;
  }
  function fill(p) {
    speed.set(isNum(p.speed_mps) ? p.speed_mps : 0);
    fillSchemaFields(p, fields);
  }
  return rollAnalysis({
    shared, prefix: "rl-decay", title: "Roll decay", kind: "roll_decay", usesDamping: true, form, submit, collect, fill, render: renderDecay,
    sub: "Free roll decay from an initial heel: the peaks, the period against the linear formula, the fitted damping B1, B2 and the damping ratio against the amplitude.",
    empty: ["No roll decay yet", "Press “Run roll decay”: the ship is released from the initial heel in calm water at the given speed."],
  });
}

function renderDecay(res, job, shared) {
  const p = (job && job.params) || {};
  const d = res.decay || {};
  const info = modelInfo(res);
  const dm = info.damping || {};
  const nodes = [];
  const plots = [];
  const nPeaks = arr(d.peak_deg).length;

  nodes.push(h("section", { class: "card" }, summaryBox([
    ["Roll period (record)", fmt(d.period_s, { sig: 4 }), "s", `${nPeaks} extremes`, "rl-decay-period"],
    ["Linear period", fmt(d.linear_period_s, { sig: 4 }), "s", isNum(d.period_error_percent) ? `record ${d.period_error_percent >= 0 ? "+" : ""}${fmt(d.period_error_percent, { sig: 2 })} %` : null],
    ["Fitted B1", fmt(d.B1_Nms_per_rad, { sig: 3 }), "N·m·s/rad"],
    ["Fitted B2", fmt(d.B2_Nms2_per_rad2, { sig: 3 }), "N·m·s²/rad²"],
  ])));
  const wc = warningsCard("rl-decay-warnings", res.warnings, "Validity of the model, the damping and the decay analysis.");
  if (wc) nodes.push(wc);

  const card = plotCard({ id: "rl-decay-plot", title: "Roll decay", height: 360,
    subtitle: `Released at φ₀ = ${fmt(p.initial_roll_deg ?? 15, { sig: 3 })}° at ${fmt((p.speed_mps ?? 0) / KNOT, { sig: 3 })} kn (${fmt(p.speed_mps ?? 0, { sig: 3 })} m/s); the extremes used by the analysis marked.` });
  nodes.push(card.card);
  plots.push(card.plotEl);

  const fitBtn = isNum(d.B1_Nms_per_rad) && isNum(d.B2_Nms2_per_rad2) && d.B1_Nms_per_rad >= 0 && d.B2_Nms2_per_rad2 >= 0
    ? h("button", { type: "button", class: "btn small", id: "rl-decay-use-fit", title: "Put the fitted B1 and B2 into the ship card as given damping" }, "Use the fitted B1, B2 as given damping")
    : null;
  if (fitBtn) fitBtn.addEventListener("click", () => shared.ship.useDamping({ B1: d.B1_Nms_per_rad, B2: d.B2_Nms2_per_rad2, B3: 0 }));
  const rows = [
    ["period_s", "Roll period from the record (2 × median half-period)", d.period_s, "s"],
    ["linear_period_s", "Linear period 2π√((I44 + A44)/(W·GM))", d.linear_period_s, "s"],
    ["period_error_percent", "Record against linear", d.period_error_percent, "%"],
    ["n_peaks", "Extremes analysed", String(nPeaks), ""],
    ["B1_fit", "B1 fitted, d = aφm + bφm²", d.B1_Nms_per_rad, "N·m·s/rad"],
    ["B2_fit", "B2 fitted", d.B2_Nms2_per_rad2, "N·m·s²/rad²"],
    ["B1_model", `B1 of the model (${dm.source === "ikeda" ? "Ikeda" : dm.source || "given"})`, dm.B1_Nms_per_rad, "N·m·s/rad"],
    ["B2_model", "B2 of the model", dm.B2_Nms2_per_rad2, "N·m·s²/rad²"],
    ["decay_a", "a (linear decrement coefficient, = πζ₁)", d.decay_a, "–"],
    ["decay_b", "b (quadratic decrement coefficient)", d.decay_b_per_rad, "1/rad"],
    ["zeta_at_5deg", "Model ζ at 5°", info.zeta_at_5deg, "–"],
    ["gm_m", "GM (calm, from the GZ slope)", info.gm_m, "m"],
  ];
  nodes.push(h("section", { class: "card", id: "rl-decay-table-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Period and damping"),
      h("div", { class: "sub" }, "The fit of the decrement d against the mean amplitude φm gives B1 = 2(I44 + A44)ωa/π, B2 = 3(I44 + A44)b/4; it should return the model's B1, B2 (nonlinear restoring and the Ikeda split at the reference amplitude make them differ).")),
      h("div", { class: "tools" }, fitBtn)),
    qtyTable("rl-decay-table", rows),
    d.formula ? h("div", { class: "hint" }, `Linear period: ${d.formula}.`) : null));

  const ySel = h("select", { id: "rl-decay-zeta-y", "aria-label": "quantity against the mean amplitude" },
    h("option", { value: "zeta", selected: true }, "damping ratio ζ"), h("option", { value: "dec" }, "decrement d"));
  const zCard = plotCard({ id: "rl-decay-zeta-plot", title: "Damping against the mean amplitude", height: 320, extraButtons: [ySel],
    subtitle: "Each half cycle: mean amplitude φm = (φn + φn+1)/2, decrement d = φn − φn+1, ζ = δ/√(π² + δ²) with δ = ln(φn/φn+1); line: the fit d = aφm + bφm²." });
  nodes.push(zCard.card);
  plots.push(zCard.plotEl);
  const drawZ = () => drawDecayZeta(zCard, d, ySel.value);
  ySel.addEventListener("change", drawZ);
  return { nodes, plots, ready: Promise.all([drawDecay(card, res, d), drawZ()]) };
}

function drawDecay(card, res, d) {
  const t = arr(res.time_s);
  const roll = arr(res.roll_deg);
  const pt = arr(d.peak_time_s);
  const pv = arr(d.peak_deg);
  const env = pv.map(Math.abs);
  const traces = [
    { x: t, y: roll, type: "scatter", mode: "lines", name: "roll φ", line: { color: COLORS.main, width: 1.5 }, hovertemplate: "t = %{x:.2f} s<br>φ = %{y:.3f}°<extra></extra>" },
    { x: pt, y: pv, type: "scatter", mode: "markers", name: "extremes", marker: { color: COLORS.crest, size: 7, symbol: "circle-open", line: { width: 2 } }, hovertemplate: "extreme<br>t = %{x:.2f} s<br>φ = %{y:.3f}°<extra></extra>" },
    { x: pt, y: env, type: "scatter", mode: "lines", name: "|extreme| envelope", line: { color: COLORS.muted, width: 1, dash: "dot" }, hoverinfo: "skip", csv: false },
  ];
  const layout = baseLayout({
    margin: { l: 60, r: 20, t: 30, b: 48 },
    xaxis: { title: axisTitle("Time t [s]"), range: [0, t.length ? t[t.length - 1] : 1] },
    yaxis: { title: axisTitle("Roll φ [deg]") },
  });
  card.setCsv(() => ({ filename: "roll_decay.csv", text: tracesCsv(traces, "time_s", "roll_deg") }));
  return renderPlot(card.plotEl, traces, layout);
}

function drawDecayZeta(card, d, mode) {
  const phi = arr(d.mean_amplitude_deg);
  const dec = arr(d.decrement_deg);
  const zeta = arr(d.zeta);
  const traces = [{
    x: phi, y: mode === "zeta" ? zeta : dec, type: "scatter", mode: "markers", name: mode === "zeta" ? "ζ per half cycle" : "d per half cycle",
    marker: { color: COLORS.main, size: 8 }, hovertemplate: mode === "zeta" ? "φm = %{x:.3f}°<br>ζ = %{y:.4f}<extra></extra>" : "φm = %{x:.3f}°<br>d = %{y:.4f}°<extra></extra>",
  }];
  const fit = d.fit || {};
  if (arr(fit.mean_amplitude_deg).length) { // the API's curve of the fitted law, with the ζ it implies
    traces.push({
      x: arr(fit.mean_amplitude_deg), y: arr(mode === "zeta" ? fit.zeta : fit.decrement_deg), type: "scatter", mode: "lines", name: "fit d = aφm + bφm²",
      line: { color: COLORS.aft, width: 1.8, dash: "dash" }, hovertemplate: mode === "zeta" ? "fit<br>φm = %{x:.3f}°<br>ζ = %{y:.4f}<extra></extra>" : "fit<br>φm = %{x:.3f}°<br>d = %{y:.4f}°<extra></extra>",
    });
  }
  const layout = baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 48 },
    xaxis: { title: axisTitle("Mean amplitude φm [deg]"), rangemode: "tozero" },
    yaxis: { title: axisTitle(mode === "zeta" ? "Damping ratio ζ [–]" : "Decrement d [deg]"), rangemode: "tozero" },
  });
  card.setCsv(() => ({ filename: mode === "zeta" ? "roll_decay_zeta.csv" : "roll_decay_decrement.csv", text: tracesCsv(traces, "mean_amplitude_deg", mode === "zeta" ? "zeta" : "decrement_deg") }));
  return renderPlot(card.plotEl, traces, layout);
}
