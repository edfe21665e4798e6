// MSI results: deck points' accelerations and MSI, the spectra, the regular-wave curves and the heat map.

import { h, fmt, DASH, isNum, placeholderCard } from "../../core/ui.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv, plotText } from "../../core/plots.js";
import { SPECTRA, arr, num, toolbar, links, warningsCard, addWarning, conventionsBlock, hdg, speedLabel } from "./common.js";
import { drawMap } from "./index.js";

const POINT_COLORS = [COLORS.main, COLORS.aft, COLORS.trough, COLORS.accent, COLORS.crest, "#0f8b8d", "#7a5c1e", "#d35400", "#2c3e50", "#16a085"];

// ---------- MSI result ----------

/** O'Hanlon & McCauley (Lloyd's form, 2 h): mean |a| giving `pct` % MSI at ω_e [rad/s]. */

/** Inverse standard normal CDF (Acklam's rational approximation, |error| < 1.2e-9). */

export function fmtPct(v) {
  if (!isNum(v)) return DASH;
  if (v === 0) return "0";
  if (v < 0.01) return "< 0.01";
  return fmt(v, { sig: 3 });
}

export function renderMsi(res, jobId, job, geo, hull) {
  const nodes = [];
  const plots = [];
  const params = (job && job.params) || {};
  const pts = arr(res.points).map((p, i) => ({ ...p, color: POINT_COLORS[i % POINT_COLORS.length], index: i }));
  const sea = res.sea || params.sea || {};
  const L = geo.L;
  const exposure = isNum(res.exposure_h) ? res.exposure_h : 2;

  const seaTxt = `${(SPECTRA.find(([k]) => k === sea.spectrum) || [null, sea.spectrum || "sea"])[1]} Hs ${fmt(sea.Hs_m, { sig: 3 })} m, Tp ${fmt(sea.Tp_s, { sig: 4 })} s${sea.spectrum === "jonswap" && isNum(sea.gamma) ? `, γ ${fmt(sea.gamma, { sig: 3 })}` : ""}`;
  const maxMsi = Math.max(0, ...pts.map((p) => p.msi_percent).filter(isNum));
  nodes.push(toolbar(
    [h("strong", {}, seaTxt), " · ", speedLabel(res.speed_mps ?? 0, L), ` · heading ${hdg(res.heading_deg)} · exposure ${fmt(exposure, { sig: 3 })} h`,
      pts.length ? h("span", { class: maxMsi >= 10 ? "warn-count" : null }, ` · highest MSI ${fmtPct(maxMsi)} %`) : null],
    links(jobId, "msi")));

  const groups = new Map();
  for (const w of arr(res.warnings)) addWarning(groups, w);
  for (const p of pts) for (const w of arr(p.warnings)) addWarning(groups, w, p.label);
  for (const p of pts) for (const w of arr(p.regular_warnings)) addWarning(groups, `regular waves: ${w}`, p.label);
  const wc = warningsCard("sk-msi-warnings", groups, "Validity of the sea, the MSI model and the ISO boundary.");
  if (wc) nodes.push(wc);

  nodes.push(pointTable(pts, res));

  const specCard = plotCard({ id: "sk-spectrum-plot", title: "Vertical acceleration spectra over the wave spectrum", height: 360,
    subtitle: "Wave spectrum S_ζ(ω) (filled, left) and the response spectra of vertical acceleration S_a(ω) = ω_e⁴|s₃|² S_ζ(ω) at the points (right), both per rad/s of wave frequency." });
  const yModeSel = h("select", { id: "sk-msi-curves-y", "aria-label": "quantity of the regular-wave curves" },
    h("option", { value: "accel", selected: true }, "acceleration vs boundaries"), h("option", { value: "accel-log" }, "acceleration, log scale"), h("option", { value: "msi" }, "MSI per frequency"));
  const curveCard = plotCard({ id: "sk-msi-curves-plot", title: "Regular waves: vertical acceleration against the MSI boundaries", height: 400, extraButtons: [yModeSel],
    subtitle: `Mean absolute vertical acceleration ā = (2/π)·ω_e²|s₃|ζa at each point in regular waves of amplitude ζa = ${fmt(res.regular_wave_amplitude_m, { sig: 3 })} m, against |ω_e| (seed 002 Figs. 8, 11, 14). `
      + `Curves below the 10 % boundaries: fewer than one in ten unhabituated passengers vomit within ${fmt(exposure, { sig: 3 })} h. Diamonds: the irregular sea (ā at the mean encounter frequency).` });
  nodes.push(specCard.card, curveCard.card);
  plots.push(specCard.plotEl, curveCard.plotEl);

  const readies = [drawSpectra(specCard, res, pts)];
  const drawCurves = () => drawMsiCurves(curveCard, res, pts, yModeSel.value, exposure);
  readies.push(drawCurves());
  yModeSel.addEventListener("change", drawCurves);

  if (res.grid && arr(res.grid.x).length) {
    const gMax = Math.max(0, ...arr(res.grid.msi_percent).flat().filter(isNum));
    const mapCard = plotCard({ id: "sk-msi-map-plot", title: `MSI over the deck (z = ${fmt(res.grid.z_m)} m): highest ${fmtPct(gMax)} %`, height: 420,
      subtitle: "Irregular-sea MSI at the grid points (plan view in hull axes, bow to the right, breadth not to scale); waterline at the loading draft (solid) and deck edge (dotted); the points of the table and G marked." });
    nodes.push(mapCard.card);
    plots.push(mapCard.plotEl);
    readies.push(drawMap(mapCard, res, pts, geo, hull, params));
  } else {
    nodes.push(placeholderCard("MSI over the deck", "Tick “Deck grid for the heat map” in the form to map the MSI over the deck.", "sk-msi-map-none"));
  }
  const conv = conventionsBlock(res.conventions);
  if (conv || res.msi_frequency) {
    nodes.push(h("section", { class: "card" }, h("h3", {}, "About these numbers"),
      res.msi_frequency ? h("p", { class: "muted" }, `Mean encounter frequency of a point in the irregular sea: ${res.msi_frequency.definition}.`) : null,
      res.iso2631_boundary && res.iso2631_boundary.note ? h("p", { class: "muted" }, res.iso2631_boundary.note + ".") : null,
      conv));
  }
  return { nodes, plots, ready: Promise.all(readies) };
}

