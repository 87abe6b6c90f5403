// The handsynth page: three tabs over the JSON API. Plain JavaScript, no framework, no network
// beyond this server. Every number shown comes from the API; nothing is computed here.
"use strict";

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------- errors and requests

/** Shows an API error (or hides the box when `message` is empty). */
function showError(message) {
  const box = $("error");
  box.textContent = message || "";
  box.hidden = !message;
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

async function loadContacts() {
  try {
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
  } catch (e) {
    showError(e.message);
  }
}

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

async function runSynthesis() {
  const params = synthesisParams();
  const body = $("structures").tBodies[0];
  try {
    const answer = await api("synthesize", params);
    showError("");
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
  } catch (e) {
    showError(e.message);
  }
}

async function showChecks(structure, row) {
  for (const r of row.parentNode.children) r.classList.toggle("selected", r === row);
  const p = lastSynthesis || synthesisParams();
  try {
    const answer = await api("mobility", {
      joints: structure.joints.join(","),
      "contact-dof": structure.contact_dof.join(","),
      planar: p.planar,
      mobility: p.mobility,
      fingers: p.fingers,
    });
    showError("");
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
  } catch (e) {
    showError(e.message);
  }
}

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
  return { "base-side": v["base-side"], links: `${v.l1},${v.l2}`, "grasp-radius": v["grasp-radius"] };
}

const redrawWorkspace = latestWins(async () => {
  workspaceShown = true;
  const v = workspaceValues();
  const params = { ...handParams(v), phi: v.phi };
  const body = handFile ? handFile.text : null;
  const started = performance.now();
  try {
    const { answer, svg } = await view("workspace", params, body);
    const ms = performance.now() - started;
    showError("");
    $("plot").innerHTML = svg;
    $("plot").dataset.phi = v.phi;
    $("outcome").textContent = answer.outcome;
    $("area").textContent = fmt(answer.area);
    $("area").dataset.value = String(answer.area);
    $("witness").textContent = answer.witness
      ? `P = (${fmt(answer.witness.point[0] ?? answer.witness.point.x, 4)}, ${fmt(answer.witness.point[1] ?? answer.witness.point.y, 4)})`
      : "none: the workspace is empty";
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
  } catch (e) {
    showError(e.message);
  }
});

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
$("ws-form").addEventListener("submit", (ev) => ev.preventDefault());

$("ws-hand").addEventListener("change", async () => {
  const file = $("ws-hand").files[0];
  if (!file) return;
  handFile = { name: file.name, text: await file.text() };
  $("ws-hand-name").textContent = `using ${file.name}`;
  $("ws-symmetric").hidden = false;
  for (const k of KEYS.slice(0, 4)) $(`ws-${k}`).disabled = $(`ws-${k}-range`).disabled = true;
  redrawWorkspace();
});
$("ws-symmetric").addEventListener("click", () => {
  handFile = null;
  $("ws-hand").value = "";
  $("ws-hand-name").textContent = "";
  $("ws-symmetric").hidden = true;
  for (const k of KEYS.slice(0, 4)) $(`ws-${k}`).disabled = $(`ws-${k}-range`).disabled = false;
  redrawWorkspace();
});

/** Puts a design into the Workspace tab and shows it. */
function loadDesign(design) {
  handFile = null;
  for (const [k, value] of Object.entries(design)) {
    $(`ws-${k}`).value = value;
    $(`ws-${k}-range`).value = value;
  }
  selectTab("workspace");
  redrawWorkspace();
}

// ---------------------------------------------------------------- Atlas

