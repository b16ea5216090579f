// The SIL operator page: chat, map, ρ/U/k chart, memory, STOP.
// Framework-free; talks to the API of `sil serve` (README, "sil serve").
"use strict";

const $ = (id) => document.getElementById(id);

// ---- access token: taken from the printed URL once, then kept out of the address bar
const access = (() => {
  const params = new URLSearchParams(location.search);
  const fromUrl = params.get("token");
  if (fromUrl) {
    sessionStorage.setItem("sil-token", fromUrl);
    params.delete("token");
    const rest = params.toString();
    history.replaceState(null, "", location.pathname + (rest ? "?" + rest : "") + location.hash);
  }
  return sessionStorage.getItem("sil-token") || "";
})();

const SESSION_KEY = "sil-session";
let session = null; // {id, key, user}
try { session = JSON.parse(localStorage.getItem(SESSION_KEY) || "null"); } catch (_) { session = null; }

class ApiError extends Error {
  constructor(status, message) { super(message); this.status = status; }
}

async function api(method, path, body) {
  const headers = {};
  if (access) headers["Authorization"] = "Bearer " + access;
  if (session) headers["X-Session-Key"] = session.key;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const r = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  if (!r.ok) {
    let message = r.statusText;
    try { message = (await r.json()).error || message; } catch (_) { /* not JSON */ }
    throw new ApiError(r.status, message);
  }
  if (r.status === 204) return null;
  const type = r.headers.get("Content-Type") || "";
  return type.includes("json") ? r.json() : r.blob();
}

function sessionPath(rest) { return `/api/sessions/${encodeURIComponent(session.id)}${rest}`; }

// ---- status and errors
function setStatus(kind, text) {
  const s = $("status");
  s.className = "status " + kind;
  s.textContent = text;
}

function banner(text) {
  const b = $("banner");
  b.textContent = text || "";
  b.hidden = !text;
}

// ---- chat log
function addMessage(kind, text) {
  const div = document.createElement("div");
  div.className = "msg " + kind;
  div.textContent = text;
  $("log").appendChild(div);
  $("log").scrollTop = $("log").scrollHeight;
  return div;
}

let openOptions = null; // the option buttons of the open question

function answerWith(text) {
  if (openOptions) openOptions.classList.add("answered");
  openOptions = null;
  say(text);
}

function addClarification(ev, live) {
  const div = addMessage("clarification", ev.question);
  const opts = document.createElement("div");
  opts.className = "options";
  if (ev.options.length === 1) {
    // A confirmation ("Shall I go ahead?"): confirm or cancel.
    const yes = document.createElement("button");
    yes.className = "confirm option";
    yes.dataset.index = "1";
    yes.textContent = "Confirm: " + ev.options[0];
    yes.onclick = () => answerWith("yes");
    const no = document.createElement("button");
    no.className = "cancel option";
    no.textContent = "Cancel";
    no.onclick = () => answerWith("no");
    opts.append(yes, no);
  } else {
    ev.options.forEach((label, i) => {
      const b = document.createElement("button");
      b.className = "option";
      b.dataset.index = String(i + 1);
      b.textContent = `${i + 1}. ${label}`;
      b.onclick = () => answerWith(String(i + 1));
      opts.appendChild(b);
    });
  }
  div.appendChild(opts);
  if (live) openOptions = opts; else opts.classList.add("answered");
}

// ---- the map
const map = {
  world: null, image: null,
  pose: null, planned: [], driven: [], seen: [],
};

// The fit of the map into the canvas: the whole map, centred, aspect kept.
function mapFit(canvas) {
  const m = map.world.map;
  const scale = Math.min(canvas.clientWidth / m.width, canvas.clientHeight / m.height);
  return {
    scale,
    left: (canvas.clientWidth - m.width * scale) / 2,
    top: (canvas.clientHeight - m.height * scale) / 2,
  };
}

