// A manoeuvre iteration's track in plan view (the API's iteration.tracks): the record's measured
// x_m, y_m beside the model's run, one pair per record. Drawn as a turning-circle plot is: y (to
// starboard) to the right, x (along the approach course) up, one metre the same length on both
// axes (a circle looks round).

import { h, fmt, isNum } from "../../core/ui.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv, plotText } from "../../core/plots.js";
import { arr, MODEL_COLOR, recordColor } from "./common.js";

const NO_POSITION = "the record has no x_m, y_m: model track only";
const H_AXIS = "y, to starboard of the approach course [m]";
const V_AXIS = "x, along the approach course [m]";

const hasMeasured = (t) => arr(t.measured_x_m).length > 0 && arr(t.measured_x_m).length === arr(t.measured_y_m).length;

/** The index of the first (or, last = true, the last) point where both xs and ys are numbers; -1 if none. */
function finiteAt(xs, ys, last = false) {
  const n = Math.min(xs.length, ys.length);
  for (let k = 0; k < n; k++) {
    const i = last ? n - 1 - k : k;
    if (isNum(xs[i]) && isNum(ys[i])) return i;
  }
  return -1;
}

/** Where each record starts (its first measured position, else the model's), records starting at
 * the same point merged into one mark: [{x, y, t, labels}] in the record frame (x ahead, y starboard). */
function startPoints(tracks) {
  const out = [];
  tracks.forEach((t, r) => {
    const [xs, ys] = hasMeasured(t) ? [arr(t.measured_x_m), arr(t.measured_y_m)] : [arr(t.model_x_m), arr(t.model_y_m)];
    const i = finiteAt(xs, ys);
    if (i < 0) return;
    const label = t.label || `record ${r + 1}`;
    const same = out.find((p) => p.x === xs[i] && p.y === ys[i]);
    if (same) same.labels.push(label);
    else out.push({ x: xs[i], y: ys[i], t: arr(t.time_s)[i], labels: [label] });
  });
  return out;
}

const short = (s) => (String(s).length > 24 ? `${String(s).slice(0, 23)}…` : String(s));

/** Notes under the title: the records without positions, and model runs that stopped early. */
function notes(tracks, multi) {
  const out = [];
  const bare = tracks.filter((t) => !hasMeasured(t));
  if (bare.length === tracks.length) {
    out.push(multi ? "the records have no x_m, y_m: model tracks only" : NO_POSITION);
  } else if (bare.length) {
    out.push(`${bare.map((t) => t.label || "a record").join(", ")}: ${NO_POSITION}`);
  }
  for (const t of tracks) {
    const time = arr(t.time_s);
    const end = finiteAt(arr(t.model_x_m), arr(t.model_y_m), true);
    const lastT = time[time.length - 1];
    if (end >= 0 && end < time.length - 1 && isNum(time[end]) && isNum(lastT)) {
      out.push(`${multi ? `${t.label}: ` : ""}the model's run stops at t = ${fmt(time[end], { sig: 4 })} s (the record goes on to ${fmt(lastT, { sig: 4 })} s).`);
    }
  }
  return out;
}

function traces(tracks, multi) {
  return tracks.flatMap((t, r) => {
    const time = arr(t.time_s);
    const label = multi ? plotText(t.label || `record ${r + 1}`) : "";
    const name = (what) => (multi ? `${label}: ${what}` : what);
    const hover = (what) => `t = %{customdata:.4g} s<br>x = %{y:.4g} m, y = %{x:.4g} m<extra>${name(what)}</extra>`;
    const color = multi ? recordColor(r) : null;
    const out = [];
    if (hasMeasured(t)) {
      const sparse = time.length < 150;
      out.push({ x: arr(t.measured_y_m), y: arr(t.measured_x_m), customdata: time, name: name("measured"), ...(multi ? { legendgroup: `r${r}` } : {}),
        type: "scatter", mode: sparse ? "markers" : "lines", line: { color: color || "#222b33", width: 1.2 }, opacity: multi ? 0.8 : 1,
        marker: { color: color || "#222b33", size: 6, symbol: "circle-open" }, hovertemplate: hover("measured") });
    }
    out.push({ x: arr(t.model_y_m), y: arr(t.model_x_m), customdata: time, name: name("model"), ...(multi ? { legendgroup: `r${r}` } : {}),
      type: "scatter", mode: "lines", line: { color: color || MODEL_COLOR, width: 2, ...(multi ? { dash: "dash" } : {}) }, opacity: 0.9,
      hovertemplate: hover("model") });
    return out;
  });
}

