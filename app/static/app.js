// Design explorer: builds a request from the form (or pasted JSON, or the URL's query string),
// POSTs it to /v1/report and the plot routes, and shows margin, verdict, orbits and figures.
// Query parameters (also listed on the page under "URL parameters"): design or model keys
// (e.g. ?inertia_x=0.06&...), or request=<JSON body>, plus m_max (1..20), kind=design|model,
// and auto=1 to analyse on load, span (boundaries search factor, default 10) and p111=1 (include
// the P(1,1,1) events in the boundaries panel). Only the chosen input group is shown and sent.
"use strict";

const DESIGN = [
  ["inertia_x", "Inertia of shaft X [kg m^2]", 0.06],
  ["inertia_y", "Inertia of shaft Y [kg m^2]", 0.04],
  ["damping_x", "Drag on shaft X [N m s/rad]", 2.5e-4],
  ["damping_y", "Drag on shaft Y [N m s/rad]", 2.5e-4],
  ["mesh_stiffness", "Mesh stiffness [N/m]", 5.0e7],
  ["pitch_radius", "Pitch radius [m]", 0.05],
  ["backlash", "Full backlash [m]", 2.0e-5],
  ["eccentricity", "Eccentricity [m]", 1.0e-6],
  ["speed_rpm", "Speed [1/min]", 3000],
];
const MODEL = [
  ["delta", "delta, rescaled damping [-]", 1e-4],
  ["kappa", "kappa, rescaled stiffness [-]", 1e3],
  ["beta", "beta, half backlash [rad]", 1e-4],
  ["epsilon", "epsilon, eccentricity [rad]", 2e-5],
  ["eta", "eta, inertia asymmetry [-]", 0.2],
  ["zeta", "zeta, damping asymmetry [-]", 0.0],
];

const $ = (id) => document.getElementById(id);

function buildFields(container, spec, prefix) {
  for (const [key, label, value] of spec) {
    const l = document.createElement("label");
    l.textContent = label;
    const inp = document.createElement("input");
    inp.type = "text";
    inp.inputMode = "decimal";
    inp.id = `${prefix}-${key}`;
    inp.name = key;
    inp.value = String(value);
    l.appendChild(inp);
    container.appendChild(l);
  }
}

function kind() {
  return document.querySelector("input[name=kind]:checked").value;
}

function setKind(k) {
  document.querySelector(`input[name=kind][value=${k}]`).checked = true;
  $("design-fields").hidden = k !== "design";
  $("model-fields").hidden = k !== "model";
  // what the browser actually lays out (not the attribute): read by tests/test_web.py
  document.body.dataset.visibleGroups = ["design", "model"]
    .filter((g) => $(`${g}-fields`).getClientRects().length > 0).join(",");
}

// Extension point: window.gearRattle.addPanel(fn) registers fn(request, report, container),
// called after every successful analysis (e.g. a boundaries panel over /v1/boundaries).
const panels = [];
window.gearRattle = { addPanel: (fn) => panels.push(fn) };

const PHASE_TEXT = { in: "in phase", out: "out of phase" };

function requestFromForm() {
  const k = kind();
  const spec = k === "design" ? DESIGN : MODEL;
  const group = {};
  for (const [key] of spec) {
    const text = $(`${k}-${key}`).value.trim();
    const v = Number(text);
    if (text === "" || !Number.isFinite(v)) throw new Error(`${key}: "${text}" is not a number`);
    group[key] = v;
  }
  return { [k]: group, m_max: Number($("m_max").value) };
}

function fillForm(req) {
  const k = req.design ? "design" : "model";
  setKind(k);
  for (const [key, v] of Object.entries(req[k])) {
    const inp = $(`${k}-${key}`);
    if (inp) inp.value = String(v);
  }
  if (req.m_max) $("m_max").value = String(req.m_max);
}

const fmt = (x, digits = 4) =>
  x === null || x === undefined ? "—" : typeof x === "number" ? x.toPrecision(digits) : String(x);

