#!/usr/bin/python3
"""Opens the report pages of `tiltwing run` and `tiltwing batch` in headless Chromium and checks them.

Usage: check_reports_chromium.py TILTWING_BINARY OUT_DIR [--self-test] [--chromium PATH]

Makes both reports from tests/report/short.yaml, then, over the Chrome DevTools Protocol (the
`websocket` module), loads each page from its file:// URL and fails on any console error, uncaught
exception, error log entry or network request; checks that the run report's video plays (metadata,
play() resolving, currentTime advancing), that every chart has finite points and a non-empty box, that
moving the mouse over each chart changes its readout; and saves a screenshot of each page as PNG.
--self-test also checks broken copies of the run page (a script error, a console error, a corrupt
video, charts without points or without their hover area, a request to the network) and fails unless
each one is caught.

Exit codes: 0 pass, 1 a check failed, 2 OUT_DIR is a folder this script did not make, 77 chromium or
the websocket module is missing (ctest: skipped).
"""
import argparse
import base64
import json
import os
import pathlib
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
SCENARIO = HERE / "short.yaml"
TOTAL_BUDGET_S = 85  # the ctest TIMEOUT is 90 s: finish, pass or fail, before it


class CheckFailed(Exception):
    """A check of a page failed; the message says which and why."""


class Deadline:
    """The whole script's time budget: every wait asks it how long it may take."""

    def __init__(self, seconds):
        self.end = time.monotonic() + seconds

    def left(self, cap):
        """Seconds left, at most `cap`; raises CheckFailed once the budget is spent."""
        rest = self.end - time.monotonic()
        if rest <= 0:
            raise CheckFailed("out of time: the whole check is limited to %d s" % TOTAL_BUDGET_S)
        return min(rest, cap)


def run_tiltwing(binary, args, deadline, log_path):
    """Runs the binary with `args`, its stderr to `log_path`; raises CheckFailed on a non-zero exit."""
    with open(log_path, "wb") as log:
        try:
            p = subprocess.run([binary] + args, stdout=log, stderr=log, timeout=deadline.left(60))
        except subprocess.TimeoutExpired:
            raise CheckFailed("tiltwing %s timed out (log: %s)" % (args[0], log_path))
    if p.returncode != 0:
        raise CheckFailed("tiltwing %s exited %d (log: %s):\n%s" % (args[0], p.returncode, log_path,
                                                                     pathlib.Path(log_path).read_text()[-2000:]))


class Browser:
    """Headless Chromium with a temporary profile, driven over one DevTools websocket."""

    def __init__(self, chromium, deadline, workdir):
        import websocket  # python3-websocket; imported here so a missing module is a skip, not a crash
        self.deadline = deadline
        self.profile = tempfile.mkdtemp(prefix="chromium-profile-", dir=workdir)
        self.log = open(os.path.join(workdir, "chromium.log"), "wb")
        self.proc = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-port=0",
             "--user-data-dir=" + self.profile, "--no-first-run", "--no-default-browser-check",
             "--window-size=1280,1600", "--autoplay-policy=no-user-gesture-required", "about:blank"],
            stdout=self.log, stderr=self.log, start_new_session=True)
        self.ws = None
        try:
            # Chromium writes the port it chose and the browser target's path into the profile
            port_file = os.path.join(self.profile, "DevToolsActivePort")
            give_up = time.monotonic() + deadline.left(20)
            while not os.path.exists(port_file) or len(open(port_file).read().split()) < 2:
                if self.proc.poll() is not None:
                    raise CheckFailed("chromium exited %d at start (log: %s)" % (self.proc.returncode, self.log.name))
                if time.monotonic() > give_up:
                    raise CheckFailed("chromium did not open its DevTools port within 20 s")
                time.sleep(0.05)
            port, path = open(port_file).read().split()[:2]
            self.ws = websocket.create_connection("ws://127.0.0.1:%s%s" % (port, path), timeout=deadline.left(10))
        except BaseException:
            self.close()
            raise
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None, timeout=10):
        """Sends one command and returns its result; events that arrive meanwhile are kept."""
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        self.ws.send(json.dumps(msg))
        end = time.monotonic() + timeout  # events arriving meanwhile do not extend the wait
        while True:
            rest = end - time.monotonic()
            try:
                if rest <= 0:
                    raise TimeoutError("timed out")
                self.ws.settimeout(self.deadline.left(rest))
                reply = json.loads(self.ws.recv())
            except CheckFailed:
                raise
            except Exception as e:  # websocket's timeout and closed-connection errors
                raise CheckFailed("no answer to %s within %g s (%s: %s)" % (method, timeout, type(e).__name__, e))
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise CheckFailed("%s failed: %s" % (method, reply["error"]))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_event(self, method, session, timeout):
        """Waits for the event `method` of `session`; returns it (or raises CheckFailed after `timeout`)."""
        end = time.monotonic() + timeout
        while True:
            for e in self.events:
                if e.get("method") == method and e.get("sessionId") == session:
                    return e
            rest = end - time.monotonic()
            if rest <= 0:
                raise CheckFailed("no %s within %g s" % (method, timeout))
            self.ws.settimeout(self.deadline.left(rest))
            try:
                reply = json.loads(self.ws.recv())
            except Exception:
                continue
            if "method" in reply:
                self.events.append(reply)

    def pump(self, seconds):
        """Collects events for `seconds`."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.ws.settimeout(self.deadline.left(max(0.01, end - time.monotonic())))
            try:
                reply = json.loads(self.ws.recv())
            except Exception:
                continue
            if "method" in reply:
                self.events.append(reply)

    def close(self):
        """Closes the connection and kills Chromium's process group; removes the profile."""
        try:
            if self.ws:
                self.ws.close()
        except Exception:
            pass
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
                self.proc.wait(timeout=5)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                self.proc.wait(timeout=5)
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


