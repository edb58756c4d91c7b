"""Time to first view of `swath view` in headless Chromium (issue 12's "18.75 M points on screen
within 5 s, page memory < 1 GB"), one JSON line:

    python bench/view_first_view.py SWATH_BINARY FILE… [--budget N]

Starts `SWATH_BINARY view FILE… --port 0` (the octree is built, or taken from FILE.swathlod/,
before the URL is printed), then opens the page in Debian's Chromium (Playwright) and waits until
every node the first view needs is loaded and drawn (`swath.whenReady()`). Reports: seconds
from the process start to the URL, from page navigation to the first points and to ready, the
points shown, megabytes of chunks loaded, the page's JS heap and the resident memory of the
browser's renderer processes (VmRSS summed over the
browser's descendants with --type=renderer; and the GPU process's, where SwiftShader draws, apart).
"""
import json
import os
import subprocess
import sys
import time

from playwright.sync_api import sync_playwright


def descendants(root):
    children = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            children.setdefault(ppid, []).append(int(pid))
        except (OSError, IndexError, ValueError):
            pass
    out, todo = [], [root]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(children.get(p, []))
    return out


def rss_mb(root, kind):
    """VmRSS, MB, summed over the descendants of `root` started with --type=`kind`."""
    if root is None:
        return None
    total = 0
    for pid in descendants(root):
        try:
            cmd = open(f"/proc/{pid}/cmdline", "rb").read()
            if f"--type={kind}".encode() not in cmd:
                continue
            for line in open(f"/proc/{pid}/status"):
                if line.startswith("VmRSS:"):
                    total += int(line.split()[1])
        except OSError:
            pass
    return total / 1024


def browser_pid(marker):
    """The Chromium browser process started with `marker` on its command line."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = open(f"/proc/{pid}/cmdline", "rb").read().split(b"\0")
        except OSError:
            continue
        if marker.encode() in cmd and not any(a.startswith(b"--type=") for a in cmd):
            return int(pid)
    return None


def main():
    args = sys.argv[1:]
    budget = None
    if "--budget" in args:
        k = args.index("--budget")
        budget = int(args[k + 1])
        del args[k : k + 2]
    binary, files = args[0], args[1:]
    t0 = time.monotonic()
    server = subprocess.Popen([binary, "view", *files, "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        url = server.stdout.readline().strip()
        url_s = time.monotonic() - t0
        if budget:
            url += f"?budget={budget}"
        with sync_playwright() as p:
            marker = f"--swath-bench-marker={os.getpid()}"
            browser = p.chromium.launch(
                executable_path="/usr/bin/chromium",
                args=["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist", marker],
            )
            page = browser.new_page(viewport={"width": 1260, "height": 800})
            t1 = time.monotonic()
            page.goto(url)
            page.wait_for_function("window.swath !== undefined")
            page.evaluate("swath.whenReady()")
            ready_s = time.monotonic() - t1
            stats = page.evaluate("swath.stats()")
            cdp = page.context.new_cdp_session(page)
            cdp.send("Performance.enable")
            heap = {m["name"]: m["value"] for m in cdp.send("Performance.getMetrics")["metrics"]}.get("JSHeapUsedSize", 0)
            root = browser_pid(marker)
            rss, gpu = rss_mb(root, "renderer"), rss_mb(root, "gpu-process")
            browser.close()
    finally:
        server.kill()
        server.wait()
    print(json.dumps({
        "url_s": round(url_s, 2), "navigation_to_ready_s": round(ready_s, 2),
        "page_first_points_s": round(stats["first_points_ms"] / 1000, 2), "page_ready_s": round(stats["ready_ms"] / 1000, 2),
        "points_shown": stats["points_shown"], "nodes_loaded": stats["nodes_loaded"], "chunks_mb": round(stats["bytes_loaded"] / 1e6, 1),
        "js_heap_mb": round(heap / 1e6, 1), "renderer_rss_mb": rss and round(rss), "gpu_process_rss_mb": gpu and round(gpu), "load": os.getloadavg()[0],
    }))


if __name__ == "__main__":
    main()
