// The roll view's ship card: loading (from the hull's loading conditions) and roll damping.

import { api } from "../../core/api.js";
import { h, clear, fmt, field, clearErrors, inputValue, isNum, formCard } from "../../core/ui.js";
import { loadingCard } from "../../forms/loading.js";
import { inp, r3, readNum } from "./common.js";

// ---------- ship: loading and damping ----------

export function buildShip(hull, geo) {
  const { L, B } = geo;
  const gmNote = h("div", { class: "rl-gm", id: "rl-gm", "aria-live": "polite" });
  const card = loadingCard({
    prefix: "rl", hull, geo, paths: ["params.loading", "params.ship.loading"], waterField: "params.water|params.loading.water|params.ship.water",
    radii: [
      { key: "kxx_m", label: "kxx roll radius of gyration", typical: { factor: 0.38, of: "B", why: "rule of thumb 0.38 B (typical 0.35–0.40 B)" }, needed: "needed by every roll analysis" },
      { key: "kyy_m", label: "kyy pitch radius (3-DOF)", placeholder: isNum(L) ? `e.g. ${fmt(0.25 * L, { sig: 3 })}` : "" },
    ],
    prefer: ["KG_m", "kxx_m"], lcgPlaceholder: "even keel", extra: gmNote,
  });

  // Damping.
  const dName = `rl-dmp-${Math.random().toString(36).slice(2, 7)}`;
  const dIkeda = h("input", { type: "radio", name: dName, value: "ikeda", id: "rl-damp-ikeda", checked: true });
  const dGiven = h("input", { type: "radio", name: dName, value: "given", id: "rl-damp-given" });
  const ampF = field({ label: "Ikeda reference amplitude", unit: "deg", name: "ikeda_amplitude_deg", id: "rl-ikeda-amp", field: "params.ikeda_amplitude_deg", value: "10", min: 0, max: 60,
    hint: "Roll amplitude at which Ikeda's quadratic (eddy, bilge-keel) parts are split off into B2." });
  const bkOn = h("input", { type: "checkbox", id: "rl-bk-on" });
  const bkLenF = field({ label: "Bilge keel length", unit: "m", name: "bk_length", id: "rl-bk-length", field: "params.bilge_keels.length_m", min: 0, value: isNum(L) ? inputValue(r3(0.25 * L)) : "" });
  const bkHF = field({ label: "height (breadth)", unit: "m", name: "bk_height", id: "rl-bk-height", field: "params.bilge_keels.height_m", min: 0, value: isNum(B) ? inputValue(r3(0.013 * B)) : "" });
  const bkSet = h("fieldset", { class: "sub-fieldset inner off", id: "rl-bk", "data-field": "params.bilge_keels" },
    h("legend", {}, h("label", {}, bkOn, "Bilge keels (one each side)")),
    h("div", { class: "collapsible" }, h("div", { class: "row" }, bkLenF, bkHF)));
  const b1F = field({ label: "B1 linear", unit: "N·m·s/rad", name: "B1", id: "rl-b1", field: "params.damping.B1", value: "0", min: 0 });
  const b2F = field({ label: "B2 quadratic", unit: "N·m·s²/rad²", name: "B2", id: "rl-b2", field: "params.damping.B2", value: "0", min: 0 });
  const b3F = field({ label: "B3 cubic", unit: "N·m·s³/rad³", name: "B3", id: "rl-b3", field: "params.damping.B3", value: "0", min: 0 });
  const givenNote = h("div", { class: "hint", id: "rl-damp-note" }, "Moment B1 φ̇ + B2 φ̇|φ̇| + B3 φ̇³ about G, φ̇ in rad/s.");
  const ikedaBox = h("div", { class: "rl-damp-ikeda" }, ampF, bkSet);
  const givenBox = h("div", { class: "rl-damp-given", hidden: true }, h("div", { class: "row three" }, b1F, b2F, b3F), givenNote);
  const dampSet = h("fieldset", { class: "sub-fieldset", id: "rl-damping", "data-field": "params.damping|params.ikeda" },
    h("legend", {}, "Roll damping"),
    h("div", { class: "seg", role: "radiogroup", "aria-label": "Roll damping" },
      h("label", {}, dIkeda, " Ikeda's method"), h("label", {}, dGiven, " given B1, B2, B3")),
    ikedaBox, givenBox);

  const el = formCard("Ship", "Loading and roll damping, shared by every analysis on this page",
    h("div", { class: "form compact", id: "rl-ship-form" },
      card.el,
      dampSet,
      h("div", { class: "form-error", role: "alert", hidden: true })),
    { cls: "rl-ship", id: "rl-ship", "data-field": "params.hull_id" });

  let gmTimer = null;
  let gmSeq = 0;
  const gmState = { gm: null, periodDry: null };
  const syncDamping = () => {
    ikedaBox.hidden = !dIkeda.checked;
    givenBox.hidden = dIkeda.checked;
  };
  [dIkeda, dGiven].forEach((r) => r.addEventListener("change", syncDamping));
  bkOn.addEventListener("change", () => bkSet.classList.toggle("off", !bkOn.checked));

  syncDamping();

  // GM of the loading (hydrostatics API): KM − KG and the dry roll period 2π kxx/√(g GM).
  function scheduleGm() {
    clearTimeout(gmTimer);
    gmTimer = setTimeout(updateGm, 250);
  }
  async function updateGm() {
    const my = ++gmSeq;
    const ld = card.values();
    const KG = ld.KG_m;
    const kxxNow = card.values().kxx_m;
    const q = { KG_m: isNum(KG) ? KG : null, water: card.water(), kxx_m: isNum(kxxNow) && kxxNow > 0 ? kxxNow : null };
    if (card.byDraft()) q.draft_m = ld.draft_m;
    else {
      q.displacement_kg = isNum(ld.displacement_kg) ? ld.displacement_kg : null;
      if (isNum(ld.LCG_m)) q.LCG_m = ld.LCG_m;
    }
    const size = q.draft_m ?? q.displacement_kg;
    if (!isNum(size) || !(size > 0) || !isNum(KG)) {
      gmState.gm = null;
      gmState.periodDry = null;
      clear(gmNote).append(h("span", { class: "muted" }, "GM appears here once the draft (or displacement) and KG are set."));
      return;
    }
    try {
      const r = await api.hydrostatics(hull.id, q);
      if (my !== gmSeq) return;
      const hs = r && r.hydrostatics ? r.hydrostatics : r;
      const gm = isNum(hs.gmt_m) ? hs.gmt_m : isNum(hs.kmt_m) ? hs.kmt_m - KG : null;
      gmState.gm = gm;
      gmState.periodDry = isNum(r.roll_period_dry_s) ? r.roll_period_dry_s : null; // the API's 2π·kxx/√(g·GM)
      clear(gmNote).append(h("div", {},
        h("span", {}, "GM ", h("strong", { id: "rl-gm-value" }, fmt(gm)), " m"),
        isNum(hs.kmt_m) ? h("span", { class: "muted" }, ` = KM ${fmt(hs.kmt_m)} − KG ${fmt(KG)} m`) : null,
        !card.byDraft() && isNum(hs.draft_m) ? h("span", { class: "muted" }, ` · floats at T ${fmt(hs.draft_m)} m`) : null,
        isNum(gmState.periodDry) ? h("div", { class: "muted" }, `Roll period without added inertia 2π·kxx/√(g·GM) = ${fmt(gmState.periodDry, { sig: 3 })} s (the jobs add A44)`) : null,
        isNum(gm) && gm <= 0 ? h("div", { class: "error-text" }, "GM ≤ 0: the upright ship is unstable and cannot roll about upright.") : null));
    } catch (e) {
      if (my !== gmSeq) return;
      gmState.gm = null;
      gmState.periodDry = null;
      clear(gmNote).append(h("span", { class: "muted" }, `GM: ${e.detail || e.message}`));
    }
  }
  card.onChange(scheduleGm);
  scheduleGm();

  const clearShipErrors = () => clearErrors(el);

  /** {loading, water} or null (errors marked). */
  const collectLoading = () => card.read();
  /** The damping part of a roll case: {ikeda, ikeda_amplitude_deg, bilge_keels} or {damping}. */
  function collectDamping() {
    if (dGiven.checked) {
      const damping = {};
      let ok = true;
      for (const [f, k] of [[b1F, "B1"], [b2F, "B2"], [b3F, "B3"]]) {
        const r = readNum(f, k);
        if (r.err) ok = false;
        else damping[k] = r.v ?? 0;
      }
      return ok ? { damping } : null;
    }
    const out = { ikeda: true };
    const a = readNum(ampF, "Ikeda reference amplitude");
    if (a.err) return null;
    if (a.v !== null) out.ikeda_amplitude_deg = a.v;
    if (bkOn.checked) {
      const l = readNum(bkLenF, "Bilge keel length", { required: true });
      const hh = readNum(bkHF, "Bilge keel height", { required: true });
      if (l.err || hh.err) return null;
      out.bilge_keels = { length_m: l.v, height_m: hh.v };
    }
    return out;
  }

  function fill(p) {
    const ld = p.loading || (p.ship && p.ship.loading);
    card.fill(ld, p.water || (p.ship && p.ship.water));
    if (p.damping) {
      dGiven.checked = true;
      inp(b1F).value = inputValue(p.damping.B1 ?? 0);
      inp(b2F).value = inputValue(p.damping.B2 ?? 0);
      inp(b3F).value = inputValue(p.damping.B3 ?? 0);
    } else if (ld && ("ikeda" in p || "ikeda_amplitude_deg" in p || "bilge_keels" in p || !("damping" in p))) {
      dIkeda.checked = true;
      if (isNum(p.ikeda_amplitude_deg)) inp(ampF).value = inputValue(p.ikeda_amplitude_deg);
      bkOn.checked = !!p.bilge_keels;
      bkSet.classList.toggle("off", !bkOn.checked);
      if (p.bilge_keels) {
        inp(bkLenF).value = inputValue(p.bilge_keels.length_m);
        inp(bkHF).value = inputValue(p.bilge_keels.height_m);
      }
    }
    syncDamping();
  }

  function resolve(fieldName) {
    const f = String(fieldName || "");
    const loadingField = card.resolve(f);
    if (loadingField) return loadingField;
    const map = [
      [/^params\.(ship\.)?damping\.B1/, b1F], [/^params\.(ship\.)?damping\.B2/, b2F], [/^params\.(ship\.)?damping\.B3/, b3F],
      [/^params\.(ship\.)?(damping|ikeda)$/, dampSet], [/^params\.(ship\.)?ikeda_amplitude_deg/, ampF],
      [/^params\.(ship\.)?bilge_keels\.length_m/, bkLenF], [/^params\.(ship\.)?bilge_keels\.height_m/, bkHF], [/^params\.(ship\.)?bilge_keels/, bkSet],
      [/^params\.(ship\.)?hull_id/, el],
    ];
    for (const [re, target] of map) if (re.test(f)) return target;
    return null;
  }

  return {
    el,
    collectLoading,
    collectDamping,
    fill,
    resolve,
    clearErrors: clearShipErrors,
    gm: () => gmState.gm,
    periodDry: () => gmState.periodDry,
    kxx: () => card.values().kxx_m,
    presetName: card.presetName,
    useDamping({ B1, B2, B3 = 0 }) {
      dGiven.checked = true;
      inp(b1F).value = inputValue(Number(B1.toPrecision(4)));
      inp(b2F).value = inputValue(Number(B2.toPrecision(4)));
      inp(b3F).value = inputValue(Number(B3.toPrecision(4)));
      givenNote.textContent = "Filled from the roll-decay fit. Moment B1 φ̇ + B2 φ̇|φ̇| + B3 φ̇³ about G, φ̇ in rad/s.";
      syncDamping();
      el.scrollIntoView({ block: "nearest" });
    },
    /** Does a job's loading equal the one in the card (so that its ωφ still holds)? */
    sameLoading(ld, water) {
      if (!ld) return false;
      const { draft_m, displacement_kg, KG_m, LCG_m, kxx_m } = card.values();
      const now = { draft_m, displacement_kg, KG_m, LCG_m, kxx_m };
      const eq = (a, b) => (a ?? null) === null ? (b ?? null) === null : isNum(b) && Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a));
      return Object.keys(now).every((k) => eq(now[k], ld[k])) && (ld.water || water || "sea") === card.water();
    },
  };
}
