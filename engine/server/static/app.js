// The page of `bt-action serve` (a live session) and `bt-action view` (a saved transcript, read-only).
// Plain JavaScript, no dependencies. Tick events follow schemas/tick.schema.json.
"use strict";

const $ = (id) => document.getElementById(id);
const state = { info: null, mode: "serve", sid: null, ticks: [], current: -1, follow: true, selected: null,
                nodes: new Map(), edges: [], messages: [] };

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  for (const c of children) node.append(c);
  return node;
}

function show(text) { $("status").textContent = text || ""; }

async function api(path, options = {}) {
  const response = await fetch(path, { ...options, headers: { "Content-Type": "application/json", ...(options.headers || {}) } });
  const body = await response.json().catch(() => ({}));
  if (!response.ok) throw new Error((body.error && body.error.message) || `${response.status} ${response.statusText}`);
  return body;
}

function fmt(value) { return typeof value === "string" ? value : JSON.stringify(value, null, 1); }

// -- the diagram ---------------------------------------------------------------------------------

async function loadDiagram() {
  if (!state.info.diagram) return;
  const text = await (await fetch("/api/tree.svg")).text();
  const svg = new DOMParser().parseFromString(text, "image/svg+xml").documentElement;
  const box = $("diagram");
  box.replaceChildren(document.importNode(svg, true));
  state.width = box.querySelector("svg").viewBox.baseVal.width || 1000;
  zoom(1);
  for (const g of box.querySelectorAll("g.node, g.cluster")) {
    const title = g.querySelector(":scope > title");
    if (!title) continue;
    const path = title.textContent.replace(/^cluster_subtree:/, "");
    if (title.textContent.startsWith("cluster_") && !title.textContent.startsWith("cluster_subtree:")) continue;
    if (!state.nodes.has(path)) state.nodes.set(path, []);
    state.nodes.get(path).push(g);
    g.dataset.path = path;
    g.addEventListener("click", (event) => { event.stopPropagation(); select(path); });
  }
  for (const g of box.querySelectorAll("g.edge")) {
    const title = g.querySelector(":scope > title");
    const [from, to] = (title ? title.textContent : "").split("->");
    state.edges.push({ g, from, to });
  }
}

function zoom(factor) {
  const svg = $("diagram").querySelector("svg");
  if (!svg) return;
  state.zoom = factor === "fit" ? ($("diagram").clientWidth - 20) / state.width : Math.min(4, Math.max(0.1, (state.zoom || 1) * factor));
  svg.style.width = `${Math.round(state.width * state.zoom)}px`;
}

function colour(tick) {
  const box = $("diagram");
  const statuses = new Map(tick ? tick.nodes.map((n) => [n.path, n.status]) : []);
  box.classList.toggle("ticked", !!tick);
  for (const [path, groups] of state.nodes) {
    for (const g of groups) {
      g.classList.remove("st-success", "st-failure", "st-running", "st-invalid", "visited");
      const status = statuses.get(path);
      if (status) g.classList.add("st-" + status.toLowerCase(), "visited");
      g.classList.toggle("selected", path === state.selected);
    }
  }
  for (const { g, from, to } of state.edges) g.classList.toggle("on-path", statuses.has(from) && statuses.has(to));
}

// -- the conversation ------------------------------------------------------------------------------

function addMessage(role, content, turn, extra = "") {
  const item = el("li", { class: role }, content);
  item.dataset.turn = turn;
  if (extra) item.append(el("span", { class: "meta" }, extra));
  $("chat").append(item);
  item.scrollIntoView({ block: "end" });
  return item;
}

function renderMessages(messages) {
  $("chat").replaceChildren();
  for (const m of messages) addMessage(m.role, m.content, m.turn);
}

// -- the timeline ----------------------------------------------------------------------------------

function setTicks(ticks) {
  state.ticks = ticks;
  $("slider").max = Math.max(0, ticks.length - 1);
  setTick(state.follow || state.current >= ticks.length ? ticks.length - 1 : state.current);
}

function addTick(tick) {
  if (state.ticks.some((t) => t.turn === tick.turn && t.tick === tick.tick)) return;
  setTicks([...state.ticks, tick]);
}

