"""The report as a person sees it: rendered by headless Chromium (issue 17).

The page that ``flightdyn report`` writes is opened in Chromium (Debian's ``chromium``,
installed in CI by .ci/run) and driven over the Chrome DevTools Protocol through
``--remote-debugging-pipe`` (the JSON messages on file descriptors 3 and 4, NUL-separated),
with the standard library only. That way one browser run gives everything at once and
each check is an event, not a guess from a log file: every request the page makes
(``Network.requestWillBeSent``), every error the browser reports (``Log.entryAdded`` at
level error -- a Content-Security-Policy violation is one --, ``Runtime.exceptionThrown``,
``console.error``), the page text (``Runtime.evaluate`` of ``document.body.innerText``), a
screenshot (``Page.captureScreenshot``) and the PDF of the browser's print
(``Page.printToPDF``, what "Save as PDF" gives). The alternative, ``--dump-dom``,
``--screenshot``, ``--print-to-pdf`` and ``--log-net-log`` on four separate runs, would
leave the requests to be read out of a net-log file whose entries also hold the browser's
own background traffic. Two probe pages (one fetching from 127.0.0.1, one throwing) check
that the recorder does see a request and an error, so an empty list means something.

Without chromium on PATH the module is skipped, except in CI (``CI`` set), where that is
a failure.
"""

from __future__ import annotations

import base64
import fcntl
import io
import json
import os
import queue
import re
import shutil
import subprocess
import threading
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from flightdyn.cli import cli
from flightdyn.display import number
from flightdyn.linear.modes import eigen_analysis
from flightdyn.targets import load_target

TARGET = "b747-fc5"
TIMEOUT = 90.0  # [s] for one protocol answer or event, on a loaded machine


def _chromium() -> str:
    found = shutil.which("chromium") or ("/usr/bin/chromium"
                                         if Path("/usr/bin/chromium").is_file() else None)
    if found:
        return found
    if os.environ.get("CI", "").lower() not in ("", "0", "false"):
        pytest.fail("chromium is not on PATH, but CI is set: the report's browser test must "
                    "run in CI (.ci/run installs the Debian package 'chromium')")
    pytest.skip("chromium is not on PATH: the report's browser test needs it (Debian "
                "package 'chromium'; CI installs it)")


class Browser:
    """Headless Chromium driven over the DevTools protocol on a pipe (fd 3 in, fd 4 out)."""

    def __init__(self, exe: str, profile: Path):
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()
        # copies above 10 so that placing them on 3 and 4 in the child cannot clobber them
        cin = fcntl.fcntl(to_child_r, fcntl.F_DUPFD, 10)
        cout = fcntl.fcntl(from_child_w, fcntl.F_DUPFD, 10)

        def place():  # in the child, before exec
            os.dup2(cin, 3)
            os.dup2(cout, 4)

        args = [exe, "--headless", "--remote-debugging-pipe", f"--user-data-dir={profile}",
                "--disable-gpu", "--no-first-run", "--no-default-browser-check",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--disable-extensions", "--disable-dev-shm-usage",
                "--hide-scrollbars", "--mute-audio", "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # Chromium refuses to run as root with it
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                     preexec_fn=place, pass_fds=(3, 4))
        for fd in (to_child_r, from_child_w, cin, cout):
            os.close(fd)
        self._id = 0
        self._answers: dict[int, dict] = {}
        self.events: "queue.Queue[dict]" = queue.Queue()
        self._lock = threading.Condition()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()
        self._stderr: list[bytes] = []
        threading.Thread(target=lambda: self._stderr.extend(self.proc.stderr), daemon=True
                         ).start()

    def _read(self) -> None:
        buf = b""
        with os.fdopen(self._from_child, "rb", buffering=0) as fh:
            while True:
                chunk = fh.read(1 << 16)
                if not chunk:
                    break
                buf += chunk
                *messages, buf = buf.split(b"\0")
                for raw in messages:
                    msg = json.loads(raw)
                    if "id" in msg:
                        with self._lock:
                            self._answers[msg["id"]] = msg
                            self._lock.notify_all()
                    else:
                        self.events.put(msg)

    def send(self, method: str, params: dict | None = None, session: str | None = None
             ) -> dict:
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._to_child, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + TIMEOUT
        with self._lock:
            while self._id not in self._answers:
                left = deadline - time.monotonic()
                if left <= 0 or self.proc.poll() is not None:
                    raise AssertionError(f"no answer to {method} from chromium: "
                                         + b"".join(self._stderr[-20:]).decode(errors="replace"))
                self._lock.wait(min(left, 1.0))
            answer = self._answers.pop(self._id)
        assert "error" not in answer, f"{method}: {answer['error']}"
        return answer["result"]

    def close(self) -> None:
        try:
            os.write(self._to_child, json.dumps({"id": 0, "method": "Browser.close"}).encode()
                     + b"\0")
            os.close(self._to_child)
        except OSError:
            pass
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=20)


