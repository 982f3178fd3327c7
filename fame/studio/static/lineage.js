// The lineage page: the whole evolution as a clickable tree (columns are generations).
import { getJSON, nav, fmt, showError } from "/static/common.js";

const NS = "http://www.w3.org/2000/svg";
const W = 134, H = 118, GAP_X = 90, GAP_Y = 10, TOP = 30;

function svg(tag, attrs, parent) {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (parent) parent.append(node);
  return node;
}

async function main() {
  try {
    const generations = await nav("lineage");
    const { nodes, edges } = await getJSON("/api/lineage");
    const columns = new Map(generations.map((g) => [g, []]));
    for (const node of nodes) columns.get(node.generation).push(node);
    const place = new Map();
    let rows = 0;
    for (const [g, list] of columns) {
      list.forEach((node, i) => place.set(node.id, { x: g * (W + GAP_X) + 10, y: TOP + i * (H + GAP_Y), node }));
      rows = Math.max(rows, list.length);
    }
    const root = svg("svg", { width: columns.size * (W + GAP_X), height: TOP + rows * (H + GAP_Y) + 10 });
    for (const g of columns.keys()) {
      const t = svg("text", { x: g * (W + GAP_X) + 10, y: 18, "font-weight": "bold" }, root);
      t.textContent = `generation ${g}`;
    }
    for (const e of edges) {
      const a = place.get(e.from), b = place.get(e.to);
      if (!a || !b) continue;
      const x1 = a.x + W, y1 = a.y + H / 2, x2 = b.x, y2 = b.y + H / 2, mx = (x1 + x2) / 2;
      svg("path", { d: `M${x1},${y1} C${mx},${y1} ${mx},${y2} ${x2},${y2}` }, root);
    }
    for (const { x, y, node } of place.values()) {
      const link = svg("a", { href: `/shape/${node.id}`, class: "node" + (node.selected ? " selected" : ""),
                              "data-id": node.id }, root);
      svg("rect", { x, y, width: W, height: H, rx: 5 }, link);
      if (node.thumbnail) svg("image", { href: node.thumbnail, x: x + (W - 84) / 2, y: y + 2, width: 84, height: 84 }, link);
      const t1 = svg("text", { x: x + 5, y: y + 100 }, link);
      t1.textContent = node.id;
      const t2 = svg("text", { x: x + 5, y: y + 113, fill: "#555" }, link);
      t2.textContent = node.rank ? `#${node.rank}  s_p ${fmt(node.s_p, 2)}` : node.status.replace("_", " ");
    }
    document.getElementById("tree").replaceChildren(root);
    document.getElementById("summary").textContent = `${nodes.length} shapes, ${edges.length} parent links`;
    window.studioReady = performance.now();
  } catch (err) { showError(err); }
}
main();
