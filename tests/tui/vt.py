"""A small terminal for the explorer's output: a pty to run it in (spawn,
read_for), and what xterm does with the bytes ncurses sends for
TERM=xterm-256color (Screen), enough to know the screen's text and which
cells a stretch of output wrote. Every code point takes one column (as in
the explorer). Used by tests/tui/idle.py and bench/tui_latency.py; a
sequence Screen does not know raises ValueError, so a check never passes
on output it could not follow."""
import codecs
import fcntl
import os
import pty
import re
import select
import struct
import termios
import time

CSI = re.compile(rb"\x1b\[([0-?]*)([ -/]*)([@-~])")


def spawn(argv, cols, rows, env):
    """argv in a new pty of cols x rows (set before the exec), TERM
    xterm-256color and LANG C.UTF-8 added to env; (pid, fd)"""
    pid, fd = pty.fork()
    if pid == 0:
        fcntl.ioctl(0, termios.TIOCSWINSZ, struct.pack("HHHH", rows, cols, 0, 0))
        env = dict(env, TERM="xterm-256color", LANG="C.UTF-8",
                   PATH=os.environ.get("PATH", "/usr/bin:/bin"))
        os.execve(argv[0], argv, env)
    return pid, fd


def read_for(fd, secs, sink):
    """every read from fd over secs s to sink; False once the program has
    ended (EIO on a pty)"""
    end = time.monotonic() + secs
    while True:
        left = end - time.monotonic()
        if left <= 0:
            return True
        r, _, _ = select.select([fd], [], [], left)
        if r:
            try:
                data = os.read(fd, 65536)
            except OSError:
                data = b""
            if not data:
                return False
            sink(data)


