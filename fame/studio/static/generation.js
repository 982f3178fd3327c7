// The generation page: ranked offspring as thumbnails, picks, constraints and runs.
import { getJSON, postJSON, css, el, legend, nav, fmt, showError } from "/static/common.js";

const n = Number(location.pathname.split("/").pop());
let view = null;

function card(e, picked) {
  const box = el("input", { type: "checkbox", class: "pick-box", "data-id": e.id, checked: picked });
  const node = el("div", { class: "card" + (picked ? " picked" : ""), "data-id": e.id },
    el("label", { class: "pick", title: "a parent of the next generation" }, box, " pick"),
    el("a", { href: `/shape/${e.id}` },
      e.thumbnail ? el("img", { src: e.thumbnail, alt: e.id, loading: "eager" })
                  : el("div", { class: "noimg" }, "no thumbnail")),
    el("div", {}, el("a", { class: "id", href: `/shape/${e.id}` }, e.id),
       e.rank ? ` #${e.rank}` : e.status === "not_diverse" ? " (not diverse)" : ""),
    e.s_p !== null ? el("div", { title: "s_p: the best score, s_m: the number of scores at " +
      "or above θ, among the categories of the shape's parents" },
      `s_p ${fmt(e.s_p)} · s_m ${e.s_m}`) : null,
    el("div", { class: "note" }, (e.categories || []).join(", ")),
    el("div", { class: "chips" }, e.labels.map((x) => {
      const lab = view.labels.find((l) => l.name === x);
      return el("span", { class: "chip", style: `background:${css(lab.rgb)}` }, x);
    })),
    e.validity ? el("div", { class: "note" },
      `${e.validity.connected ? "connected" : "disconnected"}, ${e.validity.stable ? "stable" : "unstable"}`) : null,
    e.parents.length ? el("div", { class: "note" }, "from ",
      e.parents.flatMap((p, i) => [i ? " × " : "", el("a", { href: `/shape/${p}` }, p)]),
      e.operation ? ` (${e.operation})` : "") : null);
  box.addEventListener("change", () => node.classList.toggle("picked", box.checked));
  return node;
}

function render() {
  const picks = new Set(view.selection_file || view.offspring.filter((e) => e.selected).map((e) => e.id));
  const counts = Object.entries(view.counts).map(([k, v]) => `${v} ${k.replace("_", " ")}`).join(", ");
  document.getElementById("summary").textContent =
    `generation ${n}` + (view.tag ? ` (plan ${view.tag})` : "") + `: ${counts}` +
    (view.constraints.length ? `; constraints ${view.constraints.join(", ")}` : "");
  document.title = `FAME studio: generation ${n}`;
  const stale = document.getElementById("stale");
  stale.hidden = !view.out_of_date.length;
  stale.textContent = `Generation ${n} is out of date: ${view.out_of_date.join("; ")}. ` +
    `Run it from generation ${n - 1}'s page to remake it.`;
  document.getElementById("controls-title").textContent = `Breed generation ${n + 1}`;
  const note = document.getElementById("pick-note");
  note.textContent = view.selection_file
    ? `Ticked: your picks in selections/gen${n}.txt.`
    : `Ticked: the ${picks.size} parents the workflow took, ${view.selected_why}; save to make them your picks.`;
  if (view.stale_selection) note.append(` (${view.stale_selection}.)`);
  if (view.next_out_of_date.length) {
    note.append(` Generation ${n + 1} is out of date: ${view.next_out_of_date.join("; ")}; run it to remake it.`);
  } else if (view.next_made) {
    note.append(` Generation ${n + 1} was bred from these.`);
  }
  const next = view.next_constraints;
  document.getElementById("constraints").replaceChildren(
    el("span", { class: "note", id: "constraints-note" },
      `Labels every offspring of generation ${n + 1} keeps (ticked: ${next.from}): `),
    ...view.labels.map((l) => el("label", {},
      el("input", { type: "checkbox", class: "label-box", value: l.name, checked: next.labels.includes(l.name) }),
      el("span", { class: "swatch", style: `background:${css(l.rgb)}` }), l.name)));
  document.getElementById("run").textContent = `Run generation ${n + 1}`;
  document.getElementById("legend").replaceChildren(legend(view.legend));
  document.getElementById("grid").replaceChildren(...view.offspring.map((e) => card(e, picks.has(e.id))));
  renderDropped();
}

