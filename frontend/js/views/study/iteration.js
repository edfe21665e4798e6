// One iteration: summary, measured against model, classical decay analysis, damping, tables.

import { h, fmt, DASH, isNum, splitUnit, warningItemsCard } from "../../core/ui.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv, plotText } from "../../core/plots.js";
import { arr, MODEL_COLOR, SHADE, quantity, withUnit, unitText, recordColor, residualTitle } from "./common.js";
import { showParticulars } from "./header.js";
import { trackCard } from "./track.js";

/** The curve indices of each record ([[0, 1, ...], ...]); one group when the study has one record. */
function recordGroups(c) {
  const labels = arr(c.record_labels);
  const rec = arr(c.record);
  if (labels.length < 2 || rec.length !== arr(c.x).length) return null;
  const groups = labels.map(() => []);
  rec.forEach((r, i) => { if (groups[r]) groups[r].push(i); });
  return groups.map((idx, r) => ({ label: labels[r], idx }));
}

const pick = (xs, idx) => idx.map((i) => arr(xs)[i]);

function recordMetricsTable(rows, yUnit) {
  const u = unitText(yUnit);
  const extra = ["period_error_percent", "decay_rate_error_percent", "amplitude_error_percent"].filter((k) => rows.some((r) => isNum(r[k])));
  const label = { period_error_percent: "Period error", decay_rate_error_percent: "Decay-rate error", amplitude_error_percent: "Amplitude error" };
  return h("table", { class: "data st-record-metrics", id: "st-record-metrics" },
    h("thead", {}, h("tr", {}, h("th", {}, "Record"), h("th", { class: "num" }, "Samples"), h("th", { class: "num" }, withUnit("RMSE", u)),
      h("th", { class: "num" }, "NRMSE [%]"), h("th", { class: "num" }, withUnit("Bias", u)), h("th", { class: "num" }, "R²"),
      ...extra.map((k) => h("th", { class: "num" }, `${label[k]} [%]`)))),
    h("tbody", {}, rows.map((r, i) => h("tr", { "data-record": String(i) },
      h("td", {}, h("span", { class: "st-record-label", style: `border-color: ${recordColor(i)}` }, String(r.label))),
      h("td", { class: "num" }, isNum(r.n) ? String(r.n) : DASH),
      h("td", { class: "num" }, fmt(r.rmse)),
      h("td", { class: "num" }, isNum(r.nrmse) ? fmt(r.nrmse * 100, { sig: 3 }) : DASH),
      h("td", { class: "num" }, fmt(r.bias)),
      h("td", { class: "num" }, fmt(r.r2, { sig: 4 })),
      ...extra.map((k) => h("td", { class: "num" }, fmt(r[k], { sig: 3 })))))));
}

const METRIC_ROWS = [
  ["rmse", "RMSE", "y", "root-mean-square of model − measured"],
  ["nrmse", "NRMSE", "%", "RMSE over the measured range (max − min)"],
  ["max_error", "Max |error|", "y", "largest |model − measured|"],
  ["bias", "Bias", "y", "mean of model − measured"],
  ["r2", "R²", "–", "1 − SSE/SST"],
  ["amplitude_error_percent", "Amplitude error", "%", "mean peak amplitude of the model over the measured one, − 1"],
  ["period_error_percent", "Period error", "%", "period of the model's extremes over the measured one, − 1"],
  ["decay_rate_error_percent", "Decay-rate error", "%", "mean log decrement of the model over the measured one, − 1"],
  ["heading_change_error_deg", "Heading-change error", "deg", "the model's heading change from the first sample to the last, − the measured one"],
  ["steady_rate_error_percent", "Steady yaw-rate error", "%", "yaw rate over the record's last third (a turning circle's steady turn), model over measured, − 1"],
  ["n", "Samples", "", "points compared"],
  ["k", "Free parameters", "", "fitted parameters of this iteration"],
  ["bic", "BIC", "", "Bayesian information criterion n ln(RSS/n) + k ln n (lower is better)"],
];