async function postJSON(path, body) {
  const res = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json", Accept: "application/json" },
    body: JSON.stringify(body),
  });
  const data = await res.json();
  if (!res.ok) {
    const detail = (data.detail || []).map((d) => d.msg || JSON.stringify(d)).join("\n");
    throw new Error(`${res.status}: ${detail || res.statusText}`);
  }
  return data;
}

async function plotInto(img, path, body) {
  const res = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json", Accept: "image/png" },
    body: JSON.stringify(body),
  });
  if (!res.ok) {
    img.alt = `plot failed: ${res.status}`;
    img.dataset.state = "error";
    return;
  }
  const blob = await res.blob();
  img.src = URL.createObjectURL(blob);
  img.dataset.point = res.headers.get("X-Pump-Point") || "";
  img.dataset.state = "done";
}

function showReport(r, req) {
  $("analysed").textContent = req.design
    ? `Analysed: the design (SI inputs), reduced to the model below (${r.reduction}).`
    : "Analysed: the non-dimensional model below.";
  $("verdict").textContent = r.verdict;
  $("verdict").dataset.verdict = r.verdict;
  $("verdict-reason").textContent = r.verdict_reason;
  $("margin").textContent = r.margin_unbounded ? "unbounded (epsilon = 0)" : fmt(r.margin);
  $("epsilon-crit").textContent = fmt(r.epsilon_crit);
  $("eccentricity-crit").textContent = fmt(r.eccentricity_crit);
  $("mean-gap").textContent = fmt(r.mean_gap);
  $("reduction").textContent = r.reduction;
  const m = r.model;
  $("model-out").textContent = [m.delta, m.kappa, m.beta, m.epsilon, m.eta, m.zeta]
    .map((x) => fmt(x)).join(", ");
  const tbody = $("orbits").querySelector("tbody");
  tbody.replaceChildren();
  for (const o of r.orbits) {
    const tr = document.createElement("tr");
    tr.className = o.admissible ? "admissible" : "inadmissible";
    const sigma = o.type === "P(1,1,1)" ? `${fmt(o.sigma_a)} / ${fmt(o.sigma_b)}` : fmt(o.sigma);
    for (const cell of [o.type, o.m, o.phase ?? "—", o.exists, o.admissible, o.stable ?? "—",
      sigma, fmt(o.impact_velocity), fmt(o.min_phi)]) {
      const td = document.createElement("td");
      td.textContent = String(cell);
      tr.appendChild(td);
    }
    tbody.appendChild(tr);
  }
  $("summary").hidden = false;
}

async function analyse(req) {
  const status = $("status");
  status.className = "";
  status.textContent = "Analysing…";
  document.body.dataset.state = "busy";
  try {
    const report = await postJSON("/v1/report", req);
    showReport(report, req);
    // panels (the boundaries panel) start now, beside the plots, and fill as their answers come
    const panelsDone = panels.map((fn) => Promise.resolve()
      .then(() => fn(req, report, $("extensions")))
      .catch((err) => $("extensions").append(`panel failed: ${err.message || err}`)));
    status.textContent = "Done. Drawing the plots and the boundaries…";
    const pump = req.design ? { design: req.design } : { model: req.model };
    $("plots").hidden = false;
    $("series-caption").textContent = report.silent
      ? "Time series of Φ with ±β (Figure 5), from the silent state."
      : "Time series of Φ with ±β (Figure 5), from the permanent-contact steady state: "
        + "this pump has no silent state, so the motion leaves it.";
    const plotsDone = [
      plotInto($("plot-existence"), "/v1/plots/existence", { ...pump, periods: [1, 2] }),
      plotInto($("plot-series"), "/v1/plots/time-series", { ...pump, initial: "plc", periods: 3 }),
    ];
    // a coexisting pump has two attractors: also draw the stable rattle orbit it can fall into
    const rattle = report.verdict === "coexisting" ? report.orbits.find(
      (o) => o.type === "P(m,1,0)" && o.admissible && o.stable && o.m <= 8) : undefined;
    $("rattle-figure").hidden = !rattle;
    $("plot-rattle").removeAttribute("src");
    if (rattle) {
      $("rattle-caption").textContent = `The coexisting attractor: on the stable rattle orbit `
        + `P(${rattle.m},1,0) ${PHASE_TEXT[rattle.phase]} (which one the pump runs in depends `
        + "on its start-up history).";
      plotsDone.push(plotInto($("plot-rattle"), "/v1/plots/time-series", {
        ...pump, initial: "orbit", m: rattle.m, phase: rattle.phase, periods: 3 * rattle.m,
      }));
    } else if (report.verdict === "coexisting") {
      $("rattle-figure").hidden = false;
      $("rattle-caption").textContent = "The coexisting stable rattle orbit is a P(1,1,1) "
        + "(torque reversal) or has m > 8: see the orbit table.";
    }
    await Promise.all(plotsDone);
    await Promise.all(panelsDone);
    status.textContent = "Done.";
    document.body.dataset.state = "done";
  } catch (err) {
    status.className = "error";
    status.textContent = String(err.message || err);
    document.body.dataset.state = "error";
  }
}

