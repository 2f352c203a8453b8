// robot-assistant browser view: one WebSocket to the server's single session, shared by every tab.
"use strict";

const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";
const token = new URLSearchParams(location.search).get("token");
const view = { perception: null, turn: null, question: null, chosen: null, hover: null, firstView: null };
window.robotView = view;          // read by the browser test
let socket = null;
let refs = 0;

function el(tag, attrs = {}, text = null, ns = null) {
  const e = ns ? document.createElementNS(ns, tag) : document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== null) e.textContent = text;
  return e;
}

function connect() {
  const proto = location.protocol === "https:" ? "wss" : "ws";
  socket = new WebSocket(`${proto}://${location.host}/ws${token ? "?token=" + encodeURIComponent(token) : ""}`);
  socket.onopen = () => setStatus("connected");
  socket.onclose = (ev) => { setStatus(`disconnected${ev.reason ? ": " + ev.reason : ""}; retrying…`); setTimeout(connect, 2000); };
  socket.onmessage = (ev) => handle(JSON.parse(ev.data));
}

function send(msg) {
  msg.ref = `r${++refs}`;
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(msg));
  return msg.ref;
}

function setStatus(text) { $("status").textContent = text; }

function setBusy(busy, current, queued) {
  document.body.dataset.busy = String(busy);
  setStatus(busy ? `busy: ${current || "working"}${queued ? ` (+${queued} queued)` : ""}` : "ready");
}

function handle(m) {
  switch (m.type) {
    case "state": return applyState(m.state);
    case "busy": return setBusy(m.busy, m.current, m.queued);
    case "perception": return showPerception(m.perception);
    case "frame": return showFrame(m);
    case "said": return addLine("you", m.text);
    case "turn": return showTurn(m);
    case "tasks": showTasks(m.tasks); if (m.note) addLine("robot", m.note); return;
    case "heard": return showHeard(m);
    case "queued": return;
    case "error": return addLine("error", m.message);
  }
}

function applyState(s) {
  document.body.dataset.ready = String(s.ready);
  if (s.failed) setStatus(`the robot could not start: ${s.failed}`);
  const picker = $("scene-picker");
  picker.replaceChildren(...s.scenes.map((n) => el("option", { value: n }, n)));
  picker.value = s.scene;
  $("transcript").replaceChildren();
  for (const line of s.transcript) addLine(line.who, line.text);
  if (s.map) view.map = s.map;
  if (s.perception) showPerception(s.perception);
  showTasks(s.tasks || []);
  view.turn = s.turn;
  view.chosen = s.turn && s.turn.grounding && !s.question ? s.turn.grounding.target_segment : null;
  showGrounding(s.turn);
  showQuestion(s.question);
  if (s.ready) setBusy(s.busy, s.current, s.queued);
}

function addLine(who, text) {
  const li = el("li", { class: who }, null);
  li.append(el("b", {}, who + "> "), document.createTextNode(text));
  $("transcript").append(li);
  li.scrollIntoView({ block: "nearest" });
}

function topLabel(o, kind) { const l = o.labels[kind]; return l && l.length ? l[0][0] : "?"; }
function nameOf(o) { return `${topLabel(o, "color")} ${topLabel(o, "name")}`; }
function objectBySegment(seg) { return view.perception ? view.perception.objects.find((o) => o.segment === seg) : null; }

