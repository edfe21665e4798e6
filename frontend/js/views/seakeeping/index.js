// Seakeeping view: two worker jobs sharing one loading condition.
//
//   RAOs  -> POST /api/v1/jobs {kind:"rao", params} -> heave, pitch and roll RAOs per speed and
//            heading against ω, ω_e or λ/L (amplitude or phase), with the engine's warnings.
//   MSI   -> POST /api/v1/jobs {kind:"msi", params} -> vertical acceleration and Motion Sickness
//            Incidence at deck points in an irregular sea (table), the response spectra over the
//            wave spectrum, the regular-wave acceleration curves against the ISO 2631-3 and
//            O'Hanlon & McCauley 10 % boundaries (seed 002 Figs. 8, 11, 14), and an MSI heat map
//            over the deck with the hull's waterline.
//
// The job id is kept in the URL (#/hulls/{id}/seakeeping/{job_id}); a reload asks the job for
// its kind, shows that analysis and refills the form from the job's params.

import { api } from "../../core/api.js";
import { h, fmt, isNum, placeholderCard } from "../../core/ui.js";
import { renderPlot, baseLayout, axisTitle, COLORS, toCsv } from "../../core/plots.js";
import { jobRunner, progressBox } from "../../core/jobs.js";
import { openHull, analysisPage } from "../../core/hull.js";
import { kindSchemas } from "../../forms/schema.js";
import { geometry, halfBreadthsAt, arr, num } from "./common.js";
import { buildForm } from "./form.js";
import { fmtPct, renderMsi } from "./msi.js";
import { renderRao } from "./rao.js";

export const NAME = "seakeeping";

export async function render(root, params, ctx) {
  const [hull, schemas] = await Promise.all([openHull(ctx, params.id, "Seakeeping"), kindSchemas()]);
  if (!hull) return null;
  const geo = geometry(hull);
  const form = buildForm(hull, geo, schemas);

  const raoResults = h("div", { id: "sk-rao-results", class: "stack" },
    placeholderCard("No RAOs yet", "Set the loading (with the radii of gyration kxx and kyy), the speeds, headings and wave frequencies, "
      + "and press “Compute RAOs”. Strip theory (Salvesen–Tuck–Faltinsen) runs on the worker; its progress appears here."));
  const msiResults = h("div", { id: "sk-msi-results", class: "stack", hidden: true },
    placeholderCard("No MSI result yet", "Set the sea state, speed, heading and the deck points and press “Compute MSI”. "
      + "The vertical accelerations at the points give the Motion Sickness Incidence (O’Hanlon & McCauley) after the exposure time; "
      + "a deck grid gives the heat map."));
  const raoProgress = progressBox();
  raoProgress.el.id = "sk-rao-progress";
  const msiProgress = progressBox();
  msiProgress.el.id = "sk-msi-progress";

  const route = `#/hulls/${encodeURIComponent(hull.id)}/seakeeping`;
  const raoJobs = jobRunner({
    ctx, form: form.rao, results: raoResults, progress: raoProgress, route,
    render: (job, jobId) => renderRao(job.result || {}, jobId, job, geo),
    onErrors: () => form.revealErrors(), unstaleOnSubmitError: true,
  });
  const msiJobs = jobRunner({
    ctx, form: form.msi, results: msiResults, progress: msiProgress, route,
    render: (job, jobId) => renderMsi(job.result || {}, jobId, job, geo, hull),
    onErrors: () => form.revealErrors(), unstaleOnSubmitError: true,
  });
  form.onSubmit = (kind, body) => (kind === "msi" ? msiJobs : raoJobs).submit(body);
  form.onMode = (mode) => {
    raoResults.hidden = mode !== "rao";
    raoProgress.el.classList.toggle("off", mode !== "rao");
    msiResults.hidden = mode !== "msi";
    msiProgress.el.classList.toggle("off", mode !== "msi");
  };
  form.onMode("rao");

  root.append(...analysisPage(hull, "seakeeping", { grid: "sk-grid", title: "Seakeeping in waves", sub: "Linear motions in regular waves (RAOs) and motion sickness at deck points",
    form: form.el, out: [raoProgress.el, raoResults, msiProgress.el, msiResults] }));

  if (params.jobId) {
    // Which analysis the job in the URL is: show its form and result.
    api.getJob(params.jobId).then((job) => {
      if (!ctx.isCurrent()) return;
      const kind = job.kind === "msi" ? "msi" : "rao";
      form.setMode(kind);
      (kind === "msi" ? msiJobs : raoJobs).open(params.jobId);
    }).catch((e) => {
      if (!ctx.isCurrent()) return;
      raoProgress.fail(`Cannot read job ${params.jobId}: ${e.detail || e.message}`);
    });
  }
  return () => {
    raoJobs.dispose();
    msiJobs.dispose();
  };
}

/** The loading's draft: given, else floated by the API, else the design draft. */
async function loadingDraft(hull, params, geo) {
  const ld = params.loading || {};
  if (isNum(ld.draft_m)) return { T: ld.draft_m, how: "loading draft" };
  if (isNum(ld.displacement_kg)) {
    try {
      const q = { displacement_kg: ld.displacement_kg, KG_m: ld.KG_m, LCG_m: ld.LCG_m, water: ld.water || params.water };
      const r = await api.hydrostatics(hull.id, q);
      const hs = r && (r.hydrostatics || r);
      if (hs && isNum(hs.draft_m)) return { T: hs.draft_m, how: "draft floating at the loading" };
    } catch (e) {
      console.warn("hydrostatics for the waterline outline failed", e);
    }
  }
  return { T: geo.T, how: "design draft" };
}