// Map-frame metres → canvas CSS pixels.
function toCanvas(fit, x, y) {
  const m = map.world.map, o = m.origin;
  const yaw = o.yaw_deg * Math.PI / 180;
  const dx = x - o.x, dy = y - o.y;
  const lx = Math.cos(yaw) * dx + Math.sin(yaw) * dy;
  const ly = -Math.sin(yaw) * dx + Math.cos(yaw) * dy;
  return [fit.left + (lx / m.resolution) * fit.scale, fit.top + (m.height - ly / m.resolution) * fit.scale];
}

function polyline(ctx, fit, points, style, width, dash) {
  if (points.length < 2) return;
  ctx.save();
  ctx.strokeStyle = style; ctx.lineWidth = width; ctx.setLineDash(dash || []);
  ctx.beginPath();
  points.forEach(([x, y], i) => { const [px, py] = toCanvas(fit, x, y); if (i) ctx.lineTo(px, py); else ctx.moveTo(px, py); });
  ctx.stroke();
  ctx.restore();
}

function drawMap() {
  const canvas = $("map");
  if (!map.world) return;
  const dpr = window.devicePixelRatio || 1;
  canvas.width = canvas.clientWidth * dpr;
  canvas.height = canvas.clientHeight * dpr;
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, canvas.clientWidth, canvas.clientHeight);
  const fit = mapFit(canvas);
  const m = map.world.map;
  if (map.image) {
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(map.image, fit.left, fit.top, m.width * fit.scale, m.height * fit.scale);
  }
  // Places.
  ctx.font = "11px system-ui, sans-serif";
  for (const p of map.world.places) {
    const [px, py] = toCanvas(fit, p.x, p.y);
    ctx.fillStyle = "#1e5adc";
    ctx.beginPath(); ctx.arc(px, py, 4, 0, 2 * Math.PI); ctx.fill();
    ctx.fillStyle = "#12295e";
    ctx.fillText(p.display_name, px + 6, py - 4);
  }
  // What the robot has seen.
  for (const o of map.seen) {
    const [px, py] = toCanvas(fit, o.x, o.y);
    ctx.fillStyle = "#e6641e";
    ctx.fillRect(px - 3, py - 3, 6, 6);
  }
  polyline(ctx, fit, map.driven, "#f5b400", 3);
  polyline(ctx, fit, map.planned, "#1e5adc", 2, [6, 4]);
  // The robot: a disc of its footprint (at least 7 px) and its heading.
  if (map.pose) {
    const [px, py] = toCanvas(fit, map.pose.x, map.pose.y);
    const r = Math.max(7, (map.world.robot_radius / m.resolution) * fit.scale);
    const yaw = (map.pose.yaw_deg - m.origin.yaw_deg) * Math.PI / 180;
    ctx.fillStyle = "#e0102a";
    ctx.beginPath(); ctx.arc(px, py, r, 0, 2 * Math.PI); ctx.fill();
    ctx.strokeStyle = "#ffffff"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(px + Math.cos(yaw) * r, py - Math.sin(yaw) * r); ctx.stroke();
  }
}

// ---- the chart of ρ, U and k per turn, and the table of sources
let turns = [];

function drawChart() {
  const canvas = $("chart");
  const dpr = window.devicePixelRatio || 1;
  canvas.width = canvas.clientWidth * dpr;
  canvas.height = canvas.clientHeight * dpr;
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const w = canvas.clientWidth, h = canvas.clientHeight, pad = 24;
  ctx.clearRect(0, 0, w, h);
  ctx.strokeStyle = "#d5dae3"; ctx.fillStyle = "#6b7486"; ctx.font = "10px system-ui, sans-serif";
  for (const v of [0, 0.5, 1]) {
    const y = h - pad - v * (h - 2 * pad);
    ctx.beginPath(); ctx.moveTo(pad, y); ctx.lineTo(w - 6, y); ctx.stroke();
    ctx.fillText(v.toFixed(1), 2, y + 3);
  }
  const rows = turns.filter((t) => t.belief);
  if (!rows.length) return;
  const x = (i) => pad + (rows.length === 1 ? 0.5 : i / (rows.length - 1)) * (w - pad - 10);
  const y = (v) => h - pad - Math.max(0, Math.min(1, v)) * (h - 2 * pad);
  for (const [key, color] of [["rho", "#1e5adc"], ["u", "#d0021b"], ["k_a", "#1f8a4c"], ["k_h", "#8a3fc7"]]) {
    ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 2;
    ctx.beginPath();
    rows.forEach((t, i) => { if (i) ctx.lineTo(x(i), y(t.belief[key])); else ctx.moveTo(x(i), y(t.belief[key])); });
    ctx.stroke();
    rows.forEach((t, i) => { ctx.beginPath(); ctx.arc(x(i), y(t.belief[key]), 2.5, 0, 2 * Math.PI); ctx.fill(); });
  }
  ctx.fillStyle = "#6b7486";
  ctx.fillText(`turn ${rows[0].index}`, pad, h - 6);
  if (rows.length > 1) ctx.fillText(`turn ${rows[rows.length - 1].index}`, w - 50, h - 6);
}

