// The resistance plots: power, running attitude, drag components and the porpoising chart.

import { fmt, isNum, escapeHtml } from "../../core/ui.js";
import { renderPlot, baseLayout, axisTitle, COLORS, toCsv, plotText } from "../../core/plots.js";
import { REGIMES, PORPOISING, X_AXES, COMPONENTS, arr, num, scaled, xOf, tname } from "./common.js";

/** Hover text of a speed's warnings (wrapped at ~70 characters). */
function warnHover(ws) {
  const wrap = (s) => escapeHtml(s).replace(/(.{1,70})(\s|$)/g, "$1<br>   ").replace(/<br> {3}$/, "");
  return ws.map((w) => `⚠ ${wrap(w)}`).join("<br>");
}

/** Shaded x-ranges of the pre-planing / displacement / no-solution speeds of one case. */
function regimeShapes(xs, regimes) {
  const shapes = [];
  const pts = xs.map((x, i) => ({ x, r: regimes[i] })).filter((p) => isNum(p.x)).sort((a, b) => a.x - b.x);
  const edge = (i, side) => {
    if (side < 0) return i === 0 ? pts[0].x - (pts.length > 1 ? (pts[1].x - pts[0].x) / 2 : 0.05 * Math.abs(pts[0].x || 1)) : (pts[i - 1].x + pts[i].x) / 2;
    const n = pts.length - 1;
    return i === n ? pts[n].x + (n > 0 ? (pts[n].x - pts[n - 1].x) / 2 : 0.05 * Math.abs(pts[n].x || 1)) : (pts[i].x + pts[i + 1].x) / 2;
  };
  let i = 0;
  while (i < pts.length) {
    let j = i;
    while (j + 1 < pts.length && pts[j + 1].r === pts[i].r) j++;
    const st = REGIMES[pts[i].r];
    if (st && st.fill) {
      shapes.push({ type: "rect", xref: "x", yref: "paper", x0: edge(i, -1), x1: edge(j, 1), y0: 0, y1: 1, fillcolor: st.fill, line: { width: 0 }, layer: "below" });
    }
    i = j + 1;
  }
  return shapes;
}

/** Legend entries (invisible points) explaining the shading. */
function regimeLegend(regimes) {
  const seen = [...new Set(regimes)].filter((r) => REGIMES[r] && REGIMES[r].fill);
  return seen.map((r) => ({
    x: [null], y: [null], type: "scatter", mode: "markers", name: `shaded: ${REGIMES[r].text}`,
    marker: { symbol: "square", size: 12, color: REGIMES[r].fill.replace(/[\d.]+\)$/, "0.6)") }, hoverinfo: "skip", csv: false, legendgroup: `regime-${r}`,
  }));
}

/** Markers at the speeds that carry warnings, on a curve; hover lists them. */
function warningTrace(c, xs, ys, yaxis) {
  const ws = arr(c.warnings);
  const idx = xs.map((_, i) => i).filter((i) => arr(ws[i]).length && isNum(xs[i]) && isNum(ys[i]));
  if (!idx.length) return null;
  return {
    x: idx.map((i) => xs[i]), y: idx.map((i) => ys[i]), type: "scatter", mode: "markers", yaxis,
    name: "⚠ speeds with warnings (hover)", legendgroup: "warnings", showlegend: c.index === 0,
    marker: { symbol: "triangle-up-open", size: 11, color: "#d08a00", line: { width: 1.6, color: "#d08a00" } },
    text: idx.map((i) => warnHover(arr(ws[i]))),
    hovertemplate: `<b>${plotText(c.label)}</b><br>%{text}<extra></extra>`, csv: false,
  };
}

