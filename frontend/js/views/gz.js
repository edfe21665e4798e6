// Stability view: loading form -> POST /api/v1/jobs {kind:"gz", params} -> poll
// GET /api/v1/jobs/{id} every 300 ms (progress bar) -> GZ curve, criteria, derived values,
// warnings; CSV from GET /api/v1/jobs/{id}/result.csv. The job id is kept in the URL
// (#/hulls/{id}/gz/{job_id}) so a reload shows the same result. With the optional windage
// (params.weather) the job also assesses the IS Code 2.3 weather criterion; its result
// (result.weather) is drawn as the Code's figure: GZ to windward, l_w1, l_w2, areas a and b.

import { api } from "../core/api.js";
import {
  h, fmt, DASH, field, clearErrors, showErrors, numVal, kvTable,
  particulars, designDraft, metadataKG, inputValue, isNum, inp, busyOf, placeholderCard, warningItemsCard,
} from "../core/ui.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv } from "../core/plots.js";
import { jobRunner, progressBox } from "../core/jobs.js";
import { sectionsOf, openHull, analysisPage } from "../core/hull.js";
import { fnToMps } from "../core/units.js";
import { loadingCard } from "../forms/loading.js";
import { kindSchemas, schemaField, readSchemaFields, fillSchemaFields } from "../forms/schema.js";

export const NAME = "gz";
const RAD = 180 / Math.PI; // 57.2958 deg

const DERIVED_ORDER = [
  "gm_initial_slope_m", "gz_max_m", "angle_gz_max_deg", "gz_at_30_m", "angle_vanishing_deg", "range_positive_deg",
  "area_0_30_m_rad", "area_0_40_m_rad", "area_30_40_m_rad",
  "deck_edge_angle_deg", "flooding_angle_deg", "angle_loll_deg",
];
const EQ_ORDER = ["draft_m", "trim_deg", "displacement_kg", "KG_m", "LCG_m", "GM_m"];

export async function render(root, params, ctx) {
  const [hull, schemas] = await Promise.all([openHull(ctx, params.id, "Stability"), kindSchemas()]);
  if (!hull) return null;
  const p = particulars(hull);
  const secs = sectionsOf(hull);
  const xs = secs.map((s) => s.x);
  const xMin = xs.length ? Math.min(...xs) : 0;
  const L = p.L ?? (xs.length ? Math.max(...xs) - xMin : null);
  const xMid = isNum(L) ? xMin + L / 2 : null;

  const form = buildForm(hull, p, L, xMid, schemas.gz);
  const results = h("div", { id: "gz-results", class: "stack" },
    placeholderCard("No result yet", "Set the loading condition and press “Compute GZ”. The job runs on the worker; its progress appears here."));
  const progress = progressBox();
  root.append(...analysisPage(hull, "gz", { grid: "gz-grid", title: "Loading condition", sub: "Righting lever GZ from heel-by-heel equilibrium", form: form.el, out: [progress.el, results] }));

  const jobs = jobRunner({
    ctx, form, results, progress,
    route: `#/hulls/${encodeURIComponent(hull.id)}/gz`,
    render: (job, jobId) => renderResult(job.result || {}, jobId, job),
  });
  form.onSubmit = (body) => jobs.submit(body);
  if (params.jobId) jobs.open(params.jobId);
  return () => jobs.dispose();
}

// ---------- form ----------

