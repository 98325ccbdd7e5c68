#!/usr/bin/python3
"""The play page in a real browser: headless Chromium driven over the DevTools protocol.

Starts `ltt play` on a free port in manual-step mode with Early Advising (a hint in the very
first state), loads the page, presses arrow keys in the page, steps the game, and checks what
the page drew: the score it shows changed, a hint arrow was drawn, and a screenshot of it has
the maze's blue walls, Ms. Pac-Man's yellow and the hint's green. The screenshot is saved
(docs/human-study.md shows it).

Usage: browser_test.py LTT ACTING_POLICY SCREENSHOT.png
Exit 77 (a skip for ctest) when chromium or python3-websocket is missing.
"""
import base64
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request
import zlib

SKIP = 77


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def http(method, url, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", "application/json")
    with urllib.request.urlopen(req, timeout=10) as res:
        return json.loads(res.read())


def decode_png(data):
    """RGB(A) rows of an 8-bit, non-interlaced PNG (what Chromium writes), as bytes per row."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("screenshot is not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        chunk = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = chunk
        elif kind == b"IDAT":
            idat += chunk
    width = int.from_bytes(header[0:4], "big")
    height = int.from_bytes(header[4:8], "big")
    depth, colour, interlace = header[8], header[9], header[12]
    if depth != 8 or colour not in (2, 6) or interlace != 0:
        fail("screenshot PNG is not 8-bit RGB(A) without interlace")
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        kind = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[x] = (line[x] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def colour_counts(width, height, bpp, rows, targets, tolerance=40):
    counts = {name: 0 for name in targets}
    lit = 0
    for row in rows:
        for x in range(0, width * bpp, bpp):
            r, g, b = row[x], row[x + 1], row[x + 2]
            if r + g + b > 60:
                lit += 1
            for name, (tr, tg, tb) in targets.items():
                if abs(r - tr) + abs(g - tg) + abs(b - tb) <= tolerance:
                    counts[name] += 1
    return counts, lit / float(width * height)


class DevTools:
    def __init__(self, ws_url):
        import websocket  # python3-websocket
        self.ws = websocket.create_connection(ws_url, timeout=20, suppress_origin=True)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self.next_id:
                if "error" in msg:
                    fail(method + ": " + json.dumps(msg["error"]))
                return msg.get("result", {})

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in r:
            fail("page script error in " + expression + ": " + json.dumps(r["exceptionDetails"]))
        return r["result"].get("value")

    def wait_for(self, expression, what, seconds=15):
        deadline = time.time() + seconds
        while time.time() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.05)
        errors = self.evaluate("window.lttPlay ? window.lttPlay.errors : 'no lttPlay'")
        fail("timed out waiting for " + what + " (page errors: " + json.dumps(errors) + ")")

    def key(self, name, code):
        for kind in ("keyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", type=kind, key=name, code=name,
                      windowsVirtualKeyCode=code, nativeVirtualKeyCode=code)


def start_ltt(ltt, policy, paced=False):
    cmd = [ltt, "play", "--port", "0", "--teacher", "early", "--acting-policy", policy,
           "--budget", "50", "--player", "browser"]
    if not paced:
        cmd.append("--manual-step")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if not line.startswith("ltt play: http://"):
        fail("ltt play did not print its URL: " + line + proc.stderr.read())
    return proc, line.split()[-1]


def start_chromium(chromium, profile):
    cmd = [chromium, "--headless", "--disable-gpu", "--no-first-run",
           "--no-default-browser-check", "--remote-debugging-port=0",
           "--user-data-dir=" + profile, "--window-size=600,760", "about:blank"]
    if os.geteuid() == 0:
        cmd.insert(1, "--no-sandbox")  # Chromium refuses to run as root with its sandbox
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 30
    while time.time() < deadline:
        line = proc.stderr.readline()
        if "DevTools listening on" in line:
            port = line.split("ws://")[1].split("/")[0].split(":")[1]
            return proc, int(port)
        if not line and proc.poll() is not None:
            break
    fail("chromium did not start its DevTools endpoint")


def main():
    if len(sys.argv) != 4:
        fail("usage: browser_test.py LTT ACTING_POLICY SCREENSHOT.png")
    ltt, policy, screenshot = sys.argv[1:]
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: chromium is not installed (Debian: apt-get install chromium)")
        return SKIP
    try:
        import websocket  # noqa: F401
    except ImportError:
        print("SKIP: python3-websocket is not installed (Debian: apt-get install python3-websocket)")
        return SKIP

    server, url = start_ltt(ltt, policy)
    profile = tempfile.mkdtemp(prefix="ltt-play-chromium-")
    browser = None
    try:
        browser, devtools_port = start_chromium(chromium, profile)
        targets = json.loads(urllib.request.urlopen(
            "http://127.0.0.1:%d/json/list" % devtools_port, timeout=10).read())
        page = next(t for t in targets if t["type"] == "page")
        dt = DevTools(page["webSocketDebuggerUrl"])
        dt.call("Page.enable")
        dt.call("Page.navigate", url=url)
        dt.wait_for("window.lttPlay && window.lttPlay.ready", "the page to start a game")
        game = dt.evaluate("window.lttPlay.id")
        state_url = url + "api/game/" + game
        if dt.evaluate("window.lttPlay.state.score") != 0:
            fail("a new game does not start at score 0")

        # keys pressed in the page reach the game: the server has the last one
        dt.key("ArrowUp", 38)
        dt.key("ArrowRight", 39)
        dt.wait_for("window.lttPlay.keysSent >= 2", "the page to send the keys")
        if http("GET", state_url + "/state")["key"] != "RIGHT":
            fail("the last arrow key pressed in the page is not the game's key")

        # Early Advising hints in the first state; ten steps right eat pills
        http("POST", state_url + "/step", {"steps": 10})
        dt.wait_for("window.lttPlay.state.step === 10", "the page to show step 10")
        score = dt.evaluate("window.lttPlay.state.score")
        if not score or score <= 0:
            fail("the score the page shows did not change after 10 steps right: %r" % score)
        dt.wait_for("window.lttPlay.hintsDrawn > 0 && window.lttPlay.lastHintDrawn",
                    "a hint arrow to be drawn")
        hint = dt.evaluate("window.lttPlay.state.hint")
        budget = dt.evaluate("window.lttPlay.state.budget")
        if not hint or budget["left"] != 40:
            fail("expected a hint and 40 of 50 hints left after 10 steps, got %r %r" % (hint, budget))

        # a down key then steps: the game goes on from the page's key
        dt.key("ArrowDown", 40)
        dt.wait_for("window.lttPlay.keysSent >= 3", "the page to send ArrowDown")
        http("POST", state_url + "/step", {"steps": 6})
        dt.wait_for("window.lttPlay.state.step === 16", "the page to show step 16")
        time.sleep(0.3)  # one more poll, so the frame on screen is this state's

        shot = base64.b64decode(dt.call("Page.captureScreenshot", format="png")["data"])
        with open(screenshot, "wb") as f:
            f.write(shot)
        width, height, bpp, rows = decode_png(shot)
        counts, lit = colour_counts(width, height, bpp, rows, {
            "wall blue": (0x21, 0x21, 0xde),
            "Ms. Pac-Man yellow": (0xff, 0xff, 0x00),
            "hint green": (0x00, 0xff, 0x66),
            "pill pink": (0xff, 0xb8, 0xae),
        })
        print("screenshot %dx%d, %.1f %% lit, %s" % (width, height, 100 * lit, counts))
        if lit < 0.03:
            fail("the screenshot is (nearly) blank")
        for name, least in (("wall blue", 2000), ("Ms. Pac-Man yellow", 100),
                            ("hint green", 40), ("pill pink", 200)):
            if counts[name] < least:
                fail("the screenshot has %d pixels of %s, expected at least %d"
                     % (counts[name], name, least))

        # the canvas holds the whole maze: its bottom wall (two cells below the last corridor,
        # past the node grid) is drawn in the canvas's last rows, along most of its width
        bottom = dt.evaluate("""(() => {
            const c = document.getElementById("board");
            const rows = 8, d = c.getContext("2d").getImageData(0, c.height - rows, c.width, rows).data;
            let best = 0;
            for (let r = 0; r < rows; ++r) {
              let n = 0;
              for (let x = 0; x < c.width; ++x) {
                const i = 4 * (r * c.width + x);
                if (Math.abs(d[i] - 0x21) + Math.abs(d[i + 1] - 0x21) + Math.abs(d[i + 2] - 0xde) <= 40) ++n;
              }
              best = Math.max(best, n / c.width);
            }
            return best;
        })()""")
        print("bottom wall: %.0f %% of the canvas's width in its last 8 rows" % (100 * bottom))
        if bottom < 0.5:
            fail("the canvas's last 8 rows hold no bottom wall (its widest wall row covers %.0f %% of "
                 "the width): the maze is cut off" % (100 * bottom))

        # at the server's own pace the page follows the game by polling it
        paced, paced_url = start_ltt(ltt, policy, paced=True)
        try:
            dt.call("Page.navigate", url=paced_url)
            dt.wait_for("window.lttPlay && window.lttPlay.ready", "the paced page to start")
            dt.key("ArrowLeft", 37)
            dt.wait_for("window.lttPlay.state.step >= 25 && window.lttPlay.frames >= 10",
                        "the paced game to advance on the page by itself")
            if dt.evaluate("window.lttPlay.state.key") != "LEFT":
                fail("the paced game did not take the key pressed in the page")
        finally:
            paced.send_signal(signal.SIGINT)
            paced.wait(timeout=20)
        print("PASS: page drew the maze, the score and a hint; screenshot " + screenshot)
        return 0
    finally:
        if browser:
            browser.kill()
            browser.wait()
        server.send_signal(signal.SIGINT)
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
