"""Drives `swath view`'s page in headless Chromium (Debian's /usr/bin/chromium, through
Playwright) and reports what it measures as JSON on stdout; the Rust test judges.

    python browser.py PLAN.json

PLAN.json: {"url", "screenshots": DIR, "viewport": [w, h], "steps": [...]}, steps in order:
  {"do": "wait"}                                   until every wanted node is loaded and drawn
  {"do": "mode", "mode": M, "palette": P}          colour mode (height, intensity, width, scan_id, rgb)
  {"do": "size", "px": N}                          point size
  {"do": "budget", "points": N}                    point budget; the page's stats once ready
  {"do": "view", "eye": [x,y,z], "target": [x,y,z]}
  {"do": "shot", "name": N, "probes": [[x,y,z],…]} screenshot DIR/N.png; per probe its pixel
                                                   (projected with the page's matrices) and the
                                                   colours around it; the share of non-background pixels
  {"do": "click", "point": [x,y,z]}                a mouse click where the point projects; the page's picks
  {"do": "timing"}                                 the page's stats, JS heap, page load to ready
Every result carries the step's "do". A page error ends the run with {"error": …}.
"""
import json
import os
import sys
import time

import numpy as np
from playwright.sync_api import sync_playwright

BACKGROUND = (0x1E, 0x1F, 0x22)
CHROMIUM = os.environ.get("SWATH_CHROMIUM", "/usr/bin/chromium")


def project(point, view, proj, width, height):
    """Canvas pixel (x right, y down, CSS px) of a 3D point, with the page's column-major matrices."""
    v = np.array(view, dtype=float).reshape(4, 4, order="F")
    p = np.array(proj, dtype=float).reshape(4, 4, order="F")
    clip = p @ v @ np.array([*point, 1.0])
    ndc = clip[:3] / clip[3]
    return [(ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height, float(clip[3])]


def read_png(path):
    import open3d as o3d

    return np.asarray(o3d.io.read_image(path))[:, :, :3].astype(int)


READY_S = 60


def settle(page, expression, arg=None):
    """Evaluates `expression` (a function of `arg` returning a promise for ready), failing after READY_S."""
    race = f"""(arg) => Promise.race([({expression})(arg),
        new Promise((_, no) => setTimeout(() => no(new Error('the page was not ready after {READY_S} s')), {READY_S * 1000}))])"""
    page.evaluate(race, arg)


def camera(page):
    return page.evaluate("({view: swath.viewMatrix, proj: swath.projectionMatrix, size: swath.viewport})")


def shot(page, step, out_dir):
    path = os.path.join(out_dir, step["name"] + ".png")
    page.locator("#view canvas").screenshot(path=path)
    image = read_png(path)
    cam = camera(page)
    w, h = cam["size"]["width"], cam["size"]["height"]
    background = np.all(np.abs(image - np.array(BACKGROUND)) <= 2, axis=2)
    probes = []
    for point in step.get("probes", []):
        x, y, depth = project(point, cam["view"], cam["proj"], w, h)
        xi, yi = int(round(x - 0.5)), int(round(y - 0.5))
        inside = 0 <= xi < image.shape[1] and 0 <= yi < image.shape[0]
        patch = image[max(yi - 2, 0) : yi + 3, max(xi - 2, 0) : xi + 3].reshape(-1, 3).tolist() if inside else []
        centre = image[yi, xi].tolist() if inside else None
        probes.append({"point": point, "pixel": [x, y], "depth": depth, "centre": centre, "patch": patch})
    return {"path": path, "size": [image.shape[1], image.shape[0]], "foreground": float(1 - background.mean()), "probes": probes}


def click(page, step):
    cam = camera(page)
    x, y, _ = project(step["point"], cam["view"], cam["proj"], cam["size"]["width"], cam["size"]["height"])
    box = page.locator("#view canvas").bounding_box()
    page.mouse.click(box["x"] + x, box["y"] + y)
    picks = page.evaluate("swath.picks()")
    w, h = cam["size"]["width"], cam["size"]["height"]
    at = [project(p["position"], cam["view"], cam["proj"], w, h)[:2] for p in picks]
    return {"pixel": [x, y], "picks": picks, "pick_pixels": at, "text": page.inner_text("#pick")}


def timing(page, started):
    cdp = page.context.new_cdp_session(page)
    metrics = {m["name"]: m["value"] for m in cdp.send("Performance.getMetrics")["metrics"]} if cdp.send("Performance.enable") is not None else {}
    stats = page.evaluate("swath.stats()")
    return {"stats": stats, "wall_s": time.monotonic() - started, "js_heap_mb": metrics.get("JSHeapUsedSize", 0) / 1e6}


def run(plan):
    out_dir = plan["screenshots"]
    os.makedirs(out_dir, exist_ok=True)
    results = []
    w, h = plan.get("viewport", [800, 600])
    with sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM, args=["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]
        )
        page = browser.new_page(viewport={"width": w + 260, "height": h}, device_scale_factor=1)
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        started = time.monotonic()
        page.goto(plan["url"])
        page.wait_for_function("window.swath !== undefined", timeout=READY_S * 1000)
        for step in plan["steps"]:
            kind = step["do"]
            if kind == "wait":
                settle(page, "() => swath.whenReady()")
                result = {}
            elif kind == "mode":
                settle(page, "([m, p]) => swath.setColourMode(m, p)", [step["mode"], step.get("palette", "rainbow")])
                result = {}
            elif kind == "size":
                settle(page, "(px) => swath.setPointSize(px)", step["px"])
                result = {}
            elif kind == "budget":
                settle(page, "(n) => swath.setBudget(n)", step["points"])
                result = {"stats": page.evaluate("swath.stats()")}
            elif kind == "view":
                settle(page, "([e, t]) => swath.setView(e, t)", [step["eye"], step["target"]])
                result = {}
            elif kind == "shot":
                result = shot(page, step, out_dir)
            elif kind == "click":
                result = click(page, step)
            elif kind == "timing":
                settle(page, "() => swath.whenReady()")
                result = timing(page, started)
            else:
                raise ValueError(f"unknown step {kind}")
            page_error = page.evaluate("swath.error")
            if errors or page_error:
                return {"error": "; ".join(errors + ([page_error] if page_error else [])), "steps": results}
            results.append({"do": kind, **result})
        browser.close()
    return {"steps": results}


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        print(json.dumps(run(json.load(f))))