function buildForm(hull, p, L, xMid, schema) {
  const T = designDraft(hull);
  const KG = metadataKG(hull);
  // The scalar parameters (free surface, trim, wave, running attitude) are built from the kind's
  // params schema: units, bounds, defaults and choices from the contract. The loading card and
  // the heel range (a list) are the view's own.
  const fsF = schemaField(schema, "loading.free_surface_m", { id: "gz-fs", label: "Free-surface rise GG′ (optional)", placeholder: "0", hint: "Σ FSM / Δ; added to KG (fluid GM)." });
  inp(fsF).value = ""; // blank: the contract's default 0 (the loading card shows a zero blank too)
  const card = loadingCard({
    prefix: "gz", hull, geo: { ...p, L, T }, paths: ["params.loading"], waterField: "params.water",
    radioIds: { draft: "gz-mode-draft", disp: "gz-mode-disp" }, kgValue: KG, kgHint: "Centre of gravity above the baseline.",
    kgPlaceholder: isNum(p.D) ? `e.g. ${fmt(p.D * 0.5, { sig: 3 })}` : "", lcgPlaceholder: "from AP", lcgHint: "Forward + from the hull origin; blank: even keel.",
    extras: [{ key: "free_surface_m", f: fsF, label: "Free-surface rise" }],
  });
  const trimF = schemaField(schema, "trim", { id: "gz-trim", label: "Trim while heeling", choices: { free: "Free (balanced LCG)", fixed: "Fixed" } });
  const fromF = field({ label: "Heel from", unit: "deg", name: "heel_from", id: "gz-heel-from", value: "0" });
  const toF = field({ label: "to", unit: "deg", name: "heel_to", id: "gz-heel-to", value: "90" });
  const stepF = field({ label: "step", unit: "deg", name: "heel_step", id: "gz-heel-step", value: "2", min: 0 });
  const heelGroup = h("div", { class: "field group", "data-field": "params.heels_deg|heels_deg" }, h("div", { class: "row three" }, fromF, toF, stepF));

  const waveOn = h("input", { type: "checkbox", id: "gz-wave-on", name: "wave_on" });
  const lamF = schemaField(schema, "wave.length_m", { id: "gz-wave-length", label: "Length λ" });
  const hwF = schemaField(schema, "wave.height_m", { id: "gz-wave-height", label: "Height H" });
  const crestF = schemaField(schema, "wave.crest_x_m", { id: "gz-wave-crest", label: "Crest x₀", placeholder: "amidships", hint: isNum(xMid) ? `Amidships x = ${fmt(xMid)} m` : null });
  const waveBox = h("fieldset", { class: "sub-fieldset", "data-field": "params.wave" },
    h("legend", {}, h("label", {}, waveOn, " Longitudinal wave (quasi-static)")),
    h("div", { class: "row three collapsible" }, lamF, hwF, crestF));

  const attOn = h("input", { type: "checkbox", id: "gz-att-on", name: "attitude_on" });
  const sinkF = schemaField(schema, "attitude.sinkage_m", { id: "gz-sinkage", label: "Sinkage (down +)" });
  const attTrimF = schemaField(schema, "attitude.trim_deg", { id: "gz-att-trim", label: "Trim (bow up +)" });
  // The contract has no default attitude (both values required): the view starts from rest.
  inp(sinkF).value = "0";
  inp(attTrimF).value = "0";
  const waveFields = [lamF, hwF, crestF];
  const attFields = [sinkF, attTrimF];
  // With a captive-test database (GET /hulls/{id} .captive) the attitude can instead be solved
  // from it at a speed: the curves at rest, at the running trim alone and with the dynamic lift.
  const captive = hull.captive && typeof hull.captive === "object" ? hull.captive : null;
  const attName = `gz-att-${Math.random().toString(36).slice(2, 7)}`;
  const attGiven = h("input", { type: "radio", name: attName, value: "given", id: "gz-att-given", checked: true });
  const attCaptive = h("input", { type: "radio", name: attName, value: "captive", id: "gz-att-captive" });
  const fns = captive && Array.isArray(captive.froude_numbers) ? captive.froude_numbers.filter(isNum) : [];
  const Lwl = hull.hydrostatics && isNum(hull.hydrostatics.lwl_m) ? hull.hydrostatics.lwl_m : L;
  const speedF = captive ? schemaField(schema, "attitude.speed_mps", {
    id: "gz-att-speed", label: "Speed V",
    hint: `Sinkage and trim solved from the captive database${fns.length && isNum(Lwl) ? ` (measured Fn ${fmt(Math.min(...fns), { sig: 3 })}–${fmt(Math.max(...fns), { sig: 3 })} = ${fmt(fnToMps(Math.min(...fns), Lwl), { sig: 3 })}–${fmt(fnToMps(Math.max(...fns), Lwl), { sig: 3 })} m/s)` : ""}.`,
  }) : null;
  if (speedF && fns.length && isNum(Lwl)) inp(speedF).value = inputValue(Number(fnToMps((Math.min(...fns) + Math.max(...fns)) / 2, Lwl).toPrecision(3)));
  const givenRow = h("div", { class: "row collapsible" }, sinkF, attTrimF);
  const captiveRow = speedF ? h("div", { class: "row collapsible", id: "gz-att-captive-row" }, speedF) : null;
  const attBox = h("fieldset", { class: "sub-fieldset", "data-field": "params.attitude" },
    h("legend", {}, h("label", {}, attOn, captive ? " Running attitude" : " Running attitude (prescribed)")),
    captive ? h("div", { class: "seg collapsible", role: "radiogroup", "aria-label": "Running attitude given by", id: "gz-att-source" },
      h("label", {}, attGiven, " prescribed"), h("label", {}, attCaptive, " from the captive database at speed V")) : null,
    givenRow, captiveRow);
  const fromCaptive = () => !!captive && attCaptive.checked;

  // IS Code 2008 2.3 (severe wind and rolling): the windage A and lever Z, the bilge keels.
  // Off by default; when on, params.weather is sent (else nothing, and the 2.3 row is not evaluated).
  const wxOn = h("input", { type: "checkbox", id: "gz-wx-on", name: "weather_on" });
  const freeboard = isNum(p.D) && isNum(T) && p.D > T ? p.D - T : null;
  const wxAreaF = schemaField(schema, "weather.windage_area_m2", {
    id: "gz-wx-area", label: "Windage area A",
    placeholder: isNum(L) && isNum(freeboard) ? `e.g. ${fmt(L * freeboard, { sig: 3 })}` : undefined,
  });
  const wxLeverF = schemaField(schema, "weather.windage_lever_m", {
    id: "gz-wx-lever", label: "Windage lever Z",
    placeholder: isNum(p.D) ? `e.g. ${fmt(p.D / 2, { sig: 3 })}` : undefined,
  });
  const wxKeelF = schemaField(schema, "weather.bilge_keel_area_m2", { id: "gz-wx-keel", label: "Bilge-keel area Aₖ" });
  const wxSharpF = schemaField(schema, "weather.sharp_bilge", { id: "gz-wx-sharp", label: "Sharp bilge (k = 0.7)" });
  const wxFields = [wxAreaF, wxLeverF, wxKeelF, wxSharpF];
  const wxBox = h("fieldset", { class: "sub-fieldset", id: "gz-weather", "data-field": "params.weather" },
    h("legend", {}, h("label", {}, wxOn, " Weather criterion (IS Code 2.3)")),
    h("div", { class: "row collapsible" }, wxAreaF, wxLeverF),
    h("div", { class: "hint collapsible" }, "A: lateral area above the waterline. Z: from the centre of A to the centre of the underwater lateral area (about half the draught)."),
    h("div", { class: "row collapsible" }, wxKeelF, wxSharpF));

  const submitBtn = h("button", { type: "submit", class: "btn primary", id: "gz-submit" }, "Compute GZ");
  const compareBtn = h("button", {
    type: "button", class: "btn", id: "gz-compare",
    title: isNum(L) ? `Wave λ = L = ${fmt(L)} m, H = λ/20 = ${fmt(L / 20)} m, crest amidships` : "Needs the hull length",
    disabled: !isNum(L),
  }, "Compare calm / crest / trough");

  const el = h("form", { id: "gz-form", class: "form compact", novalidate: true },
    card.el,
    h("div", { class: "row" }, trimF),
    heelGroup,
    waveBox,
    attBox,
    wxBox,
    h("div", { class: "form-error", role: "alert", hidden: true }),
    h("div", { class: "actions" }, submitBtn, compareBtn));

  const syncBoxes = () => {
    waveBox.classList.toggle("off", !waveOn.checked);
    attBox.classList.toggle("off", !attOn.checked);
    wxBox.classList.toggle("off", !wxOn.checked);
    waveBox.querySelectorAll(".collapsible input").forEach((i) => (i.disabled = !waveOn.checked));
    attBox.querySelectorAll(".collapsible input").forEach((i) => (i.disabled = !attOn.checked));
    wxBox.querySelectorAll(".collapsible input").forEach((i) => (i.disabled = !wxOn.checked));
    givenRow.hidden = fromCaptive();
    if (captiveRow) captiveRow.hidden = !fromCaptive();
  };
  [attGiven, attCaptive].forEach((r) => r.addEventListener("change", syncBoxes));
  const defaultWave = () => {
    if (!isNum(L)) return;
    if (!inp(lamF).value) inp(lamF).value = inputValue(L);
    if (!inp(hwF).value) inp(hwF).value = inputValue(Number(inp(lamF).value || L) / 20);
    if (!inp(crestF).value && isNum(xMid)) inp(crestF).value = inputValue(xMid);
  };
  // The API takes a wave or a running attitude, not both: ticking one clears the other.
  waveOn.addEventListener("change", () => {
    if (waveOn.checked) {
      defaultWave();
      attOn.checked = false;
    }
    syncBoxes();
  });
  attOn.addEventListener("change", () => {
    if (attOn.checked) waveOn.checked = false;
    syncBoxes();
  });
  wxOn.addEventListener("change", syncBoxes);
  syncBoxes();

  const submitBusy = busyOf(submitBtn);
  const api_ = {
    el,
    onSubmit: null,
    busy(b) {
      submitBusy(b);
      compareBtn.disabled = b || !isNum(L);
    },
    // Locations inside params the form has no input for go to the nearest group.
    resolver(fieldName) {
      const f = String(fieldName || "");
      const short = f.replace(/^params\./, "");
      const bare = ["KG_m", "LCG_m", "draft_m", "displacement_kg", "free_surface_m"].includes(short); // the API's older short form
      const loadingField = card.resolve(`params.${short}`) || (bare ? card.resolve(`params.loading.${short}`) : null);
      if (loadingField) return loadingField;
      if (/^(params\.)?heels?_deg/.test(f)) return heelGroup;
      if (/^(params\.)?hull_id/.test(f)) return null;
      return null;
    },
    fill(params) {
      card.fill(params.loading || {}, params.water || (params.loading || {}).water);
      fillSchemaFields(params, [trimF]);
      const heels = params.heels_deg;
      if (Array.isArray(heels) && heels.length > 1) {
        inp(fromF).value = inputValue(heels[0]);
        inp(toF).value = inputValue(heels[heels.length - 1]);
        inp(stepF).value = inputValue(heels[1] - heels[0]);
      }
      waveOn.checked = !!params.wave;
      if (params.wave) fillSchemaFields(params, waveFields);
      attOn.checked = !!params.attitude;
      const solved = !!(params.attitude && params.attitude.from === "captive");
      attCaptive.checked = solved && !!speedF;
      attGiven.checked = !attCaptive.checked;
      if (params.attitude) fillSchemaFields(params, solved ? (speedF ? [speedF] : []) : attFields);
      wxOn.checked = !!params.weather;
      if (params.weather) fillSchemaFields(params, wxFields);
      syncBoxes();
    },
  };

  function collect() {
    clearErrors(el);
    const bad = (f, msg) => {
      showErrors(el, { field: f.dataset.field.split("|")[0], detail: msg });
      return null;
    };
    const ld = card.read();
    if (!ld) return null;
    const { loading } = ld;

    const a = numVal(inp(fromF));
    const b = numVal(inp(toF));
    const s = numVal(inp(stepF));
    if (![a, b, s].every(isNum)) return bad(heelGroup, "Heel range: from, to and step must be numbers");
    if (!(s > 0)) return bad(heelGroup, "Heel step must be greater than 0°");
    if (b < a) return bad(heelGroup, "Heel range: ‘to’ must not be less than ‘from’");
    const n = Math.floor((b - a) / s + 1e-9) + 1;
    if (n > 721) return bad(heelGroup, `Heel range gives ${n} angles; use at most 721 (a larger step)`);
    const heels = Array.from({ length: n }, (_, i) => Number((a + i * s).toFixed(6)));
    if (heels[heels.length - 1] < b - 1e-9) heels.push(b);

    const params = { hull_id: hull.id, loading, water: ld.water, heels_deg: heels };
    // The free surface again (the loading card read it): checked against the contract's bound.
    const fields = [fsF, trimF, ...(waveOn.checked ? waveFields : []), ...(attOn.checked ? (fromCaptive() ? [speedF] : attFields) : []),
      ...(wxOn.checked ? wxFields : [])];
    if (!readSchemaFields(params, fields)) return null;
    if (attOn.checked && fromCaptive()) params.attitude = { from: "captive", speed_mps: params.attitude.speed_mps };
    return { kind: "gz", params };
  }

  el.addEventListener("submit", (ev) => {
    ev.preventDefault();
    const body = collect();
    if (body && api_.onSubmit) api_.onSubmit(body);
  });
  compareBtn.addEventListener("click", () => {
    if (!isNum(L)) return;
    waveOn.checked = true;
    attOn.checked = false;
    inp(lamF).value = inputValue(L);
    inp(hwF).value = inputValue(L / 20);
    inp(crestF).value = inputValue(xMid);
    syncBoxes();
    const body = collect();
    if (body && api_.onSubmit) api_.onSubmit(body);
  });
  return api_;
}