/** The x (vertical) and y (horizontal) extents [m] of the plotted points, or null. */
function extent(data) {
  const xs = data.flatMap((d) => arr(d.y)).filter(isNum);
  const ys = data.flatMap((d) => arr(d.x)).filter(isNum);
  if (!xs.length || !ys.length) return null;
  return { x: Math.max(...xs) - Math.min(...xs), y: Math.max(...ys) - Math.min(...ys) };
}

/** A plot height that shows the track at equal scales without wasting the page: the track's
 * aspect on the plot's width, within 360–640 px (Plotly widens the other range to keep 1:1). */
function fitHeight(el, box, margin, legendRows) {
  if (!box || !el.clientWidth) return;
  const w = el.clientWidth - margin.l - margin.r;
  const span = Math.max(box.y, box.x, 1e-6);
  const aspect = Math.max(box.x, 0.05 * span) / Math.max(box.y, 0.05 * span);
  const legend = 26 * legendRows;
  el.style.height = `${Math.round(Math.min(640, Math.max(360, 1.1 * aspect * w + margin.t + margin.b + legend)))}px`;
}

/** The track card of a manoeuvre iteration, or null when the iteration has no tracks. */
export function trackCard(it, study) {
  const tracks = arr(it.tracks).filter((t) => t && typeof t === "object");
  if (!tracks.length) return null;
  const multi = tracks.length > 1;
  const card = plotCard({ id: "st-track-plot", title: "Track (plan view)", height: 480,
    subtitle: `The midship's path seen from above, the approach course up and starboard to the right, one metre the same length on both axes: `
      + `${!tracks.some(hasMeasured) ? "the model's run" : multi ? "each record's measured x_m, y_m (thin) and model track (dashed)" : "the record's measured x_m, y_m (thin) and the model's run (thick)"}, from the marked start.` });
  card.card.id = "st-track";
  const said = notes(tracks, multi);
  if (said.length) {
    card.card.insertBefore(h("div", { class: "hint st-track-note", id: "st-track-note" }, said.map((s) => h("div", {}, s))), card.plotEl);
  }
  const data = traces(tracks, multi);
  const starts = startPoints(tracks);
  // The label goes up on the side the track does not turn to (left of a turn to starboard).
  const ys = data.flatMap((d) => arr(d.x)).filter(isNum);
  const toStarboard = (p) => ys.filter((v) => v > p.y).length >= ys.filter((v) => v < p.y).length;
  const annotations = starts.map((p) => ({
    x: p.y, y: p.x, xref: "x", yref: "y", ax: toStarboard(p) ? -56 : 56, ay: -34, xanchor: toStarboard(p) ? "right" : "left", showarrow: true, arrowhead: 6, arrowsize: 1.6, arrowwidth: 1.2,
    arrowcolor: COLORS.ink, font: { size: 11.5, color: COLORS.ink }, bgcolor: "rgba(255,255,255,0.85)",
    // Records starting apart are told apart by (the start of) their labels; the legend has them whole.
    text: `start${isNum(p.t) ? `, t = ${fmt(p.t, { sig: 4 })} s` : ""}${starts.length > 1 ? `<br>${p.labels.map((l) => plotText(short(l))).join(", ")}` : ""}`,
  }));
  card.setCsv(() => ({
    filename: `study${study.id}_iteration${it.index}_track.csv`,
    text: toCsv([...(multi ? ["record"] : []), "time_s", "measured_x_m", "measured_y_m", "model_x_m", "model_y_m"],
      tracks.flatMap((t, r) => arr(t.time_s).map((v, i) => [...(multi ? [t.label || `record ${r + 1}`] : []), v,
        arr(t.measured_x_m)[i], arr(t.measured_y_m)[i], arr(t.model_x_m)[i], arr(t.model_y_m)[i]]))),
  }));
  const margin = { l: 70, r: 24, t: 12, b: 52 };
  const layout = baseLayout({
    margin,
    showlegend: true,
    xaxis: { title: axisTitle(H_AXIS), zeroline: true, zerolinecolor: "#9aa5b1" },
    yaxis: { title: axisTitle(V_AXIS), scaleanchor: "x", scaleratio: 1, zeroline: true, zerolinecolor: "#9aa5b1" },
    annotations,
  });
  const ready = Promise.resolve().then(() => {
    // The card is in the page by now: its width is known.
    fitHeight(card.plotEl, extent(data), margin, multi ? Math.ceil(data.length / 4) : 1);
    return renderPlot(card.plotEl, data, layout);
  });
  return { card: card.card, plotEl: card.plotEl, ready };
}
