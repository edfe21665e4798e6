// Hull library: GET /api/v1/hulls (table), POST /api/v1/hulls (multipart upload or JSON
// generator request), DELETE /api/v1/hulls/{id}; generator forms from GET /api/v1/generators.

import { api, asList } from "../core/api.js";
import {
  h, clear, fmt, DASH, field, selectField, clearErrors, showErrors, numVal,
  particulars, sourceLabel, inputValue, isNum, confirmDelete,
} from "../core/ui.js";

export const NAME = "hulls";

const FORMATS = [
  ["offsets_csv", "Offsets CSV"],
  ["json", "Hull JSON"],
  ["stl", "STL mesh"],
];

function guessFormat(filename) {
  const f = (filename || "").toLowerCase();
  if (f.endsWith(".stl")) return "stl";
  if (f.endsWith(".json")) return "json";
  if (f.endsWith(".csv") || f.endsWith(".txt")) return "offsets_csv";
  return null;
}

function stem(filename) {
  return (filename || "").replace(/\.[^.]+$/, "").replace(/[_-]+/g, " ").trim();
}

export async function render(root, _params, ctx) {
  ctx.setCrumbs([{ text: "Hull library" }]);
  const state = { highlight: null, alive: true };

  const listBody = h("div", { class: "table-wrap" }, h("p", { class: "muted" }, "Loading hulls…"));
  const listMsg = h("div", { class: "notice", hidden: true, id: "library-message", role: "status" });
  const listCard = h("section", { class: "card", id: "library" },
    h("div", { class: "card-head" },
      h("div", {}, h("h2", {}, "Hull library"),
        h("div", { class: "sub" }, "Open a hull for its lines and hydrostatics, or go straight to stability.")),
      h("div", { class: "tools" }, h("button", { type: "button", class: "btn small ghost", onclick: () => refresh() }, "↻ Refresh"))),
    listMsg,
    listBody);

  const uploadForm = buildUploadForm(onCreated);
  const genCard = h("section", { class: "card", id: "generator-card" },
    h("div", { class: "card-head" }, h("div", {}, h("h2", {}, "Generate a parametric hull"),
      h("div", { class: "sub" }, "Analytic forms for checks and studies."))),
    h("p", { class: "muted" }, "Loading generators…"));

  root.append(h("div", { class: "grid library-grid" },
    listCard,
    h("div", { class: "stack" },
      h("section", { class: "card", id: "upload-card" },
        h("div", { class: "card-head" }, h("div", {}, h("h2", {}, "Upload a hull"),
          h("div", { class: "sub" }, "Half-sections, keel to deck, one row per offset point."))),
        uploadForm),
      genCard)));

  async function onCreated(hull) {
    state.highlight = hull && hull.id;
    await refresh();
    clear(listMsg).append("Added ", h("strong", {}, hull.name || hull.id), " — ",
      h("a", { href: `#/hulls/${encodeURIComponent(hull.id)}` }, "open"), " · ",
      h("a", { href: `#/hulls/${encodeURIComponent(hull.id)}/gz` }, "stability"));
    listMsg.hidden = false;
  }

  async function refresh() {
    let list;
    try {
      list = asList(await api.listHulls(), "hulls");
    } catch (e) {
      clear(listBody).append(h("p", { class: "error-text" }, `Cannot load the hull library: ${e.detail || e.message}`));
      return;
    }
    if (!state.alive) return;
    clear(listBody).append(hullTable(list, state, refresh, listMsg));
  }

  refresh();
  loadGenerators(genCard, onCreated);
  return () => {
    state.alive = false;
  };
}

function hullTable(list, state, refresh, listMsg) {
  if (!list.length) {
    return h("p", { class: "empty" }, "No hulls yet. Upload an offsets table or generate a hull on the right.");
  }
  const rows = list.map((hull) => {
    const p = particulars(hull);
    const href = `#/hulls/${encodeURIComponent(hull.id)}`;
    const demo = hull.source === "library:demo";
    const del = h("button", { type: "button", class: "btn small danger-ghost", disabled: demo,
      title: demo ? "Demo hulls are read-only for everyone" : "Delete this hull" }, "Delete");
    confirmDelete(del, async () => {
      try {
        await api.deleteHull(hull.id);
        listMsg.textContent = `Deleted “${hull.name || hull.id}”.`;
        listMsg.hidden = false;
        refresh();
      } catch (e) {
        del.disabled = false;
        listMsg.textContent = `Cannot delete “${hull.name}”: ${e.detail || e.message}`;
        listMsg.hidden = false;
      }
    });
    return h("tr", { "data-hull-id": hull.id, class: state.highlight === hull.id ? "new" : null },
      h("td", { class: "name" }, h("a", { href }, hull.name || hull.id)),
      h("td", { class: "src" }, sourceLabel(hull.source)),
      h("td", { class: "num" }, fmt(p.L)),
      h("td", { class: "num" }, fmt(p.B)),
      h("td", { class: "num" }, fmt(p.D)),
      h("td", { class: "num" }, fmt(p.T)),
      h("td", { class: "num" }, p.n === null ? DASH : String(p.n)),
      h("td", { class: "actions" },
        h("a", { class: "btn small", href }, "Open"),
        h("a", { class: "btn small ghost", href: `${href}/gz` }, "GZ"),
        del));
  });
  return h("table", { class: "data hull-table", id: "hull-table" },
    h("thead", {}, h("tr", {},
      h("th", {}, "Name"), h("th", {}, "Source"),
      h("th", { class: "num" }, "L [m]"), h("th", { class: "num" }, "B [m]"),
      h("th", { class: "num" }, "D [m]"), h("th", { class: "num" }, "T [m]"),
      h("th", { class: "num" }, "Stations"), h("th", {}, ""))),
    h("tbody", {}, rows));
}

