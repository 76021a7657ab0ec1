#!/usr/bin/env python3
"""check_page_browser.py PAGE.html SHOT.png — a report page as a browser shows it.

Loads PAGE in headless Chromium (Debian `chromium`) and fails unless: no
console error and no uncaught exception; every <img> loaded (naturalWidth > 0);
no request outside the page's folder (the pages must be self-contained, no
network). A full-page screenshot goes to SHOT.

Chromium is driven over its DevTools protocol on a pipe
(--remote-debugging-pipe: JSON messages ended by NUL on fds 3 and 4), so no
client library and no TCP port are needed. The browser is started and stopped
here, also when a check fails.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TIMEOUT_S = 60.0


class Browser:
    """One headless Chromium and one page, over the DevTools pipe."""

    def __init__(self, profile: str):
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if not exe:
            raise RuntimeError("chromium not found (make deps installs Debian's chromium)")
        to_child_r, self._w = os.pipe()
        self._r, from_child_w = os.pipe()
        # The child must see the pipe ends as fds 3 (its input) and 4 (its output),
        # inheritable (Python's pipes are close-on-exec, and dup2 onto itself keeps that).
        def fds():
            a, b = os.dup(to_child_r), os.dup(from_child_w)
            os.dup2(a, 3)
            os.dup2(b, 4)
        self.proc = subprocess.Popen(
            [exe, "--headless", "--remote-debugging-pipe", "--no-sandbox", "--disable-gpu",
             "--no-first-run", "--no-default-browser-check", "--disable-extensions",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--hide-scrollbars", f"--user-data-dir={profile}", "about:blank"],
            preexec_fn=fds, close_fds=False,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self._buf = b""
        self._id = 0
        self.events: list[dict] = []
        self.session = None

    def _read_one(self, deadline: float) -> dict:
        while b"\0" not in self._buf:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from chromium")
            chunk = os.read(self._r, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method: str, **params) -> dict:
        """Sends one command and returns its result; events met meanwhile are kept."""
        self._id += 1
        m = {"id": self._id, "method": method, "params": params}
        if self.session and not method.startswith("Target."):
            m["sessionId"] = self.session
        os.write(self._w, json.dumps(m).encode() + b"\0")
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            r = self._read_one(deadline)
            if r.get("id") == self._id:
                if "error" in r:
                    raise RuntimeError(f"{method}: {r['error']}")
                return r.get("result", {})
            self.events.append(r)

    def wait_event(self, method: str) -> None:
        deadline = time.monotonic() + TIMEOUT_S
        while not any(e.get("method") == method for e in self.events):
            self.events.append(self._read_one(deadline))

    def close(self) -> None:
        try:
            self.call("Browser.close")
        except Exception:  # noqa: BLE001 - the browser is killed below anyway
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def _open_page(b: Browser, url: str) -> None:
    target = b.call("Target.createTarget", url="about:blank")["targetId"]
    b.session = b.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
    for domain in ("Page", "Runtime", "Log", "Network"):
        b.call(f"{domain}.enable")
    b.call("Emulation.setDeviceMetricsOverride", width=1200, height=900, deviceScaleFactor=1, mobile=False)
    b.call("Page.navigate", url=url)
    b.wait_event("Page.loadEventFired")


def _problems(b: Browser, folder: str) -> list[str]:
    """Console errors, exceptions, failed loads and requests outside folder, from the events."""
    out = []
    for e in b.events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console error: " + " ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
        elif m == "Runtime.exceptionThrown":
            out.append("exception: " + p["exceptionDetails"].get("text", ""))
        elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
            out.append("console error: " + p["entry"].get("text", ""))
        elif m == "Network.requestWillBeSent":
            url = p["request"]["url"]
            if not (url.startswith(folder) or url.startswith("data:")):
                out.append("request outside the run folder: " + url)
        elif m == "Network.loadingFailed":
            out.append("load failed: " + p.get("errorText", ""))
    return out


def check(page: Path, shot: Path) -> int:
    page = page.resolve()
    folder = page.parent.as_uri() + "/"
    profile = tempfile.mkdtemp(prefix="ade-sil-chromium-")
    b = None
    try:
        b = Browser(profile)
        _open_page(b, page.as_uri())
        imgs = b.call("Runtime.evaluate", returnByValue=True, expression=(
            "JSON.stringify(Array.from(document.images).map(i => [i.getAttribute('src'), i.naturalWidth]))"))
        images = json.loads(imgs["result"]["value"])
        height = b.call("Runtime.evaluate", returnByValue=True,
                        expression="document.documentElement.scrollHeight")["result"]["value"]
        b.call("Emulation.setDeviceMetricsOverride", width=1200, height=min(int(height), 16000),
               deviceScaleFactor=1, mobile=False)
        png = b.call("Page.captureScreenshot", format="png")["data"]
        shot.write_bytes(base64.b64decode(png))
        problems = _problems(b, folder)
    finally:
        if b:
            b.close()
        shutil.rmtree(profile, ignore_errors=True)
    problems += [f"image not loaded: {src}" for src, w in images if not w > 0]
    requests = sum(1 for e in b.events if e.get("method") == "Network.requestWillBeSent")
    for p in problems:
        print(f"browser: {page.name}: {p}")
    loaded = sum(1 for _src, w in images if w > 0)
    print(f"browser: {page.name}: {loaded}/{len(images)} images loaded, {requests} requests, "
          f"{len(problems)} problems; screenshot {shot}")
    return 1 if problems else 0


def main(argv: list[str]) -> int:
    if len(argv) != 3:
        print("usage: check_page_browser.py PAGE.html SHOT.png", file=sys.stderr)
        return 2
    return check(Path(argv[1]), Path(argv[2]))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