/** A colour for t in [0, 1]: dark blue through teal to yellow; grey for zero. */
function colour(t) {
  const stops = [
    [68, 1, 84],
    [59, 82, 139],
    [33, 145, 140],
    [94, 201, 98],
    [253, 231, 37],
  ];
  const x = Math.min(1, Math.max(0, t)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  const c = stops[i].map((a, j) => Math.round(a + (stops[i + 1][j] - a) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

async function runAtlas() {
  const params = {
    "base-side": $("a-base-side").value.trim(),
    "grasp-radius": $("a-grasp-radius").value.trim(),
    l1: $("a-l1").value.trim(),
    l2: $("a-l2").value.trim(),
    grid: $("a-grid").value.trim(),
    metric: $("a-metric").value,
    phi: $("a-metric").value === "area" ? $("a-phi").value.trim() : "",
  };
  try {
    const text = await call("/csv/atlas", params);
    showError("");
    const lines = text.trim().split("\n");
    const column = lines[0].split(",")[2];
    const cells = lines.slice(1).map((line) => line.split(",").map(Number));
    const l1s = [...new Set(cells.map((c) => c[0]))];
    const l2s = [...new Set(cells.map((c) => c[1]))];
    const max = Math.max(...cells.map((c) => c[2]));
    const size = Math.max(8, Math.floor(480 / Math.max(l1s.length, l2s.length)));
    const ns = "http://www.w3.org/2000/svg";
    const pad = 48;
    const svg = document.createElementNS(ns, "svg");
    const w = pad + l1s.length * size + 110;
    const h = l2s.length * size + pad;
    svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
    svg.setAttribute("width", w);
    svg.setAttribute("height", h);
    for (const [l1, l2, value] of cells) {
      const i = l1s.indexOf(l1);
      const j = l2s.indexOf(l2);
      const rect = document.createElementNS(ns, "rect");
      rect.setAttribute("x", pad + i * size);
      rect.setAttribute("y", (l2s.length - 1 - j) * size);
      rect.setAttribute("width", size - 1);
      rect.setAttribute("height", size - 1);
      rect.setAttribute("fill", value > 0 ? colour(max > 0 ? value / max : 0) : "#ddd");
      rect.setAttribute("class", "cell");
      rect.dataset.l1 = l1;
      rect.dataset.l2 = l2;
      const title = document.createElementNS(ns, "title");
      title.textContent = `l1 = ${l1}, l2 = ${l2}: ${column} = ${fmt(value)}`;
      rect.appendChild(title);
      rect.addEventListener("click", () =>
        loadDesign({
          "base-side": params["base-side"],
          "grasp-radius": params["grasp-radius"],
          l1,
          l2,
          ...(params.phi !== "" ? { phi: params.phi } : {}),
        }),
      );
      svg.appendChild(rect);
    }
    const label = (x, y, text, anchor, rotate) => {
      const t = document.createElementNS(ns, "text");
      t.setAttribute("x", x);
      t.setAttribute("y", y);
      t.setAttribute("text-anchor", anchor);
      if (rotate) t.setAttribute("transform", `rotate(-90 ${x} ${y})`);
      t.textContent = text;
      svg.appendChild(t);
    };
    const bottom = l2s.length * size;
    label(pad, bottom + 16, fmt(l1s[0], 4), "start");
    label(pad + l1s.length * size, bottom + 16, fmt(l1s[l1s.length - 1], 4), "end");
    label(pad + (l1s.length * size) / 2, bottom + 36, "l1 (proximal link)", "middle");
    label(pad - 6, bottom, fmt(l2s[0], 4), "end");
    label(pad - 6, 12, fmt(l2s[l2s.length - 1], 4), "end");
    label(16, bottom / 2, "l2 (distal link)", "middle", true);
    // The colour scale: a bar from 0 to the largest value, and grey for zero.
    const barX = pad + l1s.length * size + 16;
    const steps = 40;
    for (let k = 0; k < steps; k++) {
      const rect = document.createElementNS(ns, "rect");
      rect.setAttribute("x", barX);
      rect.setAttribute("y", (bottom * (steps - 1 - k)) / steps);
      rect.setAttribute("width", 16);
      rect.setAttribute("height", bottom / steps + 0.5);
      rect.setAttribute("fill", colour(k / (steps - 1)));
      svg.appendChild(rect);
    }
    label(barX + 20, 12, fmt(max, 4), "start");
    label(barX + 20, bottom - 4, "0", "start");
    const zero = document.createElementNS(ns, "rect");
    zero.setAttribute("x", barX);
    zero.setAttribute("y", bottom + 8);
    zero.setAttribute("width", 16);
    zero.setAttribute("height", 12);
    zero.setAttribute("fill", "#ddd");
    svg.appendChild(zero);
    label(barX + 20, bottom + 19, "zero", "start");
    label(barX + 8, bottom + 36, column, "middle");
    $("heatmap").replaceChildren(svg);
    const nonzero = cells.filter((c) => c[2] > 0).length;
    $("a-summary").textContent = `${cells.length} designs, ${nonzero} with a non-zero ${column}; largest ${fmt(max)}. Grey: zero.`;
  } catch (e) {
    showError(e.message);
  }
}

$("atlas-form").addEventListener("submit", (ev) => {
  ev.preventDefault();
  runAtlas();
});

// ---------------------------------------------------------------- start

loadContacts();
runSynthesis();