def problems_of(events, session):
    """The page's console errors, uncaught exceptions, error log entries and foreign requests, as text."""
    out = []
    for e in events:
        if e.get("sessionId") != session:
            continue
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            out.append("uncaught exception: %s (line %s)" % (d.get("exception", {}).get("description") or d.get("text"),
                                                          d.get("lineNumber")))
        elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            args = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            out.append("console.%s: %s" % (p.get("type"), args))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            en = p["entry"]
            out.append("log error (%s): %s %s" % (en.get("source"), en.get("text"), en.get("url", "")))
        elif m == "Network.requestWillBeSent":
            url = p.get("request", {}).get("url", "")
            # the page itself and its inline data: URLs (the video); anything else is fetched from outside
            if not (url.startswith("file://") or url.startswith("data:")):
                out.append("request to %s: the page is meant to be self-contained" % url)
    return out


def evaluate(browser, session, expression, timeout=10):
    """The value of a JS expression (awaited if it is a promise); a JS exception is a CheckFailed."""
    r = browser.send("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True,
                                          "timeout": int(timeout * 1000)}, session, timeout=timeout + 2)
    if "exceptionDetails" in r:
        d = r["exceptionDetails"]
        raise CheckFailed("evaluating the check threw: %s" % (d.get("exception", {}).get("description") or d.get("text")))
    return r.get("result", {}).get("value")


# every chart: its polylines' points, finite, and the box they span on screen
CHARTS_JS = r"""
(function () {
  var out = [];
  document.querySelectorAll('figure.chart').forEach(function (fig) {
    var lines = fig.querySelectorAll('svg.plot polyline');
    var n = 0, finite = true, x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    lines.forEach(function (l) {
      for (var i = 0; i < l.points.numberOfItems; ++i) {
        var p = l.points.getItem(i);
        if (!isFinite(p.x) || !isFinite(p.y)) finite = false;
        ++n;
      }
      if (l.points.numberOfItems) {
        var r = l.getBoundingClientRect();
        x0 = Math.min(x0, r.left); x1 = Math.max(x1, r.right); y0 = Math.min(y0, r.top); y1 = Math.max(y1, r.bottom);
      }
    });
    var plot = fig.querySelector('svg.plot').getBoundingClientRect();
    out.push({id: fig.id, lines: lines.length, points: n, finite: finite,
              width: n ? x1 - x0 : 0, height: n ? y1 - y0 : 0, plot_w: plot.width, plot_h: plot.height});
  });
  return {ready: document.body.getAttribute('data-charts-ready'), charts: out};
})()
"""

VIDEO_JS = r"""
(async function () {
  var v = document.querySelector('video');
  if (!v) return {error: 'no <video> element'};
  function wait(ms) { return new Promise(function (r) { setTimeout(r, ms); }); }
  for (var i = 0; i < 100 && v.readyState < 1 && !v.error; ++i) await wait(50);
  var r = {readyState: v.readyState, duration: v.duration, error: v.error ? v.error.code + ' ' + v.error.message : null};
  if (r.readyState < 1 || r.error) return r;
  v.muted = true;
  try { await v.play(); r.played = true; } catch (e) { r.played = false; r.playError = String(e); return r; }
  var t0 = v.currentTime, w0 = performance.now();
  await wait(1200);
  r.advanced = v.currentTime - t0; r.wall = (performance.now() - w0) / 1000;
  r.width = v.videoWidth; r.height = v.videoHeight; r.readyStateAfter = v.readyState;
  r.decoded = v.getVideoPlaybackQuality ? v.getVideoPlaybackQuality().totalVideoFrames : null;
  v.pause();
  return r;
})()
"""