// ---------- result ----------

function arr(v) {
  return Array.isArray(v) ? v : [];
}

export function renderResult(res, jobId, job) {
  const nodes = [];
  const plots = [];
  const readies = [];
  const heel = arr(res.heel_deg);
  const gzv = arr(res.gz_m);
  const eq = res.equilibrium || {};
  const der = res.derived || {};
  const crit = arr(res.criteria);
  const summ = res.criteria_summary || {};

  // Verdict banner
  const verdict = summ.verdict ?? (crit.length ? (crit.some((c) => c.passed === false) ? "fail" : crit.every((c) => c.passed === true) ? "pass" : "incomplete") : null);
  if (verdict !== null && verdict !== undefined) {
    const v = String(verdict).toLowerCase();
    const cls = /pass|ok|comply|complies/.test(v) && !/not|fail/.test(v) ? "pass" : /fail|not/.test(v) ? "fail" : "na";
    const counts = ["n_pass", "n_fail", "n_not_evaluable", "n_passed", "n_failed", "n_not_evaluated"]
      .filter((k) => isNum(summ[k])).map((k) => `${summ[k]} ${{ n_pass: "passed", n_fail: "failed", n_not_evaluable: "not evaluable" }[k] || k.replace(/^n_/, "").replace(/_/g, " ")}`);
    nodes.push(h("section", { class: `card verdict ${cls}`, id: "gz-verdict" },
      h("strong", {}, cls === "pass" ? "✔ Criteria met" : cls === "fail" ? "✘ Criteria not met" : "◌ Criteria incomplete"),
      h("span", {}, ` verdict: ${verdict}`), counts.length ? h("span", { class: "muted" }, ` · ${counts.join(", ")}`) : null,
      summ.code || summ.standard ? h("span", { class: "muted" }, ` · ${summ.code || summ.standard}`) : null));
  }

  // GZ plot
  const csvLink = h("a", { class: "btn small ghost", href: api.jobCsvUrl(jobId), download: `gz_${jobId}.csv`, id: "gz-result-csv", title: "Full result table from the API (GET /jobs/{id}/result.csv)" }, "⤓ result.csv");
  const jsonLink = h("a", { class: "btn small ghost", href: api.jobJsonUrl(jobId), download: `gz_${jobId}.json`, title: "The result as JSON (GET /jobs/{id}/result.json)" }, "⤓ JSON");
  const gzCard = plotCard({
    id: "gz-plot", title: "Righting lever GZ", height: 420,
    subtitle: subtitleFor(job && job.params, eq),
    extraButtons: [jsonLink, csvLink],
  });
  nodes.push(gzCard.card);
  if (heel.length && gzv.length) {
    readies.push(drawGz(gzCard, res));
    plots.push(gzCard.plotEl);
  } else {
    gzCard.plotEl.append(h("p", { class: "empty" }, "The result holds no GZ curve."));
  }

  // The attitude solved from the captive database, and what each curve holds.
  if (res.attitude && typeof res.attitude === "object") nodes.push(captiveAttitudeCard(res.attitude));

  // Warnings
  const warns = arr(res.warnings);
  if (warns.length) {
    nodes.push(warningItemsCard("gz-warnings", warns.map((w) => h("li", {}, typeof w === "string" ? w : (w.message || w.detail || JSON.stringify(w)))), { shown: Infinity }));
  }

  // Criteria
  nodes.push(h("section", { class: "card", id: "criteria-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Stability criteria"),
      h("div", { class: "sub" }, [res.criteria_basis ? `Assessed on the ${res.criteria_basis}. ` : "",
        "A positive margin passes: margin = attained − required for a minimum (≥), required − attained for a maximum (≤); green passes, red fails, grey not evaluated."].join("")))),
    crit.length ? criteriaTable(crit) : h("p", { class: "muted" }, "No criteria were evaluated for this condition.")));

  // IS Code 2.3 weather criterion (only with params.weather)
  if (res.weather && typeof res.weather === "object") {
    const wx = weatherCard(res.weather);
    nodes.push(wx.card);
    if (wx.ready) {
      readies.push(wx.ready);
      plots.push(wx.plotEl);
    }
  }

  // Derived + equilibrium side by side
  const mainDerived = Object.fromEntries(DERIVED_ORDER.filter((k) => k in der).map((k) => [k, der[k]]));
  const moreDerived = Object.fromEntries(Object.entries(der).filter(([k, v]) => !(k in mainDerived) && (v === null || typeof v !== "object")));
  const nMore = Object.keys(moreDerived).length;
  nodes.push(h("div", { class: "grid two" },
    h("section", { class: "card", id: "derived-card" },
      h("h3", {}, res.overlay ? "Derived from the calm-water curve" : "Derived from the curve"),
      kvTable(mainDerived, { order: DERIVED_ORDER, id: "derived-table", showKeys: false }),
      nMore ? h("details", { class: "more" }, h("summary", {}, `All derived values (${nMore} more)`), kvTable(moreDerived, { showKeys: false })) : null),
    h("section", { class: "card", id: "equilibrium-card" }, h("h3", {}, "Upright equilibrium"), kvTable(eq, { order: EQ_ORDER, id: "equilibrium-table", showKeys: false }))));

  // Attitude vs heel (free trim: sinkage and trim change with heel)
  const trims = arr(res.trim_deg);
  const drafts = arr(res.draft_m);
  const kn = arr(res.kn_m);
  if (heel.length && (trims.some(isNum) || drafts.some(isNum) || kn.some(isNum))) {
    const cond = res.overlay ? (job && job.params && job.params.wave ? "wave crest at x₀" : job && job.params && job.params.attitude ? "running attitude" : "requested condition") : null;
    const attCard = plotCard({
      id: "gz-attitude-plot", title: "KN, draft and trim vs heel", height: 300,
      subtitle: `Free-floating attitude at each heel${cond ? ` — ${cond} (the curve drawn first above)` : ""}; draft at the reference station`,
    });
    nodes.push(attCard.card);
    readies.push(drawAttitude(attCard, heel, kn, drafts, trims));
    plots.push(attCard.plotEl);
  }

  return { nodes, plots, ready: Promise.all(readies) };
}