export function drawPower(card, cases, axis, fu, pu) {
  const ax = X_AXES[axis];
  const traces = [];
  for (const c of cases) {
    const x = xOf(c, axis);
    const R = scaled(c.resistance_N, fu.k);
    const hoverR = arr(c.regime).map((r, i) => `${plotText(c.label)}<br>regime: ${REGIMES[r] ? REGIMES[r].text : r}${arr(c.warnings)[i] && arr(c.warnings)[i].length ? `<br>⚠ ${arr(c.warnings)[i].length} warning(s)` : ""}`);
    const grp = `case-${c.index}`;
    traces.push({
      x, y: R, type: "scatter", mode: "lines+markers", name: cases.length > 1 ? plotText(c.label) : "R_T total resistance", legendgroup: grp,
      line: { color: c.color, width: 2.4 }, marker: { size: 5, symbol: c.symbol }, text: hoverR,
      hovertemplate: `%{text}<br>${ax.hover}<br>R_T = %{y:.4g} ${fu.unit}<extra></extra>`,
    });
    traces.push({
      x, y: scaled(c.effective_power_W, pu.k), yaxis: "y2", type: "scatter", mode: "lines", name: tname("P_E effective power", c, cases), legendgroup: grp, showlegend: cases.length === 1,
      line: { color: c.color, width: 1.6, dash: "dash" }, hovertemplate: `${plotText(c.label)}<br>${ax.hover}<br>P_E = %{y:.4g} ${pu.unit}<extra></extra>`,
    });
    traces.push({
      x, y: scaled(c.delivered_power_W, pu.k), yaxis: "y2", type: "scatter", mode: "lines", name: tname("P_D delivered power", c, cases), legendgroup: grp, showlegend: cases.length === 1,
      line: { color: c.color, width: 1.6, dash: "dot" }, hovertemplate: `${plotText(c.label)}<br>${ax.hover}<br>P_D = %{y:.4g} ${pu.unit}<extra></extra>`,
    });
    const wt = warningTrace(c, x, R, "y");
    if (wt) traces.push(wt);
  }
  const c0 = cases[0];
  if (cases.length > 1) traces.push(...styleLegend([["R_T", "solid"], ["P_E", "dash"], ["P_D", "dot"]]));
  traces.push(...regimeLegend(arr(c0.regime)));
  const layout = baseLayout({
    margin: { l: 64, r: 70, t: 30, b: 52 },
    xaxis: { title: axisTitle(ax.title) },
    yaxis: { title: axisTitle(`Resistance R_T [${fu.unit}]`), rangemode: "tozero" },
    yaxis2: { title: axisTitle(`Power P_E, P_D [${pu.unit}]`), overlaying: "y", side: "right", showgrid: false, rangemode: "tozero", tickmode: "auto" },
    shapes: regimeShapes(xOf(c0, axis), arr(c0.regime)),
  });
  card.setCsv(() => ({
    filename: "resistance_power.csv",
    text: toCsv(["case", "speed_kn", "speed_mps", "froude_length", "froude_volume", "regime", "resistance_N", "effective_power_W", "delivered_power_W", "warnings"],
      cases.flatMap((c) => arr(c.speed_mps).map((_, i) => [c.label, c.speed_kn[i], c.speed_mps[i], arr(c.froude_length)[i], arr(c.froude_volume)[i], arr(c.regime)[i], arr(c.resistance_N)[i], arr(c.effective_power_W)[i], arr(c.delivered_power_W)[i], arr(arr(c.warnings)[i]).join("; ")]))),
  }));
  return renderPlot(card.plotEl, traces, layout);
}