def readout_after_move(browser, session, chart_id, fraction):
    """Moves the mouse (real input events) to `fraction` across the chart's plot; returns its readout text."""
    box = evaluate(browser, session, """(function () {
      var f = document.getElementById(%s); f.scrollIntoView({block: 'center'});
      var r = f.querySelector('svg.plot').getBoundingClientRect();
      return {x: r.left, y: r.top, w: r.width, h: r.height};
    })()""" % json.dumps(chart_id))
    x, y = box["x"] + fraction * box["w"], box["y"] + 0.5 * box["h"]
    browser.send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y}, session)
    return evaluate(browser, session, "document.getElementById(%s).querySelector('div.readout').textContent"
                    % json.dumps(chart_id))


def check_page(browser, html_path, charts_expected, video, screenshot):
    """Loads `html_path` in a new tab and checks it; returns the list of failures (empty: the page passed)."""
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    failures = []
    try:
        for domain in ("Runtime", "Log", "Page", "Network"):
            browser.send(domain + ".enable", {}, session)
        browser.send("Page.navigate", {"url": pathlib.Path(html_path).resolve().as_uri()}, session)
        browser.wait_event("Page.loadEventFired", session, timeout=20)
        browser.pump(0.3)  # late errors of the inline script and the video's first load

        c = evaluate(browser, session, CHARTS_JS)
        if c["ready"] != str(len(c["charts"])):
            failures.append("the chart script did not finish (data-charts-ready=%s for %d charts)"
                            % (c["ready"], len(c["charts"])))
        if len(c["charts"]) != charts_expected:
            failures.append("%d charts on the page, expected %d" % (len(c["charts"]), charts_expected))
        for ch in c["charts"]:
            if ch["points"] < 2 or not ch["finite"]:
                failures.append("chart %s: %d points%s" % (ch["id"], ch["points"], "" if ch["finite"] else ", not all finite"))
            elif not (ch["width"] > 0 and ch["height"] > 0 and ch["plot_w"] > 0 and ch["plot_h"] > 0):
                failures.append("chart %s: empty box on screen (lines %gx%g px, plot %gx%g px)"
                                % (ch["id"], ch["width"], ch["height"], ch["plot_w"], ch["plot_h"]))
        # every chart answers the mouse: at a quarter and at three quarters of its width
        for ch in c["charts"]:
            a = readout_after_move(browser, session, ch["id"], 0.25)
            b = readout_after_move(browser, session, ch["id"], 0.75)
            if not re.search(r"\d", a or "") or a == b:
                failures.append("chart %s: hover readout did not follow the mouse (%r, then %r)" % (ch["id"], a, b))
            elif ch is c["charts"][0]:
                print("  hover on %s: %r -> %r" % (ch["id"], a, b))

        if video:
            v = evaluate(browser, session, VIDEO_JS, timeout=15)
            print("  video: %s" % json.dumps(v))
            if v.get("error") or v.get("readyState", 0) < 1:
                failures.append("video: no metadata (readyState %s, error %s)" % (v.get("readyState"), v.get("error")))
            elif not (v.get("duration", 0) > 0):
                failures.append("video: duration %s" % v.get("duration"))
            elif not v.get("played"):
                failures.append("video: play() rejected: %s" % v.get("playError"))
            elif not (v.get("advanced", 0) > 0.25 and v.get("width", 0) > 0 and v.get("decoded") != 0):
                failures.append("video: currentTime advanced %s s in %s s (frame %sx%s, %s frames decoded)"
                                % (v.get("advanced"), v.get("wall"), v.get("width"), v.get("height"),
                                   v.get("decoded")))

        browser.pump(0.2)
        failures += problems_of(browser.events, session)
        if screenshot:
            evaluate(browser, session, "window.scrollTo(0, 0)")
            shot = browser.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True}, session,
                                timeout=20)
            pathlib.Path(screenshot).write_bytes(base64.b64decode(shot["data"]))
            print("  screenshot: %s" % screenshot)
    except CheckFailed as e:
        failures.append(str(e))
    finally:
        try:
            browser.send("Target.closeTarget", {"targetId": target})
        except CheckFailed:
            pass
    return failures