function metricsTable(m, yUnit) {
  const rows = [];
  const seen = new Set(["aic", "rss"]);
  for (const [key, label, unit, title] of METRIC_ROWS) {
    seen.add(key);
    if (!(key in m)) continue;
    let v = m[key];
    if (key === "nrmse" && isNum(v)) v *= 100;
    const u = unit === "y" ? unitText(yUnit) : unit;
    const txt = key === "n" || key === "k" ? (isNum(v) ? String(v) : DASH) : fmt(v);
    rows.push(h("tr", { "data-key": key, "data-value": isNum(m[key]) ? String(m[key]) : null },
      h("th", { scope: "row", title }, label), h("td", { class: "num" }, txt), h("td", { class: "unit" }, u)));
  }
  for (const [key, v] of Object.entries(m)) {
    if (seen.has(key) || (v !== null && typeof v === "object")) continue;
    const pct = key.endsWith("_percent");
    const { base, unit } = splitUnit(pct ? key.slice(0, -8) : key);
    rows.push(h("tr", { "data-key": key, "data-value": isNum(v) ? String(v) : null },
      h("th", { scope: "row" }, base.replace(/_/g, " ")), h("td", { class: "num" }, fmt(v)), h("td", { class: "unit" }, pct ? "%" : unit)));
  }
  return h("table", { class: "kv st-kv", id: "st-metrics" },
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Metric"), h("th", { scope: "col", class: "num" }, "Value"), h("th", { scope: "col" }, "Unit"))),
    h("tbody", {}, rows));
}

/** Where a band lies on the plots' x axis: its first two intervals ("0 – 80.3"), "+ n more". */
function spanText(b) {
  const ivs = arr(b.intervals).filter((iv) => Array.isArray(iv) && iv.length > 1);
  if (!ivs.length) return DASH;
  const one = (iv) => (iv[0] === iv[1] ? fmt(iv[0], { sig: 4 }) : `${fmt(iv[0], { sig: 4 })} – ${fmt(iv[1], { sig: 4 })}`);
  return ivs.slice(0, 2).map(one).join(", ") + (ivs.length > 2 ? ` (+ ${ivs.length - 2} more)` : "");
}

function regimesTable(reg, yUnit, xSpan) {
  const bands = arr(reg && reg.bands);
  if (!bands.length) return h("p", { class: "muted" }, "No regime breakdown for this iteration.");
  const variable = (reg && reg.variable) || "";
  const vu = (/\[([^\]]+)\]\s*$/.exec(variable) || [])[1] || "";
  const single = bands.length === 1;
  const u = unitText(yUnit);
  return h("table", { class: "data st-regimes", id: "st-regimes" },
    h("thead", {}, h("tr", {},
      h("th", {}, "Regime"), h("th", { class: "num" }, withUnit("Range", vu)),
      xSpan ? h("th", { class: "num", title: `where the band lies on the plots' axis (${xSpan})` }, xSpan) : null,
      h("th", { class: "num" }, "Samples"),
      h("th", { class: "num" }, withUnit("RMSE", u)), h("th", { class: "num" }, withUnit("Bias", u)),
      h("th", { class: "num", title: "the regime's RMSE over the overall RMSE" }, "× overall"), h("th", {}, ""))),
    h("tbody", {}, bands.map((b) => h("tr", { class: single ? null : b.worst ? "worst" : b.failing ? "failing" : null, "data-regime": b.regime },
      h("td", {}, b.regime),
      h("td", { class: "num" }, `${fmt(b.lower)} – ${isNum(b.upper) ? fmt(b.upper) : "∞"}`),
      xSpan ? h("td", { class: "num st-span", title: arr(b.intervals).map((iv) => arr(iv).map((v) => fmt(v)).join(" – ")).join("; ") }, spanText(b)) : null,
      h("td", { class: "num" }, String(b.n)),
      h("td", { class: "num" }, fmt(b.rmse)),
      h("td", { class: "num" }, fmt(b.bias)),
      h("td", { class: "num" }, fmt(b.relative_to_overall, { sig: 3 })),
      h("td", {}, single ? h("span", { class: "badge na", title: "the data cover one regime only" }, "only regime")
        : b.worst ? h("span", { class: "badge fail" }, "worst") : b.failing ? h("span", { class: "badge warn" }, "failing") : h("span", { class: "badge pass" }, "ok"))))));
}