// ---------- upload ----------

function buildUploadForm(onCreated) {
  const fileField = h("div", { class: "field wide", "data-field": "file" },
    h("label", { for: "upload-file" }, "File"),
    h("input", { id: "upload-file", name: "file", type: "file", accept: ".csv,.txt,.json,.stl" }),
    h("div", { class: "hint" }, "CSV columns x_m, y_m, z_m (half-breadth y ≥ 0, z above baseline); JSON stations; or STL."));
  const formatField = selectField({ label: "Format", name: "format", id: "upload-format", options: FORMATS, value: "offsets_csv" });
  const nameField = field({ label: "Name", name: "name", type: "text", id: "upload-name", placeholder: "from the file name" });
  const unitsField = selectField({ label: "Length units in file", name: "units", id: "upload-units", options: [["m", "metres (m)"], ["cm", "centimetres (cm)"], ["mm", "millimetres (mm)"]], value: "m" });
  const halfField = h("div", { class: "field check", "data-field": "half_hull" },
    h("label", {}, h("input", { type: "checkbox", name: "half_hull", id: "upload-half" }), " Mesh is a half hull (port side, y ≥ 0)"));
  const submit = h("button", { type: "submit", class: "btn primary", id: "upload-submit" }, "Upload");
  const status = h("span", { class: "muted status" });
  const form = h("form", { id: "upload-form", class: "form", novalidate: true },
    fileField,
    h("div", { class: "row" }, formatField, unitsField),
    nameField,
    halfField,
    h("div", { class: "form-error", role: "alert", hidden: true }),
    h("div", { class: "actions" }, submit, status));

  const fileInput = fileField.querySelector("input");
  const formatSel = formatField.querySelector("select");
  const halfBox = halfField.querySelector("input");
  const syncHalf = () => {
    halfBox.disabled = formatSel.value !== "stl";
    halfField.classList.toggle("disabled", halfBox.disabled);
  };
  formatSel.addEventListener("change", syncHalf);
  syncHalf();
  fileInput.addEventListener("change", () => {
    const f = fileInput.files && fileInput.files[0];
    if (!f) return;
    const g = guessFormat(f.name);
    if (g) formatSel.value = g;
    syncHalf();
    const nameInput = nameField.querySelector("input");
    if (!nameInput.value || nameInput.dataset.auto === "1") {
      nameInput.value = stem(f.name);
      nameInput.dataset.auto = "1";
    }
  });
  nameField.querySelector("input").addEventListener("input", (e) => {
    e.target.dataset.auto = "0";
  });

  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    clearErrors(form);
    const f = fileInput.files && fileInput.files[0];
    if (!f) {
      showErrors(form, { field: "file", detail: "Choose a file to upload." });
      return;
    }
    const fd = new FormData();
    fd.append("file", f, f.name);
    fd.append("format", formatSel.value);
    fd.append("name", nameField.querySelector("input").value.trim() || stem(f.name));
    fd.append("units", unitsField.querySelector("select").value);
    fd.append("half_hull", halfBox.checked && !halfBox.disabled ? "true" : "false");
    submit.disabled = true;
    status.textContent = "Uploading…";
    try {
      const hull = await api.uploadHull(fd);
      status.textContent = "";
      form.reset();
      syncHalf();
      await onCreated(hull);
    } catch (e) {
      status.textContent = "";
      showErrors(form, e, uploadResolver(form));
    } finally {
      submit.disabled = false;
    }
  });
  return form;
}

// Any location inside the uploaded file (line, row, column, station, facet…) belongs to the file input.
function uploadResolver(form) {
  return (fieldName, err) => {
    const f = String(fieldName || "");
    if (/^(file|line|row|column|station|stations|facet|vertex|content|offsets)\b/i.test(f)) {
      return form.querySelector('[data-field="file"]');
    }
    if (!f && /\b(line|row|column)\s+\S+/i.test(err.detail || "")) return form.querySelector('[data-field="file"]');
    return null;
  };
}

// ---------- generators ----------

