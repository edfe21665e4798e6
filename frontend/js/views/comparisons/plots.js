// The overlay plots of a comparison, one trace per hull (its legend entry the hull's name): GZ
// against heel, resistance and effective power against the Froude number, heave and roll RAOs
// against the encounter frequency at a chosen heading, MSI at the deck points (bars).

import { h, fmt, isNum, inputValue, placeholderCard } from "../../core/ui.js";
import { plotCard, renderPlot, baseLayout, axisTitle, toCsv, plotText, COLORS } from "../../core/plots.js";
import { arr, num } from "./common.js";

const hdg = (d) => (isNum(d) ? `${inputValue(d)}°` : "—");

/** N or kN; W, kW or MW, from the largest value. */
function scaleOf(values, units) {
  const m = Math.max(0, ...values.filter(isNum).map(Math.abs));
  return units.find((u) => m >= u.from) || units[units.length - 1];
}
const FORCE = [{ unit: "kN", k: 1e-3, from: 1e4 }, { unit: "N", k: 1, from: 0 }];
const POWER = [{ unit: "MW", k: 1e-6, from: 1e6 }, { unit: "kW", k: 1e-3, from: 1e3 }, { unit: "W", k: 1, from: 0 }];

const scaled = (a, k) => arr(a).map((v) => (isNum(v) ? v * k : null));

/** A trace of one hull; a hull without the curve still has its (empty) legend entry. */
function hullTrace(x, xs, ys, extra = {}) {
  const have = arr(xs).length && arr(ys).length;
  return {
    x: have ? arr(xs).map(num) : [], y: have ? arr(ys).map(num) : [], type: "scatter", mode: "lines",
    name: have ? plotText(x.name) : `${plotText(x.name)} (not computed)`, legendgroup: x.key,
    line: { color: x.color, width: 2.2 }, ...extra,
  };
}

/** Long CSV of the hulls' curves: hull, x, y. */
function curvesCsv(filename, hulls, xName, yName, get) {
  return () => ({
    filename,
    text: toCsv(["hull_id", "hull", xName, yName], hulls.flatMap((x) => {
      const [xs, ys] = get(x);
      return arr(xs).map((v, i) => [x.id, x.name, v, arr(ys)[i]]);
    })),
  });
}

function emptyNote(traces, what) {
  return traces.every((t) => !t.x.length)
    ? [{ xref: "paper", yref: "paper", x: 0.5, y: 0.5, showarrow: false, text: `no ${what} in the result`, font: { size: 13, color: "#8a5a00" } }]
    : [];
}

function drawGz(card, hulls, curves) {
  const traces = hulls.map((x) => {
    const c = (curves[x.key] || {}).gz || {};
    return hullTrace(x, c.heel_deg, c.gz_m, { hovertemplate: `${plotText(x.name)}<br>φ = %{x:.0f}°<br>GZ = %{y:.4g} m<extra></extra>` });
  });
  card.setCsv(curvesCsv("comparison_gz.csv", hulls, "heel_deg", "gz_m", (x) => [((curves[x.key] || {}).gz || {}).heel_deg, ((curves[x.key] || {}).gz || {}).gz_m]));
  return renderPlot(card.plotEl, traces, baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle("Heel φ [deg]") },
    yaxis: { title: axisTitle("Righting lever GZ [m]") },
    annotations: emptyNote(traces, "GZ curve"),
  }));
}

/** Resistance (``what`` "resistance_N") or effective power ("effective_power_W") vs Fn, with the
 * compared speed of each hull marked by a dotted line. */
function drawSpeedCurve(card, hulls, curves, what) {
  const key = what === "power" ? "effective_power_W" : "resistance_N";
  const all = hulls.flatMap((x) => arr(((curves[x.key] || {}).resistance || {})[key]));
  const u = scaleOf(all, what === "power" ? POWER : FORCE);
  const symbol = what === "power" ? "P_E" : "R_T";
  const traces = hulls.map((x) => {
    const c = (curves[x.key] || {}).resistance || {};
    return hullTrace(x, c.froude_length, scaled(c[key], u.k), { mode: "lines+markers", marker: { size: 5 },
      hovertemplate: `${plotText(x.name)}<br>Fn = %{x:.3f}<br>${symbol} = %{y:.4g} ${u.unit}<extra></extra>` });
  });
  const fns = hulls.map((x) => x.info.froude_number).filter(isNum);
  const same = fns.length && fns.every((f) => Math.abs(f - fns[0]) < 1e-9);
  const shapes = (same ? [{ fn: fns[0], color: COLORS.muted }] : hulls.filter((x) => isNum(x.info.froude_number)).map((x) => ({ fn: x.info.froude_number, color: x.color })))
    .map((m) => ({ type: "line", xref: "x", yref: "paper", x0: m.fn, x1: m.fn, y0: 0, y1: 1, line: { color: m.color, width: 1.2, dash: "dot" }, layer: "below" }));
  const annotations = [...emptyNote(traces, "resistance sweep"),
    ...(same ? [{ xref: "x", yref: "paper", x: fns[0], y: 1, xanchor: "right", yanchor: "top", xshift: -4, showarrow: false, text: `compared speed Fn ${fmt(fns[0], { sig: 3 })}`, font: { size: 11, color: COLORS.muted } }] : [])];
  card.setCsv(curvesCsv(`comparison_${key}.csv`, hulls, "froude_length", key, (x) => [((curves[x.key] || {}).resistance || {}).froude_length, ((curves[x.key] || {}).resistance || {})[key]]));
  return renderPlot(card.plotEl, traces, baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle("Length Froude number Fn = V/√(g·LWL) [–]") },
    yaxis: { title: axisTitle(what === "power" ? `Effective power P_E [${u.unit}]` : `Total resistance R_T [${u.unit}]`), rangemode: "tozero" },
    shapes, annotations,
  }));
}

