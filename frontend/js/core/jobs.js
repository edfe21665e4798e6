// Running a worker job from a view: POST /api/v1/jobs -> job id into the URL hash -> poll
// GET /api/v1/jobs/{id} every POLL_MS with an AbortController (progress bar) -> the view's
// result, or the job's error next to the form fields. Shared by the GZ and resistance views.

import { api, ApiError, fieldFromDetail } from "./api.js";
import { h, clear, clearErrors, showErrors, isNum } from "./ui.js";
import { purge } from "./plots.js";

export const POLL_MS = 300;

/**
 * The job machinery of one view.
 *
 * - `ctx`: the router's context (replaceHash).
 * - `form`: {el, resolver, busy(b), fill(params)} — the view's form.
 * - `results`: the element the result goes into (marked "stale" while a new job runs).
 * - `progress`: a progressBox().
 * - `route`: the hash the job id is appended to, e.g. "#/hulls/h1/gz".
 * - `render(job, jobId)`: the result's {nodes, plots, ready}.
 * - `onErrors()`: called after the errors have been put next to the fields.
 * - `unstaleOnSubmitError`: a rejected submission shows the old result as current again.
 *
 * Returns {submit(body), poll(jobId, reused, {fill}), open(jobId), stop(), dispose()}:
 * `open` loads a job named in the URL (filling the form from its params); `dispose` is the
 * view's cleanup (stops polling, purges the plots).
 */
export function jobRunner({ ctx, form, results, progress, route, render, onErrors = null, unstaleOnSubmitError = false, pollMs = POLL_MS }) {
  const state = { alive: true, run: null, plots: [] };

  const errorsToForm = (err) => {
    showErrors(form.el, err, form.resolver);
    if (onErrors) onErrors(err);
  };

  /** Stop following the current job (its pending request aborted, its next tick cancelled). */
  function stop() {
    const run = state.run;
    state.run = null;
    if (!run) return;
    run.alive = false;
    run.timers.forEach(clearTimeout);
    run.aborts.forEach((a) => a.abort());
  }

  async function submit(body) {
    stop();
    clearErrors(form.el);
    form.busy(true);
    results.classList.add("stale"); // the shown result no longer matches the form
    progress.show("queued", 0, "Submitting…");
    let resp;
    try {
      resp = await api.submitJob(body);
    } catch (e) {
      form.busy(false);
      progress.hide();
      if (unstaleOnSubmitError) results.classList.remove("stale");
      errorsToForm(e);
      return;
    }
    if (!state.alive) return;
    const jobId = resp.job_id ?? resp.id;
    ctx.replaceHash(`${route}/${encodeURIComponent(jobId)}`);
    const waiting = resp.warning || "Waiting for the worker…"; // e.g. no worker is running yet
    progress.show(resp.status || "queued", 0, resp.reused ? "Identical parameters: reusing the stored result." : waiting);
    poll(jobId, !!resp.reused);
  }

  async function poll(jobId, reused, { fill = false } = {}) {
    stop();
    const run = { alive: true, aborts: new Set(), timers: new Set() };
    state.run = run;
    let filled = !fill;
    if (progress.setCancel) progress.setCancel(() => api.cancelJob(jobId));
    const job = await pollJob(jobId, progress, run, {
      pollMs,
      onTick: (j) => {
        if (!filled && j.params) form.fill(j.params);
        filled = true;
      },
    });
    if (progress.setCancel) progress.setCancel(null);
    if (!job || !run.alive || !state.alive) return;
    state.run = null;
    form.busy(false);
    if (job.unreachable) return; // pollJob said why in the progress box
    if (job.status === "succeeded") {
      progress.done(reused ? "Done (stored result reused)." : (job.message || "Done."));
      await showResult(job, jobId);
      return;
    }
    const err = jobError(job);
    progress.fail(`The job failed: ${err.detail}`);
    errorsToForm(err);
  }

  async function showResult(job, jobId) {
    state.plots.forEach(purge);
    state.plots = [];
    clear(results);
    results.classList.remove("stale");
    const parts = render(job, jobId);
    results.append(...parts.nodes);
    state.plots = parts.plots;
    await parts.ready;
  }

  function open(jobId) {
    form.busy(true);
    progress.show("queued", 0, `Loading job ${jobId}…`);
    poll(jobId, false, { fill: true });
  }

  function dispose() {
    state.alive = false;
    stop();
    state.plots.forEach(purge);
  }

  return { submit, poll, open, stop, dispose };
}