function setTick(index) {
  state.current = Math.max(-1, Math.min(index, state.ticks.length - 1));
  const tick = state.ticks[state.current];
  $("slider").value = Math.max(0, state.current);
  $("tick-label").textContent = tick ? `turn ${tick.turn} · tick ${tick.tick} (${state.current + 1} / ${state.ticks.length})`
                                     : "no ticks yet";
  for (const item of $("chat").children) item.classList.toggle("current", !!tick && Number(item.dataset.turn) === tick.turn);
  colour(tick);
  renderBlackboard();
  renderNode();
}

function step(delta) {
  state.follow = false;
  setTick(state.current + delta);
}

function blackboardAt(index) {
  const values = {}, changed = new Set();
  state.ticks.slice(0, index + 1).forEach((tick, i) => {
    for (const [k, v] of Object.entries(tick.writes || {})) {
      values[k] = v;
      if (i === index) changed.add(k);
    }
  });
  return { values, changed };
}

function renderBlackboard() {
  const { values, changed } = blackboardAt(state.current);
  const table = $("blackboard");
  table.replaceChildren();
  const keys = Object.keys(values).sort();
  $("bb-when").textContent = state.current >= 0 ? "after this tick" : "";
  if (!keys.length) {
    table.append(el("tr", {}, el("td", { class: "empty" }, state.ticks.some((t) => t.writes) ? "nothing written yet"
                                                                : "not recorded in this transcript")));
    return;
  }
  for (const k of keys) {
    table.append(el("tr", {}, el("th", {}, k), el("td", changed.has(k) ? { class: "changed" } : {}, fmt(values[k]))));
  }
}

// -- one node --------------------------------------------------------------------------------------

function select(path) {
  state.selected = path;
  colour(state.ticks[state.current]);
  renderNode();
}

function table(rows) {
  const t = el("table");
  for (const [k, v] of rows) t.append(el("tr", {}, el("th", {}, k), el("td", {}, v)));
  return t;
}

function renderNode() {
  const box = $("node");
  const path = state.selected;
  if (!path) return;
  const info = (state.info.nodes || {})[path] || { path, name: path.split("/").pop(), params: {}, reads: [], writes: [] };
  const tick = state.ticks[state.current];
  const ran = tick && tick.nodes.find((n) => n.path === path);
  const parts = [el("h3", {}, info.name), table([
    ["path", path], ["type", `${info.type || "?"}${info.kind ? " (" + info.kind + ")" : ""}${info.llm ? " · LLM" : ""}`],
    ["this tick", ran ? el("span", { class: "status " + ran.status }, ran.status) : "not ticked"],
    ...(info.subtree ? [["subtree", info.subtree]] : []), ...(info.description ? [["about", info.description]] : [])])];
  const params = Object.entries(info.params || {});
  if (params.length) parts.push(el("h3", {}, "Parameters"), table(params.map(([k, v]) => [k, fmt(v)])));
  if (tick) {
    const notes = tick.notes.filter((n) => n.node === path);
    for (const note of notes) {
      const rows = Object.entries(note).filter(([k]) => k !== "node").map(([k, v]) => [k.replace(/_/g, " "), fmt(v)]);
      parts.push(el("h3", {}, "Decision"), table(rows));
    }
    for (const call of tick.calls.filter((c) => c.node === path)) {
      const rows = [["answer", call.text ?? ""], ["kind", call.kind]];
      if (call.p_yes !== undefined) rows.push(["P(yes)", String(call.p_yes)]);
      if (call.probs) rows.push(["probabilities", fmt(call.probs)]);
      if (call.error) rows.push(["error", call.error]);
      rows.push(["cost", `${call.prompt_tokens || 0}+${call.completion_tokens || 0} tokens, ${(call.seconds || 0).toFixed(3)} s${call.cached ? " (cached)" : ""}`]);
      parts.push(el("h3", {}, "LLM call"), table(rows));
    }
    const prompt = tick.prompts && tick.prompts[path];
    if (prompt) {
      parts.push(el("h3", {}, `Prompt${info.prompt ? " '" + info.prompt + "'" : ""} as rendered`));
      for (const m of prompt) parts.push(el("pre", {}, `${m.role}: ${m.content}`));
    } else if (info.prompt) {
      parts.push(el("h3", {}, "Prompt"), el("p", { class: "empty" }, `'${info.prompt}' (not sent this tick)`));
    }
  }
  const { values } = blackboardAt(state.current);
  const keys = [...(info.reads || []).map((k) => [k, "reads"]), ...(info.writes || []).map((k) => [k, "writes"])];
  if (keys.length) {
    parts.push(el("h3", {}, "Blackboard keys"),
               table(keys.map(([k, how]) => [`${how} ${k}`, k in values ? fmt(values[k]) : "—"])));
  }
  box.replaceChildren(...parts);
}