/** GZ at speed: the speed, Froude number, sinkage, trim and forces of the balance, and the curves' meaning. */
function captiveAttitudeCard(att) {
  const row = (key, label, v, unit) => h("tr", { "data-key": key }, h("th", { scope: "row" }, label), h("td", { class: "num" }, v), h("td", { class: "unit" }, unit));
  const curves = att.curves && typeof att.curves === "object" ? att.curves : {};
  const names = { calm: "Calm water", running_attitude: "Running trim alone", dynamic_lift: "Running sinkage and trim, with dynamic lift" };
  return h("section", { class: "card", id: "gz-captive-attitude" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Running attitude from the captive database"),
      h("div", { class: "sub" }, "Solved at the speed asked; the curves above compare the hull at rest with it running."))),
    h("table", { class: "kv" }, h("tbody", {},
      row("speed_mps", "Speed V", fmt(att.speed_mps), "m/s"),
      row("froude_number", "Froude number Fn", fmt(att.froude_number, { sig: 3 }), "–"),
      row("sinkage_m", "Sinkage of G (down +)", fmt(att.sinkage_m), "m"),
      row("trim_deg", "Trim (bow up +)", fmt(att.trim_deg, { sig: 3 }), "deg"),
      row("lift_N", "Dynamic lift Fz", fmt(att.lift_N), "N"),
      row("moment_Nm", "Pitch moment My", fmt(att.moment_Nm), "N m"),
      row("resistance_N", "Resistance", fmt(att.resistance_N), "N"),
      row("inside", "Among the measured cells", att.inside === false ? "no: extrapolated" : att.inside === true ? "yes" : DASH, ""))),
    h("ul", { class: "warnings" }, Object.entries(curves).map(([k, text]) => h("li", {}, h("strong", {}, names[k] || k), `: ${text}`))));
}

function subtitleFor(params, eq) {
  if (!params) return isNum(eq.draft_m) ? `T = ${fmt(eq.draft_m)} m` : "";
  const ld = params.loading || {};
  const bits = [];
  if (isNum(ld.draft_m)) bits.push(`T = ${fmt(ld.draft_m)} m`);
  if (isNum(ld.displacement_kg)) bits.push(ld.displacement_kg >= 1e4 ? `Δ = ${fmt(ld.displacement_kg / 1000)} t` : `Δ = ${fmt(ld.displacement_kg)} kg`);
  if (isNum(ld.KG_m)) bits.push(`KG = ${fmt(ld.KG_m)} m`);
  if (params.water) bits.push(`${params.water} water`);
  if (params.trim) bits.push(`${params.trim} trim`);
  if (params.wave) bits.push(`wave λ = ${fmt(params.wave.length_m)} m, H = ${fmt(params.wave.height_m)} m, crest at x = ${fmt(params.wave.crest_x_m)} m`);
  if (params.attitude && params.attitude.from === "captive") bits.push(`attitude from the captive database at V = ${fmt(params.attitude.speed_mps)} m/s`);
  else if (params.attitude) bits.push(`sinkage ${fmt(params.attitude.sinkage_m)} m, trim ${fmt(params.attitude.trim_deg)}°`);
  return bits.join(" · ");
}