function requestFromQuery(params) {
  if (params.has("request")) return JSON.parse(params.get("request"));
  const k = params.get("kind") || (MODEL.some(([key]) => params.has(key)) ? "model" : "design");
  const spec = k === "design" ? DESIGN : MODEL;
  if (!spec.some(([key]) => params.has(key))) return null;
  const group = {};
  for (const [key, , def] of spec) group[key] = params.has(key) ? Number(params.get(key)) : def;
  const req = { [k]: group };
  if (params.has("m_max")) req.m_max = Number(params.get("m_max"));
  return req;
}

function init() {
  buildFields($("design-fields"), DESIGN, "design");
  buildFields($("model-fields"), MODEL, "model");
  setKind(kind());
  for (const r of document.querySelectorAll("input[name=kind]")) {
    r.addEventListener("change", () => setKind(kind()));
  }
  $("pump-form").addEventListener("submit", (ev) => {
    ev.preventDefault();
    let req;
    try {
      req = requestFromForm();
    } catch (err) {
      $("status").className = "error";
      $("status").textContent = err.message;
      return;
    }
    analyse(req);
  });
  $("use-paste").addEventListener("click", () => {
    try {
      const req = JSON.parse($("paste").value);
      fillForm(req);
      analyse({ m_max: Number($("m_max").value), ...req });
    } catch (err) {
      $("status").className = "error";
      $("status").textContent = `pasted JSON: ${err.message}`;
    }
  });
  const params = new URLSearchParams(window.location.search);
  let req = null;
  try {
    req = requestFromQuery(params);
  } catch (err) {
    $("status").className = "error";
    $("status").textContent = `query: ${err.message}`;
  }
  if (req) fillForm(req);
  else if (params.get("kind") === "model" || params.get("kind") === "design") {
    setKind(params.get("kind"));
  }
  if (params.get("auto") === "1") {
    analyse(req ? { m_max: Number($("m_max").value), ...req } : requestFromForm());
  }
}

// ---------------------------------------------------------------------------------------------
// Boundaries panel: for a handful of parameters of the analysed pump, POST /v1/boundaries over
// [value / span, value * span] (inside the parameter's accepted range) and show the nearest event
// below and above the pump's own value, with the full list in a <details>. Every number shown is
// the API's own (event values, the pump's value, the unit); the page only picks the nearest ones
// and prints the relative change (event - value) / value. For a design also POST /v1/envelope:
// the margin over a speed range (worst point, rattle speeds) and its plot.

