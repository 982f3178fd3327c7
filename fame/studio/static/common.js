// Shared helpers of the studio's pages.
export async function getJSON(url) {
  const r = await fetch(url);
  const data = await r.json();
  if (!r.ok) throw new Error(data.error || `${url}: HTTP ${r.status}`);
  return data;
}

export async function postJSON(url, body) {
  const r = await fetch(url, { method: "POST", headers: { "Content-Type": "application/json" },
                               body: JSON.stringify(body) });
  const data = await r.json();
  if (!r.ok) throw new Error(data.error || `${url}: HTTP ${r.status}`);
  return data;
}

export function css(rgb) {
  return `rgb(${rgb.map((c) => Math.round(255 * c)).join(",")})`;
}

export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") node.className = v;
    else if (k === "style") node.style.cssText = v;
    else if (k.startsWith("on")) node.addEventListener(k.slice(2), v);
    else if (v !== null && v !== undefined && v !== false) node.setAttribute(k, v);
  }
  for (const c of children.flat()) {
    if (c !== null && c !== undefined) node.append(c instanceof Node ? c : String(c));
  }
  return node;
}

export function legend(entries) {
  return el("div", { class: "chips legend" },
    entries.map((e) => el("span", {}, el("span", { class: "swatch", style: `background:${css(e.rgb)}` }), e.name)));
}

export async function nav(current) {
  const { generations, replaced } = await getJSON("/api/generations");
  const links = generations.map((n) =>
    el("a", { href: `/generation/${n}`, class: current === n ? "current" : null }, `G${n}`));
  links.push(el("a", { href: "/lineage", class: current === "lineage" ? "current" : null }, "lineage"));
  if (replaced) {
    links.push(el("a", { href: "/replaced", class: current === "replaced" ? "current" : null },
      `replaced plans (${replaced})`));
  }
  document.querySelector("header nav").replaceChildren(...links);
  return generations;
}

export function fmt(x, digits = 3) {
  return x === null || x === undefined ? "–" : Number(x).toFixed(digits);
}

export function showError(err) {
  const box = document.getElementById("error");
  box.textContent = err.message || String(err);
}
