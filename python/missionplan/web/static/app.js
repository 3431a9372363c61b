// The page of `missionplan serve` (docs/web.md). Every check is the server's:
// this file draws what /api/* returns and sends the user's edits; the
// scenario's text, held here and edited on the server line by line, is the
// one source of truth.
"use strict";

const params = new URLSearchParams(location.search);
const TOKEN = params.get("token");
const $ = (id) => document.getElementById(id);

const S = {
  text: "", path: null, view: null, mode: "select", selected: null,
  plan: null, planJob: null, planText: null, previous: null,
  run: null, frame: 0, playing: false, boxCorner: null, queue: Promise.resolve(),
  editorBusy: false, mapKey: null, savedText: null,
};

// -- the server ----------------------------------------------------------------

async function api(path, body, raw) {
  const headers = {};
  if (TOKEN) headers["X-Missionplan-Token"] = TOKEN;
  const init = { headers };
  if (body !== undefined) {
    init.method = "POST";
    headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  const r = await fetch(path, init);
  if (!r.ok) {
    let msg = `${r.status} ${r.statusText}`;
    try { const j = await r.json(); msg = j.error || msg; } catch (e) { /* not JSON */ }
    throw new Error(msg);
  }
  return raw ? r : r.json();
}

// Edits run one after another, each on the text the previous one left.
function enqueue(fn) {
  S.queue = S.queue.then(fn).catch((e) => showProblem(e.message));
  return S.queue;
}

// What is typed but not yet sent (the quarter-second pause) is sent now,
// before a plan, a run, a save or a download reads the text.
function flushEditor() {
  if (missionTimer !== null) {
    clearTimeout(missionTimer);
    missionTimer = null;
    edit({ kind: "mission", lines: cm.getValue().split("\n") });
  }
  return S.queue;
}

// `op` is an edit, or a function giving it when its turn comes (so that a
// new site's name is chosen after the edits before it).
function edit(op) {
  return enqueue(async () => {
    if (typeof op === "function") op = op();
    const view = await api("/api/edit", { text: S.text, path: S.path, op });
    // The editor keeps what is typed in it; a rename may change the mission
    // (the server renames the site there too), which is then shown.
    const lines = view.mission ? view.mission.lines.join("\n") : "";
    applyView(view, op.kind !== "mission" && missionTimer === null && cm.getValue() !== lines);
    if (op.kind !== "mission") scheduleReach();
  });
}

// -- the map -------------------------------------------------------------------

const map = L.map("map", { crs: L.CRS.Simple, minZoom: -6, maxZoom: 7, zoomSnap: 0.25,
                           attributionControl: false });
map.setView([0, 0], 0);
const layers = {
  image: null, keepout: null, boxes: L.layerGroup().addTo(map),
  previous: L.layerGroup().addTo(map), plan: L.layerGroup().addTo(map),
  points: L.layerGroup().addTo(map), sim: L.layerGroup().addTo(map),
};
L.control.scale({ imperial: false, metric: true }).addTo(map);
// The header may wrap (a status appears, the window narrows): tell Leaflet.
new ResizeObserver(() => map.invalidateSize({ pan: false })).observe($("map"));
const ll = (x, y) => L.latLng(y, x);  // metres: lat is y, lng is x

map.on("mousemove", (e) => {
  $("cursor").textContent = `x ${e.latlng.lng.toFixed(2)}  y ${e.latlng.lat.toFixed(2)} m`;
});

map.on("click", (e) => {
  const x = +e.latlng.lng.toFixed(3), y = +e.latlng.lat.toFixed(3);
  if (S.mode === "site") {
    edit(() => {
      const name = freeName();
      S.selected = "site " + name;
      return { kind: "site", name, x, y, heading: null };
    });
  } else if (S.mode === "start") {
    S.selected = "start";
    edit({ kind: "start", x, y });
  } else if (S.mode === "heading") {
    const f = S.selected;
    const item = f === "start" ? currentStart() : currentSites().find((s) => "site " + s.name === f);
    if (!item) { $("reach").textContent = "heading: select a site or the start first (Select / drag, then click it)"; return; }
    const heading = +(Math.atan2(y - item.y, x - item.x) * 180 / Math.PI).toFixed(1);
    if (f === "start") edit({ kind: "start", x: item.x, y: item.y, heading });
    else edit({ kind: "site", name: item.name, x: item.x, y: item.y, heading });
  } else if (S.mode === "box") {
    if (!S.boxCorner) {
      S.boxCorner = [x, y];
      $("reach").textContent = "box: click the opposite corner";
    } else {
      const [x0, y0] = S.boxCorner;
      S.boxCorner = null;
      edit({ kind: "box", xmin: x0, ymin: y0, xmax: x, ymax: y });
    }
  }
});

function freeName() {
  const names = new Set(currentSites().map((s) => s.name));
  for (let i = 1; ; i++) if (!names.has("S" + i)) return "S" + i;
}

function currentSites() {
  const v = S.view;
  if (!v) return [];
  if (v.scenario) return v.scenario.sites;
  return v.preview.sites.map((s) => ({ ...s, heading: null, avoided: v.preview.avoid.includes(s.name) }));
}

function currentStart() {
  const v = S.view;
  if (!v) return null;
  return v.scenario ? v.scenario.start : v.preview.start;
}

function drawMap(view) {
  const info = view.map;
  const key = info ? info.path + JSON.stringify(info.bounds) : "none";
  if (key === S.mapKey) return;
  S.mapKey = key;
  for (const k of ["image", "keepout"]) if (layers[k]) { map.removeLayer(layers[k]); layers[k] = null; }
  const q = (p, kind) => `/api/map-image?path=${encodeURIComponent(p)}&kind=${kind}` +
                         (TOKEN ? `&token=${encodeURIComponent(TOKEN)}` : "");
  let b = null;
  if (info) {
    const [x0, y0, x1, y1] = info.bounds;
    b = L.latLngBounds(ll(x0, y0), ll(x1, y1));
    layers.image = L.imageOverlay(q(info.path, "map"), b, { className: "mp-map" }).addTo(map);
    layers.image.bringToBack();
  } else if (view.scenario) {
    const [x0, y0, x1, y1] = view.scenario.bounds;
    b = L.latLngBounds(ll(x0, y0), ll(x1, y1));
    layers.image = L.rectangle(b, { color: "#555", weight: 1, fill: true, fillColor: "#fff", fillOpacity: 1 }).addTo(map);
    layers.image.bringToBack();
  }
  if (view.keepout) {
    const [x0, y0, x1, y1] = view.keepout.bounds;
    layers.keepout = L.imageOverlay(q(view.keepout.path, "keepout"),
                                    L.latLngBounds(ll(x0, y0), ll(x1, y1))).addTo(map);
  }
  if (b) map.fitBounds(b, { padding: [10, 10] });
}

function icon(cls, name, heading, extra) {
  const arrow = heading === null || heading === undefined ? "" :
    `<div class="arrow" style="transform: rotate(${-heading}deg)"></div>`;
  return L.divIcon({
    className: `${cls} ${extra || ""}`, iconSize: [14, 14], iconAnchor: [7, 7],
    html: `<div class="dot"></div>${arrow}<span class="label">${escapeHtml(name)}</span>`,
  });
}

function drawPoints() {
  layers.points.clearLayers();
  layers.boxes.clearLayers();
  const v = S.view;
  if (!v) return;
  const points = v.points || {};
  const start = currentStart();
  if (start) {
    const bad = points["start"] ? "bad" : "";
    const sel = S.selected === "start" ? "selected" : "";
    const m = L.marker(ll(start.x, start.y), {
      draggable: true, icon: icon("mp-start", "start", start.heading, `${bad} ${sel}`),
      title: points["start"] || "the start", zIndexOffset: 1000,
    });
    m.on("click", () => select("start"));
    m.on("dragend", () => {
      const p = m.getLatLng();
      S.selected = "start";
      edit({ kind: "start", x: +p.lng.toFixed(3), y: +p.lat.toFixed(3) });
    });
    layers.points.addLayer(m);
  }
  const done = doneSites();
  for (const s of currentSites()) {
    const field = "site " + s.name;
    const cls = [points[field] ? "bad" : "", s.avoided ? "avoided" : "",
                 S.selected === field ? "selected" : "", done.has(s.name) ? "done" : ""].join(" ");
    const m = L.marker(ll(s.x, s.y), {
      draggable: true, icon: icon("mp-site", s.name, s.heading, cls),
      title: points[field] || s.name,
    });
    m.on("click", () => select(field));
    m.on("dragend", () => {
      const p = m.getLatLng();
      S.selected = field;
      edit({ kind: "site", name: s.name, x: +p.lng.toFixed(3), y: +p.lat.toFixed(3) });
    });
    layers.points.addLayer(m);
    if (s.avoided && v.scenario) {
      layers.points.addLayer(L.circle(ll(s.x, s.y), { radius: v.scenario.keepout_radius,
        color: "#c00", weight: 1, dashArray: "4 4", fill: false, interactive: false }));
    }
  }
  if (v.scenario) {
    v.scenario.boxes.forEach((b, i) => {
      const r = L.rectangle(L.latLngBounds(ll(b[0], b[1]), ll(b[2], b[3])),
                            { color: "#333", weight: 1, fillColor: "#555", fillOpacity: 0.6 });
      r.on("click", (e) => {
        L.DomEvent.stopPropagation(e);
        if (S.mode === "select" && confirm(`Delete box ${b.join(" ")}?`)) edit({ kind: "delete_box", index: i });
      });
      layers.boxes.addLayer(r);
    });
    for (const poly of v.scenario.polygons) {
      layers.boxes.addLayer(L.polygon(poly.map(([x, y]) => ll(x, y)),
                                      { color: "#333", weight: 1, fillColor: "#555", fillOpacity: 0.6 }));
    }
  }
}

function select(field) {
  S.selected = field;
  showInspector();
  drawPoints();
}

function showInspector() {
  const f = S.selected;
  let item = null;
  if (f === "start") item = currentStart() && { ...currentStart(), name: "start" };
  else if (f) item = currentSites().find((s) => "site " + s.name === f);
  $("inspector").hidden = !item;
  if (!item) return;
  $("site-name").value = item.name;
  $("site-name").disabled = f === "start";
  $("site-x").value = item.x;
  $("site-y").value = item.y;
  $("site-heading").value = item.heading === null || item.heading === undefined ? "" : +item.heading.toFixed(1);
  $("avoid-label").hidden = f === "start";
  $("site-avoided").checked = !!item.avoided;
  $("site-delete").hidden = f === "start";
}

$("site-apply").onclick = () => {
  const f = S.selected;
  if (!f) return;
  // Numbers go as numbers; anything else as typed, for the server to say
  // which field is wrong.
  const num = (v) => (v.trim() !== "" && !isNaN(Number(v)) ? Number(v) : v);
  const h = $("site-heading").value.trim();
  const heading = h === "" ? null : num(h);
  const x = num($("site-x").value), y = num($("site-y").value);
  if (f === "start") { edit({ kind: "start", x, y, heading }); return; }
  const name = f.slice(5);
  const newName = $("site-name").value.trim();
  edit({ kind: "site", name, x, y, heading, new_name: newName !== name ? newName : null });
  if (newName !== name) S.selected = "site " + newName;
  const avoid = (S.view.scenario ? S.view.scenario.avoid : S.view.preview.avoid).filter((n) => n !== name);
  const was = currentSites().find((s) => s.name === name);
  if ($("site-avoided").checked !== !!(was && was.avoided)) {
    if ($("site-avoided").checked) avoid.push(newName);
    edit({ kind: "avoid", names: avoid });
  }
};

$("site-delete").onclick = () => {
  const f = S.selected;
  if (!f || f === "start") return;
  S.selected = null;
  edit({ kind: "delete_site", name: f.slice(5) });
};

for (const b of document.querySelectorAll("#tools button")) {
  b.onclick = () => {
    S.mode = b.dataset.mode;
    S.boxCorner = null;
    document.body.className = "mode-" + S.mode;
    for (const o of document.querySelectorAll("#tools button")) o.classList.toggle("on", o === b);
  };
}

// -- reachability (plan's own check, after the points move) ----------------------

let reachTimer = null, reachSeq = 0;
function scheduleReach() {
  clearTimeout(reachTimer);
  reachTimer = setTimeout(async () => {
    if (!S.view || !S.view.scenario || Object.keys(S.view.points).length) {
      $("reach").textContent = ""; return;
    }
    const seq = ++reachSeq;
    $("reach").textContent = "checking that every site is reachable…";
    try {
      const r = await api("/api/reach", { text: S.text, path: S.path });
      if (seq !== reachSeq) return;
      $("reach").textContent = r.reachable ? "every site is reachable from the start" : r.message;
      $("reach").className = r.reachable ? "status" : "status bad";
      if (!r.reachable && r.field) {
        S.view.points[r.field] = r.message;
        drawPoints();
        $("plan").disabled = !planReady();
      }
    } catch (e) { $("reach").textContent = e.message; }
  }, 500);
}

// -- the mission editor ----------------------------------------------------------

const cm = CodeMirror($("editor"), { lineNumbers: true, placeholder: "A & B\nC | D", lineWrapping: true });
let missionTimer = null;
cm.on("change", () => {
  if (S.editorBusy) return;
  clearTimeout(missionTimer);
  missionTimer = setTimeout(() => {
    missionTimer = null;
    edit({ kind: "mission", lines: cm.getValue().split("\n") });
  }, 250);
});

function showEditor(view, replace) {
  const lines = view.mission ? view.mission.lines : [];
  if (replace) {
    S.editorBusy = true;
    cm.setValue(lines.join("\n"));
    S.editorBusy = false;
  }
  for (const m of cm.getAllMarks()) m.clear();
  for (let i = 0; i < cm.lineCount(); i++) cm.removeLineClass(i, "background", "cm-mp-error-line");
  const list = $("mission-errors");
  list.innerHTML = "";
  const mark = (e, kind) => {
    const line = Math.min(e.editor.line, cm.lineCount() - 1);
    const text = cm.getLine(line) || "";
    const ch = Math.min(e.editor.ch, Math.max(text.length - 1, 0));
    const word = /^[A-Za-z0-9_]+/.exec(text.slice(ch));
    const end = Math.max(ch + (word ? word[0].length : 1), ch + 1);
    cm.markText({ line, ch }, { line, ch: end }, { className: `cm-mp-${kind}`, attributes: { title: e.reason } });
    if (kind === "error") cm.addLineClass(line, "background", "cm-mp-error-line");
    addItem(list, `line ${line + 1}, column ${ch + 1}: ${e.reason}`, kind);
  };
  for (const e of view.errors) if (e.editor) mark(e, "error");
  for (const w of view.warnings) {
    if (w.editor) mark(w, "warning");
    else addItem(list, w.message, "warning");
  }
  const tasks = $("tasks");
  tasks.innerHTML = "";
  if (view.scenario) {
    for (const t of view.scenario.tasks) {
      const li = addItem(tasks, t.words, "");
      li.title = t.text;
      if (t.done_at_once) li.appendChild(document.createElement("small")).textContent =
        " (done at once: true with nothing visited)";
    }
    if (view.scenario.avoid.length) addItem(tasks, `never, in the whole mission: ${view.scenario.avoid.join(", ")}`, "").className = "note";
  }
}

// -- showing a view ----------------------------------------------------------------

function addItem(list, text, cls) {
  const li = document.createElement("li");
  li.textContent = text;
  if (cls) li.className = cls;
  list.appendChild(li);
  return li;
}

function planReady() {
  const v = S.view;
  return !!(v && v.scenario) && Object.keys(v.points || {}).length === 0;
}

function showProblem(msg) {
  const li = addItem($("problems"), msg, "error");
  li.classList.add("transient");
}

function applyView(view, replaceEditor) {
  S.text = view.text;
  S.path = view.path;
  S.view = view;
  if (!$("save-path").value || replaceEditor === "open") $("save-path").value = view.path;
  drawMap(view);
  if (view.map && [...$("map-picker").options].some((o) => o.value === view.map.path)) $("map-picker").value = view.map.path;
  drawPoints();
  showInspector();
  showEditor(view, !!replaceEditor);
  const list = $("problems");
  list.innerHTML = "";
  for (const e of view.errors) if (!e.editor) addItem(list, e.message, "error");
  for (const [field, msg] of Object.entries(view.points || {})) addItem(list, msg, "error");
  if (!list.children.length) addItem(list, view.scenario ? "none: the scenario is ready to plan" : "", "");
  $("plan").disabled = !planReady();
  if (S.text !== S.savedText) { $("save-status").textContent = "unsaved changes"; $("save-status").className = "status"; }
  document.body.dataset.ready = view.scenario ? "yes" : "no";
  drawPlans();
}

// Opening waits for the edits before it (which were of the old text) and
// drops what was typed but not yet sent.
function openView(start) {
  clearTimeout(missionTimer);
  missionTimer = null;
  return enqueue(async () => showOpened(await start()));
}

function showOpened(view) {
  S.savedText = view.text;
  $("save-status").textContent = "";
  // The settings file beside the scenario (missionplan.toml) fills the
  // fields, as it sets missionplan plan's and simulate's defaults.
  const st = view.settings;
  const set = (id, v) => { if (v !== undefined && v !== null) $(id).value = String(v); };
  if (st) {
    set("solver", st.solver.solver); set("seed", st.solver.seed);
    set("time-limit", st.solver.time_limit); set("generations", st.solver.generations);
    set("people", st.people); set("sim-seed", st.sim_seed);
  }
  const what = st ? [st.robot_radius !== null && st.robot_radius !== undefined ? `[robot] radius ${st.robot_radius}` : "",
                     st.planner.length ? `[planner] ${st.planner.join(", ")}` : "",
                     Object.keys(st.solver).length ? `[solver] ${Object.keys(st.solver).join(", ")}` : ""].filter(Boolean) : [];
  $("settings-note").textContent = st ? `settings from ${st.path}` + (what.length ? `: ${what.join("; ")}` : "") : "";
  S.plan = null; S.previous = null; S.planJob = null; S.run = null; S.mapKey = null;
  layers.sim.clearLayers();
  $("player").hidden = true; $("metrics").textContent = ""; $("plan-result").innerHTML = "";
  $("plan-compare").textContent = "";
  S.selected = null;
  applyView(view, "open");
  scheduleReach();
}

// -- files -----------------------------------------------------------------------

async function loadFiles() {
  const f = await api("/api/files");
  const fill = (sel, items, empty) => {
    sel.innerHTML = "";
    if (!items.length) sel.appendChild(new Option(empty, ""));
    for (const p of items) sel.appendChild(new Option(p, p));
  };
  fill($("file-picker"), f.scenarios, "(no .mission files)");
  fill($("map-picker"), f.maps, "(no map YAML files)");
  const initial = params.get("file") || f.initial;
  if (initial) {
    $("file-picker").value = initial;
    await openView(() => api("/api/file?path=" + encodeURIComponent(initial)));
  } else {
    await openView(() => api("/api/check", { text: "", path: "untitled.mission" }));
  }
}

$("open-file").onclick = () => {
  const p = $("file-picker").value;
  if (p) openView(() => api("/api/file?path=" + encodeURIComponent(p)));
};
$("new-from-map").onclick = () => {
  const m = $("map-picker").value;
  if (m) openView(() => api("/api/new", { map: m, path: "untitled.mission" }));
};
$("upload").onchange = async (ev) => {
  const file = ev.target.files[0];
  if (!file) return;
  if (file.size > 2 * 1024 * 1024) { showProblem(`${file.name}: larger than 2 MiB`); return; }
  const text = await file.text();
  openView(() => api("/api/check", { text, path: file.name }));
  ev.target.value = "";
};
$("upload-map").onchange = async (ev) => {
  const files = [...ev.target.files];
  ev.target.value = "";
  const yaml = files.find((f) => /\.ya?ml$/i.test(f.name));
  const image = files.find((f) => !/\.ya?ml$/i.test(f.name));
  if (!yaml || !image) { showProblem("Upload map: choose the YAML file and its image together"); return; }
  const dataUrl = await new Promise((ok, fail) => {
    const r = new FileReader();
    r.onload = () => ok(r.result);
    r.onerror = () => fail(r.error);
    r.readAsDataURL(image);
  });
  const body = { yaml_name: yaml.name, yaml_text: await yaml.text(), image_name: image.name,
                 image_base64: String(dataUrl).split(",", 2)[1] || "", path: "untitled.mission" };
  try {
    await openView(() => api("/api/upload-map", body));
    const f = await api("/api/files");
    const sel = $("map-picker");
    sel.innerHTML = "";
    for (const p of f.maps) sel.appendChild(new Option(p, p));
    sel.value = yaml.name;
  } catch (e) { showProblem(e.message); }
};

$("save").onclick = () => flushEditor().then(() => enqueue(async () => {
  const path = $("save-path").value.trim();
  const st = $("save-status");
  let view;
  try {
    view = await api("/api/save", { text: S.text, path });
  } catch (e) { st.textContent = e.message; st.className = "status bad"; return; }
  S.savedText = view.text;
  applyView(view, false);
  st.className = "status";
  st.textContent = `saved ${view.saved}` + (view.errors.length ? ` (it has ${view.errors.length} error(s))` : "");
  loadFiles_list();
}));

window.addEventListener("beforeunload", (e) => {
  if (S.view && S.text !== S.savedText) { e.preventDefault(); e.returnValue = ""; }
});

async function loadFiles_list() {
  const f = await api("/api/files");
  const sel = $("file-picker"), keep = sel.value;
  sel.innerHTML = "";
  for (const p of f.scenarios) sel.appendChild(new Option(p, p));
  sel.value = S.path || keep;
}

// -- planning ----------------------------------------------------------------------

function planOptions() {
  return { solver: $("solver").value, seed: $("seed").value.trim(), time_limit: $("time-limit").value.trim(),
           generations: $("generations").value.trim() };
}

async function poll(job, show) {
  for (;;) {
    const j = await api("/api/jobs/" + job.id);
    show(j);
    if (j.state !== "running") return j;
    await new Promise((r) => setTimeout(r, 200));
  }
}

function progressText(j) {
  const p = j.progress || {};
  let s = `${j.stage}, ${j.elapsed.toFixed(1)} s`;
  if (p.generation !== undefined) {
    s += p.generation ? `, generation ${p.generation}` : `, ${p.evaluations} states`;
    s += p.best_cost === null ? `, no valid plan yet (${p.best_tasks_completed} tasks)` : `, best ${fmt(p.best_cost)}`;
  }
  if (p.t !== undefined) s += `, t = ${p.t.toFixed(0)} of ${p.max_time.toFixed(0)} s, ${p.done}/${p.planned} sites`;
  return s;
}

// Plans and runs wait for the edits sent before them, then run beside the
// editing (which goes on while they do).
async function runJob(kind, start, body, progressEl) {
  const stopBtn = $(kind === "plan" ? "plan-stop" : "sim-stop");
  const job = await api(start, body);
  stopBtn.hidden = false;
  stopBtn.onclick = () => api(`/api/jobs/${job.id}/stop`, {}).catch((e) => showProblem(e.message));
  try {
    const j = await poll(job, (x) => { progressEl.textContent = progressText(x); });
    if (j.state === "error") {
      progressEl.textContent = j.error.message; progressEl.className = "status bad"; return null;
    }
    progressEl.className = "status";
    progressEl.textContent = `${kind === "plan" ? "planned" : "simulated"} in ${j.elapsed.toFixed(2)} s` +
      (j.stop_requested ? " (stopped: the best found so far)" : "");
    return j;
  } finally { stopBtn.hidden = true; }
}

$("plan").onclick = async () => {
  $("plan").disabled = true;
  try {
    await flushEditor();
    const text = S.text;
    const j = await runJob("plan", "/api/plan", { text, path: S.path, ...planOptions() }, $("plan-progress"));
    if (!j) return;
    if (S.plan) S.previous = S.plan;
    S.plan = j.result; S.planJob = j.id; S.planText = text;
    showPlan();
  } catch (e) { showProblem(e.message); } finally { $("plan").disabled = !planReady(); }
};

function fmt(x) { return x === null || x === undefined ? "—" : (+x.toPrecision(6)).toString(); }

function showPlan() {
  const p = S.plan, out = $("plan-result");
  out.innerHTML = "";
  if (!p) return;
  const head = document.createElement("div");
  if (!p.valid) {
    head.className = "bad";
    head.textContent = p.proved_infeasible ? "no valid plan: the solver proved there is none" :
      `no valid plan found (best completes ${p.tasks_completed} tasks)`;
    out.appendChild(head);
  } else {
    const t = document.createElement("table");
    t.className = "legs";
    t.innerHTML = "<tr><th>#</th><th>site</th><th>leg cost</th></tr>";
    p.visits.forEach((v, i) => {
      const tr = t.insertRow();
      tr.insertCell().textContent = v.order;
      tr.insertCell().textContent = v.site + (i === 0 ? " (from the start)" : "");
      const c = tr.insertCell(); c.className = "num"; c.textContent = fmt(v.cost);
    });
    const tr = t.insertRow();
    tr.insertCell(); tr.insertCell().textContent = "total";
    const c = tr.insertCell(); c.className = "num"; c.id = "plan-total"; c.textContent = fmt(p.cost);
    c.dataset.cost = String(p.cost);
    out.appendChild(t);
    head.id = "plan-optimal";
    head.textContent = `${p.solver}, seed ${p.seed}, ${p.time_s.toFixed(3)} s — ` +
      (p.optimal ? "proved optimal" : "optimal: not proved");
    out.appendChild(head);
  }
  const pc = $("plan-compare");
  if (S.previous) {
    const a = S.previous.cost, b = p.cost;
    const diff = a !== null && b !== null ? ` (${b - a <= 0 ? "" : "+"}${fmt(b - a)})` : "";
    pc.textContent = `previous plan (dashed grey): ${fmt(a)} by ${S.previous.solver} seed ${S.previous.seed}; ` +
      `this plan: ${fmt(b)}${diff}`;
  } else pc.textContent = "";
  drawPlans();
}

function drawLegs(layer, p, previous) {
  if (!p || !p.valid) return;
  for (const leg of p.legs) {
    layer.addLayer(L.polyline(leg.path.map(([x, y]) => ll(x, y)), previous ?
      { color: "#777", weight: 3, dashArray: "6 6", interactive: false } :
      { color: "#c05621", weight: 3, opacity: 0.9, interactive: false }));
  }
  p.visits.forEach((v) => {
    layer.addLayer(L.marker(ll(v.x, v.y), { interactive: false, keyboard: false,
      icon: L.divIcon({ className: "mp-order" + (previous ? " previous" : ""), html: String(v.order),
                        iconAnchor: previous ? [-4, 22] : [-4, -8] }) }));
  });
}

function drawPlans() {
  layers.plan.clearLayers();
  layers.previous.clearLayers();
  drawLegs(layers.previous, S.previous, true);
  drawLegs(layers.plan, S.plan, false);
}

// -- simulating ---------------------------------------------------------------------

$("simulate").onclick = async () => {
  $("simulate").disabled = true;
  try {
    await flushEditor();
    const text = S.text;
    const body = { text, path: S.path, ...planOptions(), people: $("people").value.trim(),
                   sim_seed: $("sim-seed").value.trim() };
    if (S.planJob && S.planText === text) body.job = S.planJob;
    const j = await runJob("simulate", "/api/simulate", body, $("sim-progress"));
    if (!j) return;
    S.run = j.result.run;
    if (body.job === undefined) {
      if (S.plan) S.previous = S.plan;
      S.plan = j.result.plan; S.planJob = j.id; S.planText = text; showPlan();
    }
    $("metrics").textContent = S.run.summary;
    $("metrics").dataset.success = String(S.run.metrics.success);
    $("player").hidden = false;
    $("frame").max = S.run.frames.t.length - 1;
    $("frame").value = 0;
    showFrame(0);
  } catch (e) { showProblem(e.message); } finally { $("simulate").disabled = false; }
};

function doneSites() {
  const r = S.run;
  if (!r) return new Set();
  const t = r.frames.t[Math.min(S.frame, r.frames.t.length - 1)];
  return new Set(r.visits.filter((v) => v.t <= t + 1e-9).map((v) => v.site));
}

function showFrame(i) {
  const r = S.run;
  if (!r) return;
  S.frame = i;
  const f = r.frames;
  layers.sim.clearLayers();
  const x = f.x[i], y = f.y[i], th = f.theta[i];
  const scan = f.scan[i];
  if (scan) {  // the range finder's rays, as far as each saw (capped at its range)
    const cone = [ll(x, y), ...scan.map(([a, d]) => ll(x + d * Math.cos(a), y + d * Math.sin(a)))];
    layers.sim.addLayer(L.polygon(cone, { color: "#3182ce", weight: 1, fillOpacity: 0.12, interactive: false }));
  }
  const recovering = (f.state[i] || "").startsWith("recovery");
  layers.sim.addLayer(L.circle(ll(x, y), { radius: r.robot_radius, color: recovering ? "#d69e2e" : "#2b6cb0",
    fillColor: "#63b3ed", fillOpacity: 0.9, weight: 2, interactive: false }));
  layers.sim.addLayer(L.polyline([ll(x, y), ll(x + r.robot_radius * 1.6 * Math.cos(th), y + r.robot_radius * 1.6 * Math.sin(th))], { color: "#1a365d", weight: 2, interactive: false }));
  const trail = [];
  for (let k = 0; k <= i; k++) trail.push(ll(f.x[k], f.y[k]));
  layers.sim.addLayer(L.polyline(trail, { color: "#2b6cb0", weight: 1.5, opacity: 0.7, interactive: false }));
  (f.agents[i] || []).forEach((p, a) => {
    const robot = (r.agent_kinds[a] || "") === "robot";
    layers.sim.addLayer(L.circle(ll(p[0], p[1]), { radius: r.agent_radii[a] || 0.25, weight: 1,
      color: robot ? "#6b46c1" : "#9c4221", fillColor: robot ? "#b794f4" : "#f6ad55", fillOpacity: 0.9, interactive: false }));
  });
  $("sim-time").textContent = `t = ${f.t[i].toFixed(1)} s, ${r.visits.filter((v) => v.t <= f.t[i] + 1e-9).length}/${r.plan.length} visits done`;
  $("frame").value = i;
  drawPoints();
}

$("frame").oninput = () => { S.playing = false; $("play").textContent = "Play"; showFrame(+$("frame").value); };
$("play").onclick = () => {
  if (!S.run) return;
  S.playing = !S.playing;
  $("play").textContent = S.playing ? "Pause" : "Play";
  if (S.playing && S.frame >= S.run.frames.t.length - 1) S.frame = 0;
  let last = performance.now();
  const tick = (now) => {
    if (!S.playing || !S.run) return;
    const f = S.run.frames;
    let i = S.frame;
    const speed = Number($("speed").value) || 1;  // simulated seconds per second
    const target = f.t[i] + ((now - last) / 1000) * speed;
    while (i < f.t.length - 1 && f.t[i + 1] <= target) i++;
    if (i !== S.frame) { last = now; showFrame(i); }
    if (i >= f.t.length - 1) { S.playing = false; $("play").textContent = "Play"; document.body.dataset.played = "yes"; return; }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
};

// -- downloads ----------------------------------------------------------------------

function saveBlob(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

for (const b of document.querySelectorAll("[data-download]")) {
  b.onclick = async () => {
    const fmt = b.dataset.download;
    const st = $("download-status");
    if (fmt === "scenario") {
      await flushEditor();
      saveBlob(new Blob([S.text], { type: "text/plain" }), (S.path || "scenario.mission").split("/").pop());
      return;
    }
    st.textContent = `preparing ${fmt}…`; st.className = "status";
    try {
      await flushEditor();
      const body = { text: S.text, path: S.path, format: fmt };
      if (S.planJob) body.job = S.planJob;
      const r = await api("/api/export", body, true);
      const name = /filename="([^"]+)"/.exec(r.headers.get("content-disposition") || "");
      saveBlob(await r.blob(), name ? name[1] : fmt);
      st.textContent = `downloaded ${name ? name[1] : fmt}` +
        (fmt !== "problem" && S.planText !== S.text ? " (of the last plan; the scenario changed since)" : "");
    } catch (e) { st.textContent = e.message; st.className = "status bad"; }
  };
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" }[c]));
}

loadFiles().catch((e) => showProblem(e.message));
