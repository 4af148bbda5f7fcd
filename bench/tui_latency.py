#!/usr/bin/env python3
"""The explorer's key-to-screen latency and the bytes it sends, in a pty.

usage: bench/tui_latency.py VSX [WxH ...]      (default: 100x30 200x60)

vsx runs in a pseudo-terminal of the given size (set before exec),
TERM=xterm-256color, LANG=C.UTF-8, as a person's terminal would run it;
this script reads every byte it writes.

Method:
- the mode animation is paused (space) for the key measurements, so that
  every byte after a key is that key's doing; the animation is measured
  on its own (the "animating" row);
- a pane: its number key, then wait until 300 ms pass without a byte
  (at 200x60 four panes show at once, the one named first; the Map pane
  computes its map and then its optimum on worker threads, the Laws pane
  its optimal curve: the keys are sent once the screen, followed by
  tests/tui/vt.py, shows no "computing", and they keep the map's plane
  and the optimum's question, so neither is computed again);
- a key: written, then every byte read until 30 ms pass without one,
  and any later burst that starts within 80 ms of the write (a
  worker's result, such as an optimum) belongs to it too; latency is
  from the write to the last byte of the last burst; bytes are all of
  them. The keys: Right Left Right Left on the first slider (k_s),
  j k (the selection), 24 keys a pane (so that p95, the 23rd, is not
  the slowest);
- idle: bytes a second over 0.3 s after each pane's keys (animation
  paused); over 3 s with layout 3 (no Modes pane) after all the panes
  ("still"), and with the Modes pane shown and animating.
Median and p95 (nearest rank) over the keys of a pane; cpu_ms, the
median of the CPU time the explorer's main thread took for a key (its
schedstat), which time spent waiting for a core does not lengthen.
VSX_BENCH_VERBOSE=1 prints every key's time and bytes on stderr.
"""
import os
import select
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "tui"))
import vt  # noqa: E402

QUIET = 0.030
BOUND = 0.080
SETTLE = 0.300
# Right Left Right Left as xterm sends them in keypad mode, then j k
KEYS = ([b"\x1bOC", b"\x1bOD"] * 2 + [b"j", b"k"]) * 4
VERBOSE = os.environ.get("VSX_BENCH_VERBOSE")
NAMES = ["Bode", "Modes", "Power", "Map", "Laws", "Drive", "Time"]


class Term:
    def __init__(self, vsx, cols, rows, args=()):
        self.pid, self.fd = vt.spawn([vsx] + list(args), cols, rows,
                                     {"HOME": os.environ.get("HOME", "/tmp")})
        self.vt = vt.Screen(rows, cols)
        self.unread = []           # for vt, fed only when asked: not during a key

    def read1(self):
        try:
            data = os.read(self.fd, 65536)
        except OSError:  # EIO: the explorer has ended
            return b""
        self.unread.append(data)
        return data

    def has(self, s):
        self.vt.feed(b"".join(self.unread))
        self.unread = []
        return self.vt.has(s)

    def settle(self, limit=20.0):
        """until nothing computes and nothing is sent for SETTLE s"""
        end = time.monotonic() + limit
        while True:
            self.until_quiet(SETTLE, limit)
            if not self.has("computing") or time.monotonic() > end:
                return

    def read_for(self, secs):
        """every byte over secs seconds"""
        got = []
        vt.read_for(self.fd, secs, got.append)
        self.unread += got
        return sum(len(d) for d in got)

    def until_quiet(self, quiet, limit, start=None, bound=0.0):
        """bytes until `quiet` s pass without one (and no burst starts
        before start + bound); the time of the last byte"""
        start = time.monotonic() if start is None else start
        n, last = 0, None
        while True:
            now = time.monotonic()
            since = last if last is not None else start
            end = max(since + quiet, start + bound)
            if now >= end or now - start > limit:
                return n, last
            r, _, _ = select.select([self.fd], [], [], end - now)
            if r:
                data = self.read1()
                if not data:
                    return n, last
                last = time.monotonic()
                n += len(data)

    def cpu(self):
        """ns the explorer's main thread has run (workers not counted)"""
        try:
            with open("/proc/%d/task/%d/schedstat" % (self.pid, self.pid)) as f:
                return int(f.read().split()[0])
        except OSError:
            return 0

    def key(self, k):
        c0 = self.cpu()
        t0 = time.monotonic()
        os.write(self.fd, k)
        n, last = self.until_quiet(QUIET, 5.0, t0, BOUND)
        self.key_cpu = (self.cpu() - c0) / 1e6
        return (last - t0) * 1000 if last is not None else 0.0, n

    def close(self):
        os.write(self.fd, b"q")
        self.until_quiet(0.2, 2.0)
        _, st = os.waitpid(self.pid, 0)
        os.close(self.fd)
        if not os.WIFEXITED(st) or os.WEXITSTATUS(st):
            sys.exit("tui_latency.py: the explorer ended with wait status %d" % st)


def pct(xs, p):
    s = sorted(xs)
    return s[min(len(s) - 1, max(0, int(-(-p * len(s) // 100)) - 1))]


def run(vsx, cols, rows, out):
    t = Term(vsx, cols, rows)
    size = "%dx%d" % (cols, rows)
    t.until_quiet(0.2, 2.0)        # the first screen
    t.key(b" ")                    # pause the animation
    t.key(b"3")                    # a layout without the Modes pane
    t.settle()
    for p in range(7):
        t.key(b"%d" % (p + 1))
        t.settle()
        if not t.has("pane %d: %s" % (p + 1, NAMES[p])):
            sys.exit("tui_latency.py: pane %d is not shown at %s" % (p + 1, size))
        lat, nb, cpu = [], [], []
        for k in KEYS:
            ms, n = t.key(k)
            lat.append(ms)
            nb.append(n)
            cpu.append(t.key_cpu)
            if VERBOSE:
                print("%s pane %d key %r: %.2f ms %d bytes, cpu %.2f ms" %
                      (size, p + 1, k, ms, n, t.key_cpu), file=sys.stderr)
        t.until_quiet(SETTLE, 5.0)
        idle = t.read_for(0.3) / 0.3
        out.append((size, "%d %s" % (p + 1, NAMES[p]), "%.2f" % pct(lat, 50),
                    "%.2f" % pct(lat, 95), "%.2f" % pct(cpu, 50), "%d" % (sum(nb) // len(nb)),
                    "%.0f" % idle))
    t.key(b"3")
    t.settle()
    still = t.read_for(3.0) / 3.0
    out.append((size, "3 still (3 s)", "-", "-", "-", "-", "%.0f" % still))
    t.key(b"2")
    t.settle()
    t.key(b" ")                    # the animation again
    t.read_for(0.3)
    anim = t.read_for(3.0) / 3.0
    out.append((size, "2 Modes animating (3 s)", "-", "-", "-", "-", "%.0f" % anim))
    t.close()


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: tui_latency.py VSX [WxH ...]")
    vsx = sys.argv[1]
    sizes = sys.argv[2:] or ["100x30", "200x60"]
    out = []
    for s in sizes:
        c, r = s.split("x")
        run(vsx, int(c), int(r), out)
    head = ("size", "pane", "median_ms", "p95_ms", "cpu_ms", "bytes/key", "idle_B/s")
    w = [max(len(x[i]) for x in out + [head]) for i in range(len(head))]
    for row in [head] + out:
        print("  " + "  ".join(v.ljust(w[i]) if i < 2 else v.rjust(w[i])
                               for i, v in enumerate(row)))


if __name__ == "__main__":
    main()
