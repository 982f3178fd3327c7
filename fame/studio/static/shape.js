// The shape page: an interactive 3D view, category scores with their partial shapes, lineage.
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { getJSON, css, el, legend, nav, fmt, showError } from "/static/common.js";

const sid = decodeURIComponent(location.pathname.split("/").pop());
const canvas = document.getElementById("view");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setClearColor(0xffffff);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
const controls = new OrbitControls(camera, canvas);
scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
const key = new THREE.DirectionalLight(0xffffff, 1.6);
key.position.set(-1.5, 3, 2);
scene.add(key);
const parts = new Map();  // part id -> mesh
let active = null;
let current = null;  // the shape's view

function draw() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== Math.round(w * devicePixelRatio) || canvas.height !== Math.round(h * devicePixelRatio)) {
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  renderer.render(scene, camera);
}
controls.addEventListener("change", draw);
window.addEventListener("resize", draw);

function frame(object) {
  const box = new THREE.Box3().setFromObject(object);
  const size = box.getSize(new THREE.Vector3()).length();
  const centre = box.getCenter(new THREE.Vector3());
  controls.target.copy(centre);
  // the galleries' view: from the front-left, a little above
  camera.position.copy(centre).add(new THREE.Vector3(-0.55, 0.45, 1).normalize().multiplyScalar(size * 1.7));
  camera.near = size / 100; camera.far = size * 10;
  camera.updateProjectionMatrix();
  controls.update();
}

function highlight(entry, row) {
  active = active === entry ? null : entry;
  document.querySelectorAll("#scores tr").forEach((r) => r.classList.remove("active"));
  if (active) row.classList.add("active");
  const keep = active ? new Set(active.parts) : null;
  for (const [id, mesh] of parts) {
    const on = !keep || keep.has(id);
    mesh.material.transparent = !on;
    mesh.material.opacity = on ? 1 : 0.12;
    mesh.material.depthWrite = on;
  }
  document.getElementById("scores-note").textContent = active
    ? `Showing the partial shape behind ${active.category}'s score (${active.parts.length} parts); the rest is faded.`
    : scoresNote(current);
  draw();
}

function partList(ids) {
  return ids.length ? ids.join(", ") : "none";
}

function lineage(info) {
  const lin = info.lineage;
  if (!lin) return el("p", { class: "note" }, "An initial parent (generation 0).");
  const parents = lin.parents.flatMap((p, i) => [i ? " × " : "", el("a", { href: `/shape/${p}` }, p)]);
  const target = lin.parents[0];
  const steps = (lin.steps || []).map((s, k) => el("li", {},
    `${s.operation}: `,
    s.outgoing ? [`parts ${partList(s.outgoing)} of `, k ? "the shape so far" : el("a", { href: `/shape/${target}` }, target), " out; "] : "",
    s.donor ? [`parts ${partList(s.incoming || [])} of `, el("a", { href: `/shape/${s.donor}` }, s.donor), " in"] : "",
    s.label ? ` (label ${s.label})` : ""));
  const from = Object.entries(lin.parent_parts || {}).map(([p, ids]) =>
    el("li", {}, el("a", { href: `/shape/${p}` }, p), `: this shape's parts ${partList(ids)}`));
  return el("div", {}, el("p", {}, `Generation ${lin.generation}, ${lin.operation} of `, ...parents),
    steps.length ? el("p", { class: "note" }, "Steps (each step's part ids are those of the shape they are taken from):") : null,
    el("ul", {}, steps),
    from.length ? el("p", { class: "note" }, "Parts taken from each parent (ids of this shape's parts; the parts table gives each one's original shape and part):") : null,
    el("ul", {}, from));
}