function pointTable(pts, res) {
  const rows = pts.map((p) => {
    const iso = p.iso2631_boundary_mps2;
    const verdict = p.exceeds_iso2631 === true ? h("span", { class: "badge fail" }, "above")
      : p.exceeds_iso2631 === false ? h("span", { class: "badge pass" }, "below")
        : h("span", { class: "badge na", title: "The mean encounter frequency is outside ISO 2631-3's 0.1–0.63 Hz" }, "n/a");
    const nw = arr(p.warnings).length;
    return h("tr", { "data-label": p.label, "data-index": String(p.index), "data-msi": String(p.msi_percent), "data-rms": String(p.rms_vertical_acceleration_mps2) },
      h("td", {}, h("span", { class: "swatch", style: `background:${p.color}` }), p.label),
      h("td", { class: "num" }, fmt(p.x_m)), h("td", { class: "num" }, fmt(p.y_m)), h("td", { class: "num" }, fmt(p.z_m)),
      h("td", { class: "num" }, fmt(p.rms_vertical_acceleration_mps2, { sig: 3 })),
      h("td", { class: "num" }, fmt(p.mean_abs_vertical_acceleration_mps2, { sig: 3 })),
      h("td", { class: "num" }, fmt(p.mean_encounter_frequency_radps, { sig: 3 })),
      h("td", { class: "num" }, fmt(p.mean_encounter_frequency_hz, { sig: 3 })),
      h("td", { class: "num msi", title: isNum(p.msi_percent) ? `${p.msi_percent} %` : "" }, fmtPct(p.msi_percent)),
      h("td", { class: "num" }, isNum(iso) ? fmt(iso, { sig: 3 }) : DASH),
      h("td", {}, verdict),
      h("td", { class: "num" }, nw ? h("span", { class: "wn", title: arr(p.warnings).join("\n") }, `⚠ ${nw}`) : h("span", { class: "muted" }, "none")));
  });
  return h("section", { class: "card", id: "sk-msi-table-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Deck points in the irregular sea"),
      h("div", { class: "sub" }, `RMS and mean absolute (0.798 × RMS) vertical acceleration; MSI after ${fmt(res.exposure_h ?? 2, { sig: 3 })} h at the mean encounter frequency ω̄e; `
        + "ISO 2631-3 10 % MSI boundary at that frequency (n/a outside 0.1–0.63 Hz)."))),
    h("div", { class: "table-wrap" },
      h("table", { class: "data res-table", id: "sk-msi-table" },
        h("thead", {}, h("tr", {},
          h("th", {}, "Point"), h("th", { class: "num" }, "x [m]"), h("th", { class: "num" }, "y [m]"), h("th", { class: "num" }, "z [m]"),
          h("th", { class: "num" }, "a RMS [m/s²]"), h("th", { class: "num" }, "ā mean |a| [m/s²]"),
          h("th", { class: "num" }, "ω̄e [rad/s]"), h("th", { class: "num" }, "f̄e [Hz]"), h("th", { class: "num" }, "MSI [%]"),
          h("th", { class: "num" }, "ISO 10 % [m/s²]"), h("th", {}, "ā vs ISO"), h("th", { class: "num" }, "Warnings"))),
        h("tbody", {}, rows))));
}

