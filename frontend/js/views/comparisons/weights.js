// The weights: one slider per weight the ranking uses (a group, or a row given its own weight),
// each with its value and the range over which the present winner stays first. Moving a slider
// sends PUT /api/v1/comparisons/{id}/weights (debounced, the last request wins; nothing is
// recomputed on the server) and hands the answer to ``onView`` (the ranking redraws).

import { api } from "../../core/api.js";
import { h, fmt, isNum } from "../../core/ui.js";
import { WEIGHT_MAX, WEIGHT_STEP, arr, weightLabel, weightText } from "./common.js";

export const DEBOUNCE_MS = 150;

/** Where the winner stays first as words: "for w in [a, b]", "for w ≥ a", "for any w". */
export function sensitivityText(s, hullName) {
  if (!s) return "";
  const who = hullName(s.winner);
  if (!s.holds) return `${who} leads, but not through this weight alone`;
  const lo = isNum(s.min_weight) ? s.min_weight : 0;
  const hi = s.max_weight;
  const f = (v) => fmt(v, { sig: 3 });
  if (lo <= 0 && !isNum(hi)) return `${who} stays first for any w ≥ 0`;
  if (!isNum(hi)) return `${who} stays first for w ≥ ${f(lo)}`;
  return `${who} stays first for w in [${f(lo)}, ${f(hi)}]`;
}

/**
 * ``view``: the comparison (its weights, sensitivity, rows); ``state``: the page's {alive, timers,
 * aborts}; ``onView(view)``: the answer of each PUT. Returns {el}.
 */
export function weightsCard(view, hulls, { comparisonId, state, onView }) {
  const hullName = (id) => (hulls.find((x) => x.key === String(id)) || { name: `hull ${id}` }).name;
  const status = h("div", { class: "hint cmp-weights-status", id: "cmp-weights-status", role: "status" });
  let sensitivity = arr(view.sensitivity);

  const sliders = arr(view.weights).map((w) => {
    const label = weightLabel(w.key, view.rows);
    const max = Math.max(WEIGHT_MAX, isNum(w.weight) ? w.weight : 0);
    const input = h("input", { type: "range", min: 0, max, step: WEIGHT_STEP, value: isNum(w.weight) ? String(w.weight) : "1",
      class: "cmp-weight", "data-key": w.key, id: `cmp-weight-${String(w.key).replace(/[^A-Za-z0-9_-]/g, "_")}`,
      "aria-label": `Weight of ${label}`, "aria-valuetext": weightText(w.weight) });
    const value = h("output", { class: "cmp-w-value", "data-key": w.key }, weightText(w.weight));
    const band = h("div", { class: "cmp-sens-band", "aria-hidden": "true" });
    const sens = h("div", { class: "hint cmp-sens", "data-key": w.key });
    const row = h("div", { class: "cmp-weight-row", "data-key": w.key },
      h("div", { class: "cmp-weight-head" },
        h("label", { for: input.id }, label, w.key !== label ? h("code", { class: "cmp-key" }, ` ${w.key}`) : null),
        h("span", { class: "cmp-w-readout" }, "w = ", value)),
      h("div", { class: "cmp-slider" }, band, input),
      sens);
    input.addEventListener("input", () => {
      value.textContent = weightText(Number(input.value));
      input.setAttribute("aria-valuetext", value.textContent);
      schedule();
    });
    return { key: w.key, input, value, band, sens, row, max };
  });

  function drawSensitivity() {
    for (const s of sliders) {
      const sv = sensitivity.find((x) => x.weight === s.key);
      s.sens.textContent = sensitivityText(sv, hullName);
      // The band under the track: where the winner stays first.
      if (sv && sv.holds) {
        const lo = Math.max(0, isNum(sv.min_weight) ? sv.min_weight : 0);
        const hi = Math.min(s.max, isNum(sv.max_weight) ? sv.max_weight : s.max);
        s.band.hidden = lo > s.max || hi < lo;
        s.band.style.left = `${(100 * lo) / s.max}%`;
        s.band.style.width = `${(100 * Math.max(0, hi - lo)) / s.max}%`;
        s.band.title = s.sens.textContent;
      } else {
        s.band.hidden = true;
      }
    }
  }

  let timer = null;
  let seq = 0;
  let inflight = null;
  function schedule() {
    if (timer) {
      clearTimeout(timer);
      state.timers.delete(timer);
    }
    status.textContent = "…";
    timer = setTimeout(() => {
      state.timers.delete(timer);
      timer = null;
      send();
    }, DEBOUNCE_MS);
    state.timers.add(timer);
  }

  async function send() {
    const weights = Object.fromEntries(sliders.map((s) => [s.key, Number(s.input.value)]));
    const mine = ++seq;
    if (inflight) inflight.abort();
    const ac = new AbortController();
    inflight = ac;
    state.aborts.add(ac);
    status.classList.remove("error-text");
    status.textContent = "Ranking…";
    let answer;
    try {
      answer = await api.setComparisonWeights(comparisonId, weights, { signal: ac.signal });
    } catch (e) {
      state.aborts.delete(ac);
      if (e.name === "AbortError" || !state.alive || mine !== seq) return;
      status.classList.add("error-text");
      status.textContent = `The weights were refused: ${e.detail || e.message}`;
      return;
    }
    state.aborts.delete(ac);
    if (!state.alive || mine !== seq) return; // a later move is on its way
    inflight = null;
    sensitivity = arr(answer.sensitivity);
    drawSensitivity();
    status.textContent = `Ranking updated for ${Object.entries(weights).map(([k, v]) => `${k} ${weightText(v)}`).join(", ")}.`;
    onView(answer);
  }

  const allOne = h("button", { type: "button", class: "btn small ghost", id: "cmp-weights-equal", title: "Every weight 1" }, "All 1");
  allOne.addEventListener("click", () => {
    for (const s of sliders) {
      s.input.value = "1";
      s.value.textContent = weightText(1);
    }
    schedule();
  });

  drawSensitivity();
  const el = h("section", { class: "card", id: "cmp-weights-card" },
    h("div", { class: "card-head" },
      h("div", {}, h("h3", {}, "Weights [–]"),
        h("div", { class: "sub" }, "A group’s weight multiplies the mean normalised score of its rows; the band under a slider is where the present winner stays first, the other weights held.")),
      h("div", { class: "tools" }, allOne)),
    sliders.length ? h("div", { class: "cmp-weights", id: "cmp-weights" }, sliders.map((s) => s.row)) : h("p", { class: "muted" }, "No scored row: nothing to weigh."),
    status);
  return { el };
}
