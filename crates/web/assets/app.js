// The handsynth page: three tabs over the JSON API. Plain JavaScript, no framework, no network
// beyond this server. Every number shown comes from the API, and every picture is the API's SVG;
// nothing is computed here but which atlas cell a click is on (from the heat map's own data-
// attributes) and that cell's l1 and l2, rounded to the grid's precision.
"use strict";

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------- errors and requests

/** The error of each tab's latest failed request (tab name -> { message, request }). */
const errors = new Map();
/** Requests started so far: each request's number tells which errors are older than it. */
let requests = 0;
/** The tab on show. */
let currentTab = "synthesis";

/** Shows the error of the tab on show, or hides the box when it has none. */
function showErrors() {
  const box = $("error");
  const error = errors.get(currentTab);
  box.textContent = error ? error.message : "";
  box.hidden = !error;
  if (error) box.dataset.tab = currentTab;
  else delete box.dataset.tab;
}

/** Runs `task`, a request of tab `tab`. If it fails, its error is that tab's (shown while the
 * tab is). If it succeeds, every error of a request started before it is stale and cleared,
 * whichever tab raised it; an error of a request started later stays. */
async function attempt(tab, task) {
  const request = ++requests;
  try {
    await task();
    for (const [t, error] of errors) if (error.request < request) errors.delete(t);
  } catch (e) {
    errors.set(tab, { message: e.message, request });
  }
  showErrors();
}

/** The query string of `params` (entries whose value is "" or null are left out). */
function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    if (v !== "" && v !== null && v !== undefined) q.append(k, String(v));
  }
  return q.toString();
}

/** Fetches `path?params` (POSTing `body` when given); resolves to the text, or throws the
 * API's one-line error. */
async function call(path, params, body) {
  const headers = { "content-type": "text/plain" };
  // The server names an uploaded hand by its own file name, in titles and messages.
  if (body != null && handFile) headers["x-hand-name"] = handFile.name;
  const init = body == null ? {} : { method: "POST", body, headers };
  const response = await fetch(`${path}?${query(params)}`, init);
  const text = await response.text();
  if (!response.ok) {
    let message = `${response.status} ${response.statusText}`;
    try {
      message = JSON.parse(text).error || message;
    } catch (_) {
      // not JSON: keep the status line
    }
    throw new Error(message);
  }
  return text;
}

const api = async (command, params, body) => JSON.parse(await call(`/api/${command}`, params, body));

/** The answer and the picture of one computation: `{answer, svg}`. */
const view = async (command, params, body) => JSON.parse(await call(`/view/${command}`, params, body));

/** Number formatting that keeps small values readable. */
function fmt(x, digits = 6) {
  if (typeof x !== "number") return String(x);
  if (x === 0) return "0";
  return Number(x.toPrecision(digits)).toString();
}

/** Runs `task` at most once at a time: a call while one runs marks it to run again (once)
 * with the latest state, so a fast slider never queues requests. */
function latestWins(task) {
  let running = false;
  let again = false;
  const run = async () => {
    if (running) {
      again = true;
      return;
    }
    running = true;
    try {
      await task();
    } finally {
      running = false;
      if (again) {
        again = false;
        run();
      }
    }
  };
  return run;
}

// ---------------------------------------------------------------- tabs

function selectTab(name) {
  currentTab = name;
  showErrors();
  for (const button of document.querySelectorAll("nav [data-tab]")) {
    const on = button.dataset.tab === name;
    button.setAttribute("aria-selected", String(on));
    $(`panel-${button.dataset.tab}`).hidden = !on;
  }
  if (name === "workspace" && !workspaceShown) redrawWorkspace();
}

for (const button of document.querySelectorAll("nav [data-tab]")) {
  button.addEventListener("click", () => selectTab(button.dataset.tab));
}

// ---------------------------------------------------------------- Synthesis

let lastSynthesis = null;

const loadContacts = () =>
  attempt("synthesis", async () => {
    const table = await api("contacts", {});
    const rows = Array.isArray(table) ? table : table.contacts || [];
    const select = $("s-contact");
    for (const row of rows) {
      if (!row.name) continue;
      const option = document.createElement("option");
      option.value = row.name;
      option.textContent = row.name;
      select.appendChild(option);
    }
  });