export function drawAttitude(card, cases, axis) {
  const ax = X_AXES[axis];
  const traces = [];
  let anySink = false;
  for (const c of cases) {
    const x = xOf(c, axis);
    const grp = `case-${c.index}`;
    const trim = arr(c.trim_deg).map(num);
    traces.push({
      x, y: trim, type: "scatter", mode: "lines+markers", name: cases.length > 1 ? plotText(c.label) : "τ trim", legendgroup: grp,
      line: { color: c.color, width: 2.2 }, marker: { size: 5, symbol: c.symbol },
      hovertemplate: `${plotText(c.label)}<br>${ax.hover}<br>trim τ = %{y:.3f}°<extra></extra>`,
    });
    traces.push({
      x, y: arr(c.critical_trim_deg).map(num), type: "scatter", mode: "lines", name: tname("τc porpoising limit", c, cases), legendgroup: grp, showlegend: cases.length === 1,
      line: { color: c.color, width: 1.2, dash: "longdashdot" }, opacity: 0.7,
      hovertemplate: `${plotText(c.label)}<br>${ax.hover}<br>critical trim τc = %{y:.2f}°<extra></extra>`,
    });
    const sink = arr(c.sinkage_m).map(num);
    if (sink.some(isNum)) {
      anySink = true;
      traces.push({
        x, y: sink, yaxis: "y2", type: "scatter", mode: "lines", name: tname("sinkage", c, cases), legendgroup: grp, showlegend: cases.length === 1,
        line: { color: c.color, width: 1.6, dash: "dash" },
        hovertemplate: `${plotText(c.label)}<br>${ax.hover}<br>sinkage of G = %{y:.4f} m (down +)<extra></extra>`,
      });
    }
    const wt = warningTrace(c, x, trim, "y");
    if (wt) traces.push(wt);
  }
  if (cases.length > 1) traces.push(...styleLegend([["τ", "solid"], ["τc", "longdashdot"], ...(anySink ? [["sinkage (right)", "dash"]] : [])]));
  const trims = cases.flatMap((c) => arr(c.trim_deg).filter(isNum));
  const tMax = Math.max(2, ...trims) * 1.6; // τc can run far above the trims: keep the trims readable
  const layout = baseLayout({
    margin: { l: 60, r: 64, t: 30, b: 52 },
    xaxis: { title: axisTitle(ax.title) },
    yaxis: { title: axisTitle("Trim τ, bow up + [deg]"), range: [Math.min(0, ...trims), Math.min(tMax, 30)] },
    yaxis2: { title: axisTitle("Sinkage of G, down + [m]"), overlaying: "y", side: "right", showgrid: false, zeroline: true, tickmode: "auto" },
    shapes: regimeShapes(xOf(cases[0], axis), arr(cases[0].regime)),
    annotations: anySink ? [] : [{ xref: "paper", yref: "paper", x: 1, y: 0, xanchor: "right", yanchor: "bottom", xshift: -4, yshift: 4, showarrow: false, text: "no sinkage: the at-rest draft is unknown (direct inputs)", font: { size: 11, color: COLORS.muted } }],
  });
  if (!anySink) layout.yaxis2 = { ...layout.yaxis2, visible: false };
  card.setCsv(() => ({
    filename: "resistance_attitude.csv",
    text: toCsv(["case", "speed_kn", "speed_mps", "froude_length", "trim_deg", "critical_trim_deg", "sinkage_m", "lambda", "keel_wetted_length_m", "chine_wetted_length_m", "transom_draft_m"],
      cases.flatMap((c) => arr(c.speed_mps).map((_, i) => [c.label, c.speed_kn[i], c.speed_mps[i], arr(c.froude_length)[i], arr(c.trim_deg)[i], arr(c.critical_trim_deg)[i], arr(c.sinkage_m)[i], arr(c.lambda)[i], arr(c.keel_wetted_length_m)[i], arr(c.chine_wetted_length_m)[i], arr(c.transom_draft_m)[i]]))),
  }));
  return renderPlot(card.plotEl, traces, layout);
}

export function drawComponents(card, c, axis, fu) {
  const ax = X_AXES[axis];
  const x = xOf(c, axis);
  const traces = [];
  const omitted = [];
  for (const [key, name, color] of COMPONENTS) {
    const y = scaled(c[key], fu.k);
    if (!y.some((v) => isNum(v) && v !== 0)) {
      omitted.push(name.toLowerCase());
      continue;
    }
    traces.push({
      x, y: y.map((v) => (isNum(v) ? v : 0)), type: "scatter", mode: "lines", stackgroup: "R", name,
      line: { color, width: 1 }, fillcolor: color.length === 7 ? `${color}99` : color,
      hovertemplate: `${name}<br>${ax.hover}<br>%{y:.4g} ${fu.unit}<extra></extra>`,
    });
  }
  const R = scaled(c.resistance_N, fu.k);
  // Where the pre-planing regression replaced Savitsky's total, the stack is not its split.
  const sum = arr(c.speed_mps).map((_, i) => COMPONENTS.reduce((t, [k]) => t + (isNum(arr(c[k])[i]) ? arr(c[k])[i] : 0), 0) * fu.k);
  const differs = R.some((r, i) => isNum(r) && Math.abs(sum[i] - r) > 0.01 * Math.abs(r));
  traces.push({
    x, y: R, type: "scatter", mode: "lines+markers", name: differs ? "Total R_T used (pre-planing method where it differs)" : "Total R_T", line: { color: COLORS.ink, width: 2, dash: "dash" }, marker: { size: 4 },
    hovertemplate: `Total R_T<br>${ax.hover}<br>%{y:.4g} ${fu.unit}<extra></extra>`,
  });
  const layout = baseLayout({
    margin: { l: 60, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle(ax.title) },
    yaxis: { title: axisTitle(`Resistance [${fu.unit}]`), rangemode: "tozero" },
    shapes: regimeShapes(x, arr(c.regime)),
    annotations: [
      ...(omitted.length ? [{ xref: "paper", yref: "paper", x: 0, y: 1, xanchor: "left", yanchor: "top", xshift: 6, showarrow: false, text: `zero: ${omitted.join(", ")}`, font: { size: 11, color: COLORS.muted } }] : []),
      ...(differs ? [{ xref: "paper", yref: "paper", x: 0, y: 1, xanchor: "left", yanchor: "top", xshift: 6, yshift: omitted.length ? -16 : 0, showarrow: false, text: "where the line leaves the stack, R_T is the pre-planing regression's; the stack is Savitsky's planing split", font: { size: 11, color: "#8a5a00" } }] : []),
    ],
  });
  card.setCsv(() => ({
    filename: "resistance_components.csv",
    text: toCsv(["case", "speed_kn", "speed_mps", "froude_length", ...COMPONENTS.map(([k]) => k), "resistance_N"],
      arr(c.speed_mps).map((_, i) => [c.label, c.speed_kn[i], c.speed_mps[i], arr(c.froude_length)[i], ...COMPONENTS.map(([k]) => arr(c[k])[i]), arr(c.resistance_N)[i]])),
  }));
  return renderPlot(card.plotEl, traces, layout);
}