function drawGz(card, res) {
  const heel = arr(res.heel_deg);
  const gz = arr(res.gz_m);
  const eq = res.equilibrium || {};
  const der = res.derived || {};
  const ov = res.overlay && typeof res.overlay === "object" ? res.overlay : null;
  const hover = (name) => `${name}<br>φ = %{x:.1f}°<br>GZ = %{y:.4f} m<extra></extra>`;
  const STYLES = {
    calm: [COLORS.calm, "solid", "Calm water"],
    crest: [COLORS.crest, "dash", "Wave crest at x₀"],
    trough: [COLORS.trough, "dot", "Wave trough at x₀"],
    running: [COLORS.accent, "dashdot", "Running attitude"],
    running_attitude: [COLORS.aft, "dash", "Running trim alone"],
    dynamic_lift: [COLORS.accent, "dot", "Running sinkage and trim, with dynamic lift"],
  };
  // The primary curve (data[0]) is the requested condition; with an overlay it is one of the
  // overlaid curves (crest in a wave, running with an attitude), which is then not drawn twice.
  const same = (a, b) => Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((v, i) => v === b[i]);
  let primaryName = null;
  if (ov) {
    for (const [k, o] of Object.entries(ov)) if (o && same(o.gz_m, gz) && k !== "calm") primaryName = k;
    if (!primaryName && ov.calm && same(ov.calm.gz_m, gz)) primaryName = "calm";
  }
  const [pc, pd, pn] = primaryName ? STYLES[primaryName] || [COLORS.main, "solid", primaryName] : [COLORS.main, "solid", "GZ"];
  const traces = [{
    x: heel, y: gz, type: "scatter", mode: "lines", name: pn,
    line: { color: pc, width: 2.6, dash: pd }, hovertemplate: hover(pn),
  }];
  if (ov) {
    for (const [k, o] of Object.entries(ov)) {
      if (!o || !Array.isArray(o.gz_m) || k === primaryName) continue;
      const [color, dash, name] = STYLES[k] || [COLORS.muted, "dashdot", k];
      traces.push({ x: o.heel_deg || heel, y: o.gz_m, type: "scatter", mode: "lines", name, line: { color, width: 2, dash }, hovertemplate: hover(name) });
    }
  }
  const markSuffix = ov ? " (calm)" : "";
  const shapes = [];
  const annotations = [];
  const GM = isNum(eq.GM_m) ? eq.GM_m : isNum(der.gm_initial_slope_m) ? der.gm_initial_slope_m : null;
  const heelMax = Math.max(...heel.filter(isNum));
  if (isNum(GM) && heelMax > 0) {
    // Initial slope as drawn on stability booklets: the line from the origin through (1 rad, GM).
    traces.push({
      x: [0, RAD], y: [0, GM], type: "scatter", mode: "lines", name: `GM slope (GM = ${fmt(GM)} m)`,
      line: { color: COLORS.muted, width: 1.2, dash: "dot" }, hoverinfo: "skip", csv: false,
    });
    if (RAD <= heelMax) {
      shapes.push({ type: "line", x0: RAD, x1: RAD, y0: 0, y1: GM, line: { color: COLORS.muted, width: 1.2, dash: "dot" } });
      annotations.push({ x: RAD, y: GM, text: `GM ${fmt(GM, { sig: 3 })} m at 57.3°`, showarrow: false, xanchor: "left", yanchor: "bottom", xshift: 4, font: { size: 11, color: COLORS.muted } });
    }
  }
  if (isNum(der.gz_max_m) && isNum(der.angle_gz_max_deg)) {
    traces.push({
      x: [der.angle_gz_max_deg], y: [der.gz_max_m], type: "scatter", mode: "markers", name: "GZmax",
      marker: { symbol: "diamond", size: 10, color: COLORS.main, line: { color: "#fff", width: 1 } },
      hovertemplate: `GZmax${markSuffix} ${fmt(der.gz_max_m)} m at ${fmt(der.angle_gz_max_deg, { sig: 3 })}°<extra></extra>`, csv: false, showlegend: false,
    });
    annotations.push({ x: der.angle_gz_max_deg, y: der.gz_max_m, text: `GZmax${markSuffix} ${fmt(der.gz_max_m, { sig: 3 })} m at ${fmt(der.angle_gz_max_deg, { sig: 3 })}°`, ay: -26, ax: 0, arrowhead: 0, arrowcolor: COLORS.main, font: { size: 11, color: COLORS.main } });
  }
  if (isNum(der.angle_vanishing_deg)) {
    traces.push({
      x: [der.angle_vanishing_deg], y: [0], type: "scatter", mode: "markers", name: "Vanishing angle",
      marker: { symbol: "x", size: 10, color: COLORS.crest }, showlegend: false, csv: false,
      hovertemplate: `Angle of vanishing stability ${fmt(der.angle_vanishing_deg, { sig: 3 })}°<extra></extra>`,
    });
    annotations.push({ x: der.angle_vanishing_deg, y: 0, text: `φv${markSuffix} ${fmt(der.angle_vanishing_deg, { sig: 3 })}°`, ay: 24, ax: 0, arrowhead: 0, arrowcolor: COLORS.crest, font: { size: 11, color: COLORS.crest } });
  }
  if (isNum(der.deck_edge_angle_deg) && der.deck_edge_angle_deg <= heelMax) {
    shapes.push({ type: "line", x0: der.deck_edge_angle_deg, x1: der.deck_edge_angle_deg, yref: "paper", y0: 0, y1: 1, line: { color: "#c7a76b", width: 1, dash: "dash" } });
    annotations.push({ x: der.deck_edge_angle_deg, yref: "paper", y: 0.0, text: "deck edge", showarrow: false, xanchor: "left", yanchor: "bottom", xshift: 3, font: { size: 10, color: "#8a6d2f" } });
  }
  const layout = baseLayout({
    margin: { l: 64, r: 24, t: 30, b: 52 },
    xaxis: { title: axisTitle("Heel angle φ [deg]"), range: [Math.min(0, ...heel.filter(isNum)), heelMax], dtick: heelMax > 60 ? 10 : 5 },
    yaxis: { title: axisTitle("Righting lever GZ [m]"), zeroline: true, zerolinewidth: 1.5, zerolinecolor: "#6b7785" },
    shapes,
    annotations,
  });
  card.setCsv(() => {
    const cols = traces.filter((t) => t.csv !== false && t.mode === "lines");
    const header = ["heel_deg", ...cols.map((t) => `gz_m ${t.name}`.replace(/[()]/g, "").trim())];
    const allSame = cols.every((t) => t.x.length === heel.length && t.x.every((v, i) => v === heel[i]));
    if (allSame) return { filename: "gz_curve.csv", text: toCsv(header, heel.map((x, i) => [x, ...cols.map((t) => t.y[i])])) };
    const rows = cols.flatMap((t) => t.x.map((x, i) => [t.name, x, t.y[i]]));
    return { filename: "gz_curve.csv", text: toCsv(["series", "heel_deg", "gz_m"], rows) };
  });
  return renderPlot(card.plotEl, traces, layout);
}

