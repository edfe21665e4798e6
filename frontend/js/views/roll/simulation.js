// roll_simulation: the form, and the result (time series, capsize, the Mathieu operating point).

import { api } from "../../core/api.js";
import { h, fmt, selectField, numVal, inputValue, isNum } from "../../core/ui.js";
import { schemaField, readSchemaFields, fillSchemaFields } from "../../forms/schema.js";
import { plotCard, renderPlot, baseLayout, axisTitle, COLORS, toCsv } from "../../core/plots.js";
import { fnToMps, waveLength, wavePeriod, froudeTimeScale, KNOT } from "../../core/units.js";
import { arr, inp, r3, speedField, warningsCard, qtyTable, AXIS, knownOmegaPhi, WAVE_TYPES, summaryBox, badge, modelInfo, modelCard, readSpeedInto, rollAnalysis, fillNums } from "./common.js";

export function buildSimulation(shared) {
  const { geo } = shared;
  const L = geo.L;
  const tScale = isNum(L) && L > 0 ? froudeTimeScale(L, 275) : 1; // the defaults are set for seed 001's 275 m ship
  // Every field but the speed (kn/m·s toggle) and the sea's type (it shows one wave block or the
  // other) is built from the kind's params schema, the wave's through $defs/WaveSpec (units,
  // bounds, defaults, choices). The wave's heights, lengths and periods are nullable there but
  // required for their type (WaveSpec's own rule): "required" says so at the field.
  const schema = shared.schemas.roll_simulation;
  const modelF = schemaField(schema, "model", { id: "rl-sim-model", label: "Model", choices: { "1dof": "1-DOF roll (GZ on the wave)", "3dof": "3-DOF heave–roll–pitch" } });
  const speed = speedField({ id: "rl-sim-speed", fieldName: "params.speed_mps", mps: 0, L, unit: geo.model ? "mps" : "kn" });
  const headingF = schemaField(schema, "heading_deg", { id: "rl-sim-heading", label: "Wave heading β", hint: "180 head, 90 beam (from starboard), 0 following" });
  const waveTypeF = selectField({ label: "Sea", name: "wave_type", id: "rl-sim-wave-type", field: "params.wave.type|params.wave", options: WAVE_TYPES, value: "regular" });
  const hF = schemaField(schema, "wave.height_m", { id: "rl-sim-wave-h", label: "Wave height H", required: true });
  const lamF = schemaField(schema, "wave.length_m", { id: "rl-sim-wave-len", label: "Wave length λ", required: true });
  const waveHint = h("div", { class: "hint rl-wide", id: "rl-sim-wave-hint" });
  const hsF = schemaField(schema, "wave.Hs_m", { id: "rl-sim-hs", label: "Hs significant height", required: true });
  const tpF = schemaField(schema, "wave.Tp_s", { id: "rl-sim-tp", label: "Tp peak period", required: true });
  const gammaF = schemaField(schema, "wave.gamma", { id: "rl-sim-gamma", label: "γ peak enhancement" });
  const seedF = schemaField(schema, "wave.seed", { id: "rl-sim-seed", label: "Random seed", hint: "Same seed, same sea." });
  // The schema's wave heights, lengths and periods default to null: the view starts from a wave
  // scaled to the hull (seed 001's H = 0.0239 L on λ = L; Hs = 0.034 L with Tp of λ = L).
  if (isNum(L)) {
    inp(hF).value = inputValue(r3(0.0239 * L));
    inp(lamF).value = inputValue(r3(L));
    inp(hsF).value = inputValue(r3(0.034 * L));
    inp(tpF).value = inputValue(r3(wavePeriod(L)));
  }
  const regularBox = h("div", { class: "row three rl-wave-regular" }, hF, lamF, h("div", {}));
  const jonswapBox = h("div", { class: "row four rl-wave-jonswap", hidden: true }, hsF, tpF, gammaF, seedF);
  const durF = schemaField(schema, "duration_s", { id: "rl-sim-duration", label: "Duration" });
  const dtF = schemaField(schema, "dt_s", { id: "rl-sim-dt", label: "Time step dt", hint: "RK4; at most Tφ/10." });
  // The schema's 600 s and 0.1 s are the seed 001 ship's: the view Froude-scales them to the hull.
  inp(durF).value = inputValue(r3(600 * tScale));
  inp(dtF).value = inputValue(r3(0.1 * tScale));
  const phi0F = schemaField(schema, "initial_roll_deg", { id: "rl-sim-phi0", label: "Initial roll φ₀", hint: "Starboard down +; seeds the instability." });
  const radF = schemaField(schema, "radiation", { id: "rl-sim-radiation", label: "Radiation (3-DOF)", hint: null,
    choices: { constant: "constant coefficients", cummins: "Cummins (memory)" } });
  const topFields = [modelF, headingF, durF, dtF, phi0F];
  const waveFields = { regular: [hF, lamF], jonswap: [hsF, tpF, gammaF, seedF] };
  const stepsHint = h("div", { class: "hint rl-wide", id: "rl-sim-steps" });
  const presetBtn = h("button", { type: "button", class: "btn small", id: "rl-sim-preset-seed001", title: "Regular head seas of the ship's length, met at twice the roll frequency (seed 001 Figs. 13–18)" },
    "Seed 001: parametric roll, head seas λ = L");
  const presetNote = h("div", { class: "hint", id: "rl-sim-preset-note" });
  const submit = h("button", { type: "submit", class: "btn primary", id: "rl-sim-submit" }, "Run simulation");
  const form = h("form", { class: "form compact rl-form", id: "rl-sim-form", novalidate: true },
    h("div", { class: "rl-presets" }, presetBtn, presetNote),
    h("div", { class: "row four" }, modelF, speed.el, headingF, waveTypeF),
    regularBox, jonswapBox, waveHint,
    h("div", { class: "row four" }, durF, dtF, phi0F, radF),
    stepsHint,
    h("div", { class: "actions" }, submit),
    h("div", { class: "form-error", role: "alert", hidden: true }));

  let hintSeq = 0;
  const sync = () => {
    const t = inp(waveTypeF).value;
    regularBox.hidden = t !== "regular";
    jonswapBox.hidden = t !== "jonswap";
    radF.hidden = inp(modelF).value !== "3dof";
    const lam = numVal(inp(lamF));
    const H = numVal(inp(hF));
    const U = speed.mps();
    const beta = numVal(inp(headingF));
    if (t === "regular" && isNum(lam) && lam > 0) {
      const op = knownOmegaPhi(shared);
      const asked = ++hintSeq;  // the API answers; a later keystroke's answer wins
      api.regularWave({ wave_length_m: lam, speed_mps: isNum(U) && U >= 0 ? U : 0, heading_deg: isNum(beta) ? beta : 180,
        omega_phi_radps: op ? op.w : null }).then((e) => {
        if (asked !== hintSeq) return;
        const bits = [
          isNum(L) ? `λ/L = ${fmt(lam / L, { sig: 3 })}` : null,
          isNum(H) ? `H/λ = ${fmt(H / lam, { sig: 3 })}${H / lam > 1 / 7 ? " (steeper than 1/7: breaks)" : ""}` : null,
          `ω = ${fmt(e.omega_radps, { sig: 4 })} rad/s (T = ${fmt(e.period_s, { sig: 4 })} s)`,
          `ωe = ${fmt(e.omega_e_radps, { sig: 4 })} rad/s`,
          isNum(e.omega_e_over_omega_phi) ? `ωe/ωφ = ${fmt(e.omega_e_over_omega_phi, { sig: 3 })}` : null,
        ];
        waveHint.textContent = bits.filter(Boolean).join(" · ");
      }).catch(() => { if (asked === hintSeq) waveHint.textContent = ""; });
    } else if (t === "jonswap") {
      const Tp = numVal(inp(tpF));
      waveHint.textContent = isNum(Tp) && Tp > 0 ? `Peak wave length gTp²/2π = ${fmt(waveLength(2 * Math.PI / Tp), { sig: 4 })} m${isNum(L) ? ` = ${fmt(waveLength(2 * Math.PI / Tp) / L, { sig: 3 })} L` : ""}; the 1-DOF model uses Grim's effective wave of length L.` : "";
    } else {
      waveHint.textContent = "";
    }
    const d = numVal(inp(durF));
    const dt = numVal(inp(dtF));
    stepsHint.textContent = isNum(d) && isNum(dt) && dt > 0 ? `${fmt(Math.ceil(d / dt))} steps${d / dt > 400000 ? " — more than the 400,000 allowed" : ""}` : "";
  };
  [modelF, waveTypeF].forEach((f) => inp(f).addEventListener("change", sync));
  [hF, lamF, headingF, durF, dtF, tpF].forEach((f) => inp(f).addEventListener("input", sync));
  speed.input.addEventListener("input", sync);
  speed.sel.addEventListener("change", sync);

  presetBtn.addEventListener("click", async () => {
    if (!isNum(L)) return;
    inp(modelF).value = "1dof";
    inp(waveTypeF).value = "regular";
    inp(lamF).value = inputValue(r3(L));
    inp(hF).value = inputValue(r3(0.0239 * L)); // seed 001 Fig. 14: a = 3.28 m on the 275 m ship
    inp(headingF).value = "180";
    inp(durF).value = inputValue(r3(600 * tScale));
    inp(dtF).value = inputValue(r3(0.1 * tScale));
    inp(phi0F).value = "1";
    const op = knownOmegaPhi(shared);
    presetNote.textContent = "";
    let u = null;
    if (op) {
      try {
        u = (await api.regularWave({ wave_length_m: L, heading_deg: 180, omega_phi_radps: op.w, ratio: 2 })).speed_for_ratio_mps;
      } catch (e) {
        u = null;
      }
    }
    if (isNum(u)) {
      speed.set(u);
      presetNote.textContent = `Speed for ωe = 2ωφ with ${op.how}.`;
    } else {
      // Seed 001: 17 kn on the 275 m ship (Fn 0.168), where its roll builds up.
      speed.set(fnToMps(0.1684, L));
      presetNote.textContent = op
        ? `ωe = 2ωφ is not reachable in head seas on λ = L (${op.how}); the seed's Fn 0.168 is used.`
        : "Seed 001's Fn 0.168 (17 kn on the 275 m ship); run a roll decay first to set the speed for ωe = 2ωφ exactly.";
    }
    sync();
  });

  function collect(params) {
    const ok = readSpeedInto(speed, params);
    params.wave = { type: inp(waveTypeF).value };
    // only what is shown is read: the sea's own wave block, the radiation with the 3-DOF model
    const fields = [...topFields, ...(waveFields[params.wave.type] || []), ...(inp(modelF).value === "3dof" ? [radF] : [])];
    return readSchemaFields(params, fields) && ok;
  }

  function fill(p) {
    speed.set(isNum(p.speed_mps) ? p.speed_mps : 0);
    // what the job ran with: its value, else the schema's default
    fillSchemaFields(p, [...topFields, radF]);
    const w = p.wave || { type: "none" };
    inp(waveTypeF).value = w.type || "none";
    // A job leaves out the other sea's wave: those inputs keep their values.
    fillNums(w, [[hF, "height_m"], [lamF, "length_m"], [hsF, "Hs_m"], [tpF, "Tp_s"], [gammaF, "gamma"]], { keep: true });
    if (isNum(w.seed)) inp(seedF).value = String(w.seed); // an integer: not rounded like the others
    presetNote.textContent = "";
    sync();
  }

  const a = rollAnalysis({
    shared, prefix: "rl-sim", title: "Time-domain simulation", kind: "roll_simulation", usesDamping: true, form, submit, collect, fill, render: renderSimulation, sync,
    sub: "Nonlinear roll in calm water, a regular wave or an irregular sea: roll, pitch, heave and the wave at G against time, capsize, and the Mathieu operating point on a regular wave.",
    empty: ["No simulation yet", "Set the ship, the speed, the sea and the duration and press “Run simulation” — or start from the seed 001 preset (parametric roll in head seas on λ = L)."],
  });
  sync();
  shared.sim = a;
  return a;
}

