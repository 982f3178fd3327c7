// Replaced plans, read only: the list (/replaced) or one plan (/replaced/genN_TAG).
import { getJSON, el, nav, fmt, showError } from "/static/common.js";

const name = location.pathname.split("/")[2] || null;

function plansOf(ids) {
  return (ids || []).flatMap((p, i) => [i ? ", " : "", el("a", { href: `/shape/${p}` }, p)]);
}

function by(e) {
  if (!e.replaced_by) return "another plan";
  const what = `plan ${e.replaced_by.tag} of generation ${e.replaced_by.generation}`;
  return e.replaced_by_page ? el("a", { href: e.replaced_by_page }, what) : `${what} (no longer kept)`;
}

function row(e) {
  return el("tr", { "data-name": e.name },
    el("td", {}, el("a", { href: `/replaced/${e.name}` }, e.name)),
    el("td", {}, e.generation),
    el("td", { class: "note" }, e.replaced_at || "unknown"),
    el("td", {}, by(e)),
    el("td", {}, e.offspring === null ? "–" : `${e.offspring} of ${e.candidates}`),
    el("td", {}, plansOf(e.selected), e.selected_by ? ` (${e.selected_by})` : ""),
    el("td", {}, (e.constraints || []).join(", ") || "none"));
}

function card(e) {
  return el("div", { class: "card", "data-id": e.id },
    e.thumbnail ? el("img", { src: e.thumbnail, alt: e.id, loading: "eager" })
                : el("div", { class: "noimg" }, "no thumbnail"),
    el("div", {}, el("span", { class: "id" }, e.id), e.rank ? ` #${e.rank}` : ""),
    e.s_p !== null ? el("div", { class: "scores" }, `s_p ${fmt(e.s_p)} · s_m ${e.s_m}`) : null,
    el("div", { class: "note" }, e.labels.join(", ")),
    el("div", { class: "note" }, "from ", plansOf(e.parents), e.operation ? ` (${e.operation})` : ""));
}

async function main() {
  try {
    await nav("replaced");
    const table = document.getElementById("plans");
    const note = document.getElementById("replaced-note");
    if (!name) {
      const { plans } = await getJSON("/api/replaced");
      note.textContent = plans.length
        ? "Each plan a new pick or new constraints replaced, kept whole under RESULTS/replaced/. " +
          "Open one to see its offspring; fame replaced restore NAME brings it back."
        : "No plan has been replaced.";
      table.hidden = !plans.length;
      table.querySelector("tbody").replaceChildren(...plans.map(row));
    } else {
      const e = await getJSON(`/api/replaced/${encodeURIComponent(name)}`);
      document.title = `FAME studio: replaced plan ${name}`;
      document.getElementById("replaced-title").textContent = `Replaced plan ${name} (read only)`;
      note.replaceChildren(`Plan ${e.tag} of generation ${e.generation}, replaced ` +
        `${e.replaced_at || "at an unknown time"} by `, by(e), ". It was bred from ",
        ...plansOf(e.selected), e.selected_by ? ` (${e.selected_by})` : "",
        `, constraints ${(e.constraints || []).join(", ") || "none"}. ` +
        `Its ${e.shapes.length} valid offspring are below, best ranked first; none can be picked ` +
        (e.whole ? "until it is restored:" : "(it is not whole: it cannot be restored)."));
      const restore = document.getElementById("restore");
      restore.hidden = !e.whole;
      restore.textContent = e.restore;
      table.hidden = false;
      table.querySelector("tbody").replaceChildren(row(e));
      document.getElementById("grid").replaceChildren(...e.shapes.map(card));
    }
    window.studioReady = performance.now();
  } catch (err) { showError(err); }
}
main();
