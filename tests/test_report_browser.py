"""The paper report read in a real browser: every image decodes, every local link resolves.

``report.html`` of the session's paper run (the ``paper_run`` fixture) is
loaded from disk in headless Chromium, driven through the Chrome DevTools
protocol over a pipe (``--remote-debugging-pipe``: no extra package, no
network port). In the loaded page every ``<img>`` must be complete with a
natural width above zero and ``img.decode()`` must succeed; every
``<a href>`` that the browser resolves to a ``file:`` URL must name an
existing file inside the report folder (a ``#fragment`` an element id of its
page). External links (``http:``, ``https:``, ``mailto:`` ...) are not
followed. A corrupted copy of the page (two broken base64 images, a dangling
link and a link out of the folder) shows that the check fails when it should.

Chromium is Debian's ``chromium`` package (``/usr/bin/chromium``), which
``.ci/run`` installs when it is missing and apt-get is available; the tests
skip only where no Chromium is installed.
"""

from __future__ import annotations

import base64
import fcntl
import html
import json
import os
import re
import select
import shutil
import signal
import tempfile
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit
from urllib.request import url2pathname

import pytest

#: Longest a start, a page load or a script may take [s] (loaded CI machines are slow).
TIMEOUT_S = 120

#: Flags for a headless Chromium on a machine with a closed network, run as root.
CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync",
                  "--disable-dev-shm-usage", "--remote-debugging-pipe")


def find_chromium() -> str | None:
    """Path of a Chromium (or Chrome) binary, or None."""
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        path = shutil.which(name)
        if path:
            return path
    return "/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None


class BrowserError(RuntimeError):
    """Chromium failed to start, answer or load a page."""