/** Normalise GET /generators: a list or a dict keyed by generator name. */
export function normaliseGenerators(body) {
  let items = [];
  if (Array.isArray(body)) items = body;
  else if (body && typeof body === "object") {
    const inner = body.generators || body.items;
    if (Array.isArray(inner)) items = inner;
    else {
      const src = inner && typeof inner === "object" ? inner : body;
      items = Object.entries(src).map(([k, v]) => ({ name: k, ...(v || {}) }));
    }
  }
  return items.map((g) => {
    const key = g.kind || g.key || g.generator || g.id || g.name;
    let params = g.parameters || g.params || [];
    if (!Array.isArray(params)) params = Object.entries(params).map(([k, v]) => ({ name: k, ...(v || {}) }));
    return { key, title: g.title || g.label || (g.kind && g.name) || key, description: g.description || g.doc || "", parameters: params };
  }).filter((g) => g.key);
}

async function loadGenerators(card, onCreated) {
  let gens;
  try {
    gens = normaliseGenerators(await api.generators());
  } catch (e) {
    card.querySelector(".muted").replaceWith(h("p", { class: "error-text" }, `Cannot load generators: ${e.detail || e.message}`));
    return;
  }
  const placeholder = card.querySelector("p.muted");
  if (!gens.length) {
    placeholder.textContent = "The API offers no generators.";
    return;
  }
  const genSel = selectField({
    label: "Generator", name: "generator", id: "gen-select",
    options: gens.map((g) => [g.key, g.title]), value: gens[0].key,
  });
  const descr = h("p", { class: "hint gen-descr" });
  const paramBox = h("div", { class: "param-grid", id: "gen-params" });
  const nameField = field({ label: "Name", name: "name", type: "text", id: "gen-name" });
  const submit = h("button", { type: "submit", class: "btn primary", id: "gen-submit" }, "Generate");
  const status = h("span", { class: "muted status" });
  const form = h("form", { id: "generator-form", class: "form", novalidate: true },
    genSel, descr, paramBox, nameField,
    h("div", { class: "form-error", role: "alert", hidden: true }),
    h("div", { class: "actions" }, submit, status));
  placeholder.replaceWith(form);

  const sel = genSel.querySelector("select");
  const current = () => gens.find((g) => g.key === sel.value);
  const renderParams = () => {
    const g = current();
    clearErrors(form);
    descr.textContent = g.description || "";
    descr.hidden = !g.description;
    clear(paramBox);
    for (const p of g.parameters) {
      const isInt = p.integer === true || p.type === "integer" || p.type === "int" || (/^n_/.test(p.name) && Number.isInteger(p.default));
      const range = isNum(p.min) && isNum(p.max) ? `${inputValue(p.min)} … ${inputValue(p.max)}`
        : isNum(p.min) ? `≥ ${inputValue(p.min)}` : isNum(p.max) ? `≤ ${inputValue(p.max)}` : "";
      const descr = p.description || p.title || "";
      const cap = (t) => (t ? t[0].toUpperCase() + t.slice(1) : t);
      const head = descr.split(/[(,;]/)[0].trim();
      const shortDescr = head && head.length <= 28 ? cap(head) : null;
      paramBox.append(field({
        label: `${p.label || shortDescr || p.symbol || p.name}${p.optional ? " (optional)" : ""}`,
        unit: p.unit && p.unit !== "-" && p.unit !== "1" ? p.unit : null,
        name: p.name,
        id: `gen-p-${p.name}`,
        field: `parameters.${p.name}|${p.name}`,
        value: isNum(p.default) ? inputValue(p.default) : (p.default ?? ""),
        step: isInt ? "1" : "any",
        min: isNum(p.min) ? p.min : null,
        max: isNum(p.max) ? p.max : null,
        title: [p.name, descr, range].filter(Boolean).join(" — "),
        placeholder: p.optional && !isNum(p.default) ? "default" : null,
        hint: [shortDescr && head === descr ? null : cap(descr), p.name, range].filter(Boolean).join(" · "),
      }));
    }
    const nameInput = nameField.querySelector("input");
    if (!nameInput.value || nameInput.dataset.auto === "1") {
      nameInput.value = g.title;
      nameInput.dataset.auto = "1";
    }
  };
  nameField.querySelector("input").addEventListener("input", (e) => {
    e.target.dataset.auto = "0";
  });
  sel.addEventListener("change", renderParams);
  renderParams();

  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    clearErrors(form);
    const g = current();
    const parameters = {};
    for (const p of g.parameters) {
      const input = paramBox.querySelector(`[name="${CSS.escape(p.name)}"]`);
      const v = numVal(input);
      if (v === null) continue; // let the server apply its default or say it is required
      if (Number.isNaN(v)) {
        showErrors(form, { field: `parameters.${p.name}`, detail: `parameters.${p.name}: not a number: '${input.value}'` });
        return;
      }
      parameters[p.name] = v;
    }
    submit.disabled = true;
    status.textContent = "Generating…";
    try {
      const hull = await api.generateHull({ generator: g.key, name: nameField.querySelector("input").value.trim() || g.title, parameters });
      status.textContent = "";
      await onCreated(hull);
    } catch (e) {
      status.textContent = "";
      showErrors(form, e);
    } finally {
      submit.disabled = false;
    }
  });
}