function showPerception(p) {
  view.perception = p;
  const img = $("kinect-img");
  img.onload = () => { if (view.firstView === null) view.firstView = performance.now(); };
  img.src = p.image;
  const svg = $("kinect-svg");
  const [rx0, ry0, rx1, ry1] = p.region || [0, 0, p.width, p.height];
  svg.setAttribute("viewBox", `${rx0} ${ry0} ${rx1 - rx0} ${ry1 - ry0}`);
  $("kinect").style.aspectRatio = `${rx1 - rx0} / ${ry1 - ry0}`;
  svg.replaceChildren();
  for (const o of p.objects) {
    const g = el("g", { class: "segment", "data-segment": o.segment, "data-id": o.id || "" }, null, SVG);
    g.append(el("polygon", { points: o.outline.map((q) => q.join(",")).join(" ") }, null, SVG));
    const [x0, y0] = o.bbox;
    g.append(el("text", { x: x0, y: Math.max(10, y0 - 3) }, `${o.segment + 1} ${nameOf(o)}`, SVG));
    g.addEventListener("mouseenter", (ev) => showTip(o, ev));
    g.addEventListener("mousemove", (ev) => moveTip(ev));
    g.addEventListener("mouseleave", () => { $("tip").hidden = true; });
    svg.append(g);
  }
  $("view-note").textContent = `(perception ${p.seq}, ${p.objects.length} objects)`;
  drawMap();
  mark();
}

function showTip(o, ev) {
  const tip = $("tip");
  tip.replaceChildren(el("b", {}, `object ${o.segment + 1}${o.id ? " (" + o.id + ")" : ""}`));
  for (const kind of ["name", "color", "shape", "material"]) {
    const row = (o.labels[kind] || []).map(([l, p]) => `${l} ${(100 * p).toFixed(0)}%`).join(", ");
    tip.append(el("div", {}, `${kind}: ${row}`));
  }
  tip.hidden = false;
  moveTip(ev);
}

function moveTip(ev) {
  const box = $("kinect").getBoundingClientRect();
  const tip = $("tip");
  tip.style.left = `${ev.clientX - box.left + 12}px`;
  tip.style.top = `${ev.clientY - box.top + 12}px`;
}

function showFrame(m) {
  $("live-img").src = m.image;
  $("fps").textContent = m.fps ? `(${m.fps} frames/s)` : "";
  if (view.map) { view.map.base = m.base; drawMap(); }
}

function drawMap() {
  const svg = $("map");
  svg.replaceChildren();
  const m = view.map;
  if (!m) return;
  const ws = m.workspace;
  svg.append(el("rect", { class: "workspace", x: ws.x[0], y: -ws.y[1], width: ws.x[1] - ws.x[0], height: ws.y[1] - ws.y[0] }, null, SVG));
  if (m.fov.length) svg.append(el("polygon", { class: "fov", points: m.fov.map(([x, y]) => `${x},${-y}`).join(" ") }, null, SVG));
  const [bx, by] = m.base;
  svg.append(el("rect", { class: "base", x: bx - 0.08, y: -by - 0.06, width: 0.16, height: 0.12 }, null, SVG));
  svg.append(el("text", { class: "maplabel", x: bx - 0.07, y: -by + 0.05 }, "arm base", SVG));
  if (m.camera) svg.append(el("circle", { class: "camera", cx: m.camera[0], cy: -m.camera[1], r: 0.015 }, null, SVG));
  for (const o of (view.perception ? view.perception.objects : [])) {
    const [x, y] = o.centroid;
    const g = el("g", { class: "segment", "data-segment": o.segment }, null, SVG);
    g.append(el("circle", { cx: x, cy: -y, r: Math.max(0.015, o.width / 2) }, null, SVG));
    g.append(el("text", { class: "maplabel", x: x + 0.03, y: -y }, `${o.segment + 1} ${nameOf(o)}`, SVG));
    g.addEventListener("mouseenter", (ev) => showTip(o, ev));
    g.addEventListener("mouseleave", () => { $("tip").hidden = true; });
    svg.append(g);
  }
  mark();
}

// chosen / candidate / hovered segments are marked in both views
function mark() {
  const sameView = view.turn && view.perception && (view.turn.view == null || view.turn.view === view.perception.seq);
  const cands = sameView && view.turn.grounding ? view.turn.grounding.candidates.map((c) => c.segment) : [];
  const qs = view.question ? view.question.options.map((o) => o.segment) : [];
  for (const g of document.querySelectorAll("g.segment")) {
    const seg = Number(g.dataset.segment);
    g.classList.toggle("chosen", sameView && view.chosen === seg);
    g.classList.toggle("candidate", cands.includes(seg) || qs.includes(seg));
    g.classList.toggle("hovered", view.hover === seg);
  }
}