export function drawPorpoising(card, cases) {
  const traces = [];
  const annotations = [];
  const charts = [];
  const several = cases.length > 1;
  for (const c of cases) {
    const ch = c.porpoising_chart || {};
    const x = arr(ch.x);
    const y = arr(ch.critical_trim_deg);
    const on = arr(ch.on_chart);
    if (!x.length) continue;
    // Crafts whose deadrise gives the same curve (e.g. all clamped to the 20° one) share it.
    const same = charts.find((o) => o.y.length === y.length && o.y.every((v, i) => v === y[i]));
    if (same) {
      same.cases.push(c);
      continue;
    }
    charts.push({ ch, x, y, on, cases: [c] });
  }
  for (const [k, chart] of charts.entries()) {
    const { ch, x, y, on } = chart;
    const betas = [...new Set(chart.cases.map((c) => c.porpoising_chart.deadrise_deg).filter(isNum))];
    const clamp = betas.some((b) => b > 20) ? " → chart’s 20° curve" : betas.some((b) => b < 0) ? " → chart’s 0° curve" : "";
    const beta = betas.length ? `β = ${betas.map((b) => `${fmt(b, { sig: 3 })}°`).join(", ")}${clamp}` : "";
    const color = several && charts.length > 1 ? chart.cases[0].color : COLORS.ink;
    // Solid on the chart, dashed off it; the dashed part takes the neighbouring on-chart point
    // so that the two join.
    const seg = (want) => y.map((v, i) => {
      if (Boolean(on[i]) === want) return v;
      if (!want && ((i > 0 && !on[i - 1]) || (i + 1 < on.length && !on[i + 1]))) return v;
      return null;
    });
    const grp = `chart-${k}`;
    const name = `τc porpoising limit, ${beta}${on.some((v) => !v) ? " (dashed: off the chart)" : ""}`;
    const hover = `porpoising limit ${beta}<br>√(CLβ/2) = %{x:.3f}<br>τc = %{y:.2f}°`;
    if (on.some(Boolean)) {
      traces.push({ x, y: seg(true), type: "scatter", mode: "lines", name, legendgroup: grp, line: { color, width: 2.2 }, connectgaps: false, hovertemplate: `${hover}<extra></extra>` });
    }
    if (on.some((v) => !v)) {
      traces.push({ x, y: seg(false), type: "scatter", mode: "lines", name, legendgroup: grp, showlegend: !on.some(Boolean), line: { color, width: 1.8, dash: "dash" }, connectgaps: false, hovertemplate: `${hover} (off the chart)<extra></extra>` });
    }
    // τc at the operating points beyond the drawn curve (the same fit, extrapolated).
    const xMax = Math.max(...x);
    const pts = chart.cases.flatMap((c) => arr(c.porpoising_x).map((px, i) => [px, arr(c.critical_trim_deg)[i]]))
      .filter(([px, pc]) => isNum(px) && isNum(pc) && px > xMax).sort((a, b) => a[0] - b[0]);
    if (pts.length) {
      const y0 = y[y.length - 1];
      traces.push({
        x: [xMax, ...pts.map((p) => p[0])], y: [y0, ...pts.map((p) => p[1])], type: "scatter", mode: "lines", name: "τc extrapolated to the operating points",
        legendgroup: grp, showlegend: k === 0, line: { color, width: 1, dash: "dot" },
        hovertemplate: "τc (extrapolated) at √(CLβ/2) = %{x:.3f}: %{y:.2f}°<extra></extra>",
      });
    }
  }
  // Operating points: fill colour = verdict, symbol (and outline) = craft.
  const nPts = cases.reduce((s, c) => s + c.n, 0);
  for (const c of cases) {
    const px = arr(c.porpoising_x).map(num);
    const tr = arr(c.trim_deg).map(num);
    const verdicts = arr(c.porpoising);
    const idx = px.map((_, i) => i).filter((i) => isNum(px[i]) && isNum(tr[i]));
    if (!idx.length) continue;
    const labels = !several && nPts <= 16;
    traces.push({
      x: idx.map((i) => px[i]), y: idx.map((i) => tr[i]), type: "scatter", mode: labels ? "markers+text" : "markers",
      name: several ? plotText(c.label) : "operating points (speed)",
      marker: { size: 10, symbol: c.symbol, color: idx.map((i) => (PORPOISING[verdicts[i]] || PORPOISING.unknown).color), line: { color: several ? c.color : COLORS.ink, width: several ? 2 : 1.2 } },
      text: idx.map((i) => `${fmt(c.speed_kn[i], { sig: 3 })} kn`), textposition: "top center", textfont: { size: 10, color: COLORS.muted },
      customdata: idx.map((i) => [fmt(c.speed_kn[i], { sig: 3 }), (PORPOISING[verdicts[i]] || PORPOISING.unknown).text, fmt(arr(c.critical_trim_deg)[i], { sig: 3 }), fmt(arr(c.porpoising_margin_deg)[i], { sig: 3 })]),
      hovertemplate: `${plotText(c.label)}<br>V = %{customdata[0]} kn<br>√(CLβ/2) = %{x:.3f}, τ = %{y:.2f}°<br>τc = %{customdata[2]}°, margin τc − τ = %{customdata[3]}°<br><b>%{customdata[1]}</b><extra></extra>`,
    });
  }
  // Legend of the verdict colours.
  const seen = new Set(cases.flatMap((c) => arr(c.porpoising)));
  for (const [k, st] of Object.entries(PORPOISING)) {
    if (!seen.has(k)) continue;
    traces.push({ x: [null], y: [null], type: "scatter", mode: "markers", name: st.text, marker: { size: 10, color: st.color, line: { color: COLORS.ink, width: 1 } }, hoverinfo: "skip", legendgroup: "verdicts" });
  }
  annotations.push({ xref: "paper", yref: "paper", x: 0, y: 1, xanchor: "left", yanchor: "top", xshift: 6, yshift: -4, showarrow: false, align: "left",
    text: "<span style='color:#c0392b'>above τc: porpoising</span><br><span style='color:#2e8b57'>below τc: stable</span>", font: { size: 11 } });
  // Keep the operating points readable: the extrapolated τc may climb far above them.
  const trims = cases.flatMap((c) => arr(c.trim_deg).filter(isNum));
  const chartTop = Math.max(0, ...charts.flatMap((c) => c.y.filter(isNum)));
  const yTop = Math.max(chartTop, ...trims.map((t) => 1.5 * t), 5) * 1.08;
  const layout = baseLayout({
    margin: { l: 60, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle("√(CLβ/2) [–]"), rangemode: "tozero" },
    yaxis: { title: axisTitle("Trim τ [deg]"), range: [0, yTop] },
    annotations,
  });
  card.setCsv(() => {
    const rows = [];
    for (const ch of charts) arr(ch.x).forEach((x, i) => rows.push(["chart", ch.cases.map((c) => c.label).join(" / "), ch.ch.deadrise_deg, x, "", "", ch.y[i], ch.on[i] ? "on_chart" : "off_chart"]));
    for (const c of cases) arr(c.speed_mps).forEach((_, i) => rows.push(["operating_point", c.label, c.porpoising_chart ? c.porpoising_chart.deadrise_deg : "", arr(c.porpoising_x)[i], c.speed_kn[i], arr(c.trim_deg)[i], arr(c.critical_trim_deg)[i], arr(c.porpoising)[i]]));
    return { filename: "porpoising.csv", text: toCsv(["row", "case", "deadrise_deg", "sqrt_cl_beta_half", "speed_kn", "trim_deg", "critical_trim_deg", "status"], rows) };
  });
  return renderPlot(card.plotEl, traces, layout);
}

/** Legend entries for the line styles when the colours are the crafts. */
function styleLegend(styles) {
  return styles.map(([name, dash]) => ({ x: [null], y: [null], type: "scatter", mode: "lines", name, line: { color: COLORS.ink, width: 1.6, dash }, hoverinfo: "skip", legendgroup: "styles", csv: false }));
}