function renderDropped() {
  const box = document.getElementById("dropped");
  box.hidden = !view.dropped.length;
  document.getElementById("dropped-title").textContent =
    `${view.dropped.length} dropped candidates, with the reason of each`;
  document.querySelector("#dropped tbody").replaceChildren(...view.dropped.map((d) => el("tr", { "data-id": d.id },
    el("td", {}, el("a", { href: `/shape/${d.id}` }, d.id)),
    el("td", {}, d.reason),
    el("td", {}, d.parents.flatMap((p, i) => [i ? " × " : "", el("a", { href: `/shape/${p}` }, p)]), ` (${d.operation})`),
    el("td", { class: "note" }, d.shape ? "open it to see its shape" : "dropped in the plan: no shape kept"))));
}

async function save() {
  document.getElementById("saved").textContent = "";
  const ids = [...document.querySelectorAll(".pick-box:checked")].map((b) => b.dataset.id);
  const constraints = [...document.querySelectorAll(".label-box:checked")].map((b) => b.value);
  const out = await postJSON(`/api/generation/${n}/selection`, { ids, constraints });
  view = await getJSON(`/api/generation/${n}`);
  render();
  document.getElementById("saved").textContent = `wrote ${out.written.join(" and ")}`;
  return out;
}

function showRun(s) {
  const bar = document.getElementById("progress");
  bar.max = 1000;  // the share done, which never goes back (the job total grows once the plan is made)
  bar.value = Math.round(1000 * (s.progress || 0));
  const what = s.generation ? `generation ${s.generation}: ` : "";
  document.getElementById("run-state").textContent = s.state === "idle" ? "no run yet"
    : `${what}${s.state}, ${s.done} of ${s.total} jobs` + (s.seconds !== null ? ` in ${s.seconds} s` : "");
  const log = document.getElementById("log");
  log.hidden = !s.tail || !s.tail.length;
  log.textContent = (s.tail || []).join("\n");
  log.scrollTop = log.scrollHeight;
  document.getElementById("run").disabled = s.state === "running";
  if (s.state === "finished" && s.generation === n + 1) {
    document.getElementById("run-state").append(" · ", el("a", { href: `/generation/${n + 1}`, id: "next-link" },
      `see generation ${n + 1}`));
  }
}

let followed = false;  // a run was seen going: when it ends, the page shows what it made

async function follow() {
  const s = await getJSON("/api/run");
  showRun(s);
  if (s.state === "running") {
    followed = true;
    setTimeout(follow, 500);
  } else if (followed) {
    followed = false;
    await nav(n);
    view = await getJSON(`/api/generation/${n}`);
    render();
  }
}

async function run() {
  // the last run's state (and its link) goes at once: this is a new run
  document.getElementById("run").disabled = true;
  document.getElementById("run-state").textContent = "saving, then starting the run";
  await save();
  showRun(await postJSON("/api/run", { generation: n + 1 }));
  setTimeout(follow, 500);
}

async function main() {
  try {
    await nav(n);
    view = await getJSON(`/api/generation/${n}`);
    render();
    await Promise.all([...document.images].map((img) => img.complete ? null
      : new Promise((ok) => { img.onload = ok; img.onerror = ok; })));
    window.studioReady = performance.now();
    await follow();
  } catch (err) { showError(err); }
}

document.getElementById("save").addEventListener("click", () => save().catch((err) => {
  showError(err);  // at the top of the page, and beside the button that was clicked
  document.getElementById("saved").textContent = `not saved: ${err.message || err}`;
}));
document.getElementById("run").addEventListener("click", () => run().catch((err) => {
  document.getElementById("run").disabled = false;
  showError(err);
}));
main();
