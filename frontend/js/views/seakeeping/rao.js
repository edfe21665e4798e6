// RAO results: heave, pitch and roll amplitude and phase against frequency, per speed and heading.

import { h, fmt, isNum, escapeHtml } from "../../core/ui.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv } from "../../core/plots.js";
import { mpsToFn, waveLength } from "../../core/units.js";
import { arr, num, toolbar, links, warningsCard, addWarning, conventionsBlock, hdg, speedLabel } from "./common.js";

const HEADING_COLORS = { 180: COLORS.main, 135: COLORS.trough, 90: COLORS.aft, 45: COLORS.accent, 0: COLORS.crest };

const EXTRA_COLORS = ["#0f8b8d", "#7a5c1e", "#d35400", "#2c3e50", "#16a085", "#8e8e00", COLORS.muted];

const DASHES = ["solid", "dash", "dot", "dashdot", "longdash", "longdashdot"];

const MODES = {
  heave: { title: "Heave RAO", amp: "Heave ζ₃ₐ/ζₐ [m/m]", phase: "Heave phase [deg]", sub: "Heave amplitude per wave amplitude, up +." },
  pitch: { title: "Pitch RAO", amp: "Pitch θₐ/(k·ζₐ) [rad/rad]", phase: "Pitch phase [deg]", sub: "Pitch amplitude per wave slope k·ζₐ (k = ω²/g), bow down +." },
  roll: { title: "Roll RAO", amp: "Roll φₐ/(k·ζₐ) [rad/rad]", phase: "Roll phase [deg]", sub: "Roll amplitude per wave slope k·ζₐ, starboard down +." },
};

const LOG_TICKS = [0.1, 0.2, 0.3, 0.5, 1, 2, 3, 5, 10, 20, 30, 50, 100];

const X_AXES = {
  omega: { title: "Wave frequency ω [rad/s]", hover: "ω = %{x:.3f} rad/s", type: "linear" },
  omega_e: { title: "Encounter frequency ω_e [rad/s]", hover: "ω_e = %{x:.3f} rad/s", type: "linear" },
  lambda: { title: "Wave length / ship length λ/L [–] (log scale)", hover: "λ/L = %{x:.3f}", type: "log" },
};

