// Design explorer: builds a request from the form (or pasted JSON, or the URL's query string),
// POSTs it to /v1/report and the plot routes, and shows margin, verdict, orbits and figures.
// Query parameters (also listed on the page under "URL parameters"): design or model keys
// (e.g. ?inertia_x=0.06&...), or request=<JSON body>, plus m_max (1..20), kind=design|model,
// and auto=1 to analyse on load. Only the chosen input group is shown and sent.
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
    status.textContent = "Done. Drawing the plots…";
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
    for (const fn of panels) await fn(req, report, $("extensions"));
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

init();