/** The ω range where any of the spectra holds more than 0.2 % of its peak. */
function specRange(w, spectra) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const s of spectra) {
    const peak = Math.max(0, ...s.filter(isNum));
    if (!(peak > 0)) continue;
    s.forEach((v, i) => {
      if (isNum(v) && v > 0.002 * peak) {
        lo = Math.min(lo, w[i]);
        hi = Math.max(hi, w[i]);
      }
    });
  }
  if (!Number.isFinite(lo)) return undefined;
  const pad = 0.08 * (hi - lo);
  return [Math.max(0, lo - pad), hi + pad];
}

function drawSpectra(card, res, pts) {
  const w = arr(res.omega_radps);
  const S = arr(res.wave_spectrum_m2s);
  const traces = [{
    x: w, y: S.map(num), type: "scatter", mode: "lines", name: "wave spectrum S_ζ(ω)", fill: "tozeroy",
    line: { color: COLORS.water, width: 1.5 }, fillcolor: "rgba(58,141,222,0.15)",
    hovertemplate: "ω = %{x:.3f} rad/s<br>S_ζ = %{y:.4g} m²s/rad<extra></extra>",
  }];
  for (const p of pts) {
    traces.push({
      x: w, y: arr(p.acceleration_spectrum).map(num), type: "scatter", mode: "lines", yaxis: "y2", name: `S_a at ${plotText(p.label)}`,
      line: { color: p.color, width: 2 },
      hovertemplate: `${plotText(p.label)}<br>ω = %{x:.3f} rad/s<br>S_a = %{y:.4g} (m/s²)²s/rad<extra></extra>`,
    });
  }
  const layout = baseLayout({
    margin: { l: 64, r: 72, t: 30, b: 52 },
    xaxis: { title: axisTitle("Wave frequency ω [rad/s]"), range: specRange(w, [S, ...pts.map((p) => arr(p.acceleration_spectrum))]) },
    yaxis: { title: axisTitle("Wave spectrum S_ζ [m²·s/rad]"), rangemode: "tozero", exponentformat: "power" },
    yaxis2: { title: axisTitle("Acceleration spectrum S_a [(m/s²)²·s/rad]"), overlaying: "y", side: "right", showgrid: false, rangemode: "tozero", exponentformat: "power" },
  });
  card.setCsv(() => ({
    filename: "msi_spectra.csv",
    text: toCsv(["omega_radps", "omega_e_radps", "wave_spectrum_m2s", ...pts.map((p) => `acceleration_spectrum_${p.label}`)],
      w.map((x, i) => [x, arr(res.omega_e_radps)[i], S[i], ...pts.map((p) => arr(p.acceleration_spectrum)[i])])),
  }));
  return renderPlot(card.plotEl, traces, layout);
}