export function renderRao(res, jobId, job, geo) {
  const nodes = [];
  const plots = [];
  const L = geo.L;
  const responses = arr(res.responses);
  const omega = arr(res.omega_radps);
  const lambdaL = arr(res.wave_length_m).length ? arr(res.wave_length_m).map((l) => (isNum(l) ? l / L : null)) : omega.map((w) => waveLength(w) / L);
  const speeds = [...new Set(responses.map((r) => r.speed_mps))].sort((a, b) => a - b);
  const headings = [...new Set(responses.map((r) => r.heading_deg))].sort((a, b) => b - a);
  let extra = 0;
  const hColor = new Map(headings.map((d) => [d, HEADING_COLORS[d] || EXTRA_COLORS[extra++ % EXTRA_COLORS.length]]));
  const view = { x: "omega", y: "amp" };

  const xSel = h("select", { id: "sk-rao-x", "aria-label": "x axis of the RAO plots" },
    Object.entries(X_AXES).map(([k, a]) => h("option", { value: k, selected: k === view.x }, a.title.replace(" (log scale)", ""))));
  const ySel = h("select", { id: "sk-rao-y", "aria-label": "amplitude or phase" },
    h("option", { value: "amp", selected: true }, "amplitude"), h("option", { value: "phase" }, "phase"));
  const engine = res.engine === "bem" ? "BEM (Capytaine)" : "Strip theory (STF)";
  const omegaTxt = omega.length ? `${omega.length} wave frequencies ${fmt(Math.min(...omega), { sig: 3 })}–${fmt(Math.max(...omega), { sig: 3 })} rad/s` : "";
  nodes.push(toolbar(
    [h("strong", {}, engine), " · ", `${speeds.length} speed${speeds.length === 1 ? "" : "s"} × ${headings.length} heading${headings.length === 1 ? "" : "s"}`, omegaTxt ? ` · ${omegaTxt}` : "",
      isNum(res.draft_m) ? ` · T = ${fmt(res.draft_m)} m` : ""],
    [h("label", { class: "inline" }, "x ", xSel), h("label", { class: "inline" }, "y ", ySel), ...links(jobId, "rao")]));

  const groups = new Map();
  for (const r of responses) for (const w of arr(r.warnings)) addWarning(groups, w, `${hdg(r.heading_deg)}, ${speedLabel(r.speed_mps, L)}`);
  for (const w of arr(res.warnings)) addWarning(groups, w);
  // A warning that holds for every case needs no list of cases.
  for (const [t, where] of groups) if (where.size === responses.length && responses.length > 1) groups.set(t, new Set(["all cases"]));
  const wc = warningsCard("sk-rao-warnings", groups, "From the engine, per speed and heading.");
  if (wc) nodes.push(wc);

  const cards = {};
  for (const mode of Object.keys(MODES)) {
    cards[mode] = plotCard({ id: `sk-${mode}-plot`, title: MODES[mode].title, height: 340, subtitle: `${MODES[mode].sub} Colour: heading; line style: speed.` });
    nodes.push(cards[mode].card);
    plots.push(cards[mode].plotEl);
  }
  const conv = conventionsBlock(res.conventions);
  if (conv) nodes.push(h("section", { class: "card" }, h("h3", {}, "About these RAOs"),
    h("p", { class: "muted" }, "Linear responses to a regular wave of unit amplitude. ω is the wave frequency, ω_e = ω − kU cos β the frequency of encounter, λ = 2πg/ω² (deep water)."), conv));

  const xOf = (r) => (view.x === "omega" ? omega : view.x === "omega_e" ? arr(r.omega_e_radps) : lambdaL);
  function draw(mode) {
    const card = cards[mode];
    const ax = X_AXES[view.x];
    const traces = [];
    let any = false;
    for (const r of responses) {
      const key = view.y === "amp" ? mode : `${mode}_phase_deg`;
      const y = r[mode] === null || r[mode] === undefined ? null : arr(r[key]).map(num);
      if (!y) continue;
      any = true;
      const si = speeds.indexOf(r.speed_mps);
      const name = `${hdg(r.heading_deg)} · ${speedLabel(r.speed_mps, L)}`;
      traces.push({
        x: xOf(r).map(num), y, type: "scatter", mode: "lines", name,
        line: { color: hColor.get(r.heading_deg), width: 2, dash: DASHES[si % DASHES.length] },
        hovertemplate: `${escapeHtml(name)}<br>${ax.hover}<br>${view.y === "amp" ? "%{y:.4g}" : "%{y:.1f}°"}<extra></extra>`,
      });
    }
    const shapes = view.y === "amp" && mode !== "roll" && any
      ? [{ type: "line", xref: "paper", x0: 0, x1: 1, yref: "y", y0: 1, y1: 1, line: { color: "#9aa5b1", width: 1, dash: "dot" }, layer: "below" }]
      : [];
    const peak = Math.max(0, ...traces.flatMap((t) => t.y.filter(isNum).map(Math.abs)));
    // Round-off (e.g. roll of 1e-16 in head seas) must not be auto-scaled into a "response".
    const nil = any && view.y === "amp" && peak < 1e-6;
    const missing = !any ? (responses.flatMap((r) => arr(r.warnings)).find((w) => new RegExp(mode, "i").test(w)) || `no ${mode} RAO in the result`) : null;
    const layout = baseLayout({
      margin: { l: 64, r: 20, t: 30, b: 52 },
      xaxis: { title: axisTitle(ax.title), type: ax.type, ...(ax.type === "log" ? { tickvals: LOG_TICKS, ticktext: LOG_TICKS.map(String) } : {}) },
      yaxis: { title: axisTitle(view.y === "amp" ? MODES[mode].amp : `${MODES[mode].phase}, lead on the wave crest at G`), rangemode: view.y === "amp" ? "tozero" : "normal",
        ...(view.y === "phase" ? { range: [-185, 185], dtick: 90 } : {}), ...(nil ? { range: [0, 1] } : {}) },
      shapes,
      annotations: [
        ...(shapes.length ? [{ xref: "paper", yref: "y", x: 1, y: 1, xanchor: "right", yanchor: "bottom", showarrow: false, text: "long-wave limit 1", font: { size: 10, color: COLORS.muted } }] : []),
        ...(missing ? [{ xref: "paper", yref: "paper", x: 0.5, y: 0.5, showarrow: false, text: escapeHtml(`Not computed: ${missing}`), font: { size: 13, color: "#8a5a00" } }] : []),
        ...(nil ? [{ xref: "paper", yref: "paper", x: 0.5, y: 0.55, showarrow: false, font: { size: 12, color: COLORS.muted },
          text: `${MODES[mode].title.replace(" RAO", "")} is zero to round-off (largest ${peak.toExponential(1)})${mode === "roll" ? ": waves along the centre plane (0°, 180°) excite no roll" : ""}` }] : []),
      ],
    });
    if (!any) {
      layout.xaxis.showticklabels = false;
      layout.yaxis.showticklabels = false;
    }
    card.setCsv(any ? () => ({
      filename: `rao_${mode}.csv`,
      text: toCsv(["speed_mps", "froude_number", "heading_deg", "omega_radps", "omega_e_radps", "wave_length_over_L", `${mode}_amplitude`, `${mode}_phase_deg`],
        responses.filter((r) => r[mode]).flatMap((r) => omega.map((w, i) => [r.speed_mps, isNum(L) ? mpsToFn(r.speed_mps, L) : "", r.heading_deg, w, arr(r.omega_e_radps)[i], lambdaL[i], arr(r[mode])[i], arr(r[`${mode}_phase_deg`])[i]]))),
    }) : null);
    return renderPlot(card.plotEl, traces, layout);
  }
  const drawAll = () => Promise.all(Object.keys(MODES).map(draw));
  xSel.addEventListener("change", () => {
    view.x = xSel.value;
    drawAll();
  });
  ySel.addEventListener("change", () => {
    view.y = ySel.value;
    drawAll();
  });
  return { nodes, plots, ready: drawAll() };
}