const RAO_AXES = {
  heave: "Heave ζ₃ₐ/ζₐ [m/m]",
  roll: "Roll φₐ/(k·ζₐ) [rad/rad]",
};

function drawRao(card, hulls, curves, mode, heading) {
  const traces = hulls.map((x) => {
    const rao = (curves[x.key] || {}).rao || {};
    const r = arr(rao.responses).find((o) => o.heading_deg === heading) || {};
    const xs = arr(r.omega_e_radps).length ? r.omega_e_radps : rao.omega_radps;
    return hullTrace(x, r[mode] ? xs : [], r[mode] || [], {
      hovertemplate: `${plotText(x.name)}<br>ω_e = %{x:.3f} rad/s<br>${mode} %{y:.4g} ${mode === "heave" ? "m/m" : "rad/rad"}<extra></extra>` });
  });
  const peak = Math.max(0, ...traces.flatMap((t) => t.y.filter(isNum).map(Math.abs)));
  const nil = traces.some((t) => t.x.length) && peak < 1e-6; // round-off (roll in head seas) is no response
  card.setCsv(curvesCsv(`comparison_rao_${mode}_${heading}deg.csv`, hulls, "omega_e_radps", `${mode}_amplitude`, (x) => {
    const rao = (curves[x.key] || {}).rao || {};
    const r = arr(rao.responses).find((o) => o.heading_deg === heading) || {};
    return [arr(r.omega_e_radps).length ? r.omega_e_radps : rao.omega_radps, r[mode]];
  }));
  return renderPlot(card.plotEl, traces, baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle("Encounter frequency ω_e [rad/s]") },
    yaxis: { title: axisTitle(RAO_AXES[mode]), rangemode: "tozero", ...(nil ? { range: [0, 1] } : {}) },
    annotations: [...emptyNote(traces, `${mode} RAO at ${hdg(heading)}`),
      ...(nil ? [{ xref: "paper", yref: "paper", x: 0.5, y: 0.55, showarrow: false, font: { size: 12, color: COLORS.muted },
        text: `${mode === "roll" ? "Roll" : "Heave"} is zero to round-off at ${hdg(heading)}${mode === "roll" ? ": waves along the centre plane excite no roll" : ""}` }] : [])],
  }));
}

/** MSI per deck point: ``heading`` a heading, or null for each point's worst heading. */
function msiOf(list, heading) {
  const out = new Map();
  for (const m of arr(list)) {
    if (heading !== null && m.heading_deg !== heading) continue;
    for (const p of arr(m.points)) {
      const cur = out.get(p.label);
      if (!cur || (isNum(p.msi_percent) && (!isNum(cur.msi) || p.msi_percent > cur.msi))) {
        out.set(p.label, { msi: num(p.msi_percent), rms: num(p.rms_vertical_acceleration_mps2), heading: m.heading_deg });
      }
    }
  }
  return out;
}

function drawMsi(card, hulls, curves, labels, heading) {
  const traces = hulls.map((x) => {
    const by = msiOf((curves[x.key] || {}).msi, heading);
    const pts = labels.map((l) => by.get(l) || { msi: null, rms: null, heading: null });
    return {
      x: labels.map(plotText), y: pts.map((p) => p.msi), type: "bar", name: by.size ? plotText(x.name) : `${plotText(x.name)} (not computed)`,
      legendgroup: x.key, marker: { color: x.color },
      customdata: pts.map((p) => [isNum(p.heading) ? hdg(p.heading) : "—", isNum(p.rms) ? fmt(p.rms, { sig: 3 }) : "—"]),
      hovertemplate: `${plotText(x.name)}<br>%{x}: MSI %{y:.3g} %<br>heading %{customdata[0]}, RMS vertical acceleration %{customdata[1]} m/s²<extra></extra>`,
    };
  });
  card.setCsv(() => ({
    filename: `comparison_msi_${heading === null ? "worst" : `${heading}deg`}.csv`,
    text: toCsv(["hull_id", "hull", "point", "heading_deg", "msi_percent", "rms_vertical_acceleration_mps2"], hulls.flatMap((x) => {
      const by = msiOf((curves[x.key] || {}).msi, heading);
      return labels.map((l) => {
        const p = by.get(l) || {};
        return [x.id, x.name, l, p.heading, p.msi, p.rms];
      });
    })),
  }));
  return renderPlot(card.plotEl, traces, baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 52 },
    barmode: "group",
    xaxis: { title: axisTitle("Deck point"), type: "category" },
    // MSI of a small model in a long swell is tiny (1e-4 %): powers of ten, not SI prefixes ("100µ %").
    yaxis: { title: axisTitle(`MSI, ${heading === null ? "worst heading" : `heading ${hdg(heading)}`} [%]`), rangemode: "tozero", exponentformat: "power" },
  }));
}