// Accepted range of each parameter [its unit]: solver/boundaries/params.py DESIGN_RANGE and
// MODEL_RANGE (tests/test_web.py checks that the two agree).
const RANGE = {
  inertia_x: [1e-6, 1e4], inertia_y: [1e-6, 1e4], damping_x: [1e-9, 1e3], damping_y: [1e-9, 1e3],
  mesh_stiffness: [1.0, 1e12], pitch_radius: [1e-3, 10.0], backlash: [1e-9, 1e-2],
  eccentricity: [0.0, 1e-2], speed_rpm: [1.0, 1e6],
  delta: [1e-12, 1e6], kappa: [1e-12, 1e15], beta: [1e-12, 1.0], epsilon: [0.0, 1.0],
};
const BOUNDARY_PARAMETERS = {
  design: ["eccentricity", "speed_rpm", "backlash", "mesh_stiffness", "inertia_x", "inertia_y",
    "damping_x", "damping_y", "pitch_radius"],
  model: ["epsilon", "kappa", "beta", "delta"],
};
const ORBIT_TEXT = (e) => e.orbit === "PLC" ? "PLC (silent state)"
  : e.orbit === "P(m,1,0)" ? `P(${e.m},1,0) ${PHASE_TEXT[e.phase] || ""}`.trim()
    : `P(1,1,1) #${e.index}`;
const KIND_TEXT = {
  plc: "margin = 1", existence: "existence fold", admissibility: "admissibility",
  period_doubling: "period doubling", fold: "fold (multiplier +1)", torus: "torus",
};
// `becomes` is the state just above the event; below it the state is the other one
const OTHER = {
  silent: "rattle", rattle: "silent", exists: "gone", gone: "exists",
  admissible: "inadmissible", inadmissible: "admissible", stable: "unstable", unstable: "stable",
};

// A number as the panel shows it: d significant digits, plain between 1e-3 and 1e6, else
// exponent form ("1.626e-6"); tests/test_web.py parses it back with float().
function fmtv(x, d = 4) {
  if (x === null || x === undefined) return "—";
  const p = Number(x.toPrecision(d));
  return p === 0 || (Math.abs(p) >= 1e-3 && Math.abs(p) < 1e6) ? String(p) : x.toExponential(d - 1);
}

function searchRange(parameter, value, span) {
  const [lo, hi] = RANGE[parameter];
  if (!(value > 0)) return [lo, hi];  // no scale to search around (e.g. eccentricity 0)
  return [Math.max(lo, value / span), Math.min(hi, value * span)];
}

function relChange(eventValue, value) {
  if (!(value !== 0 && Number.isFinite(value))) return "";
  const pct = ((eventValue - value) / value) * 100;
  return `${pct >= 0 ? "+" : "-"}${Math.abs(pct).toPrecision(3)} %`;
}

function kindText(e) {
  return e.face ? `${KIND_TEXT[e.kind]} (${e.face} face)` : KIND_TEXT[e.kind];
}

function el(tag, attrs = {}, text) {
  const x = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) x.setAttribute(k, v);
  if (text !== undefined) x.textContent = text;
  return x;
}

// Events closer than this (relative) to the nearest one are shown with it: coincident events,
// e.g. both phases of a P(m,1,0) existence fold, or a P(1,1,1) branch touching a face where a
// P(m,1,0) does.
const SAME_PLACE = 1e-6;

const withUnit = (x, unit) => unit === "-" ? fmtv(x) : `${fmtv(x)} ${unit}`;

// The nearest events on one side as a cell: value and unit, the relative change, what changes.
// `events` are that side's events, nearest first.
function nearestCell(td, events, value, unit, side) {
  td.replaceChildren();
  if (!events.length) {
    td.append(el("span", { class: "ev-none" }, "none in range"));
    return;
  }
  const near = events[0];
  const here = events.filter((e) => Math.abs(e.value - near.value) <= SAME_PLACE * Math.abs(near.value));
  td.append(el("span", { class: "ev-value" }, withUnit(near.value, unit)), " ",
    el("span", { class: "ev-dist" }, relChange(near.value, value)));
  for (const e of here) {
    const state = side === "above" ? `${e.becomes} above` : `${OTHER[e.becomes]} below`;
    td.append(el("br"), el("span", { class: "ev-what" }, `${ORBIT_TEXT(e)}: ${kindText(e)}, ${state}`));
  }
}