function synthesisParams() {
  const contact = $("s-contact").value;
  return {
    mobility: $("s-mobility").value.trim(),
    fingers: $("s-fingers").value.trim(),
    contact: contact,
    "contact-dof": contact ? "" : $("s-dof").value.trim(),
    planar: $("s-planar").checked ? "true" : "",
    mixed: $("s-mixed").checked ? "true" : "",
  };
}

const runSynthesis = () =>
  attempt("synthesis", async () => {
    const params = synthesisParams();
    const body = $("structures").tBodies[0];
    const answer = await api("synthesize", params);
    lastSynthesis = params;
    const structures = answer.structures || [];
    body.replaceChildren();
    for (const s of structures) {
      const tr = document.createElement("tr");
      for (const cell of [s.mobility, s.fingers, s.contact_dof.join(","), s.joints.join(",")]) {
        const td = document.createElement("td");
        td.textContent = cell;
        tr.appendChild(td);
      }
      tr.tabIndex = 0;
      tr.addEventListener("click", () => showChecks(s, tr));
      tr.addEventListener("keydown", (ev) => {
        if (ev.key === "Enter") showChecks(s, tr);
      });
      body.appendChild(tr);
    }
    $("s-summary").textContent = `${structures.length} admissible structure${structures.length === 1 ? "" : "s"}`;
  });

const showChecks = (structure, row) =>
  attempt("synthesis", async () => {
    for (const r of row.parentNode.children) r.classList.toggle("selected", r === row);
    const p = lastSynthesis || synthesisParams();
    const answer = await api("mobility", {
      joints: structure.joints.join(","),
      "contact-dof": structure.contact_dof.join(","),
      planar: p.planar,
      mobility: p.mobility,
      fingers: p.fingers,
    });
    const box = $("checks");
    box.replaceChildren();
    const h = document.createElement("h3");
    h.textContent = `joints ${structure.joints.join(",")}, contact DOF ${structure.contact_dof.join(",")}: ` +
      `F = ${answer.mobility}, ${answer.admissible ? "admissible" : "not admissible"}`;
    box.appendChild(h);
    const table = document.createElement("table");
    table.id = "checks-table";
    const head = table.createTHead().insertRow();
    for (const t of ["condition", "report's Eq.", "statement", "holds"]) {
      const th = document.createElement("th");
      th.textContent = t;
      head.appendChild(th);
    }
    const tbody = table.createTBody();
    for (const c of answer.checks || []) {
      const tr = tbody.insertRow();
      tr.insertCell().textContent = (c.condition || "").replaceAll("_", " ");
      tr.insertCell().textContent = c.equation || "";
      tr.insertCell().textContent = c.statement || "";
      const cell = tr.insertCell();
      cell.textContent = c.holds ? "yes" : "NO";
      cell.className = c.holds ? "good" : "bad";
    }
    box.appendChild(table);
  });

$("synth-form").addEventListener("submit", (ev) => {
  ev.preventDefault();
  runSynthesis();
});
$("s-contact").addEventListener("change", () => {
  $("s-dof").disabled = $("s-contact").value !== "";
});

// ---------------------------------------------------------------- Workspace

const KEYS = ["base-side", "l1", "l2", "grasp-radius", "phi"];
let handFile = null; // { name, text } once a hand file is uploaded
let workspaceShown = false;
let profileKey = null;

function workspaceValues() {
  const v = {};
  for (const k of KEYS) v[k] = $(`ws-${k}`).value.trim();
  return v;
}

/** The query for the workspace and orientation commands (without φ for the latter). */
function handParams(v) {
  if (handFile) return {};
  const params = { "base-side": v["base-side"], links: `${v.l1},${v.l2}`, "grasp-radius": v["grasp-radius"] };
  // Limits: a joint left empty turns freely (a full turn is no limit).
  const [t1, t2, psi] = ["theta1", "theta2", "psi"].map((k) => $(`ws-${k}`).value.trim());
  if (t1 || t2) params["joint-limits"] = `${t1 || "-180..180"},${t2 || "-180..180"}`;
  if (psi) params["contact-limits"] = psi;
  if ($("ws-object").checked) params.object = "triangle";
  return params;
}