function drawAttitude(card, heel, kn, drafts, trims) {
  const traces = [];
  if (kn.some(isNum)) traces.push({ x: heel, y: kn, name: "KN [m]", type: "scatter", mode: "lines", line: { color: COLORS.main, width: 2 }, hovertemplate: "φ = %{x:.1f}°<br>KN = %{y:.4f} m<extra></extra>" });
  if (drafts.some(isNum)) traces.push({ x: heel, y: drafts, name: "Draft T [m]", type: "scatter", mode: "lines", line: { color: COLORS.water, width: 2, dash: "dash" }, hovertemplate: "φ = %{x:.1f}°<br>T = %{y:.4f} m<extra></extra>" });
  const tmax = Math.max(0, ...trims.filter(isNum).map(Math.abs));
  // Round-off trims (1e-15 deg) would otherwise get femto-degree ticks.
  const trimsShown = trims.map((v) => (isNum(v) ? Math.round(v * 1e6) / 1e6 : null));
  if (trims.some(isNum)) traces.push({ x: heel, y: trimsShown, name: "Trim [deg]", yaxis: "y2", type: "scatter", mode: "lines", line: { color: COLORS.aft, width: 2, dash: "dot" }, hovertemplate: "φ = %{x:.1f}°<br>trim = %{y:.3f}°<extra></extra>" });
  const layout = baseLayout({
    margin: { l: 64, r: 64, t: 30, b: 52 },
    xaxis: { title: axisTitle("Heel angle φ [deg]") },
    yaxis: { title: axisTitle("KN, draft [m]") },
    yaxis2: { title: axisTitle("Trim, bow up + [deg]"), overlaying: "y", side: "right", showgrid: false, zeroline: false, ...(tmax < 1e-3 ? { range: [-1, 1] } : {}) },
  });
  card.setCsv(() => ({
    filename: "gz_attitude.csv",
    text: toCsv(["heel_deg", "kn_m", "draft_m", "trim_deg"], heel.map((x, i) => [x, kn[i], drafts[i], trims[i]])),
  }));
  return renderPlot(card.plotEl, traces, layout);
}

/** The Required cell: "≥ v" for a minimum (sense at_least), "≤ v" for a maximum (at_most). */
function requiredText(c) {
  const v = fmt(c.required);
  if (v === DASH) return v;
  return `${c.sense === "at_most" ? "≤" : "≥"} ${v}`;
}

function criteriaTable(crit) {
  const rows = [];
  let code = undefined;
  for (const c of crit) {
    if (c.code !== code) {
      code = c.code;
      if (code) rows.push(h("tr", { class: "group" }, h("th", { colspan: "7", scope: "rowgroup" }, code)));
    }
    const cls = c.passed === true ? "pass" : c.passed === false ? "fail" : "na";
    const badge = c.passed === true ? "PASS" : c.passed === false ? "FAIL" : "n/a";
    const unit = c.unit ?? "";
    rows.push(h("tr", { class: cls, "data-criterion": c.id ?? "" },
      h("td", { class: "ref", title: c.source_note || null }, c.paragraph ? `§ ${c.paragraph}` : DASH),
      h("td", {}, h("div", {}, c.title || c.id || DASH), c.note ? h("div", { class: "note" }, c.note) : null),
      h("td", { class: "num" }, requiredText(c)),
      h("td", { class: "num" }, fmt(c.attained)),
      h("td", { class: "num" }, fmt(c.margin)),
      h("td", { class: "unit" }, unit),
      h("td", { class: "verdict-cell" }, h("span", { class: `badge ${cls}` }, badge))));
  }
  return h("table", { class: "data criteria", id: "criteria-table" },
    h("thead", {}, h("tr", {},
      h("th", {}, "Rule"), h("th", {}, "Criterion"),
      h("th", { class: "num" }, "Required"), h("th", { class: "num" }, "Attained"), h("th", { class: "num" }, "Margin"),
      h("th", {}, "Unit"), h("th", {}, "Result"))),
    h("tbody", {}, rows));
}


// ---------- IS Code 2.3: severe wind and rolling ----------

const SUB = /([A-Za-zφ])_([A-Za-z0-9]+)/g;

/** A fixed label with "l_w1"-style subscripts as nodes (l, <sub>w1</sub>) for h(). */
function subNodes(text) {
  const out = [];
  let last = 0;
  for (const m of text.matchAll(SUB)) {
    out.push(text.slice(last, m.index + 1), h("sub", {}, m[2]));
    last = m.index + m[0].length;
  }
  out.push(text.slice(last));
  return out;
}

/** The same label for Plotly (which reads <sub>); only the view's own fixed names go through it. */
const plotSub = (text) => text.replace(SUB, "$1<sub>$2</sub>");

/** y of the polyline (xs, ys) at x, by linear interpolation (null outside it). */
function interpAt(xs, ys, x) {
  if (!xs.length || x < xs[0] || x > xs[xs.length - 1]) return null;
  for (let i = 0; i < xs.length - 1; i++) {
    if (x <= xs[i + 1]) {
      const t = xs[i + 1] === xs[i] ? 0 : (x - xs[i]) / (xs[i + 1] - xs[i]);
      return ys[i] + t * (ys[i + 1] - ys[i]);
    }
  }
  return ys[ys.length - 1];
}

/** The closed polygon between the sampled GZ curve and the level `lever` from x0 to x1: along
 * the curve (interpolated at the ends, GZ at an intercept taken as the lever itself), then back
 * along the lever. null when the curve does not cover [x0, x1]. */