function eventList(details, r) {
  details.replaceChildren(el("summary", {}, `all ${r.events.length} events in `
    + `[${fmtv(r.range[0])}, ${fmtv(r.range[1])}]${r.unit === "-" ? "" : ` ${r.unit}`}`));
  if (!r.events.length) return;
  const table = el("table", { class: "events" });
  const head = el("tr");
  for (const h of ["value", "change", "orbit", "event", "above it", "admissible", "stable"]) {
    head.append(el("th", {}, h));
  }
  table.append(head);
  for (const e of r.events) {
    const tr = el("tr");
    for (const c of [withUnit(e.value, r.unit), relChange(e.value, r.value), ORBIT_TEXT(e),
      kindText(e), e.becomes, e.admissible ?? "—", e.stable ?? "—"]) {
      tr.append(el("td", {}, String(c)));
    }
    table.append(tr);
  }
  details.append(table);
}

async function postJSONStatus(path, body) {
  // like postJSON, but never throws: {ok, status, data | message}
  try {
    const res = await fetch(path, {
      method: "POST",
      headers: { "Content-Type": "application/json", Accept: "application/json" },
      body: JSON.stringify(body),
    });
    let data = null;
    try { data = await res.json(); } catch (_) { /* not JSON */ }
    if (res.ok && data) return { ok: true, status: res.status, data };
    const detail = data && Array.isArray(data.detail)
      ? data.detail.map((d) => d.msg || JSON.stringify(d)).join("\n")
      : (data && data.detail) || res.statusText;
    return { ok: false, status: res.status, message: `${res.status}: ${detail}` };
  } catch (err) {
    return { ok: false, status: 0, message: `request failed: ${err.message || err}` };
  }
}

async function boundaryRow(tr, pump, parameter, value, opts) {
  const [below, above, all, state] = ["below", "above", "all", "state"].map(
    (c) => tr.querySelector(`.${c}`));
  const body = { ...pump, parameter, range: searchRange(parameter, value, opts.span),
    m_max: opts.m_max };
  // unchecked: p111 false (fast); checked: p111 left at its default (true), so that a search past
  // the request's budget still answers every other event, with p111_status "budget"
  if (!opts.p111) body.p111 = false;
  tr.dataset.state = "busy";
  state.textContent = "computing…";
  const r = await postJSONStatus("/v1/boundaries", body);
  if (!r.ok) {
    below.replaceChildren(); above.replaceChildren(); all.replaceChildren();
    state.textContent = r.message;
    state.className = "state error";
    tr.dataset.state = "error";
    return;
  }
  const d = r.data;
  tr.querySelector(".own").textContent = withUnit(d.value, d.unit);
  const lower = d.events.filter((e) => e.value < d.value);
  const upper = d.events.filter((e) => e.value > d.value);
  nearestCell(below, lower.reverse(), d.value, d.unit, "below");
  nearestCell(above, upper, d.value, d.unit, "above");
  const details = el("details", { class: "all-events" });
  eventList(details, d);
  all.replaceChildren(details);
  state.className = "state";
  state.textContent = {
    complete: "with P(1,1,1)", skipped: "no P(1,1,1)",
    budget: "P(1,1,1) left out: its search did not fit the request's compute budget",
  }[d.p111_status];
  tr.dataset.state = "done";
}