function paramTable(rows, titles, id = "st-params") {
  if (!rows.length) return h("p", { class: "muted" }, "No free parameter.");
  return h("table", { class: "data st-params", id },
    h("thead", {}, h("tr", {},
      h("th", {}, "Parameter"), h("th", { class: "num" }, "Value"), h("th", { class: "num" }, "± std. error"), h("th", {}, "Unit"),
      h("th", { class: "num" }, "Bounds"), h("th", {}, "Effect"), h("th", {}, ""))),
    h("tbody", {}, rows.map((p) => h("tr", { "data-param": p.name, class: p.at_bound ? "at-bound" : null },
      h("td", { title: p.description || "" }, h("code", {}, p.name), p.description ? h("div", { class: "hint" }, p.description) : null),
      h("td", { class: "num" }, fmt(p.value)),
      h("td", { class: "num" }, isNum(p.stderr) ? fmt(p.stderr, { sig: 2 }) : DASH),
      h("td", { class: "unit" }, unitText(p.unit)),
      h("td", { class: "num" }, `[${fmt(p.lower)}, ${fmt(p.upper)}]`),
      h("td", {}, p.effect === "base" ? h("span", { class: "muted" }, "base model") : h("span", { title: p.effect }, (titles && titles[p.effect]) || p.effect)),
      h("td", {}, p.at_bound ? h("span", { class: "badge fail", title: "The fit stopped on a physical bound: the data push this parameter beyond physical values" }, "at bound") : null)))));
}

/** Shaded x-intervals of the failing and worst regimes (Plotly shapes) + a legend of them. */
function regimeShapes(reg, x) {
  // With a single regime there is nothing to compare it with: nothing is shaded.
  const all = arr(reg && reg.bands);
  const bands = all.length > 1 ? all.filter((b) => b.worst || b.failing) : [];
  const dx = x.length > 1 ? Math.abs(x[x.length - 1] - x[0]) / (x.length - 1) : 0;
  const lo = x.length ? Math.min(x[0], x[x.length - 1]) : -Infinity;
  const hi = x.length ? Math.max(x[0], x[x.length - 1]) : Infinity;
  const shapes = [];
  const annotations = [];
  for (const b of bands) {
    const style = b.worst ? SHADE.worst : SHADE.failing;
    let widest = null;
    for (const iv of arr(b.intervals)) {
      if (!Array.isArray(iv) || iv.length < 2) continue;
      const x0 = Math.max(lo, iv[0] - dx / 2); // a one-sample interval stays visible
      const x1 = Math.min(hi, iv[1] + dx / 2);
      shapes.push({ type: "rect", xref: "x", yref: "paper", x0, x1, y0: 0, y1: 1, fillcolor: style.fill, line: { width: 0 }, layer: "below" });
      if (!widest || x1 - x0 > widest[1] - widest[0]) widest = [x0, x1];
    }
    if (widest) {
      annotations.push({ xref: "x", yref: "paper", x: (widest[0] + widest[1]) / 2, y: 0.99, yanchor: "top", showarrow: false,
        text: `${b.regime}${b.worst ? " (worst)" : ""}`, font: { size: 11, color: b.worst ? "#8f1e18" : "#8a5a00" }, bgcolor: "rgba(255,255,255,0.75)" });
    }
  }
  return { shapes, annotations, bands };
}

/** The record's rudder angle against time (the model's input when the record carries it), drawn
 * when the measurement (GET /studies/{id}) arrives; the card goes away if it has no rudder. */
function rudderCard(it, study, measurement, xRange) {
  const card = plotCard({ id: "st-rudder-plot", title: "Rudder angle δ (measured)", height: 220,
    subtitle: "The record's rudder_deg, + to starboard: the model follows it (linear between samples, through the steering gear)." });
  const ready = Promise.resolve(measurement).then((ms) => {
    const t = arr(ms && ms[it.x_name]);
    const d = arr(ms && ms.rudder_deg);
    if (!t.length || t.length !== d.length) {
      card.card.remove();
      return null;
    }
    card.setCsv(() => ({ filename: `study${study.id}_rudder.csv`, text: toCsv([it.x_name, "rudder_deg"], t.map((v, i) => [v, d[i]])) }));
    return renderPlot(card.plotEl, [{ x: t, y: d, name: "rudder δ", type: "scatter", mode: "lines", line: { color: COLORS.main, width: 1.4 },
      hovertemplate: `%{x:.4g} ${unitText(it.x_unit)}: δ %{y:.3g} deg<extra></extra>` }], baseLayout({
      margin: { l: 64, r: 20, t: 12, b: 44 },
      showlegend: false,
      xaxis: { title: axisTitle(withUnit(quantity(it.x_name), it.x_unit)), ...(xRange ? { range: xRange } : {}) },
      yaxis: { title: axisTitle("Rudder δ [deg]"), zeroline: true, zerolinecolor: "#7a8794" },
    }));
  }).catch(() => {
    card.card.remove();
    return null;
  });
  return { card: card.card, plotEl: card.plotEl, ready };
}