function simSeries(res) {
  return {
    t: arr(res.time_s), roll: arr(res.roll_deg), pitch: arr(res.pitch_deg), heave: arr(res.heave_m), wave: arr(res.wave_m), rate: arr(res.roll_rate_degps),
  };
}

function renderSimulation(res, job, shared) {
  const p = (job && job.params) || {};
  const nodes = [];
  const plots = [];
  const s = simSeries(res);
  const info = modelInfo(res);
  const duration = isNum(p.duration_s) ? p.duration_s : isNum(info.duration_s) ? info.duration_s : s.t[s.t.length - 1];
  const sea = info.seaway || p.wave || {};
  // The 3-DOF result has no encounter block: the same numbers from its seaway and roll frequency.
  const enc = res.encounter || (sea.type === "regular" && isNum(sea.omega_e_radps) && isNum(info.omega_phi_radps)
    ? { omega_radps: sea.omega_radps, omega_e_radps: sea.omega_e_radps, omega_phi_radps: info.omega_phi_radps, ratio: Math.abs(sea.omega_e_radps) / info.omega_phi_radps,
      encounter_period_s: sea.omega_e_radps ? (2 * Math.PI) / Math.abs(sea.omega_e_radps) : null, derived: true }
    : null);
  const op = res.operating_point || null;
  const seaTxt = sea.type === "regular" ? `regular wave H ${fmt(sea.height_m)} m, λ ${fmt(sea.length_m)} m${isNum(shared.geo.L) ? ` (λ/L ${fmt(sea.length_m / shared.geo.L, { sig: 3 })})` : ""}`
    : sea.type === "jonswap" ? `JONSWAP Hs ${fmt(sea.Hs_m)} m, Tp ${fmt(sea.Tp_s)} s, γ ${fmt(sea.gamma ?? 3.3, { sig: 3 })}, seed ${sea.seed ?? 0}` : "calm water";
  const u = p.speed_mps ?? 0;

  // Headline: capsize or the amplitudes.
  const capsized = res.capsized === true;
  const phi0 = Math.abs(p.initial_roll_deg ?? 1);
  const steady = res.steady_roll_amplitude_deg;
  const trend = capsized ? `Capsized at t = ${fmt(res.capsize_time_s)} s`
    : !isNum(steady) ? "No roll amplitude"
      : steady > 25 ? `Large roll: ${fmt(steady, { sig: 3 })}° at the end of the record (beyond the 25° of IMO SGISC level 2)`
        : steady > 1.5 * phi0 + 0.1 ? `Roll builds up: from φ₀ = ${fmt(phi0, { sig: 3 })}° to ${fmt(steady, { sig: 3 })}°`
          : steady < 0.5 * phi0 ? `Roll dies out: from φ₀ = ${fmt(phi0, { sig: 3 })}° to ${fmt(steady, { sig: 3 })}°`
            : `Roll stays near φ₀: ${fmt(steady, { sig: 3 })}° at the end of the record`;
  const cls = capsized ? "fail" : isNum(steady) && steady > 25 ? "fail" : isNum(steady) && steady > 1.5 * phi0 + 0.1 ? "warn" : "na";
  nodes.push(h("section", { class: `card verdict ${cls}`, id: "rl-sim-banner" },
    h("strong", {}, trend),
    h("span", { class: "muted" }, capsized
      ? ` — the roll reached the end of the restoring table (${fmt(info.restoring && info.restoring.heel_max_deg, { sig: 2 })}°); the record stops there.`
      : `${p.model === "3dof" ? "3-DOF" : "1-DOF"}, ${fmt(u / KNOT, { sig: 3 })} kn (${fmt(u, { sig: 3 })} m/s), β ${fmt(p.heading_deg ?? 180, { sig: 3 })}°, ${seaTxt}`)));

  const items = [
    ["Max |roll|", fmt(res.max_roll_deg, { sig: 3 }), "deg", capsized ? `capsized at ${fmt(res.capsize_time_s)} s` : null, "rl-sim-max"],
    ["Steady amplitude", fmt(res.steady_roll_amplitude_deg, { sig: 3 }), "deg", "last quarter of the record"],
    ["Roll period Tφ", fmt(info.roll_period_s, { sig: 4 }), "s", isNum(info.omega_phi_radps) ? `ωφ = ${fmt(info.omega_phi_radps, { sig: 4 })} rad/s` : null],
    ["GM (calm)", fmt(info.gm_m, { sig: 4 }), "m", isNum(info.zeta_at_5deg) ? `ζ at 5° = ${fmt(info.zeta_at_5deg, { sig: 3 })}` : null],
  ];
  if (enc) items.push(["ωe / ωφ", fmt(enc.ratio, { sig: 3 }), "", `ωe = ${fmt(enc.omega_e_radps, { sig: 4 })} rad/s, Te = ${fmt(enc.encounter_period_s, { sig: 4 })} s`, "rl-sim-ratio"]);
  if (op) items.push(["h = ΔGM/GM", fmt(op.h, { sig: 3 }), "", op.unstable === true ? "Mathieu: unstable" : op.unstable === false ? "Mathieu: stable" : null, "rl-sim-h"]);
  nodes.push(h("section", { class: "card" }, summaryBox(items)));

  const warn = [...arr(res.warnings), ...arr(op && op.warnings)];
  const wc = warningsCard("rl-sim-warnings", warn, "Validity of the model, the damping and the sea.");
  if (wc) nodes.push(wc);

  const card = plotCard({ id: "rl-sim-plot", title: "Motions against time", height: 640,
    subtitle: `Roll φ (starboard down +), pitch θ (${p.model === "3dof" ? "bow up +" : "quasi-static trim on the wave, bow up +"}), heave z (up +) and the wave elevation at G's station; time axes shared.` });
  nodes.push(card.card);
  plots.push(card.plotEl);

  if (op || enc) nodes.push(operatingCard(op, enc, info));
  nodes.push(modelCard(info, res));
  return { nodes, plots, ready: drawSimulation(card, s, duration, res, p) };
}