/** What the interference check says of the pose shown (hands with limits or an object). */
function interferenceText(witness) {
  const i = witness && witness.interference;
  if (!i) return witness ? "not checked: no limits and no object" : "";
  const at = "checked at the pose shown, not over the region";
  const found = i.search && i.search.found ? `; the deepest pose collided, a free one of ${i.search.points} searched is shown` : "";
  if (!i.collisions.length) return `none (${at}${found})`;
  const list = i.collisions.map((c) => {
    const w = c.with === "object" ? "the object" : `finger ${c.with.link.finger} link ${c.with.link.link}`;
    return `finger ${c.link.finger} link ${c.link.link} × ${w} (${fmt(c.depth, 3)})`;
  });
  const none = i.search ? `; no free pose among ${i.search.points} points searched` : "";
  return `${list.join(", ")} (${at}${none})`;
}

/** What the answer says of the actuation: the loci of the pose's mode and its conditioning. */
function singularitiesText(answer) {
  const a = answer.actuation;
  if (!a) return "choose the actuated joints to trace the Type II loci";
  if (a.redundant) return `redundant: ${a.actuators} actuators for mobility ${a.mobility}, no curves`;
  const c = answer.conditioning;
  const mode = c ? c.mode : answer.singularities.length ? answer.singularities[0].mode : [];
  const loci = answer.singularities.find((m) => m.mode.join() === mode.join());
  const signs = mode.map((s) => (s > 0 ? "+" : "−")).join(",");
  const curves = loci ? `${loci.curves.length} curve(s) in mode (${signs}), the pose's` : "none";
  if (loci && loci.everywhere) return `mode (${signs}), the pose's, is singular everywhere at this φ`;
  const f = answer.singularity_free;
  const free = !f
    ? ""
    : f.area === null
      ? `; no singularity-free part: ${f.why}`
      : `; singularity-free from the pose: area ${fmt(f.area, 4)} ± ${f.error_bound.toExponential(1)}`;
  return c ? `${curves}; global conditioning index ${fmt(c.gci, 3)} (L = ${fmt(c.characteristic_length, 3)})${free}` : curves;
}

const redrawWorkspace = latestWins(() =>
  attempt("workspace", async () => {
    workspaceShown = true;
    const v = workspaceValues();
    const params = { ...handParams(v), phi: v.phi };
    const body = handFile ? handFile.text : null;
    const started = performance.now();
    // The actuation is the workspace's alone (not the orientation profile's).
    const actuated = $("ws-actuated").value;
    const { answer, svg } = await view("workspace", actuated ? { ...params, actuated } : params, body);
    const ms = performance.now() - started;
    $("plot").innerHTML = svg;
    $("plot").dataset.phi = v.phi;
    $("outcome").textContent = answer.outcome;
    $("area").textContent = fmt(answer.area);
    $("area").dataset.value = String(answer.area);
    $("witness").textContent = answer.witness
      ? `P = (${fmt(answer.witness.point[0] ?? answer.witness.point.x, 4)}, ${fmt(answer.witness.point[1] ?? answer.witness.point.y, 4)})`
      : "none: the workspace is empty";
    $("interference").textContent = interferenceText(answer.witness);
    $("singularities").textContent = singularitiesText(answer);
    $("latency").textContent = `${ms.toFixed(0)} ms`;
    const c = answer.report_criterion;
    if (c) {
      $("crit-report").textContent = c.eq20_holds ? "non-empty (Eq. 20 holds)" : "infeasible (Eq. 20 fails)";
      $("crit-exact").textContent = c.exact_nonempty ? `non-empty (area ${fmt(answer.area, 4)})` : "empty";
      $("crit-radius").textContent = fmt(c.circumradius);
      const disagree = c.eq20_holds !== c.exact_nonempty;
      $("criterion").classList.toggle("disagree", disagree);
    } else {
      for (const id of ["crit-report", "crit-radius"]) $(id).textContent = "only for the report's symmetric hand";
      $("crit-exact").textContent = answer.empty ? "empty" : "non-empty";
      $("criterion").classList.remove("disagree");
    }
    await redrawProfile(params, body);
  }),
);

/** The orientation profile, redrawn only when the hand (not φ) changes. */
async function redrawProfile(params, body) {
  const { phi, ...hand } = params;
  const key = JSON.stringify(hand) + (body || "");
  if (key === profileKey) return;
  const { answer, svg } = await view("orientation", hand, body);
  profileKey = key;
  $("profile").innerHTML = svg;
  const intervals = answer.intervals_deg.map(([a, b]) => `[${fmt(a, 5)}°, ${fmt(b, 5)}°]`);
  $("intervals").textContent = intervals.length
    ? `The object can be held at φ in ${intervals.join(" ∪ ")}: ${fmt(answer.total_deg, 5)}° in all.`
    : "The object cannot be held at any orientation.";
}

