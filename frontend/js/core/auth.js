// The API token, when the server requires one (HULLAB_REQUIRE_AUTH): asked for once in a dialog
// on the first 401, kept for this browser tab only (sessionStorage), sent as
// `Authorization: Bearer <token>` with every request, and used for the result downloads too
// (a plain link cannot carry the header, so those are fetched and saved as a blob).

import { h } from "./ui.js";

const KEY = "hullab-token";
let asking = null;

export function token() {
  try {
    return sessionStorage.getItem(KEY) || "";
  } catch {
    return "";
  }
}

export function authHeaders() {
  const t = token();
  return t ? { Authorization: `Bearer ${t}` } : {};
}

function remember(value) {
  try {
    if (value) sessionStorage.setItem(KEY, value);
    else sessionStorage.removeItem(KEY);
  } catch {
    /* private mode: the token lives for this page only */
  }
}

/** Ask for a token (one dialog at a time); resolves with it, or "" if the user cancels. */
export function askForToken(reason) {
  if (asking) return asking;
  asking = new Promise((resolve) => {
    const input = h("input", { type: "password", id: "auth-token", autocomplete: "off", "aria-label": "API token", placeholder: "hlb_…" });
    const note = h("p", { class: "hint" }, reason || "This server requires an API token.",
      " An operator prints one with ", h("code", {}, "hullab token create --workspace NAME"), ".");
    const dialog = h("dialog", { id: "auth-dialog", class: "auth-dialog" },
      h("form", { method: "dialog" },
        h("h2", {}, "API token"), note,
        h("label", { for: "auth-token" }, "Token"), input,
        h("div", { class: "actions" },
          h("button", { type: "submit", value: "ok", class: "btn", id: "auth-ok" }, "Use this token"),
          h("button", { type: "submit", value: "cancel", class: "btn ghost" }, "Cancel"))));
    dialog.addEventListener("close", () => {
      const value = dialog.returnValue === "ok" ? input.value.trim() : "";
      remember(value);
      dialog.remove();
      asking = null;
      resolve(value);
    });
    document.body.append(dialog);
    dialog.showModal();
    input.focus();
  });
  return asking;
}

/** Result links (`a[download]` to the API) fetched with the token when one is in use. */
export function installAuthenticatedDownloads() {
  document.addEventListener("click", async (event) => {
    const a = event.target.closest && event.target.closest("a[download][href^='/api/']");
    if (!a || !token()) return;
    event.preventDefault();
    const resp = await fetch(a.getAttribute("href"), { headers: authHeaders() });
    if (!resp.ok) return;
    const url = URL.createObjectURL(await resp.blob());
    const tmp = h("a", { href: url, download: a.getAttribute("download"), style: "display:none" });
    document.body.append(tmp);
    tmp.click();
    setTimeout(() => { URL.revokeObjectURL(url); tmp.remove(); }, 1000);
  });
}
