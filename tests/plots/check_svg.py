#!/usr/bin/env python3
"""Checks that every SVG file given stays inside its own picture.

    check_svg.py FILE_OR_DIR...

Each file must parse as XML with an <svg> root holding viewBox="0 0 W H".
Every drawn element's box must lie inside [0, W] x [0, H]: line, polyline,
polygon, rect, circle, and text. A text's box is estimated from its
characters (WIDTHS: the advance of a wide sans-serif such as DejaVu Sans, in
em, rounded up, so a viewer's usual sans-serif font fits inside the
estimate), its font-size (inherited), its text-anchor (inherited) and a
rotate(ANGLE CX CY) transform. Two texts of one file must not overlap
either (a note written over a legend, a legend over a legend). Exit 1 on the
first file that breaks a rule (all breaks of it listed), 2 on bad usage.
"""
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"
# Advance widths in em of a wide sans-serif (DejaVu Sans is about 0.64 for
# digits and most lower-case letters, 0.7-0.8 for capitals; m, w, M, W
# about 0.9-1.0; i, l, punctuation about 0.3).
NARROW = set("il.,:;'|!()[]ijtf ")
WIDE = set("mwMW%@")
UPPER = set("ABCDEFGHJKLNOPQRSTUVXYZ&")


def text_width(s, size):
    w = 0.0
    for ch in s:
        if ch in NARROW:
            w += 0.36
        elif ch in WIDE:
            w += 1.0
        elif ch in UPPER:
            w += 0.78
        else:
            w += 0.64
    return w * size


# 0.5 px: coordinates are written with two decimals and strokes are 1-1.6 px.
TOL = 0.5


def inherited(elem, parents, name, default):
    e = elem
    while e is not None:
        v = e.get(name)
        if v is not None:
            return v
        e = parents.get(e)
    return default


def numbers(text):
    return [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?", text or "")]


def check(path):
    problems = []
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return ["not well-formed XML: %s" % e]
    if root.tag != NS + "svg":
        return ["root element is %s, not svg" % root.tag]
    vb = numbers(root.get("viewBox"))
    if len(vb) != 4 or vb[0] != 0 or vb[1] != 0:
        return ["viewBox %r is not '0 0 W H'" % root.get("viewBox")]
    W, H = vb[2], vb[3]
    parents = {c: p for p in root.iter() for c in p}
    texts = []

    def inside(what, x0, y0, x1, y1):
        if x0 < -TOL or y0 < -TOL or x1 > W + TOL or y1 > H + TOL:
            problems.append("%s spans x %.1f..%.1f, y %.1f..%.1f outside the %gx%g viewBox" %
                            (what, x0, x1, y0, y1, W, H))

    for e in root.iter():
        tag = e.tag.replace(NS, "")
        if tag == "line":
            xs = [float(e.get("x1")), float(e.get("x2"))]
            ys = [float(e.get("y1")), float(e.get("y2"))]
            inside("line", min(xs), min(ys), max(xs), max(ys))
        elif tag in ("polyline", "polygon"):
            v = numbers(e.get("points"))
            if v:
                inside(tag, min(v[0::2]), min(v[1::2]), max(v[0::2]), max(v[1::2]))
        elif tag == "rect":
            if e.get("width", "").endswith("%"):
                continue
            x, y = float(e.get("x", 0)), float(e.get("y", 0))
            inside("rect", x, y, x + float(e.get("width")), y + float(e.get("height")))
        elif tag == "circle":
            cx, cy, r = float(e.get("cx")), float(e.get("cy")), float(e.get("r"))
            inside("circle", cx - r, cy - r, cx + r, cy + r)
        elif tag == "text":
            s = "".join(e.itertext())
            if not s.strip():
                continue
            size = float(inherited(e, parents, "font-size", "16"))
            anchor = inherited(e, parents, "text-anchor", "start")
            x, y = float(e.get("x", 0)), float(e.get("y", 0))
            w = text_width(s, size)
            x0 = {"start": x, "middle": x - w / 2, "end": x - w}[anchor]
            # Ascent 0.8 em above the baseline, descent 0.25 em below.
            box = [x0, y - 0.8 * size, x0 + w, y + 0.25 * size]
            m = re.match(r"\s*rotate\(\s*(-?[\d.]+)[ ,]+(-?[\d.]+)[ ,]+(-?[\d.]+)\s*\)", e.get("transform", ""))
            if m:
                a, cx, cy = (float(v) for v in m.groups())
                c, sn = math.cos(math.radians(a)), math.sin(math.radians(a))
                corners = [(px, py) for px in (box[0], box[2]) for py in (box[1], box[3])]
                rot = [(cx + c * (px - cx) - sn * (py - cy), cy + sn * (px - cx) + c * (py - cy)) for px, py in corners]
                box = [min(p[0] for p in rot), min(p[1] for p in rot), max(p[0] for p in rot), max(p[1] for p in rot)]
            elif e.get("transform"):
                problems.append("text %r: transform %r not understood" % (s, e.get("transform")))
                continue
            inside("text %r" % s, *box)
            texts.append((s, box))
    # Overlap of two texts' boxes, less 1 px each way (neighbouring lines of
    # a wrapped label touch at the descent/ascent estimate).
    for i in range(len(texts)):
        for j in range(i + 1, len(texts)):
            a, b = texts[i][1], texts[j][1]
            if a[0] + 1 < b[2] and b[0] + 1 < a[2] and a[1] + 1 < b[3] and b[1] + 1 < a[3]:
                problems.append("texts %r and %r overlap" % (texts[i][0], texts[j][0]))
    return problems


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    files = []
    for a in argv[1:]:
        if os.path.isdir(a):
            for d, _, names in os.walk(a):
                files += [os.path.join(d, n) for n in names if n.endswith(".svg")]
        elif os.path.isfile(a):
            files.append(a)
        else:
            print("check_svg: %s: no such file or directory" % a, file=sys.stderr)
            return 2
    if not files:
        print("check_svg: no .svg file in %s" % " ".join(argv[1:]), file=sys.stderr)
        return 1
    bad = 0
    for f in sorted(files):
        p = check(f)
        if p:
            bad += 1
            print("check_svg: %s:" % f, file=sys.stderr)
            for q in p[:20]:
                print("  " + q, file=sys.stderr)
            if len(p) > 20:
                print("  ... and %d more" % (len(p) - 20), file=sys.stderr)
    print("check_svg: %d files, %d inside their viewBox, %d not" % (len(files), len(files) - bad, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