class Chromium:
    """A headless Chromium driven through the DevTools protocol over its pipe (fds 3 and 4).

    Messages are JSON objects separated by NUL bytes; commands to a page are
    sent with the ``sessionId`` of a flattened target session.
    """

    def __init__(self, binary: str):
        self._profile = tempfile.mkdtemp(prefix="motocontrol-chromium-")
        self._log_path = Path(self._profile) / "chromium.log"
        self._buffer = b""
        self._next_id = 0
        self._events: list[dict] = []
        # Every fd used below is >= 10, so the dup2 actions cannot clobber each other.
        high = lambda fd: fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10)  # noqa: E731
        to_r, to_w = os.pipe()
        from_r, from_w = os.pipe()
        log = os.open(self._log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        null = os.open(os.devnull, os.O_RDONLY)
        fds = [high(fd) for fd in (to_r, to_w, from_r, from_w, log, null)]
        for fd in (to_r, to_w, from_r, from_w, log, null):
            os.close(fd)
        to_r, self._to_w, self._from_r, from_w, log, null = fds
        argv = [binary, *CHROMIUM_FLAGS, f"--user-data-dir={self._profile}", "about:blank"]
        try:
            self.pid = os.posix_spawn(binary, argv, os.environ, setsid=True, file_actions=[
                (os.POSIX_SPAWN_DUP2, null, 0), (os.POSIX_SPAWN_DUP2, log, 1),
                (os.POSIX_SPAWN_DUP2, log, 2), (os.POSIX_SPAWN_DUP2, to_r, 3),
                (os.POSIX_SPAWN_DUP2, from_w, 4)])
        finally:
            for fd in (to_r, from_w, log, null):
                os.close(fd)

    # -------------------------------------------------------------- protocol
    def _log_tail(self) -> str:
        try:
            lines = self._log_path.read_text(errors="replace").strip().splitlines()
        except OSError:
            return ""
        return "\n".join(lines[-15:])

    def _read_message(self, deadline: float) -> dict:
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError(f"no answer from Chromium within {TIMEOUT_S} s\n"
                                   f"{self._log_tail()}")
            ready, _, _ = select.select([self._from_r], [], [], left)
            if ready:
                chunk = os.read(self._from_r, 1 << 20)
                if not chunk:
                    raise BrowserError(f"Chromium closed its pipe (exited?)\n{self._log_tail()}")
                self._buffer += chunk
        raw, _, self._buffer = self._buffer.partition(b"\0")
        return json.loads(raw)

    def send(self, method: str, params: dict | None = None, session: str | None = None) -> dict:
        """Send one command and return its result (events meanwhile are kept)."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        data = json.dumps(message).encode() + b"\0"
        while data:
            data = data[os.write(self._to_w, data):]
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self._events.append(reply)

    def wait_event(self, method: str, session: str) -> dict:
        """Wait for (and consume) the first event ``method`` of ``session``."""
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            for i, event in enumerate(self._events):
                if event.get("method") == method and event.get("sessionId") == session:
                    return self._events.pop(i)
            self._events.append(self._read_message(deadline))

    # ------------------------------------------------------------------ use
    def open(self, url: str) -> str:
        """Open ``url`` in a new page and wait for its load event; the page's session id."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget",
                            {"targetId": target, "flatten": True})["sessionId"]
        self.send("Page.enable", session=session)
        nav = self.send("Page.navigate", {"url": url}, session=session)
        if nav.get("errorText"):
            raise BrowserError(f"loading {url}: {nav['errorText']}")
        self.wait_event("Page.loadEventFired", session)
        return session

    def evaluate(self, session: str, expression: str):
        """Value of a JavaScript expression (awaited if it is a promise) in the page."""
        result = self.send("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                "returnByValue": True}, session=session)
        if "exceptionDetails" in result:
            raise BrowserError(f"script failed: {result['exceptionDetails']}")
        return result["result"]["value"]

    def close(self) -> None:
        """Ask Chromium to quit; kill its process group if it does not."""
        try:
            try:
                self.send("Browser.close")
            except (BrowserError, OSError):
                pass
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:
                if os.waitpid(self.pid, os.WNOHANG)[0]:
                    break
                time.sleep(0.05)
            else:
                os.killpg(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
        finally:
            for fd in (self._to_w, self._from_r):
                try:
                    os.close(fd)
                except OSError:
                    pass
            shutil.rmtree(self._profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


#: What the page reports about itself once loaded: images decoded, links as resolved.
PAGE_STATE_JS = r"""
(async () => {
  const images = [];
  for (const img of Array.from(document.images)) img.loading = "eager";  // lazy ones load too
  for (const img of Array.from(document.images)) {
    let decodeError = null;
    try { await img.decode(); } catch (e) { decodeError = String(e); }
    images.push({alt: img.alt, src: (img.getAttribute("src") || "").slice(0, 40),
                 complete: img.complete, naturalWidth: img.naturalWidth,
                 naturalHeight: img.naturalHeight, decodeError});
  }
  const links = Array.from(document.querySelectorAll("a[href]"),
                           a => ({href: a.getAttribute("href"), url: a.href}));
  const ids = Array.from(document.querySelectorAll("[id], a[name]"), e => e.id || e.name);
  return {url: location.href, readyState: document.readyState, images, links, ids};
})()
"""


class _TagCounter(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images = 0
        self.links = 0

    def handle_starttag(self, tag, attrs):
        self.images += tag == "img"
        self.links += tag == "a" and any(k == "href" for k, _ in attrs)


def page_state(browser: Chromium, page: Path) -> dict:
    """Load ``page`` (a file) in the browser and return what PAGE_STATE_JS reports."""
    session = browser.open(page.resolve().as_uri())
    return browser.evaluate(session, PAGE_STATE_JS)


def page_problems(state: dict, page: Path) -> list[str]:
    """Every broken image and every local link that does not resolve, one line each."""
    page = page.resolve()
    folder = page.parent
    problems = []
    if state["url"] != page.as_uri():
        problems.append(f"the browser shows {state['url']}, not {page.as_uri()}")
    for img in state["images"]:
        if not (img["complete"] and img["naturalWidth"] > 0 and img["naturalHeight"] > 0
                and img["decodeError"] is None):
            problems.append(f"image does not decode: alt={img['alt']!r} src={img['src']!r}... "
                            f"(complete={img['complete']}, naturalWidth={img['naturalWidth']}, "
                            f"decode: {img['decodeError']})")
    ids = set(state["ids"])
    for link in state["links"]:
        url = urlsplit(link["url"])
        if url.scheme != "file":
            continue  # external: not followed
        target = Path(url2pathname(unquote(url.path))).resolve()
        if target != folder and folder not in target.parents:
            problems.append(f"link {link['href']!r} points outside the report folder: {target}")
        elif not target.is_file():
            problems.append(f"link {link['href']!r} is dangling: {target} does not exist")
        elif url.fragment and target == page and unquote(url.fragment) not in ids:
            problems.append(f"link {link['href']!r}: no element with id {url.fragment!r}")
    return problems


@pytest.fixture(scope="module")
def browser():
    binary = find_chromium()
    if binary is None:
        pytest.skip("Chromium is not installed (Debian: apt-get install chromium; .ci/run "
                    "installs it where apt-get is available)")
    with Chromium(binary) as b:
        yield b


def test_report_html_images_decode_and_local_links_resolve(paper_run, browser):
    page = Path(paper_run.out_dir) / "report.html"
    state = page_state(browser, page)
    assert state["readyState"] == "complete"
    # the page the browser shows is the page on disk: all its images and links are there
    counts = _TagCounter()
    counts.feed(page.read_text(encoding="utf-8"))
    assert counts.images >= 6 and len(state["images"]) == counts.images
    assert counts.links > 0 and len(state["links"]) == counts.links
    assert all(img["src"].startswith("data:image/png;base64,") for img in state["images"])
    assert page_problems(state, page) == []
    # every figure and data file of the run is linked from the report
    local = {Path(url2pathname(unquote(urlsplit(link["url"]).path))).resolve()
             for link in state["links"] if link["url"].startswith("file:")}
    for rel in paper_run.files:
        if rel.startswith("data/") or rel.endswith(".svg"):
            assert (Path(paper_run.out_dir) / rel).resolve() in local, rel


def test_a_broken_image_and_a_dangling_link_are_reported(paper_run, browser, tmp_path):
    copy = tmp_path / "report"
    shutil.copytree(paper_run.out_dir, copy)
    page = copy / "report.html"
    text = page.read_text(encoding="utf-8")
    payloads = re.findall(r'src="data:image/png;base64,([^"]+)"', text)
    assert len(payloads) >= 3
    # image 1: not base64 at all; image 2: valid base64, but of bytes that are no PNG
    # (the PNG signature, then text). A PNG cut short after its header is not used:
    # browsers draw such a file partially, with its full size, as they do while loading.
    text = text.replace(payloads[0], "!!not*base64!!", 1)
    garbage = base64.b64encode(b"\x89PNG\r\n\x1a\n" + b"no image data " * 8).decode()
    text = text.replace(payloads[1], garbage, 1)
    # a link to a file that is not there (the others still resolve)
    links = re.findall(r'<a href="(data/[^"]+\.csv)"', text)
    assert links
    text = text.replace(f'<a href="{links[0]}"', '<a href="data/no_such_file.csv"', 1)
    text = text.replace("</body>", '<a href="../outside.html">out</a></body>', 1)
    page.write_text(text, encoding="utf-8")
    (tmp_path / "outside.html").write_text("<p>outside</p>", encoding="utf-8")

    problems = page_problems(page_state(browser, page), page)
    broken = [p for p in problems if p.startswith("image does not decode")]
    assert len(broken) == 2, problems
    alts = [html.unescape(a) for a in re.findall(r'<img\b[^>]*?\balt="([^"]*)"', text)]
    assert f"alt={alts[0]!r}" in broken[0] and f"alt={alts[1]!r}" in broken[1]
    assert "link 'data/no_such_file.csv' is dangling" in "\n".join(problems), problems
    assert "link '../outside.html' points outside the report folder" in "\n".join(problems)
    assert len(problems) == 4, problems  # the intact images and links pass


TINY_STUDY = """
[speeds]
kmh = [60.0, 100.0, 140.0]

[monte_carlo]
samples = 64

[[monte_carlo.nonuniformity]]
kind = "runout"
wheel = "front"
amplitude = { distribution = "uniform", low = 0.0, high = 0.001 }

[sensitivity]
parameters = ["m", "k_f"]

[[sensitivity.nonuniformity]]
kind = "imbalance"
wheel = "front"
amplitude = 0.05

[tolerance]
nonuniformities = ["runout"]

[mounting]
wheel = "front"
imbalance_kg = 0.05
runout_m = 0.0005
n_angles = 16
"""


def test_study_report_html_images_decode_and_local_links_resolve(browser, tmp_path):
    # the design-study summary: every figure decodes, every table and figure is linked
    from motocontrol.report.study import write_study
    from motocontrol.study.plan import parse_plan, run_plan

    report = write_study(run_plan(parse_plan(TINY_STUDY)), tmp_path / "study")
    page = report.out_dir / "report.html"
    state = page_state(browser, page)
    assert state["readyState"] == "complete"
    assert len(state["images"]) == 5 and page_problems(state, page) == []
    local = {Path(url2pathname(unquote(urlsplit(link["url"]).path))).resolve()
             for link in state["links"] if link["url"].startswith("file:")}
    for rel in report.files:
        assert (report.out_dir / rel).resolve() in local, rel