function drawMsiCurves(card, res, pts, yMode, exposure) {
  const we = arr(res.omega_e_radps).map((v) => (isNum(v) ? Math.abs(v) : null));
  const order = we.map((_, i) => i).filter((i) => isNum(we[i])).sort((a, b) => we[a] - we[b]);
  const monotonic = order.every((v, k) => v === order[0] + k) || order.every((v, k) => k === 0 || v < order[k - 1]);
  const traces = [];
  const ys = [];
  // Regular waves of height 2ζa break beyond the steepness H/λ = 1/7 (the API's frequency).
  const zeta = res.regular_wave_amplitude_m;
  const wBreak = isNum(res.regular_wave_breaking_omega_radps) ? res.regular_wave_breaking_omega_radps : Infinity;
  const w = arr(res.omega_radps);
  const steep = order.filter((i) => w[i] > wBreak);
  for (const p of pts) {
    const y = yMode === "msi" ? arr(p.regular_msi_percent) : arr(p.regular_acceleration_amplitude_mps2).map((a) => (isNum(a) ? (2 / Math.PI) * a : null));
    const ok = (i) => !(w[i] > wBreak);
    const yy = order.map((i) => num(y[i]));
    ys.push(...order.filter(ok).map((i) => num(y[i])).filter(isNum));
    const hover = `${plotText(p.label)}<br>|ω_e| = %{x:.3f} rad/s<br>${yMode === "msi" ? "MSI = %{y:.3g} %" : "ā = %{y:.4g} m/s²"}`;
    // Solid where the regular wave can exist; dotted where it would break (with one shared point).
    const part = (keep) => order.map((i, k) => (keep(i) || (k > 0 && keep(order[k - 1])) || (k + 1 < order.length && keep(order[k + 1])) ? yy[k] : null));
    traces.push({
      x: order.map((i) => we[i]), y: steep.length ? part(ok) : yy, type: "scatter", mode: monotonic ? "lines" : "markers", name: plotText(p.label), legendgroup: p.label,
      line: { color: p.color, width: 2.2 }, marker: { size: 4, color: p.color }, connectgaps: false, hovertemplate: `${hover}<extra></extra>`,
    });
    if (steep.length) {
      traces.push({
        x: order.map((i) => we[i]), y: part((i) => !ok(i)), type: "scatter", mode: monotonic ? "lines" : "markers", name: `${plotText(p.label)} (breaking waves)`, legendgroup: p.label, showlegend: false,
        line: { color: p.color, width: 1.4, dash: "dot" }, marker: { size: 3, color: p.color }, connectgaps: false, hovertemplate: `${hover}<br>wave steeper than 1/7: breaks<extra></extra>`, csv: false,
      });
    }
  }
  const xAll = Math.max(1, ...order.map((i) => we[i]));
  // Seed 002 plots 0-10 rad/s; wider when the response peaks beyond it.
  let xPeak = 0;
  for (const p of pts) {
    const a = arr(p.regular_acceleration_amplitude_mps2);
    let k = -1;
    a.forEach((v, i) => { if (isNum(v) && isNum(we[i]) && (k < 0 || v > a[k])) k = i; });
    if (k >= 0) xPeak = Math.max(xPeak, we[k]);
  }
  const xMax = Math.min(xAll, Math.max(10, 1.6 * xPeak));
  let yTop;
  const logY = yMode === "accel-log";
  if (yMode === "msi") {
    traces.push({ x: [0, xMax], y: [10, 10], type: "scatter", mode: "lines", name: "10 % MSI", line: { color: COLORS.crest, width: 1.5, dash: "dash" }, hoverinfo: "skip", csv: false });
    yTop = Math.max(12, ...ys) * 1.08;
  } else {
    const iso = res.iso2631_boundary || {};
    const isoX = arr(iso.frequency_hz).map((f) => 2 * Math.PI * f);
    const isoY = arr(iso.acceleration_mps2).map(num);
    if (isoX.length) {
      traces.push({ x: isoX, y: isoY, type: "scatter", mode: "lines", name: `ISO 2631-3 10 % MSI boundary, ${fmt(exposure, { sig: 3 })} h`, line: { color: COLORS.crest, width: 2.2, dash: "dash" },
        hovertemplate: "ISO 2631-3<br>ω_e = %{x:.3f} rad/s<br>a = %{y:.3f} m/s²<extra></extra>" });
    }
    const mb = res.msi_boundary;  // the API's 10 % MSI curve for this exposure
    if (mb && arr(mb.omega_e_radps).length) {
      const keep = arr(mb.omega_e_radps).map((w, i) => [w, arr(mb.mean_abs_acceleration_mps2)[i]]).filter(([w, a]) => w <= xMax + 1e-9 && isNum(a));
      traces.push({ x: keep.map((p) => p[0]), y: keep.map((p) => p[1]), type: "scatter", mode: "lines",
        name: `10 % MSI after ${fmt(mb.exposure_h, { sig: 3 })} h (${mb.model})`,
        line: { color: COLORS.accent, width: 1.8, dash: "dot" }, hovertemplate: "10 % MSI<br>ω_e = %{x:.3f} rad/s<br>ā = %{y:.3f} m/s²<extra></extra>" });
    }
    const isoMax = Math.max(0, ...isoY.filter(isNum));
    yTop = Math.max(1.15 * Math.max(0, ...ys), 1.3 * isoMax, 0.5);
    // Irregular-sea operating points.
    const ip = pts.filter((p) => isNum(p.mean_encounter_frequency_radps) && isNum(p.mean_abs_vertical_acceleration_mps2));
    if (ip.length) {
      traces.push({
        x: ip.map((p) => p.mean_encounter_frequency_radps), y: ip.map((p) => p.mean_abs_vertical_acceleration_mps2), type: "scatter", mode: "markers",
        name: "irregular sea: ā at ω̄e", marker: { symbol: "diamond", size: 11, color: ip.map((p) => p.color), line: { color: COLORS.ink, width: 1 } },
        text: ip.map((p) => plotText(p.label)), hovertemplate: "%{text} (irregular sea)<br>ω̄e = %{x:.3f} rad/s<br>ā = %{y:.4g} m/s²<extra></extra>", csv: false,
      });
      yTop = Math.max(yTop, 1.15 * Math.max(...ip.map((p) => p.mean_abs_vertical_acceleration_mps2)));
    }
  }
  const yPos = ys.filter((v) => v > 0);
  const layout = baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle("Encounter frequency |ω_e| [rad/s]"), range: [0, xMax * 1.02] },
    yaxis: logY
      ? { title: axisTitle("Mean absolute vertical acceleration ā [m/s²] (log scale)"), type: "log", exponentformat: "power",
        range: [Math.log10(Math.max(1e-4, Math.min(0.05, ...yPos) / 2)), Math.log10(Math.max(yTop, 1) * 1.5)] }
      : { title: axisTitle(yMode === "msi" ? `MSI after ${fmt(exposure, { sig: 3 })} h [%]` : "Mean absolute vertical acceleration ā [m/s²]"), range: [0, yTop] },
    annotations: steep.length ? [{ xref: "paper", yref: "paper", x: 1, y: 1, xanchor: "right", yanchor: "top", xshift: -6, yshift: -4, showarrow: false, align: "right",
      text: `dotted: ω > ${fmt(wBreak, { sig: 3 })} rad/s, where a ${fmt(2 * zeta, { sig: 2 })} m high wave is steeper than 1/7 and breaks`, font: { size: 11, color: "#8a5a00" } }] : [],
  });
  card.setCsv(() => ({
    filename: yMode === "msi" ? "msi_regular_percent.csv" : "msi_regular_acceleration.csv",
    text: toCsv(["point", "omega_radps", "omega_e_radps", "abs_omega_e_radps", "acceleration_amplitude_mps2", "mean_abs_acceleration_mps2", "msi_percent"],
      pts.flatMap((p) => order.map((i) => [p.label, arr(res.omega_radps)[i], arr(res.omega_e_radps)[i], we[i], arr(p.regular_acceleration_amplitude_mps2)[i],
        isNum(arr(p.regular_acceleration_amplitude_mps2)[i]) ? (2 / Math.PI) * p.regular_acceleration_amplitude_mps2[i] : "", arr(p.regular_msi_percent)[i]]))),
  }));
  return renderPlot(card.plotEl, traces, layout);
}
