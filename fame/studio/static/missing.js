// A page that says what is not here: only the header's links are drawn.
import { nav, showError } from "/static/common.js";

nav(null).then(() => { window.studioReady = performance.now(); }).catch(showError);