/** The plot cards of a comparison ``view``: {nodes, plots, ready}. */
export function comparisonPlots(view, hulls) {
  const curves = view.curves || {};
  const params = view.params || {};
  const headings = [...new Set(hulls.flatMap((x) => arr(((curves[x.key] || {}).rao || {}).responses).map((r) => r.heading_deg)))];
  const order = arr(params.headings_deg);
  headings.sort((a, b) => (order.indexOf(a) - order.indexOf(b)) || a - b);
  const labels = [...new Set([...arr(params.deck_points).map((p) => p.label),
    ...hulls.flatMap((x) => arr((curves[x.key] || {}).msi).flatMap((m) => arr(m.points).map((p) => p.label)))])];
  const anyMsi = hulls.some((x) => arr((curves[x.key] || {}).msi).length);

  const gzCard = plotCard({ id: "cmp-gz-plot", title: "GZ curves", height: 340, subtitle: "Righting lever against heel, each hull at the comparison’s loading." });
  const resCard = plotCard({ id: "cmp-resistance-plot", title: "Resistance", height: 340, subtitle: "Calm-water resistance (Savitsky) against each hull’s Froude number; dotted: the compared speed." });
  const powCard = plotCard({ id: "cmp-power-plot", title: "Effective power", height: 340, subtitle: "P_E = R_T·V against the Froude number; dotted: the compared speed." });
  const headingSel = h("select", { id: "cmp-rao-heading", "aria-label": "Heading of the RAO plots" },
    headings.map((d) => h("option", { value: String(d) }, `heading ${hdg(d)}`)));
  const heaveCard = plotCard({ id: "cmp-heave-plot", title: "Heave RAO", height: 340, extraButtons: [headingSel],
    subtitle: "Heave amplitude per wave amplitude against the encounter frequency, at the chosen heading (180° head seas)." });
  const rollCard = plotCard({ id: "cmp-roll-plot", title: "Roll RAO", height: 340,
    subtitle: "Roll amplitude per wave slope k·ζₐ against the encounter frequency, at the heading chosen for heave." });
  const rollHeading = h("span", { class: "cmp-roll-heading muted" });
  rollCard.card.querySelector(".tools").prepend(rollHeading);
  const plots = [gzCard.plotEl, resCard.plotEl, powCard.plotEl, heaveCard.plotEl, rollCard.plotEl];
  let msiCard = null;
  let msiSel = null;
  let msiNode;
  if (anyMsi && labels.length) {
    msiSel = h("select", { id: "cmp-msi-heading", "aria-label": "Heading of the MSI bars" },
      h("option", { value: "" }, "worst heading"), headings.map((d) => h("option", { value: String(d) }, `heading ${hdg(d)}`)));
    msiCard = plotCard({ id: "cmp-msi-plot", title: "MSI at the deck points", height: 340, extraButtons: [msiSel],
      subtitle: "Motion sickness incidence in the irregular sea, per deck point; “worst heading” is the criteria table’s value." });
    msiNode = msiCard.card;
    plots.push(msiCard.plotEl);
  } else {
    msiNode = placeholderCard("Motion sickness incidence", "No MSI: the comparison was made without a sea (or without deck points).", "cmp-msi-none");
  }
  const nodes = [
    h("div", { class: "grid two cmp-plots" }, gzCard.card, msiNode),
    h("div", { class: "grid two cmp-plots" }, resCard.card, powCard.card),
    h("div", { class: "grid two cmp-plots" }, heaveCard.card, rollCard.card),
  ];

  const drawRaos = () => {
    const d = Number(headingSel.value);
    rollHeading.textContent = `heading ${hdg(d)}`;
    return Promise.all([drawRao(heaveCard, hulls, curves, "heave", d), drawRao(rollCard, hulls, curves, "roll", d)]);
  };
  const drawBars = () => (msiCard ? drawMsi(msiCard, hulls, curves, labels, msiSel.value === "" ? null : Number(msiSel.value)) : null);
  headingSel.addEventListener("change", drawRaos);
  if (msiSel) msiSel.addEventListener("change", drawBars);
  const ready = Promise.all([
    drawGz(gzCard, hulls, curves),
    drawSpeedCurve(resCard, hulls, curves, "resistance"),
    drawSpeedCurve(powCard, hulls, curves, "power"),
    headings.length ? drawRaos() : Promise.all([drawRao(heaveCard, hulls, curves, "heave", null), drawRao(rollCard, hulls, curves, "roll", null)]),
    drawBars(),
  ]);
  return { nodes, plots, ready };
}
