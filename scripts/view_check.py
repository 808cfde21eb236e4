#!/usr/bin/env python3
"""Opens a plan view page in headless Chromium and reports how it went (tests/programs/view_browser.sh).

    view_check.py PAGE.html --screenshot OUT.png [--expect ready|failed] [--timeout 60] [--browser PATH]
                  [--fragment 'frame=mid&field=on']   (the page's #options, docs/viewer.md)
                  [--expect-status REGEX]             (the panel's status line, e.g. '^no path')

Drives the browser over the DevTools protocol on a pipe (--remote-debugging-pipe: no port, no network, no
package beyond Python's own): loads the page, waits until the page's window.mgsView.state leaves 'loading',
collects every JavaScript exception and console error, takes a screenshot and measures it.

Prints one JSON object (state, errors, stats, pixel statistics) and exits 0 when the page ended as --expect
says and, for 'ready', raised no JavaScript error and drew a canvas that is not blank; 1 otherwise; 77 when no
browser is installed or --browser is 'none' (the test then reports a skip).
"""
import argparse
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
WIDTH, HEIGHT = 1280, 800
PANEL_WIDTH = 320  # the page's left panel and bottom bar are not the canvas


class Browser:
    """One headless Chromium spoken to over fds 3 (commands) and 4 (answers), messages ending in NUL."""

    def __init__(self, executable, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-extensions", "--mute-audio", "--hide-scrollbars",
                 f"--window-size={WIDTH},{HEIGHT}", f"--user-data-dir={profile}", "--remote-debugging-pipe",
                 "about:blank"]

        def wire():
            # Through fresh numbers first: one of the pipe ends may itself be 3 or 4.
            read_end, write_end = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(read_end, 3)
            os.dup2(write_end, 4)

        # Only 3 and 4 stay open in the browser (subprocess closes the others after wire()).
        self.process = subprocess.Popen([executable] + flags, pass_fds=(3, 4), preexec_fn=wire,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None, timeout=30.0):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self.read(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error'].get('message')}")
                return reply.get("result", {})
            self.events.append(reply)

    def read(self, deadline):
        while b"\0" not in self.buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("the browser did not answer in time")
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError("the browser closed the pipe (it crashed or could not start)")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def close(self):
        try:
            self.send("Browser.close", timeout=5.0)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self.to_browser)
        os.close(self.from_browser)


def errors_in(events):
    """The JavaScript exceptions and console errors among the protocol's events."""
    found = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            d = params.get("exceptionDetails", {})
            found.append("exception: " + (d.get("exception", {}).get("description") or d.get("text", "")))
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            found.append("console.error: " + " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            # The browser's own complaints about missing GPU features are not the page's errors.
            if entry.get("source") in ("javascript", "network", "security"):
                found.append(f"{entry.get('source')}: {entry.get('text')}")
    return found


def pixel_statistics(png_file):
    """Statistics of the canvas part of the screenshot (right of the panel, above the timeline)."""
    import numpy as np
    import matplotlib.image as mpimg

    image = mpimg.imread(png_file)[..., :3]
    canvas = image[20:-70, PANEL_WIDTH + 10:]
    background = np.median(canvas.reshape(-1, 3), axis=0)
    differs = np.abs(canvas - background).max(axis=2) > 0.06
    quantised = (canvas * 31).astype(np.int32)
    colours = np.unique(quantised[..., 0] * 1024 + quantised[..., 1] * 32 + quantised[..., 2]).size
    return {"drawn_fraction": float(differs.mean()), "std": float(canvas.std()), "colours": int(colours),
            "background": [round(float(c), 3) for c in background]}


def check(page, screenshot, expect, timeout, executable, fragment="", expect_status=None):
    profile = tempfile.mkdtemp(prefix="view_check_")
    browser = Browser(executable, profile)
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime.enable", "Page.enable", "Log.enable"):
            browser.send(domain, session=session)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False}, session=session)
        url = "file://" + os.path.abspath(page) + ("#" + fragment if fragment else "")
        browser.send("Page.navigate", {"url": url}, session=session)
        deadline = time.monotonic() + timeout
        state = "loading"
        while time.monotonic() < deadline:
            value = browser.send("Runtime.evaluate", {"expression": "window.mgsView ? window.mgsView.state : 'loading'",
                                                      "returnByValue": True}, session=session)
            state = value.get("result", {}).get("value", "loading")
            if state != "loading":
                break
            time.sleep(0.25)
        time.sleep(0.5)  # a last frame, and any late error
        view = browser.send("Runtime.evaluate", {"expression": "JSON.stringify(window.mgsView || null)",
                                                 "returnByValue": True}, session=session)
        view = json.loads(view.get("result", {}).get("value") or "null") or {}
        status = browser.send("Runtime.evaluate", {"expression": "(document.getElementById('status') || {}).textContent",
                                                   "returnByValue": True}, session=session)
        status = status.get("result", {}).get("value") or ""
        shot = browser.send("Page.captureScreenshot", {"format": "png"}, session=session, timeout=60.0)
        with open(screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        errors = errors_in(browser.events)
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)

    stats = pixel_statistics(screenshot)
    report = {"page": page, "state": state, "expected": expect, "status": status, "page_errors": view.get("errors", []),
              "javascript_errors": errors, "stats": view.get("stats", {}), "pixels": stats}
    problems = []
    if state != expect:
        problems.append(f"the page ended '{state}', expected '{expect}'")
    if expect == "ready":
        if errors or view.get("errors"):
            problems.append("JavaScript errors were raised")
        # A blank canvas is one colour: the scene must cover part of it in several colours.
        if stats["drawn_fraction"] < 0.03 or stats["colours"] < 24 or stats["std"] < 0.02:
            problems.append("the canvas looks blank")
    else:
        # A failed page must say why in words, not stay blank.
        if not view.get("errors"):
            problems.append("the failed page shows no message")
    if expect_status and not re.search(expect_status, status):
        problems.append(f"the status line says '{status}', expected '{expect_status}'")
    report["problems"] = problems
    print(json.dumps(report, indent=1))
    return 0 if not problems else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("page")
    parser.add_argument("--screenshot", required=True)
    parser.add_argument("--expect", choices=("ready", "failed"), default="ready")
    parser.add_argument("--timeout", type=float, default=90.0)
    parser.add_argument("--browser", default=os.environ.get("OMPL_MGS_BROWSER", ""))
    parser.add_argument("--fragment", default="", help="the page's #options (docs/viewer.md)")
    parser.add_argument("--expect-status", default=None, help="a regular expression the status line must match")
    args = parser.parse_args()
    # --browser none (or OMPL_MGS_BROWSER=none) skips as if none were installed.
    executable = None if args.browser == "none" else args.browser or next(
        (shutil.which(b) for b in BROWSERS if shutil.which(b)), None)
    if not executable:
        print("SKIP: no headless browser installed (Debian: apt-get install chromium; scripts/setup.sh does it)")
        return SKIP
    return check(args.page, args.screenshot, args.expect, args.timeout, executable, args.fragment, args.expect_status)


if __name__ == "__main__":
    sys.exit(main())