function drawSimulation(card, s, duration, res, p) {
  const rows = [
    { key: "roll", y: s.roll, name: "roll φ", title: "Roll φ [deg]", color: COLORS.main, hover: "φ = %{y:.3f}°" },
    { key: "pitch", y: s.pitch, name: "pitch θ", title: "Pitch θ [deg]", color: COLORS.aft, hover: "θ = %{y:.3f}°" },
    { key: "heave", y: s.heave, name: "heave z", title: "Heave z [m]", color: COLORS.trough, hover: "z = %{y:.3f} m" },
    { key: "wave", y: s.wave, name: "wave ζ at G", title: "Wave ζ [m]", color: COLORS.water, hover: "ζ = %{y:.3f} m" },
  ];
  const gap = 0.035;
  const hgt = (1 - 3 * gap) / 4;
  const traces = [];
  const layout = baseLayout({
    margin: { l: 64, r: 20, t: 24, b: 48 },
    showlegend: false,
    hovermode: "x unified",
    xaxis: { title: axisTitle("Time t [s]"), range: [0, duration], anchor: "y4" },
  });
  rows.forEach((r, i) => {
    const ax = i ? `y${i + 1}` : "y";
    const top = 1 - i * (hgt + gap);
    traces.push({ x: s.t, y: r.y, type: "scatter", mode: "lines", name: r.name, yaxis: ax, line: { color: r.color, width: 1.4 }, hovertemplate: `${r.hover}<extra>${r.name}</extra>` });
    layout[i ? `yaxis${i + 1}` : "yaxis"] = { ...AXIS, domain: [top - hgt, top], title: axisTitle(r.title), anchor: "x" };
  });
  // Every subplot shares the one x axis (ticks on the bottom one only).
  layout.xaxis = { ...AXIS, ...layout.xaxis, showticklabels: true };
  const shapes = [];
  const annotations = [];
  if (res.capsized && isNum(res.capsize_time_s)) {
    shapes.push({ type: "line", xref: "x", yref: "paper", x0: res.capsize_time_s, x1: res.capsize_time_s, y0: 0, y1: 1, line: { color: COLORS.crest, width: 1.5, dash: "dash" } });
    annotations.push({ xref: "x", yref: "paper", x: res.capsize_time_s, y: 1, xanchor: "right", yanchor: "bottom", showarrow: false, text: "capsize", font: { color: COLORS.crest, size: 11 } });
  }
  layout.shapes = shapes;
  layout.annotations = annotations;
  // Helper lines every panel draws across the whole x range (x4 is the bottom axis).
  for (let i = 1; i < 4; i++) layout[`yaxis${i + 1}`].anchor = "x";
  card.setCsv(() => ({
    filename: "roll_simulation.csv",
    text: toCsv(["time_s", "roll_deg", "roll_rate_degps", "pitch_deg", "heave_m", "wave_m"], s.t.map((t, i) => [t, s.roll[i], s.rate[i], s.pitch[i], s.heave[i], s.wave[i]])),
  }));
  return renderPlot(card.plotEl, traces, layout);
}