/** A failed job's error as an ApiError (so that showErrors can place it). */
export function jobError(job) {
  const e = job.error;
  if (e && typeof e === "object") {
    const detail = e.detail || e.message || e.title || JSON.stringify(e);
    const fieldErrors = Array.isArray(e.errors) ? e.errors.map((x) => ({ field: Array.isArray(x.loc) ? x.loc.filter((s) => s !== "body").join(".") : x.loc, msg: x.msg })) : [];
    return new ApiError({ status: 0, title: e.title, detail, field: fieldErrors[0]?.field || fieldFromDetail(detail), fieldErrors });
  }
  const detail = String(e || job.message || "unknown error");
  return new ApiError({ status: 0, title: "Job failed", detail, field: fieldFromDetail(detail) });
}

// ---------- progress ----------

/** The job's progress card: show(status, fraction, message), done(msg), fail(msg), hide(). */
export function progressBox() {
  const bar = h("div", { class: "bar" });
  const track = h("div", { class: "track", role: "progressbar", "aria-valuemin": "0", "aria-valuemax": "100", "aria-valuenow": "0" }, bar);
  const label = h("div", { class: "plabel" });
  const cancel = h("button", { type: "button", class: "btn small ghost job-cancel", hidden: true,
    title: "Stop this job (POST /jobs/{id}/cancel): it ends as failed, nothing is stored" }, "Cancel");
  const el = h("section", { class: "card progress-card", id: "job-progress", hidden: true, "data-status": "" }, label, track, cancel);
  let onCancel = null;
  cancel.addEventListener("click", async () => {
    if (!onCancel) return;
    cancel.disabled = true;
    try {
      await onCancel();
    } catch (e) {
      label.append(h("span", { class: "muted" }, ` — cannot cancel: ${e.detail || e.message}`));
    } finally {
      cancel.disabled = false;
    }
  });
  const set = (status, frac, msg) => {
    cancel.hidden = !onCancel || !(status === "queued" || status === "running");
    const pct = Math.round(100 * Math.max(0, Math.min(1, isNum(frac) ? frac : 0)));
    el.hidden = false;
    el.dataset.status = status || "";
    bar.style.width = `${status === "succeeded" ? 100 : pct}%`;
    track.setAttribute("aria-valuenow", String(status === "succeeded" ? 100 : pct));
    clear(label).append(h("strong", {}, statusText(status)), status === "running" ? ` ${pct}%` : "", msg ? h("span", { class: "muted" }, ` — ${msg}`) : "");
  };
  return {
    el,
    show: set,
    done: (msg) => set("succeeded", 1, msg),
    fail: (msg) => set("failed", 1, msg),
    hide: () => (el.hidden = true),
    /** While a job is followed: a function that cancels it (null: no Cancel button). */
    setCancel: (fn) => {
      onCancel = fn;
      cancel.hidden = !fn;
    },
  };
}

function statusText(s) {
  return { queued: "Queued", running: "Running", succeeded: "Finished", failed: "Failed" }[s] || (s ? s[0].toUpperCase() + s.slice(1) : "");
}

/** Poll one job until it ends; resolves with the job, or null once ``state.alive`` is false
 * (``state``: {alive, aborts: Set, timers: Set}, so that its owner can stop it). The progress box
 * shows the status, the fraction done and the job's message (fanned-out jobs: parts done of total).
 * A job that cannot be read resolves as {status: "failed", unreachable: true, error}. */
export function pollJob(jobId, progress, state, { onTick, pollMs = POLL_MS } = {}) {
  return new Promise((resolve) => {
    const tick = async () => {
      if (!state.alive) return resolve(null);
      const ac = new AbortController();
      state.aborts.add(ac);
      let job;
      try {
        job = await api.getJob(jobId, { signal: ac.signal });
      } catch (e) {
        state.aborts.delete(ac);
        if (e.name === "AbortError" || !state.alive) return resolve(null);
        progress.fail(`Cannot read job ${jobId}: ${e.detail || e.message}`);
        return resolve({ status: "failed", unreachable: true, error: e.detail || e.message });
      }
      state.aborts.delete(ac);
      if (!state.alive) return resolve(null);
      if (onTick) onTick(job);
      if (job.status === "succeeded" || job.status === "failed") return resolve(job);
      const parts = job.parts;
      if (parts && parts.total) {
        progress.show(job.status, parts.done / parts.total, job.message || `${parts.done} of ${parts.total} parts`);
      } else {
        progress.show(job.status, job.progress, job.message);
      }
      const t = setTimeout(() => {
        state.timers.delete(t);
        tick();
      }, pollMs);
      state.timers.add(t);
    };
    tick();
  });
}
