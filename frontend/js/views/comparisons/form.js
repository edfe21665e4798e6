// The "New comparison" form: 2–8 library hulls, one loading for all, the speed, the sea, the
// headings, the deck points and the group weights -> POST /api/v1/comparisons. The scalar fields
// are built from the comparison kind's params schema (GET /api/v1/kinds); the API's 422 locations
// ("hull_ids.1", "loading.KG_m", "sea.Hs_m", "deck_points.0.x_frac", "weights.looks") are the
// fields' data-field, so each message lands next to its input.

import { api } from "../../core/api.js";
import { h, field, clearErrors, showErrors, numVal, inputValue, isNum, inp, r3, fmt, particulars, metadataKG,
  busyOf, fieldErrors, parseList, formCard } from "../../core/ui.js";
import { presetsOf } from "../../core/hull.js";
import { fnToMps, wavePeriod } from "../../core/units.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { deckPointRow } from "../../forms/deck_point_row.js";
import { MIN_HULLS, MAX_HULLS, MAX_POINTS, MAX_HEADINGS, GROUPS, SPECTRA } from "./common.js";

const DEFAULT_POINTS = [{ label: "bow", x_frac: 0.9 }, { label: "midship", x_frac: 0.5 }];
const DEFAULT_HEADINGS = "90, 135, 180";

/** Seed 002 (four V-shaped monohulls): Table 1's loading, Table 2's lake sea, Table 5's priority. */
const SEED002 = {
  name: "Seed 002 Models I–IV",
  models: ["I", "II", "III", "IV"],
  loading: { displacement_kg: 1.9, KG_m: 0.045 },
  water: "fresh",
  froude_number: 1.0,
  sea: { spectrum: "jonswap", Hs_m: 0.1, Tp_s: 9.967 },
  wave_amplitude_m: 0.05,
  headings: "90, 135, 180",
  weights: { stability: 1, resistance: 2, seakeeping: 1 },
};

/** The demo hulls "V-hull Model I … IV" of the library, in model order (absent ones left out). */
function seedHulls(hulls) {
  return SEED002.models
    .map((m) => hulls.find((x) => new RegExp(`^V-hull Model ${m}\\b(?!I)`).test(x.name || "")))
    .filter(Boolean);
}

/** The loading a hull's data offer: its first stored condition with a draft or displacement. */
function hullLoading(hull) {
  const c = presetsOf(hull).find((x) => isNum(x.displacement_kg) || isNum(x.draft_m)) || {};
  return { ...c, KG_m: isNum(c.KG_m) ? c.KG_m : metadataKG(hull) };
}