function drawSources() {
  const body = $("sources").querySelector("tbody");
  body.textContent = "";
  const f = (v) => (v === undefined || v === null ? "–" : Number(v).toFixed(2));
  for (const t of turns.slice(-8).reverse()) {
    const tr = document.createElement("tr");
    const b = t.belief || {};
    for (const [v, cls] of [[t.index], [t.text, "said"], [f(b.rho)], [f(b.u)], [f(b.d)], [f(b.c_ling)], [f(b.c_ctx)], [b.source || "–"], [t.outcome || "…"]]) {
      const td = document.createElement("td");
      td.textContent = v;
      if (cls) { td.className = cls; td.title = v; }
      tr.appendChild(td);
    }
    body.appendChild(tr);
  }
}

function drawTurns() { drawChart(); drawSources(); }

// ---- memory view
async function loadMemory() {
  if (!session) return;
  let m;
  try { m = await api("GET", sessionPath("/memory")); } catch (e) { return failed(e); }
  const root = $("memory");
  root.textContent = "";
  const section = (title, items, render) => {
    const h = document.createElement("h4");
    h.textContent = title;
    root.appendChild(h);
    const ul = document.createElement("ul");
    if (!items.length) { const li = document.createElement("li"); li.className = "muted"; li.textContent = "none yet"; ul.appendChild(li); }
    for (const it of items) ul.appendChild(render(it));
    root.appendChild(ul);
  };
  const forgettable = (kind, key, text) => {
    const li = document.createElement("li");
    li.append(text + " ");
    const b = document.createElement("button");
    b.className = "small forget";
    b.dataset.kind = kind; b.dataset.key = key;
    b.textContent = "forget";
    b.onclick = async () => {
      try { await api("DELETE", sessionPath(`/memory/${kind}/${encodeURIComponent(key)}`)); } catch (e) { return failed(e); }
      loadMemory();
    };
    li.appendChild(b);
    return li;
  };
  section("Taught aliases", m.aliases, (a) => forgettable("alias", a.key, `“${a.key}” = ${a.value}`));
  section("Preferences", m.preferences, (p) => forgettable("preference", p.key, `${p.key} = ${p.value}`));
  section("Learned names", m.learned, (n) => forgettable("learned", n.key,
    `“${n.key}” = ${n.place} (confirmed ${n.confirmed}×, contradicted ${n.contradicted}×${n.trusted ? ", used without asking" : ""})`));
  const r = m.ask_readiness;
  const asks = document.createElement("p");
  asks.id = "ask-readiness";
  asks.textContent = "How readily I ask: " + (Math.abs(r) < 1e-6 ? "as configured"
    : `${r > 0 ? "more" : "less"} readily (${r > 0 ? "+" : "−"}${Math.abs(r).toFixed(1)}), from your feedback`);
  root.appendChild(asks);
  section(`Recent episodes (${m.episodes_total} in all)`, m.episodes, (e) =>
    forgettable("episode", String(e.id), `${e.success ? "✓" : "✗"} “${e.input}” → ${e.response}`));
}