export function renderIteration(it, study, extras = {}) {
  showParticulars(it);
  const nodes = [];
  const plots = [];
  const c = it.curves || {};
  const x = arr(c.x);
  const xu = it.x_unit;
  const yu = it.y_unit;
  const xTitle = withUnit(quantity(it.x_name), xu);
  const yTitle = withUnit(quantity(it.y_name), yu);
  const m = it.metrics || {};
  const envelope = it.compares === "envelope";

  // Headline numbers.
  const head = [
    ["RMSE", fmt(m.rmse), unitText(yu), "st-sum-rmse"],
    ["NRMSE", isNum(m.nrmse) ? fmt(m.nrmse * 100, { sig: 3 }) : DASH, "%", null],
    ["R²", fmt(m.r2, { sig: 4 }), "", null],
    ["Max |error|", fmt(m.max_error), unitText(yu), null],
    ...(m.noise_floor && isNum(m.noise_floor.rmse) ? [["Noise floor", fmt(m.noise_floor.rmse), unitText(yu), "st-sum-noise"]] : []),
  ];
  const allBands = arr(it.regimes && it.regimes.bands);
  const atNoise = !!(it.regimes && it.regimes.at_noise_level);
  const worst = allBands.length > 1 && !atNoise ? allBands.find((b) => b.worst) : null;
  nodes.push(h("section", { class: "card st-summary-card" },
    h("div", { class: "st-summary" }, head.map(([k, v, u, id]) => h("div", { class: "st-sum-item", id },
      h("div", { class: "k" }, k), h("div", { class: "v" }, v, u ? h("span", { class: "u" }, ` ${u}`) : null))),
      worst ? h("div", { class: "st-sum-item st-sum-worst" }, h("div", { class: "k" }, "Fails most in"),
        h("div", { class: "v" }, worst.regime), h("div", { class: "x" }, `RMSE ${fmt(worst.rmse)} ${unitText(yu)} = ${fmt(worst.relative_to_overall, { sig: 3 })} × overall`)) : null),
    atNoise ? h("div", { class: "notice st-noise-note", id: "st-noise-note" },
      h("strong", {}, "At the noise level: "), `the RMSE is within ${fmt(1.5, { sig: 2 })} × the data's own noise estimate, so no regime is singled out as failing; what is left is mostly noise.`) : null,
    envelope ? h("div", { class: "notice st-envelope-note", id: "st-envelope-note" },
      h("strong", {}, "Compared by envelope: phase cannot be reproduced"), " (the roll builds up from noise at an unknown phase), so the metrics, the residual and the regimes compare the envelopes of the measured and modelled roll, not the signals.") : null));

  // Overlay.
  const ov = plotCard({ id: "st-overlay-plot", title: "Measured and model", height: 340,
    subtitle: envelope ? "Signals (thin) and their envelopes (thick), which are what is compared."
      : arr(c.record_labels).length > 1 ? `${quantity(it.y_name)} against ${quantity(it.x_name).toLowerCase()}, one colour per record: measured (thin) and model (dashed).`
        : `${quantity(it.y_name)} against ${quantity(it.x_name).toLowerCase()}; shaded: the regimes where the model fails.` });
  nodes.push(ov.card);
  plots.push(ov.plotEl);
  const sparse = x.length < 150;
  const groups = recordGroups(c);
  const traces = groups ? groups.flatMap((g, r) => [
    { x: pick(x, g.idx), y: pick(c.measured, g.idx), name: `${plotText(g.label)}: measured`, legendgroup: `r${r}`, type: "scatter",
      mode: g.idx.length < 150 ? "markers" : "lines", line: { color: recordColor(r), width: 1 }, opacity: 0.75,
      marker: { color: recordColor(r), size: 6, symbol: "circle-open" }, hovertemplate: `${plotText(g.label)} measured %{y:.4g} ${unitText(yu)}<extra></extra>` },
    { x: pick(x, g.idx), y: pick(c.model, g.idx), name: `${plotText(g.label)}: model`, legendgroup: `r${r}`, type: "scatter", mode: "lines",
      line: { color: recordColor(r), width: 2, dash: "dash" }, hovertemplate: `${plotText(g.label)} model %{y:.4g} ${unitText(yu)}<extra></extra>` },
  ]) : [
    { x, y: arr(c.measured), name: "measured", type: "scatter", mode: sparse ? "markers" : "lines",
      line: { color: "#222b33", width: envelope ? 0.7 : 1 }, marker: { color: "#222b33", size: 6, symbol: "circle-open" },
      hovertemplate: `measured %{y:.4g} ${unitText(yu)}<extra></extra>` },
    { x, y: arr(c.model), name: "model", type: "scatter", mode: "lines", line: { color: MODEL_COLOR, width: envelope ? 1 : 2 }, opacity: 0.9,
      hovertemplate: `model %{y:.4g} ${unitText(yu)}<extra></extra>` },
  ];
  if (envelope && !groups) {
    traces.push({ x, y: arr(c.measured_envelope), name: "measured envelope", type: "scatter", mode: "lines", line: { color: "#222b33", width: 2.6, dash: "dot" } });
    traces.push({ x, y: arr(c.model_envelope), name: "model envelope", type: "scatter", mode: "lines", line: { color: MODEL_COLOR, width: 2.6 } });
  }
  // With several records x restarts in each: regime intervals would overlap, the table says it.
  const shade = groups ? { shapes: [], annotations: [], bands: [] } : regimeShapes(it.regimes, x);
  const shadeLegend = shade.bands.some((b) => b.worst) || shade.bands.length ? [
    ...(shade.bands.some((b) => b.worst) ? [{ x: [null], y: [null], name: SHADE.worst.label, type: "scatter", mode: "markers", marker: { symbol: "square", size: 12, color: SHADE.worst.fill, line: { color: SHADE.worst.line, width: 1 } }, hoverinfo: "skip", csv: false }] : []),
    ...(shade.bands.some((b) => !b.worst) ? [{ x: [null], y: [null], name: SHADE.failing.label, type: "scatter", mode: "markers", marker: { symbol: "square", size: 12, color: SHADE.failing.fill, line: { color: SHADE.failing.line, width: 1 } }, hoverinfo: "skip", csv: false }] : []),
  ] : [];
  ov.setCsv(() => {
    const header = [...(groups ? ["record"] : []), it.x_name, `measured_${it.y_name}`, `model_${it.y_name}`];
    if (envelope) header.push(`measured_envelope_${it.y_name}`, `model_envelope_${it.y_name}`);
    return {
      filename: `study${study.id}_iteration${it.index}_overlay.csv`,
      text: toCsv(header, x.map((v, i) => [...(groups ? [c.record_labels[c.record[i]]] : []), v, c.measured[i], c.model[i],
        ...(envelope ? [c.measured_envelope[i], c.model_envelope[i]] : [])])),
    };
  });
  const ready = [renderPlot(ov.plotEl, [...traces, ...shadeLegend.map((t) => ({ ...t, showlegend: true }))], baseLayout({
    margin: { l: 64, r: 20, t: 28, b: 48 },
    xaxis: { title: axisTitle(xTitle) },
    yaxis: { title: axisTitle(yTitle) },
    shapes: shade.shapes,
    hovermode: "x unified",
  }))];

  // The rudder the model follows (a manoeuvre record's rudder_deg column), under the heading.
  const rudder = extras.measurement && !groups && x.length ? rudderCard(it, study, extras.measurement, [Math.min(x[0], x[x.length - 1]), Math.max(x[0], x[x.length - 1])]) : null;
  if (rudder) {
    nodes.push(rudder.card);
    plots.push(rudder.plotEl);
    ready.push(rudder.ready);
  }

  // Residual.
  const rs = plotCard({ id: "st-residual-plot", title: "Residual: where the model fails", height: 300,
    subtitle: arr(c.record_labels).length > 1 ? `model − measured, one colour per record; the regime table below says where it fails.` : `model − measured${envelope ? " (of the envelopes)" : ""}. Shaded: ${shade.bands.length ? shade.bands.map((b) => `${b.regime}${b.worst ? " (worst)" : ""}`).join(", ") : "no failing regime"} — regimes of ${(it.regimes && it.regimes.variable) || "the regime variable"}.` });
  nodes.push(rs.card);
  plots.push(rs.plotEl);
  const resid = arr(c.residual);
  rs.setCsv(() => ({
    filename: `study${study.id}_iteration${it.index}_residual.csv`,
    text: toCsv([...(groups ? ["record"] : []), it.x_name, `residual_${it.y_name}`],
      x.map((v, i) => [...(groups ? [c.record_labels[c.record[i]]] : []), v, resid[i]])),
  }));
  ready.push(renderPlot(rs.plotEl, groups ? groups.map((g, r) => ({
    x: pick(x, g.idx), y: pick(resid, g.idx), name: plotText(g.label), type: "scatter", mode: g.idx.length < 150 ? "lines+markers" : "lines",
    line: { color: recordColor(r), width: 1.3 }, marker: { size: 5 },
    hovertemplate: `%{x:.4g} ${unitText(xu)}: %{y:.4g} ${unitText(yu)}<extra>${plotText(g.label)}</extra>`,
  })) : [
    { x, y: resid, name: "residual", type: "scatter", mode: sparse ? "lines+markers" : "lines", line: { color: COLORS.aft, width: 1.3 }, marker: { size: 5 },
      hovertemplate: `%{x:.4g} ${unitText(xu)}: %{y:.4g} ${unitText(yu)}<extra>residual</extra>` },
    ...shadeLegend,
  ], baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 48 },
    xaxis: { title: axisTitle(xTitle) },
    yaxis: { title: axisTitle(withUnit(residualTitle(it.y_name), yu)), zeroline: true, zerolinecolor: "#7a8794" },
    shapes: shade.shapes,
    annotations: shade.annotations,
  })));

  // A manoeuvre's plan-view track: the record's x_m, y_m beside the model's run.
  const track = trackCard(it, study);
  if (track) {
    nodes.push(track.card);
    plots.push(track.plotEl);
    ready.push(track.ready);
  }

  // The kind's classical analysis: a decay's plots, a manoeuvre's measures.
  if (arr(it.classical).length && arr(it.classical).every((t) => t && t.kind === "manoeuvre")) {
    nodes.push(manoeuvreMeasuresCard(arr(it.classical)));
  } else if (arr(it.classical).length) {
    const cl = classicalCards(it, study);
    nodes.push(...cl.nodes);
    plots.push(...cl.plots);
    ready.push(...cl.ready);
  }

  if (it.damping) nodes.push(dampingCard(it.damping));

  // Tables.
  if (arr(m.records).length > 1) {
    nodes.push(h("section", { class: "card" }, h("h3", {}, "Each record"),
      h("div", { class: "sub" }, "One ship, one physics: the parameters are shared, each record keeps its own conditions (and, for a decay, its own release state)."),
      h("div", { class: "table-wrap" }, recordMetricsTable(m.records, yu))));
  }
  nodes.push(h("div", { class: "grid st-two" },
    h("section", { class: "card" }, h("h3", {}, "Metrics"), metricsTable(m, yu)),
    h("section", { class: "card" }, h("h3", {}, "Where it fails: error by regime"),
      h("div", { class: "sub st-table-sub" }, (it.regimes && it.regimes.variable) || ""),
      // Where each band lies in the plots (x restarts in each record of several: not shown then).
      regimesTable(it.regimes, yu, groups ? null : withUnit(quantity(it.x_name), xu)))));
  nodes.push(h("section", { class: "card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Fitted parameters"),
      h("div", { class: "sub" }, "The base model's calibration parameters and those of the iteration's effects, fitted together to the data."))),
    h("div", { class: "table-wrap" }, paramTable(arr(it.parameter_rows), it.effect_titles))));
  const warn = arr(it.warnings);
  if (warn.length) nodes.push(warningItemsCard("st-warnings", warn.map((w) => h("li", {}, String(w))), { shown: Infinity }));
  return { nodes, plots, ready: Promise.all(ready) };
}