for (const k of KEYS) {
  const range = $(`ws-${k}-range`);
  const number = $(`ws-${k}`);
  range.addEventListener("input", () => {
    number.value = range.value;
    redrawWorkspace();
  });
  number.addEventListener("input", () => {
    if (number.value !== "" && Number.isFinite(Number(number.value))) range.value = number.value;
    redrawWorkspace();
  });
}
for (const k of ["theta1", "theta2", "psi"]) $(`ws-${k}`).addEventListener("change", () => redrawWorkspace());
$("ws-object").addEventListener("change", () => redrawWorkspace());
$("ws-actuated").addEventListener("change", () => redrawWorkspace());
$("ws-form").addEventListener("submit", (ev) => ev.preventDefault());

$("ws-hand").addEventListener("change", async () => {
  const file = $("ws-hand").files[0];
  if (!file) return;
  handFile = { name: file.name, text: await file.text() };
  $("ws-hand-name").textContent = `using ${file.name}`;
  $("ws-symmetric").hidden = false;
  for (const k of KEYS.slice(0, 4)) $(`ws-${k}`).disabled = $(`ws-${k}-range`).disabled = true;
  $("ws-limits").disabled = true; // the file has its own limits and [object]
  redrawWorkspace();
});
/** Forgets an uploaded hand file: the sliders describe the hand again. */
function useSymmetricHand() {
  handFile = null;
  $("ws-hand").value = "";
  $("ws-hand-name").textContent = "";
  $("ws-symmetric").hidden = true;
  for (const k of KEYS.slice(0, 4)) $(`ws-${k}`).disabled = $(`ws-${k}-range`).disabled = false;
  $("ws-limits").disabled = false;
}
$("ws-symmetric").addEventListener("click", () => {
  useSymmetricHand();
  redrawWorkspace();
});

/** Puts a design into the Workspace tab and shows it. */
function loadDesign(design) {
  useSymmetricHand();
  for (const [k, value] of Object.entries(design)) {
    $(`ws-${k}`).value = value;
    $(`ws-${k}-range`).value = value;
  }
  selectTab("workspace");
  redrawWorkspace();
}

// ---------------------------------------------------------------- Atlas

/** The decimals of a grid of `n` values from `a` to `b`: the fewest that write `a` and the
 * step exactly (to a billionth of a step), or, when the step has no short decimal, those that
 * resolve a hundredth of a step. A 15-value grid over 0.1..1.5 has step 0.1: one decimal. */
function gridDecimals(a, b, n) {
  const step = n > 1 ? Math.abs(b - a) / (n - 1) : 0;
  if (!(step > 0)) return null; // one value: the one asked for, as it was written
  const most = Math.min(15, Math.max(0, Math.ceil(-Math.log10(step / 100))));
  const exact = (v, d) => Math.abs(Number(v.toFixed(d)) - v) <= 1e-9 * step;
  for (let d = 0; d < most; d++) if (exact(a, d) && exact(step, d)) return d;
  return most;
}

/** The `n` values of a grid axis from `a` to `b`, as the atlas computes them (both ends exact),
 * rounded to the grid's decimals. */
function gridValues([a, b], n) {
  const d = gridDecimals(a, b, n);
  return Array.from({ length: n }, (_, i) => {
    const v = i === 0 ? a : i === n - 1 ? b : a + (b - a) * (i / (n - 1));
    return d === null ? v : Number(v.toFixed(d));
  });
}

/** Lays a transparent target over each cell of the heat map `svg` (as its plot area's `data-`
 * attributes place them), holding the cell's rounded l1 and l2; a click on it calls
 * `pick({l1, l2})`. The picture itself is the server's. */
