"""The studio in a real headless browser (Chromium through Selenium): page load times, the 3D
canvas's pixels, and the studio's benchmark.

Chromium and its driver come from the system (Debian: ``apt install chromium
chromium-driver``); ``FAME_CHROMIUM`` and ``FAME_CHROMEDRIVER`` name other
binaries. Selenium is in the test extra.
"""

from __future__ import annotations

import os
import shutil
import statistics
import threading
import time
from contextlib import contextmanager

from ..errors import FameError
from . import views

#: Browser window size for every measurement and screenshot.
WINDOW = (1400, 1000)


def _binaries() -> tuple:
    browser = os.environ.get("FAME_CHROMIUM") or next(
        (p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p),
        None)
    driver = os.environ.get("FAME_CHROMEDRIVER") or shutil.which("chromedriver")
    return browser, driver


def missing() -> str | None:
    """Why the browser cannot run here, or ``None`` when it can."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "Selenium is not installed (pip install -e '.[test]')"
    browser, driver = _binaries()
    if not browser or not driver:
        return ("Chromium or its driver is not installed (Debian: apt install chromium "
                "chromium-driver; or set FAME_CHROMIUM and FAME_CHROMEDRIVER)")
    return None


@contextmanager
def running(app):
    """Serve a studio app on a free local port in a thread; yields its base URL."""
    from .server import serve

    server = serve(app, "127.0.0.1", 0)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_port}"
    finally:
        server.shutdown()
        server.server_close()


class Browser:
    """A headless Chromium window (use as a context manager)."""

    def __init__(self, width: int = WINDOW[0], height: int = WINDOW[1]):
        reason = missing()
        if reason:
            raise FameError(reason)
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service

        browser, driver = _binaries()
        options = webdriver.ChromeOptions()
        options.binary_location = browser
        for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                    f"--window-size={width},{height}", "--use-angle=swiftshader",
                    "--enable-unsafe-swiftshader"):
            options.add_argument(arg)
        self.driver = webdriver.Chrome(service=Service(driver), options=options)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.driver.quit()

    def open(self, url: str, timeout: float = 30.0) -> float:
        """Load a studio page and wait until it says it is ready (thumbnails loaded, 3D view
        drawn); returns milliseconds from the start of navigation to then.

        Raises
        ------
        FameError
            If the page shows an error or is not ready in ``timeout`` seconds.
        """
        self.driver.get(url)
        end = time.time() + timeout
        while time.time() < end:
            ready = self.driver.execute_script("return window.studioReady || null")
            error = self.driver.execute_script(
                "var e = document.getElementById('error'); return e ? e.textContent : ''")
            if error:
                raise FameError(f"the page says: {error}", url)
            if ready:
                return float(ready)
            time.sleep(0.02)
        raise FameError(f"not ready after {timeout} s", url)

    def screenshot(self, png) -> None:
        """Save the window as PNG."""
        self.driver.save_screenshot(str(png))

    def element_pixels(self, selector: str):
        """The pixels of one element, cut from a screenshot, as an ``(h, w, 3)`` array."""
        import io

        import numpy as np
        from PIL import Image

        rect = self.driver.execute_script(
            "const r = document.querySelector(arguments[0]).getBoundingClientRect();"
            "return [r.left, r.top, r.width, r.height, window.devicePixelRatio];", selector)
        image = Image.open(io.BytesIO(self.driver.get_screenshot_as_png())).convert("RGB")
        left, top, width, height, ratio = rect
        box = [round(v * ratio) for v in (left, top, left + width, top + height)]
        return np.asarray(image.crop(box))


def drawn_share(pixels, background=(255, 255, 255), tolerance: int = 8) -> float:
    """Share of pixels that differ from the background colour (a blank canvas gives 0)."""
    import numpy as np

    diff = np.abs(pixels.astype(int) - np.array(background)).max(axis=-1)
    return float((diff > tolerance).mean())


def bench_studio(results="results", generation: int | None = None, repeats: int = 5,
                 selections="selections") -> dict:
    """Load times of the studio's pages in headless Chromium, medians of ``repeats`` loads.

    ``generation`` defaults to the generation with the most valid offspring. The
    shape page is that generation's best ranked shape; its time runs until the
    3D view has drawn the model.
    """
    from .folder import ResultsFolder
    from .server import create_app

    folder = ResultsFolder(results, selections)
    if generation is None:
        made = [n for n in folder.generations() if n > 0] or [0]
        generation = max(made, key=lambda n: len(views.generation(folder, n)["offspring"]))
    view = views.generation(folder, generation)
    shown = view["offspring"]
    if not all(e["thumbnail"] for e in shown):
        raise FameError(f"generation {generation} has offspring without thumbnails: make "
                        f"{results}/gen{generation}/thumbs with snakemake first", results)
    shape = shown[0]["id"]
    app = create_app(folder.root, selections)
    times = {"generation_page": [], "shape_page": [], "lineage_page": []}
    with running(app) as url, Browser() as browser:
        browser.open(f"{url}/generation/{generation}")  # warm the browser's start-up once
        for _ in range(repeats):
            times["generation_page"].append(browser.open(f"{url}/generation/{generation}"))
            times["shape_page"].append(browser.open(f"{url}/shape/{shape}"))
            times["lineage_page"].append(browser.open(f"{url}/lineage"))
        browser.open(f"{url}/shape/{shape}")
        canvas = drawn_share(browser.element_pixels("#view"))
    return {"results": str(results), "generation": generation, "offspring": len(shown),
            "shape": shape, "repeats": repeats,
            **{f"{k}_ms": round(statistics.median(v), 1) for k, v in times.items()},
            **{f"{k}_ms_all": [round(x, 1) for x in v] for k, v in times.items()},
            "canvas_drawn_share": round(canvas, 3), "window": list(WINDOW)}


def screenshots(app, out_dir, generation: int | None = None, shape: str | None = None) -> list:
    """One screenshot of each page (generation, shape, lineage) as PNGs in ``out_dir``.

    ``generation`` defaults to the last one made, ``shape`` to its best ranked
    offspring; the shape page is shot with a partial shape highlighted (the
    smallest one behind a score of at least theta that is not the whole shape).
    """
    from pathlib import Path

    folder = app.config["folder"]
    made = folder.generations()
    generation = made[-1] if generation is None else generation
    shape = shape or views.generation(folder, generation)["offspring"][0]["id"]
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    shots = []
    with running(app) as url, Browser() as web:
        for name, page in (("generation", f"/generation/{generation}"),
                           ("shape", f"/shape/{shape}"), ("lineage", "/lineage")):
            web.open(url + page)
            if name == "shape":
                pick = _partial_to_show(views.shape(folder, shape))
                if pick:
                    web.driver.find_element(
                        "css selector", f"button.show[data-category='{pick}']").click()
                    time.sleep(0.3)
            path = out_dir / f"{name}.png"
            web.screenshot(path)
            shots.append(path)
    return shots


def _partial_to_show(info: dict) -> str | None:
    """The category whose partial shape a screenshot highlights (see :func:`screenshots`)."""
    whole = len(info["parts"])
    theta = info["theta"] or 0.0
    partial = [s for s in info["scores"] if s["score"] >= theta and 0 < len(s["parts"]) < whole]
    return min(partial, key=lambda s: len(s["parts"]))["category"] if partial else None
