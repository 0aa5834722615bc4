#!/usr/bin/python3
"""squirrel-world-browser.py SERVER — the Squirrel World's browser view in a real browser.

Headless Chromium (Debian's chromium, driven over the DevTools protocol on a pipe) loads the
page during a game; the test reads what the page drew (window.sw) and checks the pixels of
screenshots: the squirrels and the acorns are drawn, in their colours, where the game has
them; they move between two screenshots as the squirrels (played by this script over TCP)
move; a second browser watches the same game. Standard library only.
"""
import base64
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import zlib

SERVER = sys.argv[1]
FAILS = 0


def check(name, ok):
    global FAILS
    print(("ok - " if ok else "FAIL - ") + name, flush=True)
    if not ok:
        FAILS += 1
    return ok


def wait_for(what, predicate, seconds=40):
    end = time.time() + seconds
    while time.time() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise SystemExit(f"FAIL - gave up waiting for {what}")


# --- PNG: just enough to read Chromium's screenshots (8-bit RGB or RGBA, not interlaced) ---
def decode_png(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
            assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return lambda x, y: tuple(rows[y][x * bpp:x * bpp + 3])


def rgb(hex_colour):
    return tuple(int(hex_colour[i:i + 2], 16) for i in (1, 3, 5))


def near(a, b, tolerance=40):
    return all(abs(p - q) <= tolerance for p, q in zip(a, b))


# --- Chromium over the DevTools protocol (--remote-debugging-pipe: fd 3 in, fd 4 out) ---
class Browser:
    def __init__(self):
        self.profile = tempfile.mkdtemp(prefix="sw-chromium-")
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        parent_ends = (self.to_browser, self.from_browser)

        def pipes():   # in the child: the protocol's pipes on fds 3 and 4
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)
            for fd in (to_browser_r, from_browser_w) + parent_ends:
                if fd > 4:
                    os.close(fd)

        self.proc = subprocess.Popen(
            ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--remote-debugging-pipe", "--window-size=1100,1000",
             "--force-device-scale-factor=1", f"--user-data-dir={self.profile}"],
            close_fds=False, preexec_fn=pipes,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer, self.next_id = b"", 0

    def call(self, method, params=None, session=None, seconds=20):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        end = time.time() + seconds
        while True:
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self.next_id:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply["result"]
            if time.time() > end:
                raise SystemExit(f"FAIL - no answer from the browser to {method}")
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                raise SystemExit("FAIL - the browser has gone")
            self.buffer += chunk

    def open_page(self, url):
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self.call("Page.enable", session=session)
        self.call("Page.navigate", {"url": url}, session=session)
        return Page(self, session)

    def close(self):
        try:
            self.call("Browser.close", seconds=5)
        except (SystemExit, RuntimeError, OSError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


class Page:
    def __init__(self, browser, session):
        self.browser, self.session = browser, session

    def eval(self, expression):
        r = self.browser.call("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                              session=self.session)
        return r["result"].get("value")

    def screenshot(self):
        data = self.browser.call("Page.captureScreenshot", {"format": "png"}, session=self.session)["data"]
        return decode_png(base64.b64decode(data))


# --- The game, and squirrels played over TCP ----------------------------------------------
class Squirrel:
    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        self.file = self.sock.makefile("rw", newline="\n")
        self.name = self.file.readline().strip()

    def do(self, action):
        self.file.write(action + "\n")
        self.file.flush()
        return self.file.readline().strip()


def main():
    log_path = tempfile.mktemp(prefix="sw-log-")
    out_path = tempfile.mktemp(prefix="sw-out-")
    with open(log_path, "w") as log, open(out_path, "w") as out:
        # Fast answers (speed 20), and energy and time for the game to outlive the test, however
        # slowly it runs (10^7 ticks at speed 20 are 104 minutes).
        server = subprocess.Popen([SERVER, "0", "--seed", "5", "--speed", "20", "--energy", "10000000",
                                   "--time-limit", "10000000", "--view", "web", "--web-port", "0"],
                                  stdout=out, stderr=log)
    browser = None
    try:
        text = lambda: open(log_path).read()
        wait_for("the server to listen", lambda: "listening on" in text())
        game_port = int(re.search(r"listening on [0-9.]+:(\d+)", text()).group(1))
        web_port = int(re.search(r"browser view is at http://[0-9.]+:(\d+)/", text()).group(1))
        url = f"http://127.0.0.1:{web_port}/"

        nutty, skwirl = Squirrel(game_port), Squirrel(game_port)
        check("two clients play Nutty and Skwirl", (nutty.name, skwirl.name) == ("Nutty", "Skwirl"))
        browser = Browser()
        page = browser.open_page(url)
        drawn = wait_for("the page to draw two squirrels",
                         lambda: page.eval("window.sw && sw.drawn.squirrels.length === 2 && sw.drawn"))
        check("the page draws the two squirrels where the game has them",
              sorted((s["name"], s["x"], s["y"]) for s in drawn["squirrels"]) == [("Nutty", 0, 29), ("Skwirl", 49, 0)])
        state = page.eval("sw.state")
        total = sum(n for _, _, n in state["acorns"])
        check(f"the page draws every acorn cell of the world ({len(drawn['acorns'])} cells, {total} acorns)",
              len(drawn["acorns"]) == len(state["acorns"]) and total == 24)
        check("the page has the world's walls (seed 5: 4 segments, in units)", len(state["walls"]) > 40)
        status = page.eval("document.getElementById('status').textContent")
        check(f"the status line says the game is on ({status!r})", "playing" in status and "seed 5" in status)
        rows = page.eval("[...document.querySelectorAll('#squirrels tbody tr')].map(r => r.children[1].textContent)")
        check("the table lists the four squirrels", rows == ["Nutty", "Skwirl", "Edgy", "Wally"])
        origin = page.eval("(() => { const c = document.getElementById('world'), r = c.getBoundingClientRect();"
                           " return [r.left + c.clientLeft, r.top + c.clientTop]; })()")
        ox, oy = round(origin[0]), round(origin[1])

        def pixel(shot, point):
            return shot(ox + point["px"], oy + point["py"])

        shot1 = page.screenshot()
        colours = {s["name"]: rgb(s["color"]) for s in drawn["squirrels"]}
        for s in drawn["squirrels"]:
            check(f"screenshot 1: {s['name']} is drawn in its colour at ({s['x']} {s['y']})",
                  near(pixel(shot1, s), colours[s["name"]]))
        brown = rgb("#8b4513")
        acorns_seen = sum(near(pixel(shot1, a), brown) for a in drawn["acorns"])
        check(f"screenshot 1: the acorns are drawn in brown ({acorns_seen} of {len(drawn['acorns'])})",
              acorns_seen == len(drawn["acorns"]))
        background = shot1(ox + 5 * 20 + 10 + 5, oy + 20 * 20 + 10 + 5)   # inside cell (5,20), off its dot
        check(f"an empty cell is the background colour {background}", near(background, rgb("#e3ecd0"), 12))

        second = browser.open_page(url)   # another viewer of the same game
        old = {s["name"]: s for s in drawn["squirrels"]}
        for _ in range(3):
            check("Nutty steps north", nutty.do("forward") == "ok")
        check("Skwirl turns right (it faced south: now west)", skwirl.do("right") == "ok")
        check("... and steps", skwirl.do("forward") == "ok")
        moved = wait_for("the page to show the squirrels' moves", lambda: page.eval(
            "sw.drawn.squirrels.length === 2 && sw.drawn.squirrels.find(s => s.name === 'Nutty').y === 26 &&"
            " sw.drawn.squirrels.find(s => s.name === 'Skwirl').x === 48 && sw.drawn"))
        shot2 = page.screenshot()
        new = {s["name"]: s for s in moved["squirrels"]}
        check("Nutty is now drawn at (0 26), Skwirl at (48 0)",
              (new["Nutty"]["x"], new["Nutty"]["y"], new["Skwirl"]["x"], new["Skwirl"]["y"]) == (0, 26, 48, 0))
        for name in ("Nutty", "Skwirl"):
            check(f"screenshot 2: {name} is drawn at its new cell", near(pixel(shot2, new[name]), colours[name]))
            check(f"screenshot 2: its old cell no longer shows it", not near(pixel(shot2, old[name]), colours[name]))
            check(f"... which screenshot 1 did", near(pixel(shot1, old[name]), colours[name]))
        watched = wait_for("the second browser to draw", lambda: second.eval(
            "window.sw && sw.frames > 0 && sw.drawn.squirrels.find(s => s.name === 'Nutty').y === 26 && sw.drawn"))
        check("a second browser watches the same game", watched["squirrels"] == moved["squirrels"])
        n1 = page.eval("sw.frames")
        check("the page keeps receiving the state (the clock runs)",
              wait_for("another frame", lambda: page.eval("sw.frames") > n1, 10))

        nutty.do("quit")
        skwirl.do("quit")
        over = wait_for("the page to show the end", lambda: page.eval("sw.state.end === 'empty' && sw.state"))
        check("the page shows that the game is over", over["end"] == "empty")
        server.wait(timeout=10)
        check("the server ends with the game: status 0", server.returncode == 0)
        check("the result line is printed", open(out_path).read().startswith("(squirrel-world (seed 5)"))
        wait_for("the page to notice the server has gone", lambda: page.eval("sw.connected === false"), 10)
        status = page.eval("document.getElementById('status').textContent")
        check(f"the page keeps the last picture and says the server closed ({status!r})",
              "game over" in status and "closed" in status)
    finally:
        if browser:
            browser.close()
        if server.poll() is None:
            server.kill()
        for p in (log_path, out_path):
            if os.path.exists(p):
                os.remove(p)
    print("all passed" if FAILS == 0 else f"{FAILS} failed")
    sys.exit(1 if FAILS else 0)


if __name__ == "__main__":
    main()