function operatingCard(op, enc, info) {
  const rows = [];
  if (enc) {
    rows.push(["omega_radps", "Wave frequency ω", enc.omega_radps, "rad/s"]);
    rows.push(["omega_e_radps", "Encounter frequency ωe", enc.omega_e_radps, "rad/s"]);
    rows.push(["encounter_period_s", "Encounter period Te", enc.encounter_period_s, "s"]);
    rows.push(["omega_phi_radps", "Natural roll frequency ωφ", enc.omega_phi_radps, "rad/s"]);
    rows.push(["ratio", `ωe / ωφ (principal resonance at 2)${enc.derived ? " — from the seaway and the 3-DOF roll frequency" : ""}`, enc.ratio, "–"]);
  }
  if (op) {
    rows.push(["gm_mean_m", "Mean GM on the wave", op.gm_mean_m, "m"]);
    rows.push(["delta_gm_m", "ΔGM, half the range over the crest positions", op.delta_gm_m, "m"]);
    rows.push(["h", "h = ΔGM / GM", op.h, "–"]);
    rows.push(["zeta", "Equivalent linear damping ratio ζ at the simulated amplitude", op.zeta, "–"]);
    rows.push(["delta", "δ = (ωφ/ωe)²", op.delta, "–"]);
    rows.push(["eps", "ε = h δ", op.eps, "–"]);
    rows.push(["c", "c = 2 ζ ωφ/ωe", op.c, "–"]);
    rows.push(["unstable", "Damped Mathieu equation (Floquet)", badge(op.unstable), ""]);
  }
  return h("section", { class: "card", id: "rl-sim-op-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h3", {}, "Operating point"),
      h("div", { class: "sub" }, "The regular wave on the Ince–Strutt chart: linear roll with GM(t) = GM + ΔGM cos ωe t, φ'' + cφ' + (δ + ε cos τ)φ = 0, τ = ωe t."))),
    qtyTable("rl-sim-op", rows));
}
