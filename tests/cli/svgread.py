"""Reads what vsx plot --svg drew, for tests/cli/plot.sh: the plots'
frames, the curves in data units (through the tick labels' places), and
PNG files (what rsvg-convert made of an SVG), without third-party modules.

  svgread.py curve SVG PLOT STROKE XLOG YLOG   "x y" per point of the line
                                               of that colour in plot PLOT
                                               (0: the first frame), the
                                               points inside the area only
  svgread.py pieces SVG PLOT STROKE            "x0 y0 x1 y1" (px) per piece
  svgread.py marks SVG PLOT GLYPH XLOG YLOG    "x y dx dy" per mark GLYPH
                                               (a text drawn at a point)
                                               in plot PLOT: its place and
                                               a cell's size, in data units
  svgread.py stats SVG                         counts of what is drawn
  svgread.py png PNG [X Y]...                  width height, then r g b
                                               at each pixel X Y
"""
import math
import re
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

NS = "{http://www.w3.org/2000/svg}"
CW, CH = 8.0, 16.0


def pieces(el):
    """The pieces of a polyline or path as lists of (x, y)."""
    if el.tag == NS + "polyline":
        pts = [tuple(map(float, p.split(","))) for p in el.get("points").split()]
        return [pts]
    out, cur = [], []
    for cmd, x, y in re.findall(r"([ML])\s*(-?[\d.]+)\s+(-?[\d.]+)", el.get("d")):
        if cmd == "M" and cur:
            out.append(cur)
            cur = []
        cur.append((float(x), float(y)))
    if cur:
        out.append(cur)
    return out


def lines(root):
    return [e for e in root.iter() if e.tag in (NS + "polyline", NS + "path")]


def frames(root):
    """The frames' rectangles (x0, y0, x1, y1), in document order: the thin
    dark paths that start with a closed rectangle."""
    out = []
    for e in lines(root):
        if e.get("stroke") != "#1a1a1a" or e.get("stroke-width") != "1" or e.get("stroke-dasharray"):
            continue
        p = pieces(e)[0]
        if len(p) >= 5 and p[0] == p[4] and p[0][1] == p[1][1] and p[1][0] == p[2][0]:
            out.append((p[0][0], p[0][1], p[2][0], p[2][1]))
    return out


def number(s):
    try:
        return float(s)
    except ValueError:
        return None


def axes(root, rect):
    """Tick labels around a frame: [(px, value)] for x (centred under the
    bottom) and for y (ending left of the frame), in px of the tick."""
    x0, y0, x1, y1 = rect
    xs, ys = [], []
    for t in root.iter(NS + "text"):
        v = number((t.text or "").strip())
        if v is None or t.get("text-anchor") is None:
            continue
        tx, ty = float(t.get("x")), float(t.get("y")) - CH / 4  # the middle of the text
        if t.get("text-anchor") == "end" and tx <= x0 and y0 <= ty <= y1:
            ys.append((ty, v))
        elif t.get("text-anchor") == "middle" and y1 < ty < y1 + 1.5 * CH and x0 - CW <= tx <= x1 + CW:
            xs.append((tx, v))
    return sorted(xs), sorted(ys)


def mapping(pairs, log):
    """px -> value through the two outermost labelled ticks."""
    (p0, v0), (p1, v1) = pairs[0], pairs[-1]
    if log:
        a, b = math.log10(v0), math.log10(v1)
        return lambda p: 10 ** (a + (p - p0) / (p1 - p0) * (b - a))
    return lambda p: v0 + (p - p0) / (p1 - p0) * (v1 - v0)


def plot_lines(root, index, stroke):
    rect = frames(root)[index]
    x0, y0, x1, y1 = rect
    out = []
    for e in lines(root):
        thin = e.get("stroke-width") == "1" and not e.get("stroke-dasharray")
        if e.get("stroke") != stroke or thin:  # a frame
            continue
        pts = [p for pc in pieces(e) for p in pc]
        if pts and all(x0 <= x <= x1 and y0 <= y <= y1 for x, y in pts):
            out.append(e)
    return rect, out


def main():
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "png":
        print(*png(args[0], [(int(args[i]), int(args[i + 1])) for i in range(1, len(args), 2)]))
        return
    root = ET.parse(args[0]).getroot()
    if cmd == "stats":
        strokes = {}
        for e in lines(root):
            if e.get("stroke") != "#ffffff":
                strokes[e.get("stroke")] = strokes.get(e.get("stroke"), 0) + 1
        print("circles", len(list(root.iter(NS + "circle"))))
        print("frames", len(frames(root)))
        for s in sorted(strokes):
            print("lines", s, strokes[s])
        return
    if cmd == "marks":
        marks(root, int(args[1]), args[2], args[3] == "1", args[4] == "1")
        return
    rect, els = plot_lines(root, int(args[1]), args[2])
    if cmd == "pieces":
        for e in els:
            for pc in pieces(e):
                print(pc[0][0], pc[0][1], pc[-1][0], pc[-1][1])
        return
    xs, ys = axes(root, rect)
    fx, fy = mapping(xs, args[3] == "1"), mapping(ys, args[4] == "1")
    # the dots' area: 0.75 cells inside the frame's line across, 0.625 rows
    # down (a braille dot's centre at the area's edge); a point there was
    # clipped to it
    top, bottom = rect[1] + 0.625 * CH, rect[3] - 0.625 * CH
    for e in els:
        for x, y in (p for pc in pieces(e) for p in pc):
            if abs(y - top) > 1e-3 and abs(y - bottom) > 1e-3:
                print("%.10g %.10g" % (fx(x), fy(y)))


def marks(root, index, glyph, xlog, ylog):
    rect = frames(root)[index]
    x0, y0, x1, y1 = rect
    xs, ys = axes(root, rect)
    fx, fy = mapping(xs, xlog), mapping(ys, ylog)
    for t in root.iter(NS + "text"):
        if (t.text or "") != glyph or t.get("text-anchor") != "middle":
            continue
        x, y = float(t.get("x")), float(t.get("y")) - CH / 4
        if x0 <= x <= x1 and y0 <= y <= y1:
            print("%.10g %.10g %.10g %.10g" % (fx(x), fy(y), abs(fx(x + CW) - fx(x)),
                                               abs(fy(y + CH) - fy(y))))


def png(path, where):
    """Width, height and the RGB at each (x, y) of an 8-bit RGB(A) PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w, bpp = 8, b"", 0, 4
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), "not 8-bit RGB or RGBA"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), bpp * w
    rows, prev = [], bytearray(stride)
    for r in range(h):
        f, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    out = [w, h]
    for x, y in where:
        out += list(rows[y][bpp * x:bpp * x + 3])
    return out


if __name__ == "__main__":
    main()