function hover(seg) { view.hover = seg; mark(); }

function showTurn(m) {
  view.turn = m;
  view.chosen = m.grounding && !m.question ? m.grounding.target_segment : null;   // asked: nothing chosen yet
  addLine("robot", m.reply);
  showGrounding(m);
  showQuestion(m.question);
  if (m.fps) $("fps").textContent = `(${m.fps} frames/s while acting)`;
}

function showGrounding(m) {
  const box = $("grounding");
  box.replaceChildren();
  if (!m) { box.append(el("p", { class: "note" }, "Say a command to see which object it means.")); return; }
  const g = m.grounding;
  box.append(el("p", {}, `“${m.say}”`));
  if (!g) { box.append(el("p", { class: "note" }, "This sentence names no object.")); return; }
  if (g.reason) box.append(el("p", { class: "note" }, g.reason));
  if (m.question) box.append(el("p", { class: "note" }, "Too close to call: the robot asks which one."));
  const list = el("ul", { class: "candidates" });
  for (const c of g.candidates) {
    const o = objectBySegment(c.segment);
    const li = el("li", { "data-segment": c.segment, class: c.segment === g.target_segment && !m.question ? "best" : "" });
    li.append(el("span", { class: "cname" }, `${c.segment + 1} ${o ? nameOf(o) : c.id || ""}`));
    const bar = el("span", { class: "bar" });
    bar.append(el("span", { class: "fill", style: `width:${(100 * c.probability).toFixed(1)}%` }));
    li.append(bar, el("span", { class: "p" }, c.probability.toFixed(2)));
    li.addEventListener("mouseenter", () => hover(c.segment));
    li.addEventListener("mouseleave", () => hover(null));
    list.append(li);
  }
  box.append(list);
  const chain = el("details", { id: "annotation" });
  chain.append(el("summary", {}, "reference chain"), el("code", {}, g.annotation || "-"));
  for (const r of g.references) chain.append(el("div", { class: "note" }, `${r.variable} = ${r.id} [${r.labels.join(", ")}]${r.landmark ? " of " + r.landmark : ""}`));
  box.append(chain);
  mark();
}

function showQuestion(q) {
  view.question = q;
  const box = $("question");
  const buttons = $("question-buttons");
  buttons.replaceChildren();
  box.hidden = !q;
  if (!q) { mark(); return; }
  $("question-text").textContent = q.question;
  for (const o of q.options) {
    const b = el("button", { type: "button", class: "answer", "data-segment": o.segment }, o.answer);
    b.addEventListener("mouseenter", () => hover(o.segment));
    b.addEventListener("mouseleave", () => hover(null));
    b.addEventListener("click", () => { hover(null); send({ type: "answer", segment: o.segment }); });
    buttons.append(b);
  }
  mark();
}

function showTasks(tasks) {
  const ul = $("tasks");
  ul.replaceChildren();
  if (!tasks.length) ul.append(el("li", { class: "note" }, "No tasks yet: say \"sort the blocks\" and show me how."));
  for (const t of tasks) {
    const li = el("li", {});
    li.append(el("b", {}, t.word + ": "), document.createTextNode(t.description + " "));
    if (t.builtin) li.append(el("span", { class: "note" }, "(built in)"));
    else {
      const b = el("button", { type: "button", class: "forget" }, "forget");
      b.addEventListener("click", () => send({ type: "forget", task: t.word }));
      li.append(b);
    }
    ul.append(li);
  }
}