def broken_copies(run_html, out_dir):
    """Writes the self-test's broken copies of the run report; returns (name, path, expected failure) each."""
    html = pathlib.Path(run_html).read_text(encoding="utf-8")
    cases = []

    def write(name, text, expect):
        p = os.path.join(out_dir, name + ".html")
        pathlib.Path(p).write_text(text, encoding="utf-8")
        cases.append((name, p, expect))

    # a typo in the chart script: an uncaught ReferenceError, and the charts never get ready
    if "JSON.parse(" not in html:
        raise CheckFailed("self-test: the run report's script has no JSON.parse( to break")
    write("script_error", html.replace("JSON.parse(", "JSON.prase(", 1), "uncaught exception")
    write("console_error", html.replace("</body>", "<script>console.error('deliberate');</script></body>", 1),
          "console.error")
    # the video's bytes replaced by random ones of the same length: no decoder accepts them
    m = re.search(r'src="data:video/mp4;base64,([^"]*)"', html)
    if not m:
        raise CheckFailed("self-test: the run report has no embedded video to corrupt")
    junk = base64.b64encode(random.Random(1).randbytes(len(m.group(1)) * 3 // 4)).decode()
    write("corrupt_video", html[:m.start(1)] + junk + html[m.end(1):], "video:")
    write("no_points", re.sub(r'(<polyline [^>]*points=")[^"]*"', r'\1"', html), "points")
    # without the transparent hit area the plot takes the mouse only on its thin lines
    write("no_hit_area", re.sub(r'<rect class="hit"[^>]*/>', "", html), "hover readout")
    write("remote_image", html.replace("</body>", '<img src="http://127.0.0.1:9/x.png"></body>', 1), "request to")
    return cases


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("out_dir")
    ap.add_argument("--self-test", action="store_true", help="also check that broken copies of the page fail")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    a = ap.parse_args()
    start = time.monotonic()
    deadline = Deadline(TOTAL_BUDGET_S)
    if not os.access(a.chromium, os.X_OK):
        print("skipped: %s not found (apt-get install chromium)" % a.chromium)
        return 77
    try:
        import websocket  # noqa: F401
    except ImportError:
        print("skipped: the websocket module is missing (apt-get install python3-websocket)")
        return 77
    out = pathlib.Path(a.out_dir)
    marker = out / ".made_by_check_reports_chromium"
    if out.exists() and any(out.iterdir()):
        # an earlier run's folder is cleared; any other folder is left alone
        if not marker.exists():
            print("error: %s exists and was not made by this script; give an empty or new folder" % out)
            return 2
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    marker.touch()
    failures = []
    browser = None
    try:
        # short.yaml's video is 320x180 at 10 fps; figures off: the check is about the page
        run_tiltwing(a.binary, ["run", str(SCENARIO), "--out", str(out / "run"), "--no-figures"], deadline,
                     str(out / "run.log"))
        run_tiltwing(a.binary, ["batch", str(SCENARIO), "--samples", "4", "--seed", "3", "--threads", "2",
                                "--no-figures", "--out", str(out / "batch")], deadline, str(out / "batch.log"))
        print("reports made in %.1f s" % (time.monotonic() - start))
        browser = Browser(a.chromium, deadline, str(out))
        pages = [("run", out / "run" / "report.html", 7, True)]
        batch_page = out / "batch" / "report.html"
        if batch_page.exists():
            # one chart per drawn metric: counted in the file (none is a failure), then each must render
            n = batch_page.read_text(encoding="utf-8").count('<figure class="chart"')
            if n == 0:
                failures.append("batch report: no chart in %s" % batch_page)
            pages.append(("batch", batch_page, n, False))
        else:
            failures.append("tiltwing batch wrote no %s" % batch_page)
        for name, path, charts, video in pages:
            print("%s report: %s" % (name, path))
            f = check_page(browser, path, charts, video, str(out / (name + "_report.png")))
            failures += ["%s report: %s" % (name, x) for x in f]
        if a.self_test:
            selftest = out / "selftest"
            selftest.mkdir()
            for name, path, expect in broken_copies(out / "run" / "report.html", str(selftest)):
                f = check_page(browser, path, 7, True, None)
                caught = [x for x in f if expect in x]
                print("self-test %s: %s" % (name, "caught: " + caught[0] if caught else "NOT CAUGHT"))
                for x in f:
                    print("    " + x)
                if not caught:
                    failures.append("self-test %s: the broken page passed (expected a failure '%s'; got %s)"
                                    % (name, expect, f))
    except CheckFailed as e:
        failures.append(str(e))
    finally:
        if browser:
            browser.close()
    print("%.1f s in all" % (time.monotonic() - start))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