// ---------- the damping in naval-architecture terms ----------

/** zeta, B44 and B^ against amplitude: the fitted model's and Ikeda's estimate side by side. */
function dampingCard(d) {
  const mo = d.model || {};
  const ik = d.ikeda;
  const amps = arr(d.amplitude_deg);
  const cell = (v, sig = 3) => h("td", { class: "num" }, isNum(v) ? fmt(v, { sig }) : DASH);
  const pair = (a, b) => (ik ? [cell(a), cell(b)] : [cell(a)]);
  const head2 = (label, unit) => h("th", { class: "num", colspan: ik ? "2" : "1" }, label, unit ? h("span", { class: "u" }, ` [${unit}]`) : null);
  const sub = () => (ik ? [h("th", { class: "num" }, "fitted"), h("th", { class: "num" }, "Ikeda")] : [h("th", { class: "num" }, "fitted")]);
  return h("section", { class: "card", id: "st-damping" },
    h("h3", {}, "Roll damping in naval-architecture terms"),
    h("div", { class: "sub" }, `Equivalent linear damping at each roll amplitude (equal energy per cycle): ζ, B44 and B̂44 = B44/(ρ∇B²)·√(B/2g). `
      + (ik ? `Ikeda's estimate at the measured roll frequency ${fmt(ik.omega_radps, { sig: 4 })} rad/s and the test speed.` : "No Ikeda estimate (no measured period).")),
    h("table", { class: "data", id: "st-damping-table" },
      h("thead", {}, h("tr", {}, h("th", { class: "num", rowspan: "2" }, "φa [deg]"), head2("ζ", "–"), head2("B44", "N·m·s"), head2("B̂44", "–")),
        h("tr", {}, ...sub(), ...sub(), ...sub())),
      h("tbody", {}, amps.map((a, i) => h("tr", { "data-amplitude": String(a) }, cell(a, 3),
        ...pair(arr(mo.zeta)[i], ik && arr(ik.zeta)[i]), ...pair(arr(mo.B44_eq_Nms)[i], ik && arr(ik.B44_eq_Nms)[i]),
        ...pair(arr(mo.B44_hat)[i], ik && arr(ik.B44_hat)[i]))))),
    h("p", { class: "hint" }, `Fitted: B1 = ${fmt(mo.B1_Nms, { sig: 3 })} N·m·s, B2 = ${fmt(mo.B2_Nms2, { sig: 3 })} N·m·s², B3 = ${fmt(mo.B3_Nms3, { sig: 3 })} N·m·s³`
      + (ik ? `; Ikeda: B1 = ${fmt(ik.B1_Nms, { sig: 3 })}, B2 = ${fmt(ik.B2_Nms2, { sig: 3 })}.` : ".")
      + (d.note ? ` ${d.note[0].toUpperCase()}${d.note.slice(1)}.` : "")));
}