async function envelopeInto(pump) {
  const out = $("envelope-result");
  const lo = Number($("env-lo").value);
  const hi = Number($("env-hi").value);
  const exponent = Number($("env-exponent").value);
  const body = { design: pump.design, speed_rpm: [lo, hi], drag_law: { exponent }, points: 201 };
  out.className = "";
  out.textContent = "computing…";
  $("envelope").dataset.state = "busy";
  const generation = ++envelopeGeneration;
  const plot = plotInto($("plot-envelope"), "/v1/plots/envelope", body);
  const r = await postJSONStatus("/v1/envelope", { ...body, points: 0 });
  if (generation !== envelopeGeneration) return;
  if (!r.ok) {
    out.className = "error";
    out.textContent = r.message;
  } else {
    const d = r.data;
    const w = d.worst;
    const rattle = d.rattle_speeds.map(([a, b]) => `${fmtv(a, 5)}–${fmtv(b, 5)}`).join(", ");
    out.replaceChildren(
      el("span", { id: "env-worst" }, `worst margin ${w.margin === null ? "unbounded" : fmtv(w.margin)}`
        + ` at ${fmtv(w.speed_rpm, 5)} rpm (eccentricity_crit ${fmtv(w.eccentricity_crit)} m)`), "; ",
      el("span", { id: "env-rattle" }, d.silent_everywhere ? "silent at every speed"
        : `rattle speeds [rpm]: ${rattle}`), ".");
  }
  await plot;
  if (generation === envelopeGeneration) $("envelope").dataset.state = r.ok ? "done" : "error";
}

let lastPump = null;
let envelopeGeneration = 0;  // a newer envelope request makes older answers stale

async function boundariesPanel(req, report) {
  const k = req.design ? "design" : "model";
  const pump = { [k]: req[k] };
  const span = Number($("bnd-span").value);
  const opts = { m_max: req.m_max ?? Number($("m_max").value), p111: $("bnd-p111").checked, span };
  lastPump = { req, report };
  const panel = $("boundaries");
  panel.hidden = false;
  $("bnd-what").textContent = `${k === "design" ? "The design" : "The model"}, each parameter `
    + `moved alone from value/${span} to value×${span} (inside its accepted range), `
    + `P(m,1,0) with m ≤ ${opts.m_max}.`;
  const tbody = $("bnd-table").querySelector("tbody");
  tbody.replaceChildren();
  panel.dataset.state = "busy";
  const jobs = [];
  let jobsRow = null;  // this call's first row: gone from the table when a newer call redrew it
  for (const p of BOUNDARY_PARAMETERS[k]) {
    const tr = el("tr", { id: `bnd-${p}`, "data-parameter": p });
    const margins = el("td", { class: "margins" });
    // the report's own margins: the nearest boundary that changes what the pump can do
    for (const dir of ["down", "up"]) {
      const g = (report.margins || []).find((x) => x.parameter === p && x.direction === dir);
      if (!g) continue;
      if (margins.childNodes.length) margins.append(el("br"));
      // a margin without a boundary in its searched range (the same factor 10) is one line
      margins.append(g.event ? el("span", { class: `margin-${dir}` }, g.text)
        : el("span", { class: `margin-${dir} ev-none`, title: g.text }, `${dir}: none in range`));
    }
    tr.append(el("th", {}, p), el("td", { class: "own" }, fmtv(req[k][p])),
      el("td", { class: "below" }), el("td", { class: "above" }), margins,
      el("td", { class: "all" }), el("td", { class: "state" }));
    tbody.append(tr);
    jobsRow = jobsRow || tr;
    // all rows at once: the panel fills as the answers come
    jobs.push(boundaryRow(tr, pump, p, req[k][p], opts));
  }
  $("envelope").hidden = k !== "design";
  if (k === "design") {
    const n = req.design.speed_rpm;
    $("env-lo").value = String(Math.max(1, n / span));
    $("env-hi").value = String(Math.min(1e6, n * span));
    jobs.push(envelopeInto(pump));
  }
  await Promise.all(jobs);
  if (tbody.contains(jobsRow)) panel.dataset.state = "done";
}

function initBoundaries() {
  const params = new URLSearchParams(window.location.search);
  if (params.has("span")) $("bnd-span").value = params.get("span");
  if (params.get("p111") === "1") $("bnd-p111").checked = true;
  window.gearRattle.addPanel(boundariesPanel);
  const redo = () => { if (lastPump) boundariesPanel(lastPump.req, lastPump.report); };
  $("bnd-redo").addEventListener("click", redo);
  $("bnd-p111").addEventListener("change", redo);
  $("env-redo").addEventListener("click", () => {
    if (lastPump && lastPump.req.design) envelopeInto({ design: lastPump.req.design });
  });
}

initBoundaries();
init();