export async function drawMap(card, res, pts, geo, hull, params) {
  const g = res.grid;
  const secs = geo.secs;
  // Grid points off the deck (beyond the deck edge, interpolated along x) are not drawn.
  const deckHalf = secs.map((s) => Math.max(...s.y));
  const dy = g.y.length > 1 ? Math.abs(g.y[1] - g.y[0]) / 2 : 0;
  const deckAt = (x) => {
    if (!secs.length) return Infinity;
    if (x < secs[0].x || x > secs[secs.length - 1].x) return -Infinity;
    let i = 0;
    while (i + 2 < secs.length && secs[i + 1].x < x) i++;
    const x0 = secs[i].x;
    const x1 = secs[i + 1] ? secs[i + 1].x : x0;
    return x1 > x0 ? deckHalf[i] + ((deckHalf[i + 1] - deckHalf[i]) * (x - x0)) / (x1 - x0) : deckHalf[i];
  };
  const onDeck = g.x.map((x) => deckAt(x) + dy);
  const z = arr(g.msi_percent).map((row, iy) => arr(row).map((v, ix) => (Math.abs(g.y[iy]) <= onDeck[ix] + 1e-9 ? num(v) : null)));
  const flat = z.flat().filter(isNum);
  const zMax = Math.max(0, ...flat);
  const traces = [{
    type: "heatmap", x: g.x, y: g.y, z, zmin: 0, zmax: zMax > 0 ? zMax : 1, colorscale: "YlOrRd", reversescale: true, name: "MSI", hoverongaps: false,
    colorbar: { title: { text: "MSI [%]", side: "right" }, thickness: 14, outlinewidth: 0, exponentformat: "power" },
    hovertemplate: "x = %{x:.3f} m<br>y = %{y:.3f} m<br>MSI = %{z:.3g} %<extra></extra>",
  }];
  const { T, how } = await loadingDraft(hull, params, geo);
  const outline = (ys, name, dash, width) => {
    const idx = ys.map((_, i) => i).filter((i) => isNum(ys[i]));
    if (!idx.length) return null;
    const xs = idx.map((i) => secs[i].x);
    const yy = idx.map((i) => ys[i]);
    return {
      x: [...xs, ...xs.slice().reverse(), xs[0]], y: [...yy, ...yy.slice().reverse().map((v) => -v), yy[0]], type: "scatter", mode: "lines", name,
      line: { color: COLORS.ink, width, dash }, hoverinfo: "skip",
    };
  };
  if (secs.length && isNum(T)) {
    const wl = outline(halfBreadthsAt(secs, T), `waterline, T = ${fmt(T)} m (${how})`, "solid", 2);
    if (wl) traces.push(wl);
  }
  if (secs.length) {
    const deck = outline(secs.map((s) => Math.max(...s.y)), "deck edge", "dot", 1.2);
    if (deck) traces.push(deck);
  }
  const cg = arr(res.centre_of_gravity_m);
  if (isNum(cg[0])) {
    traces.push({ x: [cg[0]], y: [isNum(cg[1]) ? cg[1] : 0], type: "scatter", mode: "markers+text", name: "G", text: ["G"], textposition: "bottom center",
      marker: { symbol: "circle-x-open", size: 12, color: COLORS.ink, line: { width: 1.5 } }, hovertemplate: "G<br>x = %{x:.3f} m<extra></extra>" });
  }
  if (pts.length) {
    traces.push({
      x: pts.map((p) => p.x_m), y: pts.map((p) => p.y_m), type: "scatter", mode: "markers+text", name: "points", text: pts.map((p) => p.label), textposition: "top center",
      marker: { symbol: "diamond", size: 10, color: pts.map((p) => p.color), line: { color: "#fff", width: 1 } }, textfont: { size: 11, color: COLORS.ink },
      customdata: pts.map((p) => fmtPct(p.msi_percent)), hovertemplate: "%{text}<br>x = %{x:.3f} m, y = %{y:.3f} m<br>MSI = %{customdata} %<extra></extra>",
    });
  }
  const xs = [...g.x, ...secs.map((s) => s.x)];
  const yMaxAbs = Math.max(...g.y.map(Math.abs), ...secs.flatMap((s) => s.y), 1e-6);
  const layout = baseLayout({
    margin: { l: 64, r: 20, t: 30, b: 52 },
    xaxis: { title: axisTitle("x from the hull origin, forward + [m]"), range: [Math.min(...xs) - 0.02 * (geo.xMax - geo.xMin), Math.max(...xs) + 0.02 * (geo.xMax - geo.xMin)] },
    yaxis: { title: axisTitle("y, port + [m]"), range: [-1.25 * yMaxAbs, 1.25 * yMaxAbs], zeroline: false },
    legend: { orientation: "h", x: 0, y: 1.02, yanchor: "bottom" },
  });
  card.setCsv(() => ({
    filename: "msi_deck_grid.csv",
    text: toCsv(["x_m", "y_m", "z_m", "msi_percent", "rms_vertical_acceleration_mps2"],
      g.y.flatMap((y, iy) => g.x.map((x, ix) => [x, y, g.z_m, arr(g.msi_percent[iy])[ix], arr(arr(g.rms_vertical_acceleration_mps2)[iy])[ix]]))),
  }));
  return renderPlot(card.plotEl, traces, layout);
}