class Screen:
    def __init__(self, rows, cols):
        self.rows, self.cols = rows, cols
        self.cell = [[" "] * cols for _ in range(rows)]
        self.row = self.col = 0
        self.wrap = False          # xterm's pending wrap at the last column
        self.top, self.bottom = 0, rows - 1
        self.saved = (0, 0)
        self.last = " "
        self.touched = set()       # (row, col) written since the last reset
        self.buf = b""
        self.utf8 = codecs.getincrementaldecoder("utf-8")()

    def text(self, r):
        return "".join(self.cell[r])

    def has(self, s):
        return any(s in self.text(r) for r in range(self.rows))

    def _put(self, ch):
        if self.wrap:
            self.col, self.wrap = 0, False
            self._lf()
        self.cell[self.row][self.col] = ch
        self.touched.add((self.row, self.col))
        self.last = ch
        if self.col == self.cols - 1:
            self.wrap = True
        else:
            self.col += 1

    def _blank(self, r, c0, c1):
        for c in range(max(c0, 0), min(c1, self.cols)):
            self.cell[r][c] = " "
            self.touched.add((r, c))

    def _scroll(self, n):
        """up by n lines in the scroll region (down for n < 0)"""
        region = self.cell[self.top:self.bottom + 1]
        for _ in range(abs(n)):
            if n > 0:
                region = region[1:] + [[" "] * self.cols]
            else:
                region = [[" "] * self.cols] + region[:-1]
        self.cell[self.top:self.bottom + 1] = region
        for r in range(self.top, self.bottom + 1):
            self.touched.update((r, c) for c in range(self.cols))

    def _lf(self):
        if self.row == self.bottom:
            self._scroll(1)
        elif self.row < self.rows - 1:
            self.row += 1

    def _move(self, r, c):
        self.row = min(max(r, 0), self.rows - 1)
        self.col = min(max(c, 0), self.cols - 1)
        self.wrap = False

    def _csi(self, params, inter, final):
        if params.startswith(b"?") or params.startswith(b">") or inter:
            return                 # modes, queries: nothing on the screen
        p = [int(x) if x else 0 for x in params.split(b";")] if params else []
        n = max(p[0], 1) if p else 1
        r, c = self.row, self.col
        if final in b"Hf":
            self._move((p[0] if p else 1) - 1, (p[1] if len(p) > 1 and p[1] else 1) - 1)
        elif final == ord("d"):
            self._move(n - 1, c)
        elif final in b"G`":
            self._move(r, n - 1)
        elif final == ord("A"):
            self._move(r - n, c)
        elif final == ord("B"):
            self._move(r + n, c)
        elif final == ord("C"):
            self._move(r, c + n)
        elif final == ord("D"):
            self._move(r, c - n)
        elif final == ord("E"):
            self._move(r + n, 0)
        elif final == ord("F"):
            self._move(r - n, 0)
        elif final == ord("K"):
            k = p[0] if p else 0
            self._blank(r, c if k == 0 else 0, c + 1 if k == 1 else self.cols)
        elif final == ord("J"):
            k = p[0] if p else 0
            for rr in range(self.rows):
                if (k == 0 and rr > r) or (k == 1 and rr < r) or k >= 2:
                    self._blank(rr, 0, self.cols)
            if k == 0:
                self._blank(r, c, self.cols)
            elif k == 1:
                self._blank(r, 0, c + 1)
        elif final == ord("X"):
            self._blank(r, c, c + n)
        elif final == ord("@"):
            line = self.cell[r]
            self.cell[r] = line[:c] + [" "] * n + line[c:self.cols - n]
            self.touched.update((r, cc) for cc in range(c, self.cols))
        elif final == ord("P"):
            line = self.cell[r]
            self.cell[r] = line[:c] + line[c + n:] + [" "] * n
            self.touched.update((r, cc) for cc in range(c, self.cols))
        elif final == ord("b"):
            for _ in range(n):
                self._put(self.last)
        elif final in b"LM":
            if self.top <= r <= self.bottom:
                top, self.top = self.top, r
                self._scroll(-n if final == ord("L") else n)
                self.top = top
        elif final in b"ST":
            self._scroll(n if final == ord("S") else -n)
        elif final == ord("r"):
            self.top = (p[0] if p and p[0] else 1) - 1
            self.bottom = (p[1] if len(p) > 1 and p[1] else self.rows) - 1
            self._move(0, 0)
        elif final not in b"mhltnqc":
            raise ValueError("unknown CSI %r" % (params + inter + bytes([final])))

    def feed(self, data):
        data = self.buf + data
        i = 0
        text = []

        def flush():
            for ch in self.utf8.decode(bytes(text)):
                self._put(ch)
            text.clear()
        while i < len(data):
            b = data[i]
            if b == 0x1b:
                flush()
                if i + 1 >= len(data):
                    break
                nxt = data[i + 1]
                if nxt == ord("["):
                    m = CSI.match(data, i)
                    if not m:
                        if re.match(rb"\x1b\[[0-?]*[ -/]*$", data[i:]):
                            break  # the rest comes in the next read
                        raise ValueError("bad CSI at %r" % data[i:i + 16])
                    self._csi(*m.groups()[:2], m.group(3)[0])
                    i = m.end()
                    continue
                if nxt == ord("]"):  # OSC: up to BEL or ST
                    end = min([j for j in (data.find(b"\x07", i), data.find(b"\x1b\\", i))
                               if j >= 0] or [-1])
                    if end < 0:
                        break
                    i = end + (1 if data[end] == 7 else 2)
                    continue
                if nxt in b"()*+":
                    if i + 2 >= len(data):
                        break
                    i += 3
                    continue
                if nxt == ord("7"):
                    self.saved = (self.row, self.col)
                elif nxt == ord("8"):
                    self._move(*self.saved)
                elif nxt == ord("M"):
                    if self.row == self.top:
                        self._scroll(-1)
                    else:
                        self._move(self.row - 1, self.col)
                elif nxt == ord("D"):
                    self._lf()
                elif nxt not in b"=>":
                    raise ValueError("unknown escape %r" % data[i:i + 2])
                i += 2
                continue
            if b < 0x20 or b == 0x7f:
                flush()
                if b == 0x0d:
                    self._move(self.row, 0)
                elif b == 0x0a:
                    self.wrap = False
                    self._lf()
                elif b == 0x08:
                    self._move(self.row, self.col - 1)
                elif b == 0x09:
                    self._move(self.row, (self.col // 8 + 1) * 8)
                i += 1
                continue
            text.append(b)
            i += 1
        flush()
        self.buf = data[i:]
