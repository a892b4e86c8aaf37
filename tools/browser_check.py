"""Open every page of the built book in headless Chromium with the network off.

Checks, for each page: no uncaught JavaScript error; every image loads; math, where the page
has any, is typeset by the book's own MathJax without errors. Then the search page must find
"Cauchy". Saves screenshots of the front page and of the spanwise chapter.

Usage: python tools/browser_check.py [BUILD_DIR] [SCREENSHOT_DIR]
Exit status 0 when every check passes, 1 otherwise.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import socketserver
import sys
import threading
from pathlib import Path
from urllib.parse import urlparse

from playwright.sync_api import sync_playwright

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


def serve(root: Path):
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(root))
    handler.log_message = lambda *a, **k: None
    httpd = socketserver.TCPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}"


def main(build=Path("book/_build/html"), shots=Path("book/_build/screenshots")) -> int:
    build, shots = Path(build), Path(shots)
    if not (build / "index.html").exists():
        print(f"no built book at {build}: run `make book` first", file=sys.stderr)
        return 1
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("chromium not found (make test-browser installs Debian's chromium)", file=sys.stderr)
        return 1
    shots.mkdir(parents=True, exist_ok=True)
    httpd, base = serve(build)
    pages = sorted(p.name for p in build.glob("*.html"))
    failures, blocked = [], set()
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        context = browser.new_context(viewport={"width": 1280, "height": 900})

        def route(r):
            host = urlparse(r.request.url).hostname
            if host in ("127.0.0.1", "localhost") or r.request.url.startswith("data:"):
                return r.continue_()
            blocked.add(r.request.url)
            return r.abort()

        context.route("**/*", route)
        for name in pages:
            page = context.new_page()
            errors = []
            page.on("pageerror", lambda exc, errors=errors: errors.append(str(exc)))
            page.goto(f"{base}/{name}", wait_until="load")
            page.wait_for_load_state("networkidle")
            has_math = page.evaluate("document.querySelectorAll('.math, div.math, span.math')"
                                     ".length")
            if has_math:
                page.wait_for_function("window.MathJax && MathJax.startup && "
                                       "MathJax.startup.document && "
                                       "document.querySelectorAll('mjx-container').length > 0",
                                       timeout=30000)
                page.evaluate("MathJax.startup.promise")
                n_math = page.evaluate("document.querySelectorAll('mjx-container').length")
                n_err = page.evaluate("document.querySelectorAll('mjx-merror').length")
                if n_err:
                    failures.append(f"{name}: {n_err} MathJax errors")
            else:
                n_math = 0
            broken = page.evaluate("Array.from(document.images).filter(i => !i.complete || "
                                   "i.naturalWidth === 0).map(i => i.src)")
            n_img = page.evaluate("document.images.length")
            if broken:
                failures.append(f"{name}: images that did not load: {broken}")
            if errors:
                failures.append(f"{name}: JavaScript errors: {errors}")
            print(f"{name:28s} images {n_img:3d}  math {n_math:4d}  js errors {len(errors)}")
            if name in ("intro.html", "spanwise.html"):
                page.screenshot(path=str(shots / name.replace(".html", ".png")), full_page=False)
            page.close()
        page = context.new_page()
        page.goto(f"{base}/search.html?q=Cauchy", wait_until="load")
        try:
            page.wait_for_function("document.querySelectorAll('#search-results li').length > 0",
                                   timeout=30000)
            hits = page.evaluate("document.querySelectorAll('#search-results li').length")
            print(f"search 'Cauchy': {hits} results")
        except Exception as exc:  # noqa: BLE001 - reported as a failure
            failures.append(f"search page found no result for 'Cauchy': {exc}")
        browser.close()
    httpd.shutdown()
    if blocked:
        print(f"blocked {len(blocked)} off-machine requests (network off): "
              f"{sorted(blocked)[:5]}")
    print(f"screenshots: {shots / 'intro.png'}, {shots / 'spanwise.png'}")
    for f in failures:
        print("FAIL", f, file=sys.stderr)
    print(f"{len(pages) - len({f.split(':')[0] for f in failures})} passed, "
          f"{len({f.split(':')[0] for f in failures})} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