// ---------- the classical manoeuvre measures ----------

const TURNING_ROWS = [
  ["heading_change_deg", "Heading change reached", "deg", 4],
  ["time_to_90_deg_s", "Time to 90° of heading change", "s", 4],
  ["time_to_180_deg_s", "Time to 180°", "s", 4],
  ["time_to_360_deg_s", "Time to 360°", "s", 4],
  ["steady_yaw_rate_degps", "Steady yaw rate (last third)", "deg/s", 4],
];

// A turning circle's times and steady rate, or a zig-zag's overshoots, measured beside the model
// (read from the headings, as a trials report gives them).
function manoeuvreMeasuresCard(tables) {
  const multi = tables.length > 1;
  const body = tables.flatMap((t) => {
    const label = multi ? h("td", {}, t.label || "") : null;
    if (t.type === "zigzag") {
      const n = Math.max(arr(t.measured.overshoots_deg).length, arr(t.model.overshoots_deg).length);
      return Array.from({ length: n }, (_, i) => h("tr", { "data-key": `overshoot_${i + 1}` }, label,
        h("td", {}, `Overshoot ${i + 1} (switch ${fmt(t.measured.switch_deg, { sig: 3 })}°)`),
        h("td", { class: "num" }, fmt(arr(t.measured.overshoots_deg)[i], { sig: 3 })),
        h("td", { class: "num" }, fmt(arr(t.model.overshoots_deg)[i], { sig: 3 })), h("td", {}, "deg")));
    }
    return TURNING_ROWS.map(([key, text, unit, sig]) => h("tr", { "data-key": key }, label, h("td", {}, text),
      h("td", { class: "num" }, fmt(t.measured[key], { sig })), h("td", { class: "num" }, fmt(t.model[key], { sig })),
      h("td", {}, unit)));
  });
  const table = h("table", { class: "data", id: "st-manoeuvre-measures" },
    h("thead", {}, h("tr", {}, multi ? h("th", {}, "Record") : null, h("th", {}, "Measure"), h("th", { class: "num" }, "Measured"),
      h("th", { class: "num" }, "Model"), h("th", {}, "Unit"))),
    h("tbody", {}, body));
  return h("section", { class: "card", id: "st-classical" }, h("h3", {}, "Manoeuvre measures"),
    h("div", { class: "sub" }, "Read from the headings alone, measured beside the model (ITTC 7.5-04-02-01): a turning circle's times and steady yaw rate, a zig-zag's overshoot beyond the switching heading after each reversal. An empty cell: the record does not reach it."),
    h("div", { class: "table-wrap" }, table));
}