function showHeard(m) {
  const box = $("heard");
  box.replaceChildren();
  box.hidden = false;
  if (!m.text) { box.append(document.createTextNode(m.reply || "I heard nothing.")); return; }
  if (!m.confirm) { box.append(document.createTextNode(`heard: “${m.text}”`)); return; }
  box.append(document.createTextNode(m.reply + " "));
  const yes = el("button", { type: "button" }, "yes");
  yes.addEventListener("click", () => { box.hidden = true; send({ type: "say", text: m.text }); });
  const no = el("button", { type: "button" }, "no");
  no.addEventListener("click", () => { box.hidden = true; });
  box.append(yes, no);
}

// ---------------------------------------------------------------- microphone: 16 kHz mono WAV
const mic = { ctx: null, stream: null, node: null, chunks: [], timer: null };

async function startMic() {
  mic.stream = await navigator.mediaDevices.getUserMedia({ audio: true });
  mic.ctx = new AudioContext();
  const src = mic.ctx.createMediaStreamSource(mic.stream);
  mic.node = mic.ctx.createScriptProcessor(4096, 1, 1);
  mic.chunks = [];
  mic.node.onaudioprocess = (e) => mic.chunks.push(new Float32Array(e.inputBuffer.getChannelData(0)));
  src.connect(mic.node);
  mic.node.connect(mic.ctx.destination);
  $("mic").classList.add("recording");
  mic.timer = setTimeout(stopMic, 30000);          // the recogniser takes at most 30 s
}

function stopMic() {
  clearTimeout(mic.timer);
  if (!mic.ctx) return;
  const rate = mic.ctx.sampleRate;
  mic.node.disconnect();
  mic.stream.getTracks().forEach((t) => t.stop());
  mic.ctx.close();
  mic.ctx = null;
  $("mic").classList.remove("recording");
  send({ type: "audio", wav: wavBase64(mic.chunks, rate) });
}

function wavBase64(chunks, rate) {
  const n = chunks.reduce((s, c) => s + c.length, 0);
  const all = new Float32Array(n);
  let off = 0;
  for (const c of chunks) { all.set(c, off); off += c.length; }
  const out = 16000, m = Math.floor(n * out / rate);
  const pcm = new Int16Array(m);
  for (let i = 0; i < m; i++) {            // box-filter resample to 16 kHz
    const a = Math.floor(i * rate / out), b = Math.max(a + 1, Math.floor((i + 1) * rate / out));
    let s = 0;
    for (let j = a; j < b && j < n; j++) s += all[j];
    pcm[i] = Math.max(-32768, Math.min(32767, Math.round(32767 * s / (b - a))));
  }
  const buf = new ArrayBuffer(44 + 2 * m), dv = new DataView(buf);
  const str = (o, s) => { for (let i = 0; i < s.length; i++) dv.setUint8(o + i, s.charCodeAt(i)); };
  str(0, "RIFF"); dv.setUint32(4, 36 + 2 * m, true); str(8, "WAVE"); str(12, "fmt ");
  dv.setUint32(16, 16, true); dv.setUint16(20, 1, true); dv.setUint16(22, 1, true);
  dv.setUint32(24, out, true); dv.setUint32(28, 2 * out, true); dv.setUint16(32, 2, true); dv.setUint16(34, 16, true);
  str(36, "data"); dv.setUint32(40, 2 * m, true);
  new Int16Array(buf, 44).set(pcm);
  let bin = "";
  const bytes = new Uint8Array(buf);
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(bin);
}

// ---------------------------------------------------------------- wiring
$("say-form").addEventListener("submit", (ev) => {
  ev.preventDefault();
  const text = $("say").value.trim();
  if (!text) return;
  send({ type: "say", text });
  $("say").value = "";
});
$("mic").addEventListener("click", () => {
  if (mic.ctx) stopMic();
  else startMic().catch((e) => addLine("error", `microphone: ${e.message}`));
});
$("scene-load").addEventListener("click", () => send({ type: "scene", name: $("scene-picker").value }));
if (token) $("transcript-link").href = `/transcript?token=${encodeURIComponent(token)}`;
connect();