// ---- feedback after a task
let rating = 0;
function showFeedback() {
  rating = 0;
  const stars = $("stars");
  stars.textContent = "";
  for (let i = 1; i <= 5; i++) {
    const b = document.createElement("button");
    b.textContent = String(i);
    b.title = ["not at all", "poorly", "partly", "well", "fully"][i - 1];
    b.onclick = () => {
      rating = i;
      [...stars.children].forEach((c, j) => c.classList.toggle("chosen", j < i));
      $("fb-send").disabled = false;
    };
    stars.appendChild(b);
  }
  $("fb-more").checked = false; $("fb-fewer").checked = false;
  $("fb-send").disabled = true;
  $("feedback").hidden = false;
}

$("fb-send").onclick = async () => {
  if (!rating) return;
  try {
    const r = await api("POST", sessionPath("/feedback"), {
      satisfaction: rating,
      needed_more_clarification: $("fb-more").checked,
      too_many_questions: $("fb-fewer").checked,
    });
    addMessage("system", `Thanks for the feedback: ${r.learned}.`);
  } catch (e) { return failed(e); }
  $("feedback").hidden = true;
  loadMemory();
};

// ---- events from the session
function onEvent(ev, live) {
  switch (ev.type) {
    case "hello": break;
    case "turn": addMessage("you", ev.text); if (live) $("feedback").hidden = true; break;
    case "reply": addMessage(ev.suggestion ? "suggestion" : "robot", ev.text); break;
    case "clarification": addClarification(ev, live); break;
    case "progress": {
      $("progress").hidden = false;
      $("progress-bar").style.width = ((ev.fraction || 0) * 100).toFixed(0) + "%";
      $("progress-text").textContent = ev.text;
      break;
    }
    case "pose": case "live_pose":
      map.pose = { x: ev.x, y: ev.y, yaw_deg: ev.yaw_deg };
      if (ev.type === "live_pose") {
        const last = map.driven[map.driven.length - 1];
        if (!last || Math.hypot(last[0] - ev.x, last[1] - ev.y) > 0.02) map.driven.push([ev.x, ev.y]);
      }
      drawMap();
      break;
    case "planned_path": map.planned = ev.points; drawMap(); break;
    case "belief": {
      // A replayed transcript comes with its turns' metrics already.
      const t = live && turns[turns.length - 1];
      if (t) { t.belief = ev; drawTurns(); }
      break;
    }
    case "done": {
      const t = live && turns[turns.length - 1];
      if (t) { t.outcome = ev.outcome; drawTurns(); }
      $("progress").hidden = true;
      if (live) {
        if (ev.outcome !== "clarified") showFeedback();
        refreshState();
        loadMemory();
      }
      break;
    }
    case "stopped": addMessage("system", "STOP: the robot stopped; waiting turns were dropped."); break;
    case "dropped": addMessage("system", `Not run (stopped before it began): “${ev.text}”`); break;
    case "error": addMessage("error", ev.message); break;
    case "control": showDriver(ev.user); break;
    case "pong": break;
    default: addMessage("system", `(an event this page does not know: ${ev.type})`);
  }
}

// Turn events arrive before their belief and done; keep the turn list in step.
function track(ev) {
  if (ev.type === "turn") turns.push({ index: (turns.length ? turns[turns.length - 1].index : 0) + 1, text: ev.text });
}

// ---- the WebSocket, reconnecting
let socket = null, retry = 500;

function connect() {
  const proto = location.protocol === "https:" ? "wss:" : "ws:";
  const q = new URLSearchParams({ session_key: session.key });
  if (access) q.set("token", access);
  setStatus("connecting", "connecting…");
  const ws = new WebSocket(`${proto}//${location.host}${sessionPath("/ws")}?${q}`);
  socket = ws;
  ws.onopen = () => { retry = 500; setStatus("online", "connected"); banner(""); };
  ws.onmessage = (m) => {
    let ev;
    try { ev = JSON.parse(m.data); } catch (_) { return; }
    track(ev);
    onEvent(ev, true);
  };
  ws.onclose = () => {
    if (socket !== ws) return;
    socket = null;
    setStatus("offline", "disconnected — reconnecting");
    setTimeout(async () => {
      if (!session) return;
      // The session may be gone (server restarted): then start afresh.
      try { await refreshState(true); } catch (_) { /* reported */ }
      if (session) connect();
    }, retry);
    retry = Math.min(retry * 2, 8000);
  };
}

