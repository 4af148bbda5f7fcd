"""The explorer at 200x60 in a pty, its output followed by tests/tui/vt.py:
nothing is sent while nothing moves (the mode animation paused; the
animation running but the Modes pane not shown), and while the animation
runs every cell written is in a 'swing' row of the Modes pane, the
left one of two panes side by side (README: a blank column between them;
the pane area starts right of the slider panel's divider). No timing is
checked: waits end on what the screen shows, and the quiet spells count
bytes. Prints FAIL lines and 'checks N'; run by tests/tui/idle.sh."""
import os
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vt  # noqa: E402

COLS, ROWS = 200, 60
LIMIT = 120.0  # s a wait may take (a sanitizer build is slow), never a check
checks = 0
fails = 0


def check(ok, what):
    global checks, fails
    checks += 1
    if not ok:
        fails += 1
        print("FAIL: " + what)
    return ok


class Run:
    def __init__(self, vsx, home):
        self.pid, self.fd = vt.spawn([vsx], COLS, ROWS, {"HOME": home, "XDG_CONFIG_HOME": home})
        self.screen = vt.Screen(ROWS, COLS)
        self.sent = 0

    def take(self, data):
        self.sent += len(data)
        self.screen.feed(data)

    def pump(self, secs):
        """reads for secs; False when the explorer has ended"""
        return vt.read_for(self.fd, secs, self.take)

    def wait(self, what, cond):
        end = time.monotonic() + LIMIT
        while not cond(self.screen):
            if time.monotonic() > end or not self.pump(0.05):
                dump = "\n".join("    | " + self.screen.text(r).rstrip() for r in range(ROWS))
                return check(False, "%s: not seen in %.0f s\n%s" % (what, LIMIT, dump))
        return True

    def settled(self, what):
        """nothing computing, then 0.3 s without a byte"""
        if not self.wait(what, lambda s: not s.has("computing")):
            return False
        end = time.monotonic() + LIMIT
        while time.monotonic() < end:
            n = self.sent
            self.pump(0.3)
            if self.sent == n:
                return True
        return check(False, "%s: output never stops" % what)

    def key(self, k):
        os.write(self.fd, k)

    def silent(self, what, secs=1.0):
        """no byte over secs s (a 250 ms wait of the loop passes 4 times)"""
        n = self.sent
        self.pump(secs)
        check(self.sent == n, "%s: %d bytes sent while nothing moves, want 0" %
              (what, self.sent - n))


def main():
    home = tempfile.mkdtemp(prefix="vsx-idle.")
    try:
        run = Run(sys.argv[1], home)
        scr = run.screen
        run.wait("start", lambda s: s.has("mode shapes"))
        run.key(b"2")  # Modes, Power, Map, Laws
        run.wait("pane 2", lambda s: s.has("pane 2: Modes"))
        # the animation runs: no quiet spell to wait for
        run.wait("pane 2: the map and the optima", lambda s: not s.has("computing"))
        # the pane area: right of the divider; two panes and a blank column
        div = next((c for c in range(COLS) if scr.cell[10][c] in "\u2502|"), None)
        if check(div is not None, "no divider of the slider panel in row 10"):
            left_end = div + 1 + (COLS - div - 1 - 1) // 2  # the blank column
            scr.touched.clear()
            run.pump(1.5)
            cells = sorted(scr.touched)
            check(len(cells) > 0, "animation running: nothing sent")
            swing = [r for r in range(ROWS) if "swing" in scr.text(r)]
            check(len(swing) >= 2, "the Modes pane shows %d 'swing' rows, want 2" % len(swing))
            out = [(r, c) for r, c in cells if r not in swing or not div < c < left_end]
            check(not out, "animation: %d cells written outside the Modes pane's swing rows "
                  "(rows %s, columns %d..%d), e.g. %s" %
                  (len(out), swing, div + 1, left_end - 1, out[:8]))
        run.key(b" ")
        run.wait("space", lambda s: s.has("animation paused"))
        run.settled("paused")
        run.silent("animation paused")
        run.key(b"3")  # Power, Map, Laws, Drive
        run.wait("pane 3", lambda s: s.has("pane 3: Power"))
        run.key(b" ")
        run.wait("space again", lambda s: s.has("animation running"))
        run.settled("pane 3")
        run.silent("animation running, the Modes pane not shown")
        run.key(b"q")
        run.pump(2.0)
        _, st = os.waitpid(run.pid, 0)
        check(os.WIFEXITED(st) and os.WEXITSTATUS(st) == 0, "q: exit status %r, want 0" % st)
    finally:
        shutil.rmtree(home, ignore_errors=True)
    print("checks %d" % checks)
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
