// The seakeeping form: loading, the RAO set (speeds, headings, frequencies) and the MSI set
// (sea state, speed, heading, deck points and grid).

import { h, fmt, field, selectField, clearErrors, numVal, inputValue, isNum, busyOf, fieldErrors } from "../../core/ui.js";
import { loadingCard } from "../../forms/loading.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { deckPointRow } from "../../forms/deck_point_row.js";
import { fnToMps, mpsToFn, waveLength, waveOmega, lengthFrequency, KNOT } from "../../core/units.js";
import { MAX_SPEEDS, MAX_OMEGAS, MAX_POINTS, MAX_GRID, HEADINGS, SEA_PRESETS, SPECTRA, SPEED_UNITS, inp, r3, parseList, num } from "./common.js";

/** The form; ``schemas`` holds the params JSON Schemas of the kinds "rao" and "msi" (GET /api/v1/kinds).
 * Their scalar parameters are built from them (units, bounds, defaults, choices); the loading card,
 * the lists (speeds, headings, frequencies, deck points), the MSI speed (with its unit) and what
 * the contract says nothing about (the grid's extent, JONSWAP's γ) are the view's own. */
export function buildForm(hull, geo, schemas) {
  const { L, B, D } = geo;
  const wn = isNum(L) && L > 0 ? lengthFrequency(L) : 1;

  // --- mode: RAOs or MSI
  const modeRao = h("button", { type: "button", class: "active", id: "sk-mode-rao", "aria-pressed": "true" }, "Motion RAOs");
  const modeMsi = h("button", { type: "button", id: "sk-mode-msi", "aria-pressed": "false" }, "Motion sickness (MSI)");
  const modeBar = h("div", { class: "mode-tabs", role: "tablist", "aria-label": "Analysis" }, modeRao, modeMsi);

  // --- loading (shared)
  const card = loadingCard({
    prefix: "sk", hull, geo, paths: ["params.loading"], waterField: "params.water|params.loading.water",
    dataField: "params.loading|params.hull_id", waterInLoading: true,
    kgHint: "Centre of gravity above the baseline.", kgPlaceholder: isNum(D) ? `e.g. ${fmt(D * 0.5, { sig: 2 })}` : "", lcgPlaceholder: "at-rest LCB",
    radii: [
      { key: "kxx_m", label: "kxx roll radius of gyration", typical: { factor: 0.35, of: "B", why: "rule of thumb 0.35 B (typical 0.35–0.40 B)" }, needed: "roll radius needed for the RAOs (optional for MSI)" },
      { key: "kyy_m", label: "kyy pitch radius of gyration", typical: { factor: 0.25, of: "L", why: "rule of thumb 0.25 L (typical 0.24–0.26 L)" }, needed: "pitch radius needed" },
    ],
  });
  const loadSet = card.el;

  // --- RAOs
  const speedUnitF = selectField({ label: "Speeds in", name: "speed_unit", id: "sk-speed-unit", options: Object.entries(SPEED_UNITS).map(([k, u]) => [k, u.label]), value: "fr" });
  const speedsF = field({ label: "Speeds", name: "speeds", id: "sk-speeds", field: "params.speeds_mps", type: "text", value: "0, 0.2", hint: " ", inputAttrs: { autocomplete: "off", spellcheck: "false" } });
  const speedsHint = speedsF.querySelector(".hint");
  speedsHint.id = "sk-speeds-hint";
  const hdChecks = HEADINGS.map(([deg, label]) => h("label", {}, h("input", { type: "checkbox", id: `sk-hd-${deg}`, value: String(deg), checked: deg === 180 || deg === 135 || deg === 90 }), ` ${label}`));
  const hdCustom = h("input", { type: "text", id: "sk-hd-custom", placeholder: "other headings, e.g. 150, 165", "aria-label": "Other headings [deg]", autocomplete: "off" });
  const headingsF = h("div", { class: "field group", id: "sk-headings", "data-field": "params.headings_deg" },
    h("label", {}, "Wave headings ", h("span", { class: "unit" }, "[deg]")),
    h("div", { class: "checks" }, hdChecks),
    hdCustom,
    h("div", { class: "hint" }, "Direction the waves travel relative to the bow: 180° head seas, 90° beam seas (from starboard), 0° following."));
  const freqModeF = selectField({ label: "Frequencies as", name: "freq_mode", id: "sk-freq-mode", options: [["omega", "ω [rad/s]"], ["lambda", "λ/L [–]"]], value: "omega" });
  const fMinF = field({ label: "from", name: "f_min", id: "sk-f-min", value: inputValue(r3(0.5 * wn)), min: 0 });
  const fMaxF = field({ label: "to", name: "f_max", id: "sk-f-max", value: inputValue(r3(5 * wn)), min: 0 });
  const fNF = field({ label: "number", name: "f_n", id: "sk-f-n", value: "60", min: 2, max: MAX_OMEGAS, step: "1" });
  const freqHint = h("div", { class: "hint", id: "sk-freq-hint" });
  const freqF = h("div", { class: "field group", id: "sk-freq", "data-field": "params.omega_range|params.omegas_radps" },
    h("div", { class: "row three" }, fMinF, fMaxF, fNF), freqHint);
  const engineF = schemaField(schemas.rao, "engine", { id: "sk-engine", label: "Engine",
    choices: { strip: "Strip theory (STF)", bem: "BEM (Capytaine), U = 0" }, hint: "STF at any speed and heading; BEM at zero speed only." });
  const ampF = schemaField(schemas.rao, "wave_amplitude_m", { id: "sk-wave-amp", label: "Wave amplitude for roll damping", placeholder: "engine default", hint: "Ikeda’s viscous roll damping is linearised at this amplitude." });
  const raoFields = [engineF, ampF];
  const raoSubmit = h("button", { type: "submit", class: "btn primary", id: "sk-rao-submit", "data-kind": "rao" }, "Compute RAOs");
  const raoSet = h("fieldset", { class: "sub-fieldset", id: "sk-rao-set" },
    h("legend", {}, "Regular waves: RAOs"),
    h("div", { class: "row" }, speedUnitF, engineF),
    speedsF,
    headingsF,
    h("div", { class: "row" }, freqModeF),
    freqF,
    h("details", { class: "more", id: "sk-more-roll" }, h("summary", {}, "Roll damping"), ampF),
    h("div", { class: "actions" }, raoSubmit));

  // --- MSI
  // The first preset is the API's sea scaled to this hull (peak wave length = L); seed 002's lake
  // sea suits its 1 m models only.
  const scaled = hull.defaults && hull.defaults.sea;
  const seaPresets = scaled ? [{ id: "hull", name: `Scaled to this hull: JONSWAP Hs ${fmt(scaled.Hs_m, { sig: 3 })} m, Tp ${fmt(scaled.Tp_s, { sig: 3 })} s`,
    sea: { spectrum: scaled.spectrum, Hs_m: scaled.Hs_m, Tp_s: scaled.Tp_s, gamma: scaled.gamma }, note: `${scaled.note}.` }, ...SEA_PRESETS] : SEA_PRESETS;
  const seaPresetF = selectField({ label: "Sea state", name: "sea_preset", id: "sk-sea-preset",
    options: [...seaPresets.map((s) => [s.id, s.name]), ["", "— custom —"]], value: seaPresets[0].id });
  const seaNote = h("div", { class: "hint", id: "sk-sea-note" });
  seaPresetF.append(seaNote);
  const msi = schemas.msi;
  const spectrumF = schemaField(msi, "sea.spectrum", { id: "sk-spectrum", label: "Spectrum", field: "params.sea.spectrum|params.sea", choices: Object.fromEntries(SPECTRA) });
  const hsF = schemaField(msi, "sea.Hs_m", { id: "sk-hs", label: "Hs" });
  // The contract takes one of Tp, Tz and T1 (a rule of its own); the form offers Tp.
  const tpF = schemaField(msi, "sea.Tp_s", { id: "sk-tp", label: "Tp peak period", required: true });
  // γ is a number or "dnv" in the contract, with no bound there (the spectrum refuses γ < 1): the view's own field.
  const gammaF = field({ label: "γ peak shape", name: "gamma", id: "sk-gamma", field: "params.sea.gamma", min: 1, value: "3.3" });
  const msiSpeedF = field({ label: "Speed", name: "speed", id: "sk-msi-speed", field: "params.speed_mps", value: "0.2", min: 0 });
  const msiUnitSel = h("select", { id: "sk-msi-speed-unit", "aria-label": "Speed unit" }, Object.entries(SPEED_UNITS).map(([k, u]) => h("option", { value: k, selected: k === "fr" }, u.short)));
  const msiSpeedIn = inp(msiSpeedF);
  const withUnit = h("div", { class: "with-unit" });
  msiSpeedIn.replaceWith(withUnit);
  withUnit.append(msiSpeedIn, msiUnitSel);
  const msiSpeedHint = h("div", { class: "hint", id: "sk-msi-speed-hint" });
  msiSpeedF.append(msiSpeedHint);
  const msiHeadingF = schemaField(msi, "heading_deg", { id: "sk-msi-heading", label: "Heading", hint: "180 head, 90 beam, 0 following" });
  const exposureF = schemaField(msi, "exposure_h", { id: "sk-exposure", label: "Exposure", field: "params.exposure_h|params.msi_model", hint: "2 h: O’Hanlon & McCauley; else McCauley (1976)." });
  const regAmpF = schemaField(msi, "regular_wave_amplitude_m", { id: "sk-reg-amp", label: "Regular-wave amplitude ζa", hint: "For the per-frequency curves; seed 002: 10 cm height." });
  const msiFields = [spectrumF, hsF, tpF, msiHeadingF, exposureF, regAmpF];

  const pointsBody = h("tbody", {});
  const pointsTable = h("table", { class: "data points-table", id: "sk-points" },
    h("thead", {}, h("tr", {}, h("th", {}, "Label"), h("th", { class: "num" }, "x [m]"), h("th", { class: "num" }, "y [m]"), h("th", { class: "num" }, "z [m]"), h("th", {}, ""))),
    pointsBody);
  const addPoint = h("button", { type: "button", class: "btn small", id: "sk-point-add" }, "+ Add point");
  const pointsF = h("div", { class: "field group", id: "sk-points-group", "data-field": "params.points" },
    h("label", {}, "Deck points ", h("span", { class: "unit" }, "(hull axes: x from the origin forward +, y port +, z above the baseline)")),
    h("div", { class: "table-wrap" }, pointsTable),
    h("div", { class: "points-actions" }, addPoint, h("span", { class: "hint" }, `up to ${MAX_POINTS} points`)));
  const pointRows = [];
  function addRow(pt = {}) {
    return deckPointRow(pointRows, pt, { x: { value: pt.x_m, label: "x [m]" }, z: D, labelMax: 80, parent: pointsBody, reindex });
  }
  function reindex() {
    pointRows.forEach((r, i) => {
      r.tr.dataset.field = `params.points.${i}`;
      ["label", "x_m", "y_m", "z_m"].forEach((k, j) => (r.cells[j].dataset.field = `params.points.${i}.${k}`));
    });
    addPoint.disabled = pointRows.length >= MAX_POINTS;
  }
  addPoint.addEventListener("click", () => {
    const r = addRow({ x_m: null });
    r.xIn.focus();
  });
  function defaultPoints() {
    const xc = isNum(geo.lcb) ? geo.lcb : (geo.xMin + geo.xMax) / 2;
    const span = geo.xMax - geo.xMin;
    return [
      { label: "near CG", x_m: r3(xc), y_m: 0, z_m: D },
      { label: "bow", x_m: r3(geo.xMin + 0.9 * span), y_m: 0, z_m: D },
    ];
  }
  defaultPoints().forEach((p) => addRow(p));

  const gridOn = h("input", { type: "checkbox", id: "sk-grid-on", checked: true });
  const span = geo.xMax - geo.xMin;
  const halfB = isNum(B) ? B / 2 : 0;
  const gx0 = field({ label: "x from", unit: "m", name: "x_min", id: "sk-grid-xmin", field: "params.grid.x_min", value: inputValue(r3(geo.xMin + 0.02 * span)) });
  const gx1 = field({ label: "x to", unit: "m", name: "x_max", id: "sk-grid-xmax", field: "params.grid.x_max", value: inputValue(r3(geo.xMax - 0.02 * span)) });
  const gnx = schemaField(msi, "grid.nx", { id: "sk-grid-nx", label: "nx" });
  const gy0 = field({ label: "y from", unit: "m", name: "y_min", id: "sk-grid-ymin", field: "params.grid.y_min", value: inputValue(r3(-halfB)) });
  const gy1 = field({ label: "y to", unit: "m", name: "y_max", id: "sk-grid-ymax", field: "params.grid.y_max", value: inputValue(r3(halfB)) });
  const gny = schemaField(msi, "grid.ny", { id: "sk-grid-ny", label: "ny" });
  const gz = schemaField(msi, "grid.z_m", { id: "sk-grid-z", label: "deck height z" });
  // The grid's extent (x/y from, to above) has no unit, bound or default in the contract: the
  // view's own fields. Its size and height come from the contract, filled with the view's values:
  // 25 × 7 points (the contract has none) on the deck (the contract's z default 0 is the baseline).
  fillSchemaFields({ grid: { nx: 25, ny: 7, z_m: D } }, [gnx, gny, gz]);
  const gridFields = [gnx, gny, gz];
  const gridSet = h("fieldset", { class: "sub-fieldset inner", id: "sk-grid", "data-field": "params.grid" },
    h("legend", {}, h("label", {}, gridOn, "Deck grid for the heat map")),
    h("div", { class: "collapsible" },
      h("div", { class: "row three" }, gx0, gx1, gnx),
      h("div", { class: "row three" }, gy0, gy1, gny),
      h("div", { class: "row three" }, gz),
      h("div", { class: "hint", id: "sk-grid-hint" })));
  const msiSubmit = h("button", { type: "submit", class: "btn primary", id: "sk-msi-submit", "data-kind": "msi" }, "Compute MSI");
  const msiSet = h("fieldset", { class: "sub-fieldset", id: "sk-msi-set", hidden: true },
    h("legend", {}, "Irregular sea: motion sickness"),
    seaPresetF,
    h("div", { class: "row" }, spectrumF, hsF),
    h("div", { class: "row" }, tpF, gammaF),
    h("div", { class: "row" }, msiSpeedF, msiHeadingF),
    h("div", { class: "row" }, exposureF, regAmpF),
    pointsF,
    gridSet,
    h("div", { class: "actions" }, msiSubmit));

  const formError = h("div", { class: "form-error", role: "alert", hidden: true });
  const el = h("form", { id: "sk-form", class: "form compact", novalidate: true },
    modeBar, loadSet, raoSet, msiSet, formError);

  // --- behaviour
  let mode = "rao";
  function setMode(m) {
    mode = m;
    modeRao.classList.toggle("active", m === "rao");
    modeMsi.classList.toggle("active", m === "msi");
    modeRao.setAttribute("aria-pressed", String(m === "rao"));
    modeMsi.setAttribute("aria-pressed", String(m === "msi"));
    raoSet.hidden = m !== "rao";
    msiSet.hidden = m !== "msi";
    formError.hidden = true;
    if (api_.onMode) api_.onMode(m);
  }
  modeRao.addEventListener("click", () => setMode("rao"));
  modeMsi.addEventListener("click", () => setMode("msi"));

  // Speeds: unit conversions for the hint and the API (which takes m/s).
  const toMps = (v, unit) => (unit === "kn" ? v * KNOT : unit === "mps" ? v : fnToMps(v, L));
  const fromMps = (v, unit) => (unit === "kn" ? v / KNOT : unit === "mps" ? v : mpsToFn(v, L));
  function speedsMps() {
    const unit = inp(speedUnitF).value;
    const r = parseList(inp(speedsF).value, "Speeds");
    if (r.err) return r;
    if (!r.list.length) return { err: "Speeds: give at least one speed (0 for zero speed)" };
    if (r.list.some((v) => v < 0)) return { err: "Speeds must not be negative" };
    if (r.list.length > MAX_SPEEDS) return { err: `Speeds: at most ${MAX_SPEEDS}` };
    const mps = r.list.map((v) => Number(toMps(v, unit).toPrecision(10)));
    if (new Set(mps).size !== mps.length) return { err: "Speeds: values must not repeat" };
    return { list: mps, given: r.list };
  }
  function speedWords(mps, unit = inp(speedUnitF).value) {
    const f = (a, d = 3) => a.map((v) => fmt(v, { sig: d })).join(", ");
    const bits = [];
    if (unit !== "mps") bits.push(`${f(mps)} m/s`);
    if (unit !== "kn") bits.push(`${f(mps.map((v) => v / KNOT))} kn`);
    if (unit !== "fr") bits.push(`Fn ${f(mps.map((v) => mpsToFn(v, L)))}`);
    return `= ${bits.join(" = ")} (Fn on L = ${fmt(L)} m)`;
  }
  function updateSpeedHint() {
    const r = speedsMps();
    speedsHint.textContent = r.err ? "Comma-separated list." : `${r.list.length} speed${r.list.length === 1 ? "" : "s"} ${speedWords(r.list)}`;
    const v = numVal(msiSpeedIn);
    msiSpeedHint.textContent = isNum(v) ? speedWords([toMps(v, msiUnitSel.value)], msiUnitSel.value).replace(/^= /, "") : "";
  }
  inp(speedsF).addEventListener("input", updateSpeedHint);
  msiSpeedIn.addEventListener("input", updateSpeedHint);
  let lastUnit = inp(speedUnitF).value;
  inp(speedUnitF).addEventListener("change", () => {
    const u = inp(speedUnitF).value;
    const r = parseList(inp(speedsF).value, "Speeds");
    if (!r.err) inp(speedsF).value = r.list.map((v) => inputValue(r3(fromMps(toMps(v, lastUnit), u)))).join(", ");
    lastUnit = u;
    updateSpeedHint();
  });
  let lastMsiUnit = msiUnitSel.value;
  msiUnitSel.addEventListener("change", () => {
    const v = numVal(msiSpeedIn);
    if (isNum(v)) msiSpeedIn.value = inputValue(r3(fromMps(toMps(v, lastMsiUnit), msiUnitSel.value)));
    lastMsiUnit = msiUnitSel.value;
    updateSpeedHint();
  });

  // Frequencies: ω range or λ/L range (sent as an ω range, evenly spaced in ω).
  const lamOf = (w) => waveLength(w) / L;
  const omegaOf = (lam) => waveOmega(lam * L);
  function omegaRange() {
    const a = numVal(inp(fMinF));
    const b = numVal(inp(fMaxF));
    const n = numVal(inp(fNF));
    const lam = inp(freqModeF).value === "lambda";
    const what = lam ? "λ/L" : "Frequencies";
    if (![a, b].every(isNum)) return { err: `${what}: ‘from’ and ‘to’ must be numbers` };
    if (!(a > 0)) return { err: `${what} must be greater than 0: ‘from’ is ${inputValue(a)}` };
    if (!(b > a)) return { err: `${what}: ‘to’ must be greater than ‘from’` };
    if (!isNum(n) || !Number.isInteger(n) || n < 2 || n > MAX_OMEGAS) return { err: `${what}: the number must be a whole number from 2 to ${MAX_OMEGAS}` };
    const lo = lam ? omegaOf(b) : a;
    const hi = lam ? omegaOf(a) : b;
    return { range: { min: Number(lo.toPrecision(8)), max: Number(hi.toPrecision(8)), n } };
  }
  function updateFreqHint() {
    const r = omegaRange();
    if (r.err) {
      freqHint.textContent = "";
      return;
    }
    const { min, max, n } = r.range;
    freqHint.textContent = `${n} frequencies, ω ${fmt(min, { sig: 3 })}–${fmt(max, { sig: 3 })} rad/s = λ/L ${fmt(lamOf(max), { sig: 3 })}–${fmt(lamOf(min), { sig: 3 })} `
      + `= ω√(L/g) ${fmt(min / wn, { sig: 3 })}–${fmt(max / wn, { sig: 3 })} (L = ${fmt(L)} m)`;
  }
  [fMinF, fMaxF, fNF].forEach((f) => inp(f).addEventListener("input", updateFreqHint));
  let lastFreq = inp(freqModeF).value;
  inp(freqModeF).addEventListener("change", () => {
    const m = inp(freqModeF).value;
    const a = numVal(inp(fMinF));
    const b = numVal(inp(fMaxF));
    if (m !== lastFreq && isNum(a) && isNum(b) && a > 0 && b > 0) {
      // ω and λ/L run opposite ways: the lowest frequency is the longest wave.
      const conv = m === "lambda" ? lamOf : omegaOf;
      inp(fMinF).value = inputValue(r3(conv(b)));
      inp(fMaxF).value = inputValue(r3(conv(a)));
    }
    lastFreq = m;
    updateFreqHint();
  });

  // Engine: BEM is zero speed only.
  inp(engineF).addEventListener("change", () => {
    if (inp(engineF).value === "bem") {
      const r = speedsMps();
      if (!r.err && r.list.some((v) => v > 0)) inp(speedsF).value = "0";
      updateSpeedHint();
    }
  });

  // Sea: presets; γ only for JONSWAP.
  function applySea(id) {
    const p = seaPresets.find((s) => s.id === id);
    if (!p) {
      seaNote.textContent = "";
      return;
    }
    inp(spectrumF).value = p.sea.spectrum;
    inp(hsF).value = inputValue(p.sea.Hs_m);
    inp(tpF).value = inputValue(p.sea.Tp_s);
    inp(gammaF).value = inputValue(p.sea.gamma ?? 3.3);
    seaNote.textContent = p.note || "";
    syncSea();
  }
  const syncSea = () => {
    gammaF.hidden = inp(spectrumF).value !== "jonswap";
  };
  inp(seaPresetF).addEventListener("change", () => applySea(inp(seaPresetF).value));
  for (const f of [spectrumF, hsF, tpF, gammaF]) {
    inp(f).addEventListener("input", () => {
      inp(seaPresetF).value = "";
      seaNote.textContent = "";
      syncSea();
    });
    inp(f).addEventListener("change", syncSea);
  }
  applySea(seaPresets[0].id);

  const syncGrid = () => {
    gridSet.classList.toggle("off", !gridOn.checked);
    const nx = numVal(inp(gnx));
    const ny = numVal(inp(gny));
    const hint = gridSet.querySelector("#sk-grid-hint");
    hint.textContent = isNum(nx) && isNum(ny) ? `${nx * ny} grid points${nx * ny > MAX_GRID ? ` — at most ${MAX_GRID}` : ""}; the MSI is evaluated at each.` : "";
  };
  gridOn.addEventListener("change", syncGrid);
  [gnx, gny].forEach((f) => inp(f).addEventListener("input", syncGrid));
  syncGrid();

  // --- collecting the bodies
  const { bad, num: numOf } = fieldErrors(el, () => api_.revealErrors());
  function collectLoading() {
    const ld = card.read();
    if (!ld) api_.revealErrors();
    return ld;
  }
  function collectRao() {
    clearErrors(el);
    const ld = collectLoading();
    if (!ld) return null;
    const sp = speedsMps();
    if (sp.err) return bad(speedsF, sp.err);
    const headings = hdChecks.map((l) => l.querySelector("input")).filter((c) => c.checked).map((c) => Number(c.value));
    const custom = parseList(hdCustom.value, "Headings");
    if (custom.err) return bad(headingsF, custom.err);
    for (const v of custom.list) {
      if (v < 0 || v > 360) return bad(headingsF, `Headings must be within 0–360°: ${inputValue(v)}`);
      if (!headings.includes(v)) headings.push(v);
    }
    if (!headings.length) return bad(headingsF, "Headings: tick at least one (or type one)");
    const fr = omegaRange();
    if (fr.err) return bad(freqF, fr.err);
    const params = { hull_id: hull.id, loading: ld.loading, water: ld.water, speeds_mps: sp.list, headings_deg: headings, omega_range: fr.range };
    if (!readSchemaFields(params, raoFields)) {
      api_.revealErrors();
      return null;
    }
    return { kind: "rao", params };
  }
  function collectMsi() {
    clearErrors(el);
    const ld = collectLoading();
    if (!ld) return null;
    const sea = { spectrum: inp(spectrumF).value };
    if (sea.spectrum === "jonswap") {
      const r = numOf(gammaF, "γ");
      if ("err" in r) return null;
      if (r.v !== null) sea.gamma = r.v;
    }
    const params = { hull_id: hull.id, loading: ld.loading, water: ld.water, sea };
    const sp = numOf(msiSpeedF, "Speed");
    if ("err" in sp) return null;
    if (sp.v !== null) {
      if (sp.v < 0) return bad(msiSpeedF, "Speed must not be negative");
      params.speed_mps = Number(toMps(sp.v, msiUnitSel.value).toPrecision(10));
    }
    params.points = [];
    for (const [i, r] of pointRows.entries()) {
      const pt = {};
      const label = r.labelIn.value.trim();
      if (label) pt.label = label;
      for (const [input, k, j] of [[r.xIn, "x_m", 1], [r.yIn, "y_m", 2], [r.zIn, "z_m", 3]]) {
        const v = numVal(input);
        if (Number.isNaN(v)) return bad(r.cells[j], `point ${i + 1}: ${k}: not a number: '${input.value}'`);
        if (v !== null) pt[k] = v; // x missing: the API names it
      }
      params.points.push(pt);
    }
    if (gridOn.checked) {
      const grid = {};
      for (const [f, k] of [[gx0, "x_min"], [gx1, "x_max"], [gy0, "y_min"], [gy1, "y_max"]]) {
        const r = numOf(f, `grid ${k}`);
        if ("err" in r) return null;
        if (r.v !== null) grid[k] = r.v;
      }
      params.grid = grid;
    }
    // Last, as ``bad`` clears every message: each field the contract refuses is marked at once.
    if (!readSchemaFields(params, [...msiFields, ...(gridOn.checked ? gridFields : [])])) {
      api_.revealErrors();
      return null;
    }
    return { kind: "msi", params };
  }

  el.addEventListener("submit", (ev) => {
    ev.preventDefault();
    const kind = mode; // only the shown analysis has a visible submit button (Enter submits it too)
    const body = kind === "msi" ? collectMsi() : collectRao();
    if (body && api_.onSubmit) api_.onSubmit(kind, body);
  });

  // --- filling from a job's params (a reload of #/hulls/{id}/seakeeping/{job})
  function fillCommon(params) {
    card.fill(params.loading, params.water);
  }
  const speedText = (mps, unit = inp(speedUnitF).value) => mps.map((v) => inputValue(Number(fromMps(v, unit).toPrecision(4)))).join(", ");
  function fillRao(params) {
    fillCommon(params);
    if (Array.isArray(params.speeds_mps)) inp(speedsF).value = speedText(params.speeds_mps);
    const hd = Array.isArray(params.headings_deg) ? params.headings_deg : [180];
    const std = HEADINGS.map(([d]) => d);
    hdChecks.forEach((l) => (l.querySelector("input").checked = hd.includes(Number(l.querySelector("input").value))));
    hdCustom.value = hd.filter((d) => !std.includes(d)).map(inputValue).join(", ");
    const w = params.omega_range ? [params.omega_range.min, params.omega_range.max, params.omega_range.n]
      : Array.isArray(params.omegas_radps) && params.omegas_radps.length > 1 ? [params.omegas_radps[0], params.omegas_radps[params.omegas_radps.length - 1], params.omegas_radps.length] : null;
    if (w) {
      inp(freqModeF).value = "omega";
      lastFreq = "omega";
      inp(fMinF).value = inputValue(Number(w[0].toPrecision(4)));
      inp(fMaxF).value = inputValue(Number(w[1].toPrecision(4)));
      inp(fNF).value = String(w[2]);
    }
    fillSchemaFields(params, raoFields);
    updateSpeedHint();
    updateFreqHint();
  }
  function fillMsi(params) {
    fillCommon(params);
    const sea = params.sea || {};
    const preset = seaPresets.find((s) => Object.entries(s.sea).every(([k, v]) => sea[k] === v) && Object.keys(sea).every((k) => k in s.sea));
    inp(seaPresetF).value = preset ? preset.id : "";
    seaNote.textContent = preset ? preset.note : "";
    fillSchemaFields(params, msiFields);
    if (isNum(sea.gamma)) inp(gammaF).value = inputValue(sea.gamma);
    syncSea();
    msiSpeedIn.value = isNum(params.speed_mps) ? speedText([params.speed_mps], msiUnitSel.value) : "0";
    pointRows.splice(0).forEach((r) => r.tr.remove());
    (Array.isArray(params.points) ? params.points : []).forEach((p) => addRow(p));
    gridOn.checked = !!params.grid;
    if (params.grid) {
      const g = params.grid;
      for (const [f, k] of [[gx0, "x_min"], [gx1, "x_max"], [gy0, "y_min"], [gy1, "y_max"]]) inp(f).value = inputValue(g[k]);
      fillSchemaFields(params, gridFields);
    }
    syncGrid();
    updateSpeedHint();
  }

  const resolver = (fieldName) => {
    const f = String(fieldName || "");
    if (f === "loading") return card.field("draft_m");
    const loadingField = card.resolve(f);
    if (loadingField) return loadingField;
    if (/^params\.hull_id/.test(f)) return null;
    if (/^params\.sea$/.test(f)) return spectrumF;
    if (/^params\.(omega_range|omegas_radps)/.test(f)) return freqF;
    if (/^params\.speeds_mps/.test(f)) return speedsF;
    if (/^params\.headings_deg/.test(f)) return headingsF;
    return null;
  };

  const api_ = {
    el,
    onSubmit: null,
    onMode: null,
    setMode,
    revealErrors() {
      const errs = [...el.querySelectorAll(".field-error")];
      if (errs.some((e) => e.closest("#sk-more-roll"))) el.querySelector("#sk-more-roll").open = true;
      if (errs.some((e) => e.closest("#sk-msi-set")) && mode !== "msi") setMode("msi");
      else if (errs.some((e) => e.closest("#sk-rao-set")) && mode !== "rao") setMode("rao");
      if (errs[0] && errs[0].scrollIntoView) errs[0].scrollIntoView({ block: "nearest" });
    },
    rao: { el, resolver, busy: busyOf(raoSubmit), fill: fillRao },
    msi: { el, resolver, busy: busyOf(msiSubmit), fill: fillMsi },
  };
  updateSpeedHint();
  updateFreqHint();
  return api_;
}