function scoreRows(info) {
  const body = document.querySelector("#scores tbody");
  for (const s of info.scores) {
    const met = info.theta !== null && s.score >= info.theta;
    const row = el("tr", { class: (met ? "met" : "") + (s.counted ? " counted" : ""), "data-category": s.category,
                           title: met ? `at least θ = ${info.theta}` : null },
      el("td", {}, s.category), el("td", {}, fmt(s.score)), el("td", { class: "counted" }, s.counted ? "●" : ""),
      el("td", { class: "why" }, s.why || ""),
      el("td", {}, el("button", { class: "show", "data-category": s.category }, "show")));
    row.querySelector("button").addEventListener("click", () => highlight(s, row));
    body.append(row);
  }
}

function showAudit(info) {
  const audit = info.audit;
  document.getElementById("audit-note").textContent = audit
    ? `The audit (evolved/audit.json) measured it as shown #${audit.rank} of the evolved ` +
      "gallery: " + (audit.pass ? "it passes every check." : "it fails the checks marked ✗.")
    : info.audit_note;
  document.querySelector("#audit tbody").replaceChildren(...(audit ? audit.checks : []).map((c) =>
    el("tr", { class: c.pass ? null : "failed", "data-check": c.check },
      el("td", {}, c.pass ? "✓" : "✗"), el("td", {}, c.check.replace("_", " ")),
      el("td", {}, c.found), el("td", { class: "note" }, c.limit))));
}

function scoresNote(info) {
  if (info.status === "parent") return "No scores (an initial parent).";
  if (!info.scores.length) return "No scores (the candidate was dropped before it was scored).";
  return `s_p is the best score and s_m the number of scores at or above θ = ${info.theta} ` +
    `among the categories of the shape's parents (marked ●: ${info.relevant.join(", ")}); ` +
    "the other categories are scored too, for reference. Bold: at least θ. A category whose " +
    "functional space other parts block scores 0 (the thesis's section 4.2.3); the last column " +
    "names those parts. " +
    "Click a category to show the partial shape behind its score.";
}

async function main() {
  try {
    await nav(null);
    const info = await getJSON(`/api/shape/${encodeURIComponent(sid)}`);
    current = info;
    document.title = `FAME studio: ${sid}`;
    document.getElementById("summary").textContent = `${sid}: ${info.categories.join(", ")}` +
      (info.s_p !== null ? `; s_p ${fmt(info.s_p)}, s_m ${info.s_m} (θ ${info.theta})` : "");
    const status = document.getElementById("status");
    status.hidden = info.status !== "dropped";
    status.textContent = `${sid} was dropped: ${info.reason}. ` +
      (info.model ? "Its shape is shown as it was composed; it is not a parent anyone can pick."
                  : "It was never composed, so there is no shape to show.");
    document.getElementById("legend").replaceChildren(legend(info.legend));
    const download = document.getElementById("download");
    download.hidden = !info.model;
    for (const a of download.querySelectorAll("a[data-format]")) {  // /api/export/ID.FORMAT
      if (info.model) a.href = `/api/export/${encodeURIComponent(sid)}.${a.dataset.format}`;
      else a.removeAttribute("href");  // never composed: nothing to download
    }
    scoreRows(info);
    document.getElementById("scores").hidden = !info.scores.length;
    document.getElementById("scores-note").textContent = scoresNote(info);
    showAudit(info);
    document.getElementById("lineage").replaceChildren(lineage(info));
    document.querySelector("#parts tbody").replaceChildren(...info.parts.map((p) => el("tr", {},
      el("td", {}, p.id), el("td", {}, p.name),
      el("td", {}, el("span", { class: "swatch", style: `background:${css(p.rgb)}` }), p.label || "unlabeled"),
      el("td", { class: "note" }, p.source ? `part ${p.source.part} of ${p.source.shape}` : ""))));
    if (info.model) {
      const gltf = await new GLTFLoader().loadAsync(info.model);
      gltf.scene.traverse((o) => {
        if (o.isMesh) {
          o.material = o.material.clone();
          o.material.side = THREE.DoubleSide;
          o.material.flatShading = true;
          parts.set(Number(o.userData.part), o);  // the part id, from the node's extras
        }
      });
      scene.add(gltf.scene);
      frame(gltf.scene);
    }
    draw();
    window.studioReady = performance.now();
  } catch (err) { showError(err); }
}
main();