function bandPolygon(xs, ys, x0, x1, lever, { atLever0 = false, atLever1 = false } = {}) {
  if (!(x1 > x0)) return null;
  const y0 = atLever0 ? lever : interpAt(xs, ys, x0);
  const y1 = atLever1 ? lever : interpAt(xs, ys, x1);
  if (!isNum(y0) || !isNum(y1)) return null;
  const px = [x0];
  const py = [y0];
  xs.forEach((x, i) => {
    if (x > x0 && x < x1) {
      px.push(x);
      py.push(ys[i]);
    }
  });
  px.push(x1, x1, x0, x0);
  py.push(y1, lever, lever, y0);
  return { x: px, y: py };
}

/** Where to write a band's letter: at the band's height-weighted mean heel, half-way between the
 * curve and the lever there (the polygon of bandPolygon: curve points, then x1, x1, x0, x0). */
function labelSpot(poly) {
  const n = poly.x.length - 3; // the curve part: points 0 .. n-1
  const lever = poly.y[n];
  let sw = 0;
  let sx = 0;
  for (let i = 0; i < n; i++) {
    const w = Math.abs(poly.y[i] - lever);
    sw += w;
    sx += w * poly.x[i];
  }
  const x = sw > 0 ? sx / sw : (poly.x[0] + poly.x[n - 1]) / 2;
  const y = interpAt(poly.x.slice(0, n), poly.y.slice(0, n), x);
  return { x, y: isNum(y) ? (lever + y) / 2 : lever };
}

const WX_ROWS = [
  // [key, label, unit, sig]
  ["lw1_m", "l_w1 steady wind lever = P A Z / (g Δ)", "m", 4],
  ["lw2_m", "l_w2 gust lever = 1.5 l_w1", "m", 4],
  ["phi0_deg", "φ_0 heel under the steady wind", "deg", 3],
  ["phi0_limit_deg", "φ_0 limit: min(16°, 0.8 × deck-edge angle)", "deg", 3],
  ["phi1_deg", "φ_1 roll amplitude to windward", "deg", 3],
  ["phi_r_deg", "φ_r = φ_0 − φ_1 (to windward)", "deg", 3],
  ["phi_e_deg", "φ_e first intercept of GZ with l_w2", "deg", 3],
  ["phi_c_deg", "φ_c second intercept of GZ with l_w2", "deg", 3],
  ["phi2_deg", "φ_2 = min(50°, φ_f, φ_c)", "deg", 3],
  ["area_a_m_rad", "Area a (φ_r to φ_e, below l_w2)", "m·rad", 4],
  ["area_b_m_rad", "Area b (φ_e to φ_2, above l_w2)", "m·rad", 4],
  ["roll_period_s", "T roll period = 2 C B / √GM", "s", 4],
  ["C", "C = 0.373 + 0.023 B/d − 0.043 L/100", "–", 4],
  ["s", "s wave steepness (from T)", "–", 4],
  ["r", "r = 0.73 + 0.6 OG/d", "–", 4],
  ["OG_m", "OG = KG − d", "m", 4],
  ["X1", "X_1 (from B/d)", "–", 3],
  ["X2", "X_2 (from C_B)", "–", 3],
  ["k", "k (bilge keels)", "–", 3],
  ["keel_ratio", "Keel ratio 100 A_k / (L B)", "–", 3],
  ["B_over_d", "B/d", "–", 4],
];
const WX_SHIP = [
  ["windage_area_m2", "A windage area", "m²"],
  ["windage_lever_m", "Z windage lever", "m"],
  ["displacement_kg", "Δ displacement", "kg"],
  ["waterline_length_m", "L waterline length", "m"],
  ["breadth_m", "B breadth", "m"],
  ["draft_m", "d draught", "m"],
  ["KG_m", "KG", "m"],
  ["gm_m", "GM", "m"],
  ["block_coefficient", "C_B block coefficient", "–"],
  ["deck_edge_angle_deg", "Deck-edge angle", "deg"],
  ["flooding_angle_deg", "φ_f flooding angle", "deg"],
];

function wxTable(w, rows, id) {
  return h("table", { class: "kv", id },
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Quantity"), h("th", { scope: "col", class: "num" }, "Value"), h("th", { scope: "col" }, "Unit"))),
    h("tbody", {}, rows.map(([k, label, unit, sig]) => {
      const v = w[k];
      const cell = h("td", { class: "num" }, fmt(v, { sig: sig || 4 }));
      if (k.endsWith("_kg") && isNum(v) && Math.abs(v) >= 1e4) cell.append(h("span", { class: "alt" }, ` (${fmt(v / 1000)} t)`));
      return h("tr", { "data-key": k }, h("th", { scope: "row" }, subNodes(label)), cell, h("td", { class: "unit" }, unit));
    })));
}

/** The weather criterion's card: the Code's figure, its values, the particulars used, its warnings. */
function weatherCard(w) {
  const heel = arr(w.heel_deg);
  const gz = arr(w.gz_m);
  const verdict = w.passed === true ? "pass" : w.passed === false ? "fail" : "na";
  const badge = h("span", { class: `badge ${verdict}`, id: "gz-weather-verdict" }, verdict === "pass" ? "PASS" : verdict === "fail" ? "FAIL" : "n/a");
  const pc = plotCard({
    id: "gz-weather-plot", title: "Severe wind and rolling (IS Code 2.3)", height: 440,
    subtitle: subNodes("The steady wind l_w1 heels the ship to φ_0; it rolls φ_1 to windward, to φ_r = φ_0 − φ_1; the gust l_w2 then acts. "
      + "Passes when φ_0 ≤ its limit and area b ≥ area a (calm-water GZ, extended to windward)."),
    extraButtons: [badge],
  });
  pc.card.id = "gz-weather-card";
  pc.card.classList.add("weather-card");
  const notes = [];
  let ready = null;
  if (heel.length > 1 && gz.length === heel.length) {
    const drawn = drawWeather(pc, w, heel, gz);
    ready = drawn.ready;
    notes.push(...drawn.notes);
  } else {
    pc.plotEl.append(h("p", { class: "empty" }, "The result holds no weather curve."));
  }
  if (notes.length) pc.card.append(h("ul", { class: "warnings", id: "gz-weather-notes" }, notes.map((n) => h("li", {}, subNodes(n)))));
  const warns = arr(w.warnings);
  pc.card.append(h("div", { class: "grid two" },
    h("div", {}, h("h4", {}, "Weather criterion values"), wxTable(w, WX_ROWS, "gz-weather-table")),
    h("div", {},
      h("h4", {}, "Ship particulars used"), wxTable(w, WX_SHIP, "gz-weather-ship"),
      warns.length ? h("div", { id: "gz-weather-warnings" }, h("h4", {}, `Warnings (${warns.length})`),
        h("ul", { class: "warnings" }, warns.map((x) => h("li", {}, typeof x === "string" ? x : (x.message || x.detail || JSON.stringify(x)))))) : null)));
  return { card: pc.card, plotEl: pc.plotEl, ready };
}