/** ``schema``: the comparison kind's params JSON Schema. ``onCreated(id)`` after a 201. */
export function buildComparisonForm({ hulls, schema, onCreated }) {
  const sf = (name, o) => schemaField(schema, name, { field: name, ...o });

  const nameF = field({ label: "Name", name: "name", type: "text", id: "cmp-name", field: "name", placeholder: "default: the hulls’ names",
    inputAttrs: { maxlength: 200 } });

  // --- hulls, in the order picked (the first one prefills the loading)
  const picked = [];
  const boxes = new Map();
  const hullCount = h("span", { class: "hint", id: "cmp-hull-count" });
  const hullList = h("div", { class: "cmp-hull-list", id: "cmp-hull-list" },
    hulls.map((x) => {
      const cb = h("input", { type: "checkbox", value: String(x.id), class: "cmp-hull-check" });
      boxes.set(String(x.id), cb);
      cb.addEventListener("change", () => {
        const k = String(x.id);
        if (cb.checked && !picked.includes(k)) picked.push(k);
        if (!cb.checked && picked.includes(k)) picked.splice(picked.indexOf(k), 1);
        syncHulls();
      });
      const L = particulars(x).L;
      return h("label", { class: "cmp-hull-option", "data-hull-id": String(x.id) }, cb,
        h("span", { class: "cmp-hull-name" }, x.name || `hull ${x.id}`),
        isNum(L) ? h("span", { class: "muted" }, ` L ${fmt(L, { sig: 3 })} m`) : null);
    }));
  const hullsF = h("div", { class: "field group", "data-field": "hull_ids", id: "cmp-hulls" },
    h("label", {}, `Hulls (${MIN_HULLS}–${MAX_HULLS})`, " ", hullCount), hullList);

  // --- one loading for every hull
  const radio = (value, id, checked) => h("input", { type: "radio", name: "cmp-loading-by", value, id, checked });
  const byDisp = radio("displacement", "cmp-by-disp", true);
  const byDraft = radio("draft", "cmp-by-draft", false);
  const dispF = sf("loading.displacement_kg", { id: "cmp-disp", label: "Displacement Δ", required: true });
  const draftF = sf("loading.draft_m", { id: "cmp-draft", label: "Draft T", required: true });
  const kgF = sf("loading.KG_m", { id: "cmp-kg", label: "KG", hint: "G above each hull’s baseline." });
  const kxxF = sf("loading.kxx_m", { id: "cmp-kxx", label: "kxx (optional)", placeholder: "0.40 B", hint: "Blank: 0.40 B of each hull." });
  const kyyF = sf("loading.kyy_m", { id: "cmp-kyy", label: "kyy (optional)", placeholder: "0.25 LWL", hint: "Blank: 0.25 LWL of each hull." });
  const waterF = sf("water", { id: "cmp-water", label: "Water", choices: { sea: "Sea (1026 kg/m³)", fresh: "Fresh (999 kg/m³)" }, hint: null });
  const loadingNote = h("div", { class: "hint", id: "cmp-loading-note" });
  const loadingSet = h("fieldset", { class: "sub-fieldset", id: "cmp-loading", "data-field": "loading|loadings" },
    h("legend", {}, "Loading (the same for every hull)"),
    h("div", { class: "seg", role: "radiogroup", "aria-label": "Loading given by" },
      h("label", {}, byDisp, " by displacement"), h("label", {}, byDraft, " by draft")),
    h("div", { class: "row three" }, dispF, draftF, kgF),
    h("div", { class: "row three" }, kxxF, kyyF, waterF),
    loadingNote);
  const syncLoading = () => {
    dispF.hidden = !byDisp.checked;
    draftF.hidden = byDisp.checked;
  };
  [byDisp, byDraft].forEach((r) => r.addEventListener("change", syncLoading));
  // Typed by the user: the first hull's data no longer replace it.
  let loadingTouched = false;
  for (const f of [dispF, draftF, kgF, kxxF, kyyF]) inp(f).addEventListener("input", () => {
    loadingTouched = true;
    loadingNote.textContent = "";
  });
  [byDisp, byDraft].forEach((r) => r.addEventListener("change", () => (loadingTouched = true)));
  inp(waterF).addEventListener("change", () => (loadingTouched = true));

  // --- speed: a Froude number on each hull's own waterline length, or one speed in m/s
  const byFn = h("input", { type: "radio", name: "cmp-speed-by", value: "fr", id: "cmp-by-fn", checked: true });
  const byMps = h("input", { type: "radio", name: "cmp-speed-by", value: "mps", id: "cmp-by-mps" });
  const fnF = sf("froude_number", { id: "cmp-fn", label: "Froude number Fn = V/√(g·LWL)", required: true, field: "froude_number|speed_mps" });
  const mpsF = sf("speed_mps", { id: "cmp-mps", label: "Speed V", required: true, field: "speed_mps|froude_number" });
  inp(fnF).value = "1";
  const speedHint = h("div", { class: "hint", id: "cmp-speed-hint" });
  const speedSet = h("fieldset", { class: "sub-fieldset", id: "cmp-speed" },
    h("legend", {}, "Speed"),
    h("div", { class: "seg", role: "radiogroup", "aria-label": "Speed given as" },
      h("label", {}, byFn, " Froude number (each hull at the same Fn)"), h("label", {}, byMps, " m/s (every hull at the same V)")),
    h("div", { class: "row" }, fnF, mpsF), speedHint);
  const syncSpeed = () => {
    fnF.hidden = !byFn.checked;
    mpsF.hidden = byFn.checked;
    updateSpeedHint();
  };
  [byFn, byMps].forEach((r) => r.addEventListener("change", syncSpeed));
  inp(fnF).addEventListener("input", () => updateSpeedHint());

  // --- sea (MSI) and the regular-wave amplitude
  const seaOn = h("input", { type: "checkbox", id: "cmp-sea-on", checked: true });
  const spectrumF = sf("sea.spectrum", { id: "cmp-spectrum", label: "Spectrum", choices: Object.fromEntries(SPECTRA), hint: null });
  const hsF = sf("sea.Hs_m", { id: "cmp-hs", label: "Significant height Hs" });
  const tpF = sf("sea.Tp_s", { id: "cmp-tp", label: "Peak period Tp", required: true });
  const ampF = sf("wave_amplitude_m", { id: "cmp-amp", label: "Regular-wave amplitude ζa (optional)",
    hint: "For the MSI curves in regular waves and the roll damping; blank: the analyses’ defaults." });
  const seaNote = h("div", { class: "hint", id: "cmp-sea-note" });
  const seaSet = h("fieldset", { class: "sub-fieldset", id: "cmp-sea", "data-field": "sea" },
    h("legend", {}, h("label", {}, seaOn, "Irregular sea (for MSI at the deck points)")),
    h("div", { class: "collapsible" }, h("div", { class: "row three" }, spectrumF, hsF, tpF), seaNote),
    h("div", { class: "row" }, ampF));
  let seaTouched = false;
  [hsF, tpF].forEach((f) => inp(f).addEventListener("input", () => {
    seaTouched = true;
    seaNote.textContent = "";
  }));
  const syncSea = () => seaSet.classList.toggle("off", !seaOn.checked);
  seaOn.addEventListener("change", syncSea);

  // --- headings and deck points
  const headingsF = field({ label: "Headings", unit: "deg", name: "headings", type: "text", id: "cmp-headings", field: "headings_deg", value: DEFAULT_HEADINGS,
    hint: `1–${MAX_HEADINGS} headings: 180 head seas, 90 beam, 0 following.` });
  const pointsBody = h("tbody", {});
  const pointsTable = h("table", { class: "data points-table", id: "cmp-points" },
    h("thead", {}, h("tr", {}, h("th", {}, "Label"), h("th", { class: "num", title: "fraction of each hull's length from its aft end" }, "x / L [–]"),
      h("th", { class: "num" }, "y [m]"), h("th", { class: "num" }, "z [m]"), h("th", {}, ""))),
    pointsBody);
  const addPoint = h("button", { type: "button", class: "btn small", id: "cmp-point-add" }, "+ Add point");
  const pointsF = h("div", { class: "field group", id: "cmp-points-group", "data-field": "deck_points" },
    h("label", {}, "Deck points ", h("span", { class: "unit" }, "(the same place on every hull: x as a fraction of its length from aft, y port +, z above the baseline)")),
    h("div", { class: "table-wrap" }, pointsTable),
    h("div", { class: "points-actions" }, addPoint, h("span", { class: "hint" }, `up to ${MAX_POINTS} points; MSI needs the sea`)));
  const pointRows = [];
  function addRow(pt = {}) {
    return deckPointRow(pointRows, pt, { x: { value: pt.x_frac, label: "x as a fraction of the length [–]", min: 0, max: 1 },
      labelMax: 40, parent: pointsBody, reindex });
  }
  function reindex() {
    pointRows.forEach((r, i) => {
      r.tr.dataset.field = `deck_points.${i}`;
      r.cells[0].dataset.field = `deck_points.${i}.label`;
      r.cells[1].dataset.field = `deck_points.${i}.x_frac|deck_points.${i}.x_m`;
      r.cells[2].dataset.field = `deck_points.${i}.y_m`;
      r.cells[3].dataset.field = `deck_points.${i}.z_m`;
    });
    addPoint.disabled = pointRows.length >= MAX_POINTS;
  }
  addPoint.addEventListener("click", () => addRow({}).xIn.focus());
  const setPoints = (pts) => {
    pointRows.splice(0).forEach((r) => r.tr.remove());
    pts.forEach((p) => addRow(p));
    reindex();
  };
  setPoints(DEFAULT_POINTS);

  // --- weights per group (the comparison page changes them later without recomputing)
  const weightFields = Object.entries(GROUPS).map(([key, title]) => field({ label: title, name: `w-${key}`, id: `cmp-w-${key}`, field: `weights.${key}`, value: "1", min: 0 }));
  const weightsSet = h("fieldset", { class: "sub-fieldset", id: "cmp-weights", "data-field": "weights" },
    h("legend", {}, "Weights of the groups [–]"),
    h("div", { class: "row three" }, weightFields),
    h("div", { class: "hint" }, "Each hull’s score is the weighted mean of its criteria normalised over the hulls (best 1, worst 0). Change them live on the comparison page."));

  // --- preset
  const seed = seedHulls(hulls);
  const presetBtn = h("button", { type: "button", class: "btn small", id: "cmp-preset-seed002", disabled: seed.length < MIN_HULLS,
    title: seed.length < MIN_HULLS ? "The demo hulls “V-hull Model I … IV” are not in the library" : "Seed 002: the four V-hull models at 1.9 kg in fresh water, Fn 1, the lake sea of Table 2, resistance weighted 2 (Table 5)" },
  "Seed 002 Models I–IV");
  const readyBtn = h("button", { type: "button", class: "btn small primary", id: "cmp-ready-seed002", disabled: seed.length < 4,
    title: "Runs seed 002’s case as published (POST /comparisons/presets/seed002): the paper’s Table 3 and 4 values appear beside hullab’s, each difference explained" },
  "Seed 002 ready-made, with the paper’s values");
  readyBtn.addEventListener("click", async () => {
    readyBtn.disabled = true;
    try {
      onCreated((await api.createComparisonPreset("seed002")).id);
    } catch (e) {
      readyBtn.disabled = false;
      showErrors(el, e, resolver);
    }
  });
  const presetNote = h("span", { class: "hint", id: "cmp-preset-note" });

  const submitBtn = h("button", { type: "submit", class: "btn primary", id: "cmp-submit" }, "Compare");
  const el = h("form", { id: "cmp-form", class: "form compact", novalidate: true },
    h("div", { class: "cmp-presets" }, readyBtn, presetBtn, presetNote),
    nameF, hullsF, loadingSet, speedSet, seaSet, headingsF, pointsF, weightsSet,
    h("div", { class: "form-error", role: "alert", hidden: true }),
    h("div", { class: "actions" }, submitBtn, h("span", { class: "hint" }, "Runs GZ, resistance, RAOs, MSI and SGISC level 1 of every hull on the workers; stored results are reused.")));
  const busy = busyOf(submitBtn);

  const firstHull = () => hulls.find((x) => String(x.id) === picked[0]) || null;

  function syncHulls() {
    const n = picked.length;
    hullCount.textContent = `${n} selected${n > 0 && n < MIN_HULLS ? `: pick at least ${MIN_HULLS}` : ""}`;
    for (const cb of boxes.values()) cb.disabled = !cb.checked && n >= MAX_HULLS;
    prefill();
    updateSpeedHint();
  }

  /** The first hull's stored loading and a sea of its size, while the user has typed neither. */
  let prefilledFrom = null;
  function prefill() {
    const hull = firstHull();
    if (!hull || String(hull.id) === prefilledFrom) return;
    prefilledFrom = String(hull.id);
    const name = hull.name || `hull ${hull.id}`;
    if (!loadingTouched) {
      const ld = hullLoading(hull);
      if (isNum(ld.displacement_kg) || isNum(ld.draft_m)) fillLoading(ld);
      else inp(kgF).value = inputValue(ld.KG_m);
      const bits = [];
      if (ld.name) bits.push(`“${ld.name}”`);
      if (!isNum(ld.KG_m)) bits.push("no KG in its data: enter one");
      loadingNote.textContent = `Prefilled from ${name}${bits.length ? `: ${bits.join("; ")}` : ""}.`;
    }
    const L = particulars(hull).L;
    if (!seaTouched && isNum(L) && L > 0) {
      // A peak wave as long as the hull (the worst case for pitch and heave), Hs = L/20.
      inp(tpF).value = inputValue(r3(wavePeriod(L)));
      inp(hsF).value = inputValue(r3(L / 20));
      seaNote.textContent = `Prefilled for ${name}: peak wavelength λp = L = ${fmt(L, { sig: 3 })} m, Hs = L/20.`;
    }
  }

  function fillLoading(ld) {
    if (isNum(ld.displacement_kg)) {
      byDisp.checked = true;
      inp(dispF).value = inputValue(ld.displacement_kg);
    } else if (isNum(ld.draft_m)) {
      byDraft.checked = true;
      inp(draftF).value = inputValue(ld.draft_m);
    }
    inp(kgF).value = inputValue(ld.KG_m);
    inp(kxxF).value = inputValue(ld.kxx_m);
    inp(kyyF).value = inputValue(ld.kyy_m);
    if (ld.water) inp(waterF).value = ld.water;
    syncLoading();
  }

  function updateSpeedHint() {
    const hull = firstHull();
    const fn = numVal(inp(fnF));
    const L = hull ? particulars(hull).L : null;
    if (byFn.checked && isNum(fn) && fn > 0 && isNum(L) && L > 0) {
      speedHint.textContent = `Fn ${fmt(fn, { sig: 3 })} on ${hull.name || `hull ${hull.id}`} (L ${fmt(L, { sig: 3 })} m) ≈ ${fmt(fnToMps(fn, L), { sig: 3 })} m/s; the API uses each hull’s waterline length.`;
    } else {
      speedHint.textContent = byFn.checked ? "The API turns Fn into a speed on each hull’s waterline length." : "";
    }
  }

  presetBtn.addEventListener("click", () => {
    clearErrors(el);
    picked.splice(0);
    for (const cb of boxes.values()) cb.checked = false;
    for (const x of seed) {
      boxes.get(String(x.id)).checked = true;
      picked.push(String(x.id));
    }
    loadingTouched = true;
    seaTouched = true;
    prefilledFrom = picked[0];
    inp(nameF).value = SEED002.name;
    fillLoading({ ...SEED002.loading, water: SEED002.water });
    byFn.checked = true;
    inp(fnF).value = inputValue(SEED002.froude_number);
    seaOn.checked = true;
    fillSchemaFields({ sea: SEED002.sea, wave_amplitude_m: SEED002.wave_amplitude_m }, [spectrumF, hsF, tpF, ampF]);
    inp(headingsF).value = SEED002.headings;
    setPoints(DEFAULT_POINTS);
    weightFields.forEach((f, i) => (inp(f).value = inputValue(SEED002.weights[Object.keys(GROUPS)[i]])));
    loadingNote.textContent = "Seed 002 Table 1: 1.9 kg in fresh water; KG 0.045 m assumed (not published).";
    seaNote.textContent = "Seed 002 Table 2: Maxsurf’s lake sea (JONSWAP Hs 0.1 m, Tp 9.967 s).";
    presetNote.textContent = `${seed.length} hull${seed.length === 1 ? "" : "s"} selected; resistance weighted 2 (seed 002 Table 5 prioritises it).`;
    syncLoading();
    syncSpeed();
    syncSea();
    syncHulls();
  });

  function collect() {
    clearErrors(el);
    const reveal = () => {
      const first = el.querySelector(".field-error");
      if (first && first.scrollIntoView) first.scrollIntoView({ block: "nearest" });
    };
    const { bad, num } = fieldErrors(el, reveal);
    if (picked.length < MIN_HULLS) return bad(hullsF, `Pick ${MIN_HULLS} to ${MAX_HULLS} hulls (${picked.length} selected).`);
    const hullIds = picked.map(Number);
    const names = picked.map((k) => (hulls.find((x) => String(x.id) === k) || {}).name || `hull ${k}`);
    const body = { name: inp(nameF).value.trim() || names.join(" vs ").slice(0, 200), hull_ids: hullIds };
    const scalar = [byDisp.checked ? dispF : draftF, kgF, kxxF, kyyF, waterF, byFn.checked ? fnF : mpsF, ampF];
    if (seaOn.checked) scalar.push(spectrumF, hsF, tpF);
    if (!readSchemaFields(body, scalar)) {
      reveal();
      return null;
    }
    const hd = parseList(inp(headingsF).value, "Headings");
    if (hd.err) return bad(headingsF, hd.err);
    if (!hd.list.length) return bad(headingsF, "Headings: give at least one, e.g. 180");
    body.headings_deg = hd.list;
    body.deck_points = [];
    for (const r of pointRows) {
      const pt = { label: r.labelIn.value.trim() };
      for (const [input, k, j] of [[r.xIn, "x_frac", 1], [r.yIn, "y_m", 2], [r.zIn, "z_m", 3]]) {
        const v = numVal(input);
        if (Number.isNaN(v)) return bad(r.cells[j], `${pt.label || "point"}: ${k}: not a number: '${input.value}'`);
        if (v !== null) pt[k] = v;
      }
      body.deck_points.push(pt);
    }
    body.weights = {};
    for (const [i, key] of Object.keys(GROUPS).entries()) {
      const r = num(weightFields[i], GROUPS[key]);
      if ("err" in r) return null;
      if (r.v !== null) body.weights[key] = r.v;
    }
    return body;
  }

  const resolver = (f) => {
    const s = String(f || "");
    if (s === "loading" || s === "loadings" || /^loadings\./.test(s)) return byDisp.checked ? dispF : draftF;
    return null;
  };

  el.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    const body = collect();
    if (!body) return;
    busy(true);
    let resp;
    try {
      resp = await api.createComparison(body);
    } catch (e) {
      busy(false);
      showErrors(el, e, resolver);
      const first = el.querySelector(".field-error:not([hidden]), .form-error:not([hidden])");
      if (first && first.scrollIntoView) first.scrollIntoView({ block: "nearest" });
      return;
    }
    busy(false);
    onCreated(resp.id);
  });

  syncLoading();
  syncSpeed();
  syncSea();
  syncHulls();
  return {
    el,
    card: formCard("New comparison", "Several hulls through the same analyses, side by side and ranked (seed 002, Tables 4 and 5).", el, { id: "cmp-form-card" }),
  };
}
