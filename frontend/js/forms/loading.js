// The loading card shared by the analysis forms: a preset from the hull's loading conditions,
// draft or displacement, KG, LCG, the radii of gyration the analysis needs, and the water.
// Ids are `${prefix}-draft`, `${prefix}-kg`, ...; data-field paths are each of `paths` + the key,
// so the API's error locations land on the field.

import { h, fmt, field, selectField, inputValue, isNum, markField, numVal, inp, r3 } from "../core/ui.js";
import { displacementUnit, presetsOf } from "../core/hull.js";


/**
 * @param {object} o
 * @param {string} o.prefix          id prefix ("rl", "sk")
 * @param {object} o.hull            the hull (its metadata's loading conditions are the presets)
 * @param {object} o.geo             {L, B, D, T} of the hull [m]
 * @param {string[]} o.paths         error paths of the loading, e.g. ["params.loading", "params.ship.loading"]
 * @param {string} o.waterField      data-field of the water select
 * @param {string} [o.dataField]     data-field of the whole fieldset (default: paths)
 * @param {object[]} [o.radii]       [{key, label, typical: {factor, of: "B"|"L", why}, needed, placeholder}]
 * @param {string[]} [o.prefer]      the first preset that has all of these keys is picked
 * @param {boolean} [o.waterInLoading] read() also puts the water into the loading
 * @param {object[]} [o.extras]      more loading inputs built by the caller: [{key, f, label}]
 * @param {object} [o.radioIds]      ids of the draft / displacement radios ({draft, disp})
 */