function cellTargets(svg, pick, [xName, yName] = ["l1", "l2"]) {
  const frame = svg.querySelector("rect.plot-area");
  if (!frame) return;
  const columns = Number(frame.dataset.columns);
  const rows = Number(frame.dataset.rows);
  const range = (text) => (text || "").split(" ").map(Number);
  const l1s = gridValues(range(frame.dataset.xRange), columns);
  const l2s = gridValues(range(frame.dataset.yRange), rows);
  const x = frame.x.baseVal.value;
  const y = frame.y.baseVal.value;
  const w = frame.width.baseVal.value / columns;
  const h = frame.height.baseVal.value / rows;
  const ns = "http://www.w3.org/2000/svg";
  const layer = document.createElementNS(ns, "g");
  layer.setAttribute("class", "cells");
  for (let c = 0; c < columns; c++) {
    for (let r = 0; r < rows; r++) {
      const [l1, l2] = [l1s[c], l2s[r]];
      if (!Number.isFinite(l1) || !Number.isFinite(l2)) continue;
      const rect = document.createElementNS(ns, "rect");
      rect.setAttribute("x", x + c * w);
      rect.setAttribute("y", y + (rows - 1 - r) * h);
      rect.setAttribute("width", w);
      rect.setAttribute("height", h);
      rect.setAttribute("class", "cell");
      rect.setAttribute("fill", "transparent");
      rect.setAttribute("pointer-events", "all");
      rect.dataset.l1 = String(l1);
      rect.dataset.l2 = String(l2);
      const title = document.createElementNS(ns, "title");
      title.textContent = `${xName} = ${l1}, ${yName} = ${l2}: click to load this design`;
      rect.appendChild(title);
      rect.addEventListener("click", () => pick({ l1, l2 }));
      layer.appendChild(rect);
    }
  }
  svg.appendChild(layer);
}

/** Shows the inputs of the chosen axes: the links' at a palm, or the proportions' at a total. */
function showAtlasAxes() {
  const proportions = $("a-axes").value === "proportions";
  for (const el of document.querySelectorAll(".a-links")) el.hidden = proportions;
  for (const el of document.querySelectorAll(".a-proportions")) el.hidden = !proportions;
}
$("a-axes").addEventListener("change", showAtlasAxes);

const runAtlas = () =>
  attempt("atlas", async () => {
    const proportions = $("a-axes").value === "proportions";
    const axes = proportions
      ? { "total-length": $("a-total").value.trim(), ratio: $("a-ratio").value.trim(), palm: $("a-palm").value.trim() }
      : { "base-side": $("a-base-side").value.trim(), l1: $("a-l1").value.trim(), l2: $("a-l2").value.trim() };
    const params = {
      ...axes,
      "grasp-radius": $("a-grasp-radius").value.trim(),
      grid: $("a-grid").value.trim(),
      metric: $("a-metric").value,
      phi: $("a-metric").value === "area" ? $("a-phi").value.trim() : "",
    };
    // One computation: the answer, and the heat map that `handsynth atlas --svg` draws.
    const { answer, svg } = await view("atlas", params);
    const box = $("heatmap");
    box.innerHTML = svg;
    // A cell is (l1, l2), or (l2/l1, L/l3) made a design at the total length.
    const design = ({ l1: x, l2: y }) => {
      if (!proportions) return { "base-side": params["base-side"], l1: x, l2: y };
      const total = Number(params["total-length"]);
      const l3 = Number(params["grasp-radius"]);
      const round = (v) => Number(v.toPrecision(9));
      return { "base-side": round(y * l3), l1: round(total / (1 + x)), l2: round((total * x) / (1 + x)) };
    };
    cellTargets(
      box.querySelector("svg"),
      (cell) =>
        loadDesign({
          ...design(cell),
          "grasp-radius": params["grasp-radius"],
          ...(params.phi !== "" ? { phi: params.phi } : {}),
        }),
      proportions ? ["l2/l1", "L/l3"] : ["l1", "l2"],
    );
    const b = answer.best;
    const at = !b
      ? ""
      : b.l2_over_l1 !== undefined
        ? `l2/l1 = ${fmt(b.l2_over_l1)}, L/l3 = ${fmt(b.palm_over_object)} (l1 = ${fmt(b.l1)}, l2 = ${fmt(b.l2)}, L = ${fmt(b.base_side)})`
        : `l1 = ${fmt(b.l1)}, l2 = ${fmt(b.l2)}`;
    const best = b ? `the best ${fmt(b.value)} at ${at} (ringed)` : `none is better than 0`;
    $("a-summary").textContent =
      `${answer.designs} designs, ${answer.nonzero} with a non-zero ${answer.metric}; ${best}.`;
  });

$("atlas-form").addEventListener("submit", (ev) => {
  ev.preventDefault();
  runAtlas();
});

// ---------------------------------------------------------------- start

loadContacts();
runSynthesis();