class Page:
    """One tab, recording its requests and errors."""

    def __init__(self, browser: Browser):
        self.b = browser
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = browser.send("Target.attachToTarget",
                                    {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Network", "Log", "Runtime"):
            self.send(f"{domain}.enable")
        self.requests: list[str] = []
        self.errors: list[str] = []

    def send(self, method: str, params: dict | None = None) -> dict:
        return self.b.send(method, params, self.session)

    def _record(self, ev: dict) -> None:
        if ev.get("sessionId") != self.session:
            return
        method, p = ev["method"], ev.get("params", {})
        if method == "Network.requestWillBeSent":
            self.requests.append(p["request"]["url"])
        elif method == "Log.entryAdded" and p["entry"]["level"] == "error":
            self.errors.append(f"{p['entry'].get('source')}: {p['entry']['text']}")
        elif method == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            self.errors.append(f"exception: {d.get('text', '')} "
                               + str(d.get("exception", {}).get("description", "")))
        elif method == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
            self.errors.append("console: " + " ".join(str(a.get("value", a.get("description")))
                                                      for a in p["args"]))

    def drain(self, until: str | None = None) -> None:
        """Record the events received; with ``until``, wait for that event of this tab."""
        deadline = time.monotonic() + TIMEOUT
        while True:
            try:
                ev = self.b.events.get(timeout=0.2 if until is None else 1.0)
            except queue.Empty:
                if until is None:
                    return
                assert time.monotonic() < deadline, f"no {until} from chromium"
                continue
            self._record(ev)
            if until and ev["method"] == until and ev.get("sessionId") == self.session:
                return

    def load(self, url: str) -> None:
        self.send("Page.navigate", {"url": url})
        self.drain(until="Page.loadEventFired")
        time.sleep(0.5)  # late events (a failed request's log entry) arrive after load
        self.drain()

    def text(self) -> str:
        return self.send("Runtime.evaluate", {"expression": "document.body.innerText",
                                              "returnByValue": True})["result"]["value"]


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    """The report of TARGET rendered: (page text, requests, errors, screenshot PNG, PDF,
    the probes' requests and errors, the file's URL)."""
    exe = _chromium()
    tmp = tmp_path_factory.mktemp("browser")
    out = tmp / "report.html"
    r = CliRunner().invoke(cli, ["report", TARGET, "--class", "III", "--category", "B",
                                 "-o", str(out)], catch_exceptions=False)
    assert r.exit_code == 0, r.output
    browser = Browser(exe, tmp / "profile")
    try:
        page = Page(browser)
        page.send("Emulation.setDeviceMetricsOverride",
                  {"width": 1200, "height": 1600, "deviceScaleFactor": 1, "mobile": False})
        url = out.resolve().as_uri()
        page.load(url)
        doc = {"url": url, "text": page.text()}
        doc["png"] = base64.b64decode(page.send("Page.captureScreenshot",
                                                {"format": "png"})["data"])
        doc["pdf"] = base64.b64decode(page.send("Page.printToPDF",
                                                {"printBackground": True})["data"])
        page.drain()
        doc["requests"], doc["errors"] = list(page.requests), list(page.errors)
        probe = Page(browser)
        probe.load("data:text/html,<p>probe</p><img src='http://127.0.0.1:65534/probe.png'>"
                   "<script>throw new Error('probe error')</script>")
        doc["probe_requests"], doc["probe_errors"] = probe.requests, probe.errors
    finally:
        browser.close()
    return doc


def test_the_recorder_sees_requests_and_errors(rendered):
    assert "http://127.0.0.1:65534/probe.png" in rendered["probe_requests"]
    assert any("probe error" in e for e in rendered["probe_errors"]), rendered["probe_errors"]


def test_no_request_but_the_page_itself_and_no_error(rendered):
    others = [u for u in rendered["requests"] if u != rendered["url"]]
    assert others == [], f"the page made requests: {others}"
    assert rendered["url"] in rendered["requests"]  # the page's own load was recorded
    assert rendered["errors"] == [], rendered["errors"]


def test_the_key_numbers_are_in_the_page_text(rendered):
    text = rendered["text"]
    models = load_target(TARGET).models
    lon = eigen_analysis(models["longitudinal"])
    lat = eigen_analysis(models["lateral"])
    for mode in (lon.short_period, lon.phugoid, lat.dutch_roll):
        assert number(mode.natural_frequency) in text, mode
        assert number(mode.damping_ratio) in text, mode
    assert number(lat.roll.time_constant) in text
    assert "Handling qualities" in text and "Step responses" in text


def test_the_screenshot_is_not_blank(rendered):
    from PIL import Image, ImageStat  # matplotlib's own dependency
    img = Image.open(io.BytesIO(rendered["png"])).convert("L")
    assert img.size == (1200, 1600)
    assert ImageStat.Stat(img).var[0] > 100.0  # a blank page has none
    colours = img.getcolors(256)
    assert colours is not None and len(colours) > 20


def test_the_browser_prints_a_pdf(rendered):
    pdf = rendered["pdf"]
    assert pdf.startswith(b"%PDF-") and pdf.rstrip().endswith(b"%%EOF")
    pages = len(re.findall(rb"/Type\s*/Page\b", pdf))
    assert pages >= 3, f"{pages} pages"  # tables, the s-plane, responses and charts
    assert len(pdf) > 100_000