export function loadingCard({ prefix, hull, geo, paths, waterField, dataField, radii = [], prefer = ["KG_m"],
  kgHint = "G above the baseline.", kgPlaceholder, kgValue, lcgPlaceholder = "even keel", lcgHint = "From the hull origin, forward +.",
  waterInLoading = false, extras = [], radioIds = {}, extra = null }) {
  const { L, B } = geo;
  const { unit: dispUnit, scale: dispScale } = displacementUnit(L);
  const presets = presetsOf(hull);
  const at = (key) => paths.map((p) => `${p}.${key}`).join("|");
  const presetF = presets.length ? selectField({
    label: "Loading condition from the hull's data", name: "preset", id: `${prefix}-preset`,
    options: [["", "— custom —"], ...presets.map((c, i) => [String(i), c.name || `condition ${i + 1}`])], value: "",
  }) : null;
  const presetNote = h("div", { class: "hint", id: `${prefix}-preset-note` });
  if (presetF) presetF.append(presetNote);
  const group = `${prefix}-ld-${Math.random().toString(36).slice(2, 7)}`;
  const byDraft = h("input", { type: "radio", name: group, value: "draft", id: radioIds.draft || `${prefix}-by-draft`, checked: true });
  const byDisp = h("input", { type: "radio", name: group, value: "displacement", id: radioIds.disp || `${prefix}-by-disp` });
  const draftF = field({ label: "Draft T", unit: "m", name: "draft_m", id: `${prefix}-draft`, field: at("draft_m"), value: inputValue(geo.T), min: 0 });
  const dispF = field({ label: "Displacement Δ", unit: dispUnit, name: "displacement", id: `${prefix}-disp`, field: at("displacement_kg"), min: 0,
    hint: dispUnit === "t" ? "Mass; sent to the API in kg." : null });
  const kgF = field({ label: "KG", unit: "m", name: "KG_m", id: `${prefix}-kg`, field: at("KG_m"), hint: kgHint, placeholder: kgPlaceholder, value: inputValue(kgValue) });
  const lcgF = field({ label: "LCG (optional)", unit: "m", name: "LCG_m", id: `${prefix}-lcg`, field: at("LCG_m"), placeholder: lcgPlaceholder, hint: lcgHint });
  const waterF = selectField({ label: "Water", name: "water", id: `${prefix}-water`, field: waterField, options: [["sea", "Sea (1026 kg/m³)"], ["fresh", "Fresh (999 kg/m³)"]], value: "sea" });

  const listeners = [];
  // Radii of gyration: a rule-of-thumb button and a note saying where the value came from.
  const radius = radii.map((spec) => {
    const short = spec.key.replace(/_m$/, "");
    const f = field({ label: spec.label, unit: "m", name: spec.key, id: `${prefix}-${short}`, field: at(spec.key), min: 0, placeholder: spec.placeholder });
    const note = h("div", { class: "hint", id: `${prefix}-${short}-note` });
    const base = spec.typical ? (spec.typical.of === "B" ? B : L) : null;
    const typical = isNum(base) ? r3(spec.typical.factor * base) : null;
    f.append(note);
    if (spec.typical) {
      const btn = h("button", { type: "button", class: "btn small ghost typical", id: `${prefix}-${short}-typical`, title: "Fill in a rule-of-thumb value", disabled: !isNum(typical) },
        isNum(typical) ? `use ${spec.typical.factor} ${spec.typical.of} = ${fmt(typical, { sig: 3 })} m` : `${spec.typical.factor} ${spec.typical.of}`);
      f.append(btn);
      btn.addEventListener("click", () => {
        inp(f).value = inputValue(typical);
        note.textContent = spec.typical.why;
        f.querySelectorAll(".field-error").forEach((e) => e.remove());
        inp(f).removeAttribute("aria-invalid");
        listeners.forEach((cb) => cb());
      });
    }
    if (spec.needed) inp(f).addEventListener("input", () => (note.textContent = inp(f).value ? "" : spec.needed));
    return { spec, f, note };
  });

  const el = h("fieldset", { class: "sub-fieldset", id: `${prefix}-loading`, "data-field": dataField || paths.join("|") },
    h("legend", {}, "Loading"),
    presetF,
    h("div", { class: "seg", role: "radiogroup", "aria-label": "Loading given by" },
      h("label", {}, byDraft, " by draft"), h("label", {}, byDisp, " by displacement")),
    h("div", { class: "row three" }, draftF, dispF, kgF, lcgF),
    h("div", { class: "row" }, ...radius.map((r) => r.f), ...extras.map((x) => x.f), waterF),
    extra);

  const sync = () => {
    draftF.hidden = !byDraft.checked;
    dispF.hidden = byDraft.checked;
  };
  [byDraft, byDisp].forEach((r) => r.addEventListener("change", sync));

  function fill(ld, { fromPreset = false } = {}) {
    if (isNum(ld.displacement_kg) && !isNum(ld.draft_m)) {
      byDisp.checked = true;
      inp(dispF).value = inputValue(ld.displacement_kg / dispScale);
    } else if (isNum(ld.draft_m)) {
      byDraft.checked = true;
      inp(draftF).value = inputValue(ld.draft_m);
    }
    inp(kgF).value = isNum(ld.KG_m) ? inputValue(ld.KG_m) : "";
    inp(lcgF).value = isNum(ld.LCG_m) ? inputValue(ld.LCG_m) : "";
    for (const { spec, f, note } of radius) {
      inp(f).value = isNum(ld[spec.key]) ? inputValue(ld[spec.key]) : "";
      note.textContent = isNum(ld[spec.key]) ? (fromPreset ? "from the loading condition" : "") : (fromPreset && spec.needed ? "not in the hull's data: enter one" : "");
    }
    for (const { key, f } of extras) inp(f).value = isNum(ld[key]) && ld[key] ? inputValue(ld[key]) : "";
    if (ld.water) inp(waterF).value = ld.water;
    sync();
  }
  function applyPreset(i) {
    const c = presets[i];
    if (!c) {
      presetNote.textContent = "";
      return;
    }
    fill(c, { fromPreset: true });
    presetNote.textContent = [c.note, isNum(c.KG_m) ? null : "No KG given: enter one."].filter(Boolean).join(" · ");
  }
  const inputs = [draftF, dispF, kgF, lcgF, ...radius.map((r) => r.f), ...extras.map((x) => x.f)];
  if (presetF) {
    const sel = inp(presetF);
    sel.addEventListener("change", () => applyPreset(sel.value === "" ? -1 : Number(sel.value)));
    for (const f of inputs) inp(f).addEventListener("input", () => {
      sel.value = "";
      presetNote.textContent = "";
    });
    let pick = presets.findIndex((c) => prefer.every((k) => isNum(c[k])));
    if (pick < 0) pick = presets.findIndex((c) => isNum(c.KG_m));
    if (pick < 0) pick = 0;
    sel.value = String(pick);
    applyPreset(pick);
  } else {
    for (const { spec, note } of radius) if (spec.needed) note.textContent = "not in the hull's data: enter one";
  }
  sync();

  const byKey = { KG_m: kgF, LCG_m: lcgF, ...Object.fromEntries(radius.map((r) => [r.spec.key, r.f])),
    ...Object.fromEntries(extras.map((x) => [x.key, x.f])) };
  return {
    el,
    water: () => inp(waterF).value,
    byDraft: () => byDraft.checked,
    field: (key) => (key === "water" ? waterF : key === "draft_m" || key === "displacement_kg" ? (byDraft.checked ? draftF : dispF) : byKey[key]),
    /** The loading as numbers (null where blank, NaN where not a number), displacement in kg. */
    values() {
      const out = { draft_m: byDraft.checked ? numVal(inp(draftF)) : null,
        displacement_kg: byDraft.checked ? null : (numVal(inp(dispF)) ?? NaN) * dispScale };
      for (const [k, f] of Object.entries(byKey)) out[k] = numVal(inp(f));
      return out;
    },
    /** {loading, water}, or null with every field that is not a number marked. Blank fields are
     * left out: the API names a missing one. */
    read() {
      const water = inp(waterF).value;
      const loading = waterInLoading ? { water } : {};
      const specs = [byDraft.checked ? [draftF, "draft_m", "Draft", 1] : [dispF, "displacement_kg", "Displacement", dispScale],
        [kgF, "KG_m", "KG", 1], [lcgF, "LCG_m", "LCG", 1], ...radius.map((r) => [r.f, r.spec.key, r.spec.key.replace(/_m$/, ""), 1]),
        ...extras.map((x) => [x.f, x.key, x.label, 1])];
      let ok = true;
      for (const [f, k, label, scale] of specs) {
        const v = numVal(inp(f));
        if (Number.isNaN(v)) {
          markField(f, `${label}: not a number: '${inp(f).value}'`);
          ok = false;
        } else if (v !== null) loading[k] = Number((v * scale).toPrecision(12));
      }
      return ok ? { loading, water } : null;
    },
    fill(ld, water) {
      if (presetF) inp(presetF).value = "";
      presetNote.textContent = "";
      if (ld) fill(ld);
      if (water) inp(waterF).value = water;
    },
    presetName: () => (presetF && inp(presetF).value !== "" ? (presets[Number(inp(presetF).value)] || {}).name || null : null),
    /** Call ``cb`` whenever a loading input changes. */
    onChange(cb) {
      listeners.push(cb);
      for (const f of inputs) inp(f).addEventListener("input", cb);
      inp(waterF).addEventListener("change", cb);
      [byDraft, byDisp].forEach((r) => r.addEventListener("change", cb));
    },
    /** The field an API error location names (one of ``paths`` + a key), else null. */
    resolve(location) {
      const f = String(location || "");
      for (const p of paths) {
        if (f === p) return byDraft.checked ? draftF : dispF;
        if (!f.startsWith(`${p}.`)) continue;
        const key = f.slice(p.length + 1).split(".")[0];
        return key === "water" ? waterF : key === "draft_m" || key === "displacement_kg" ? (byDraft.checked ? draftF : dispF) : byKey[key] || kgF;
      }
      return waterField.split("|").includes(f) ? waterF : null;
    },
  };
}