// ---------- the classical decay analysis ----------

// Froude's decrement plot and the period against amplitude, measured (markers) beside the model
// (lines), one colour per record; the extinction coefficients of d = a phi_m + b phi_m^2.
function classicalCards(it, study) {
  const tables = arr(it.classical);
  const multi = tables.length > 1;
  const name = (t, what) => (multi ? `${plotText(t.label)}: ${what}` : what);
  const traces = (key) => tables.flatMap((t, r) => {
    const color = multi ? recordColor(r) : null;
    return [
      { x: arr(t.measured.mean_amplitude_deg), y: arr(t.measured[key]), name: name(t, "measured"), type: "scatter", mode: "markers",
        marker: { color: color || "#222b33", size: 7, symbol: "circle-open" }, legendgroup: `r${r}` },
      { x: arr(t.model.mean_amplitude_deg), y: arr(t.model[key]), name: name(t, "model"), type: "scatter", mode: "lines+markers",
        line: { color: color || MODEL_COLOR, width: 2 }, marker: { size: 4 }, legendgroup: `r${r}` },
    ];
  });
  const dec = plotCard({ id: "st-decrement-plot", title: "Decrement against mean amplitude", height: 300,
    subtitle: "Froude's decay plot, per half cycle: Δφ = φn − φn+1 against φm = (φn + φn+1)/2. A straight line through the origin is linear damping; upward curvature is quadratic or cubic damping." });
  const per = plotCard({ id: "st-period-plot", title: "Period against amplitude", height: 300,
    subtitle: "2 × the time between successive extremes, against their mean amplitude: a period that changes with amplitude is nonlinear restoring (or inertia)." });
  const layout = (yTitle) => baseLayout({ margin: { l: 60, r: 20, t: 24, b: 46 },
    xaxis: { title: axisTitle("Mean amplitude φm [deg]"), rangemode: "tozero" }, yaxis: { title: axisTitle(yTitle) } });
  const csvOf = (key, unit, file) => () => ({
    filename: `study${study.id}_iteration${it.index}_${file}.csv`,
    text: toCsv(["record", "side", "mean_amplitude_deg", `${key}_${unit}`],
      tables.flatMap((t) => ["measured", "model"].flatMap((side) => arr(t[side].mean_amplitude_deg).map((a, i) => [t.label || "", side, a, arr(t[side][key])[i]])))),
  });
  dec.setCsv(csvOf("decrement", "deg", "decrement"));
  per.setCsv(csvOf("period", "s", "period"));
  const ready = [
    renderPlot(dec.plotEl, traces("decrement_deg"), layout("Decrement Δφ [deg]")),
    renderPlot(per.plotEl, traces("period_s"), layout("Period [s]")),
  ];
  const coef = h("table", { class: "data st-extinction", id: "st-extinction" },
    h("thead", {}, h("tr", {}, multi ? h("th", {}, "Record") : null, h("th", {}, ""), h("th", { class: "num", title: "linear extinction coefficient: pi x damping ratio" }, "a [–]"),
      h("th", { class: "num", title: "quadratic extinction coefficient" }, "b [1/rad]"), h("th", { class: "num" }, "Median period [s]"))),
    h("tbody", {}, tables.flatMap((t) => ["measured", "model"].map((side) => h("tr", { "data-side": side },
      multi ? h("td", {}, t.label || "") : null, h("td", {}, side),
      h("td", { class: "num" }, fmt(t[side].extinction.a, { sig: 3 })),
      h("td", { class: "num" }, fmt(t[side].extinction.b_per_rad, { sig: 3 })),
      h("td", { class: "num" }, fmt(t[side].period_median_s, { sig: 4 })))))));
  const nodes = [
    h("div", { class: "grid st-two", id: "st-classical" }, dec.card, per.card),
    h("section", { class: "card" }, h("h3", {}, "Extinction coefficients"),
      h("div", { class: "sub" }, "Least squares of Δφ = a φm + b φm² (φ in rad) over the half cycles; a = π ζ for linear damping. Measured beside the model: where they differ, the model's damping law is wrong."),
      h("div", { class: "table-wrap" }, coef)),
  ];
  return { nodes, plots: [dec.plotEl, per.plotEl], ready };
}