// -- live sessions ---------------------------------------------------------------------------------

function connect() {
  const scheme = location.protocol === "https:" ? "wss" : "ws";
  const socket = new WebSocket(`${scheme}://${location.host}/sessions/${state.sid}/events`);
  socket.onmessage = (message) => {
    const event = JSON.parse(message.data);
    if (event.type === "tick") addTick(event);
  };
  socket.onclose = (event) => { if (event.code !== 1000) setTimeout(connect, 2000); };
}

async function openSession() {
  let sid = new URLSearchParams(location.search).get("session") || localStorage.getItem("bt-action-session");
  let data = null;
  if (sid) data = await api(`/sessions/${sid}`).catch(() => null);
  if (!data) {
    sid = (await api("/sessions", { method: "POST", body: "{}" })).id;
    data = await api(`/sessions/${sid}`);
  }
  state.sid = sid;
  localStorage.setItem("bt-action-session", sid);
  renderMessages(data.messages);
  if (data.interrupted) show(`the server restarted during "${data.interrupted.text}": send it again`);
  setTicks((await api(`/sessions/${sid}/ticks`)).ticks);
  connect();
}

async function send(event) {
  event.preventDefault();
  const text = $("text").value.trim();
  if (!text) return;
  $("text").value = "";
  $("send").disabled = true;
  state.follow = true;
  const pending = addMessage("user", text, state.ticks.length ? state.ticks[state.ticks.length - 1].turn + 1 : 1);
  pending.classList.add("pending");
  const id = `web-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`;
  try {
    const reply = await api(`/sessions/${state.sid}/messages`, { method: "POST", body: JSON.stringify({ text, message_id: id }) });
    pending.classList.remove("pending");
    pending.dataset.turn = reply.turn;
    addMessage("robot", reply.text, reply.turn, `${reply.category || "—"} · ${reply.llm_calls} LLM calls · ${reply.wall_seconds} s`);
    setTicks((await api(`/sessions/${state.sid}/ticks`)).ticks);
    show("");
  } catch (error) {
    pending.remove();
    $("text").value = text;
    show(error.message);
  } finally {
    $("send").disabled = false;
    $("text").focus();
  }
}

// -- start -----------------------------------------------------------------------------------------

async function start() {
  try {
    state.info = await api("/api/info");
    state.mode = state.info.mode;
    document.body.classList.toggle("view", state.mode === "view");
    $("mode").textContent = state.mode === "view" ? "read-only transcript" : "live";
    $("about").textContent = `tree ${state.info.tree || "?"} · domain ${state.info.domain || "?"} · model ${state.info.model || "?"}`;
    await loadDiagram();
    if (state.mode === "view") {
      const timeline = await api("/api/transcript");
      renderMessages(timeline.messages);
      setTicks(timeline.ticks);
    } else {
      await openSession();
    }
  } catch (error) {
    show(error.message);
  }
}

$("say").addEventListener("submit", send);
$("first").addEventListener("click", () => { state.follow = false; setTick(0); });
$("prev").addEventListener("click", () => step(-1));
$("next").addEventListener("click", () => step(1));
$("last").addEventListener("click", () => { state.follow = true; setTick(state.ticks.length - 1); });
$("zoom-in").addEventListener("click", () => zoom(1.25));
$("zoom-out").addEventListener("click", () => zoom(0.8));
$("zoom-fit").addEventListener("click", () => zoom("fit"));
$("slider").addEventListener("input", (e) => { state.follow = false; setTick(Number(e.target.value)); });
document.addEventListener("keydown", (e) => {
  if (e.target.tagName === "INPUT") return;  // the slider moves itself
  if (e.key === "ArrowLeft") step(-1);
  if (e.key === "ArrowRight") step(1);
});
start();