function drawWeather(card, w, heel, gz) {
  const notes = [];
  const xMin = Math.min(...heel);
  const xMax = Math.max(...heel);
  const { lw1_m: lw1, lw2_m: lw2, phi0_deg: phi0, phi_r_deg: phiR, phi_e_deg: phiE, phi2_deg: phi2 } = w;
  const traces = [{
    x: heel, y: gz, type: "scatter", mode: "lines", name: "GZ (calm water)", legendrank: 1,
    line: { color: COLORS.main, width: 2.6 }, hovertemplate: "GZ<br>φ = %{x:.1f}°<br>GZ = %{y:.4f} m<extra></extra>",
  }];
  const level = (v, name, color, dash) => traces.push({
    x: [xMin, xMax], y: [v, v], type: "scatter", mode: "lines", name: `${plotSub(name)} = ${fmt(v, { sig: 3 })} m`, legendrank: traces.length + 1,
    line: { color, width: 1.6, dash }, hovertemplate: `${plotSub(name)} = ${fmt(v)} m<extra></extra>`, csv: false,
  });
  if (isNum(lw1)) level(lw1, "l_w1", COLORS.aft, "dash");
  if (isNum(lw2)) level(lw2, "l_w2", COLORS.crest, "solid");
  // Areas a and b, between the sampled curve and l_w2 (shading only: the areas are the API's),
  // drawn under the curve and the levers (first in the data), listed after them in the legend.
  const shading = [];
  const shade = (poly, name, fill) => shading.push({
    x: poly.x, y: poly.y, type: "scatter", mode: "lines", fill: "toself", fillcolor: fill, name, legendrank: 10 + shading.length,
    line: { width: 0 }, hoverinfo: "skip", csv: false,
  });
  const areas = [];
  if (!isNum(lw2)) notes.push("No gust lever l_w2: areas a and b are not drawn.");
  else if (!isNum(phi0)) notes.push("GZ never reaches the steady wind lever l_w1 (no φ_0): φ_r, and so areas a and b, are not defined.");
  else if (!isNum(phiE)) notes.push("GZ never reaches the gust lever l_w2 (no φ_e): areas a and b are not defined.");
  else {
    const a = isNum(phiR) ? bandPolygon(heel, gz, phiR, phiE, lw2, { atLever1: true }) : null;
    if (a) {
      shade(a, `area a = ${fmt(w.area_a_m_rad, { sig: 3 })} m·rad`, "rgba(192,57,43,0.28)");
      areas.push({ text: "a", ...labelSpot(a), color: COLORS.crest });
    } else notes.push(isNum(phiR) ? `The curve does not cover φ_r = ${fmt(phiR, { sig: 3 })}° to φ_e: area a is not drawn.` : "No φ_r: area a is not drawn.");
    const b = isNum(phi2) ? bandPolygon(heel, gz, phiE, phi2, lw2, { atLever0: true, atLever1: isNum(w.phi_c_deg) && Math.abs(phi2 - w.phi_c_deg) < 1e-9 }) : null;
    if (b) {
      shade(b, `area b = ${fmt(w.area_b_m_rad, { sig: 3 })} m·rad`, "rgba(46,139,87,0.28)");
      areas.push({ text: "b", ...labelSpot(b), color: COLORS.trough });
    } else notes.push(isNum(phi2) ? (phi2 > phiE ? "The curve does not reach φ_2: area b is not drawn." : "φ_2 is not beyond φ_e: area b is zero.") : "No φ_2: area b is not drawn.");
  }
  // Vertical markers, their labels staggered at the top where they are close together.
  const marks = [
    [phiR, "φ_r", COLORS.crest, "dot"], [phi0, "φ_0", COLORS.aft, "dash"], [phiE, "φ_e", COLORS.muted, "dot"], [phi2, "φ_2", COLORS.trough, "dash"],
  ].filter(([x]) => isNum(x)).sort((p, q) => p[0] - q[0]);
  const shapes = [];
  const annotations = [];
  const lastAt = [];
  const near = (xMax - xMin) * 0.06;
  for (const [x, name, color, dash] of marks) {
    let lv = 0;
    while (lv < lastAt.length && x - lastAt[lv] < near) lv++;
    lastAt[lv] = x;
    shapes.push({ type: "line", x0: x, x1: x, yref: "paper", y0: 0, y1: 1, line: { color, width: 1.3, dash } });
    annotations.push({ x, yref: "paper", y: 1 - 0.065 * lv, text: `${plotSub(name)} ${fmt(x, { sig: 3 })}°`, showarrow: false, xanchor: "left", yanchor: "top", xshift: 3,
      font: { size: 11, color }, bgcolor: "rgba(255,255,255,0.8)" });
  }
  // Head room above the curve for the staggered marker labels.
  const ys = [...gz, 0, ...[lw1, lw2].filter(isNum)];
  const yLo = Math.min(...ys);
  const yHi = Math.max(...ys);
  const span = yHi - yLo || 1;
  const yRange = [yLo - 0.05 * span, yHi + (0.08 + 0.065 * lastAt.length) * span];
  for (const a of areas) annotations.push({ x: a.x, y: a.y, text: `<b>${a.text}</b>`, showarrow: false, font: { size: 15, color: a.color } });
  const layout = baseLayout({
    margin: { l: 64, r: 24, t: 30, b: 52 },
    xaxis: { title: axisTitle("Heel angle φ [deg] (negative: to windward)"), range: [xMin, xMax], dtick: 10, zeroline: true, zerolinecolor: "#6b7785" },
    yaxis: { title: axisTitle("Righting lever GZ, wind heeling levers l<sub>w</sub> [m]"), range: yRange, zeroline: true, zerolinewidth: 1.5, zerolinecolor: "#6b7785" },
    shapes,
    annotations,
  });
  card.setCsv(() => ({ filename: "gz_weather_curve.csv", text: toCsv(["heel_deg", "gz_m"], heel.map((x, i) => [x, gz[i]])) }));
  return { ready: renderPlot(card.plotEl, [...shading, ...traces], layout), notes };
}