function say(text) {
  text = text.trim();
  if (!text) return;
  if (!socket || socket.readyState !== WebSocket.OPEN) {
    addMessage("error", "Not connected to the robot: that was not sent. Reconnecting…");
    return;
  }
  socket.send(JSON.stringify({ type: "say", text }));
}

async function stopNow() {
  // Over HTTP, so that it works while the socket reconnects.
  if (!session) return;
  try { await api("POST", sessionPath("/stop")); } catch (e) { failed(e); }
}

// A shared robot: who drives it now.
function showDriver(user) {
  const d = $("driver");
  d.hidden = !user || (session && user === session.user);
  d.textContent = user ? `${user} is driving the robot` : "";
}

// ---- state (on load, reconnect and after each turn)
async function refreshState(replay) {
  let s;
  try { s = await api("GET", sessionPath("/state")); } catch (e) {
    if (e.status === 404 || e.status === 403) { forgetSession(); return; }
    throw e;
  }
  map.pose = s.pose;
  map.planned = s.planned;
  map.driven = s.driven;
  map.seen = s.seen;
  if (replay) {
    $("log").textContent = "";
    turns = s.turns.map((t) => ({ ...t }));
    const open = s.question;
    s.transcript.forEach((ev) => onEvent(ev, false));
    // The open question is live again.
    if (open) addClarification(open, true);
    drawTurns();
  }
  if (s.error) banner(s.error);
  showDriver(s.driver);
  drawMap();
}

function forgetSession() {
  session = null;
  localStorage.removeItem(SESSION_KEY);
  if (socket) { const s = socket; socket = null; s.close(); }
  $("login").hidden = false;
  $("who").textContent = "";
  setStatus("offline", "not connected");
}

function failed(e) {
  if (e.status === 401) banner("The access token is missing or wrong: open the URL that `sil serve` printed.");
  else addMessage("error", e.message || String(e));
}

async function start() {
  $("who").textContent = "— " + session.user;
  $("login").hidden = true;
  await refreshState(true);
  if (!session) return;
  loadMemory();
  connect();
}

$("login-form").onsubmit = async (e) => {
  e.preventDefault();
  const user = $("login-user").value.trim();
  $("login-error").hidden = true;
  try {
    session = null;
    session = await api("POST", "/api/sessions", { user });
    localStorage.setItem(SESSION_KEY, JSON.stringify(session));
    await start();
  } catch (err) {
    session = null;
    $("login-error").textContent = err.status === 401 ? "The access token is missing or wrong: open the URL that `sil serve` printed." : err.message;
    $("login-error").hidden = false;
  }
};

$("say-form").onsubmit = (e) => {
  e.preventDefault();
  const input = $("say-input");
  if (openOptions) openOptions.classList.add("answered");
  openOptions = null;
  say(input.value);
  input.value = "";
};

$("stop").onclick = stopNow;
$("memory-refresh").onclick = loadMemory;

document.addEventListener("keydown", (e) => {
  if (e.key === "Escape") { e.preventDefault(); stopNow(); return; }
  // Number keys answer the open question (unless typing a sentence).
  const typing = document.activeElement === $("say-input") && $("say-input").value !== "";
  if (openOptions && !typing && /^[1-9]$/.test(e.key)) {
    const b = openOptions.querySelector(`button[data-index="${e.key}"]`);
    if (b) { e.preventDefault(); b.click(); }
  }
});

window.addEventListener("resize", () => { drawMap(); drawChart(); });

async function boot() {
  try {
    map.world = await api("GET", "/api/world");
    $("world-name").textContent = map.world.name;
    const png = await api("GET", map.world.map.image);
    map.image = await createImageBitmap(png);
  } catch (e) {
    failed(e);
    return;
  }
  drawMap();
  drawChart();
  if (session) {
    try { await start(); } catch (e) { failed(e); forgetSession(); }
  } else {
    $("login").hidden = false;
    $("login-user").focus();
  }
}

boot();
