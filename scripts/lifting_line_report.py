#!/usr/bin/env python3
"""Generate reports/lifting-line.md: the lifting line against closed forms and
against the vortex lattice, in and out of ground effect.

Every number is computed by the `vlmfig` binary given (no copied numbers):
    scripts/lifting_line_report.py build/bin/vlmfig > reports/lifting-line.md
Re-run after any change of either engine (the lattice's physics included).
Case files go to a temporary directory that is removed at the end.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

VLMFIG = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vlmfig"


def planform(shape, aspect, taper, sweep_c4=0.0):
    if shape == "elliptic":
        return 'shape = "elliptic"\nspan = %r\nroot_chord = 1\n' % (aspect * math.pi / 4)
    span = aspect * (1 + taper) / 2
    # quarter-chord sweep sweep_c4 (0: a straight unswept quarter-chord line)
    sweep = math.degrees(math.atan(math.tan(math.radians(sweep_c4)) + (1 - taper) / (2 * span)))
    return 'shape = "trapezoid"\nspan = %r\nroot_chord = 1\ntip_chord = %r\nleading_edge_sweep_deg = %r\n' % (
        span, taper, sweep)


def run(tmp, shape, aspect, taper, method, alpha, h=None, sections=80, chordwise=6, sweep=0.0,
        formulation="goates_hunsaker"):
    text = "[planform]\n" + planform(shape, aspect, taper, sweep)
    text += '[model]\nmethod = "%s"\n' % method
    if method == "lifting_line":
        text += 'lifting_line = "%s"\n' % formulation
    if method == "lifting_line":
        text += "[lattice]\nspanwise = %d\n" % sections
    else:
        text += '[lattice]\nchordwise = %d\nspanwise = %d\nspacing = "cosine"\n[wake]\nmodel = "flat"\n' % (
            chordwise, sections)
    text += "[flight]\nalpha_deg = %r\n" % alpha
    if h is not None:
        text += "height_over_span = %r\n" % h
    path = os.path.join(tmp, "case.toml")
    with open(path, "w") as f:
        f.write(text)
    out = subprocess.run([VLMFIG, "run", path, "--quiet"], capture_output=True, text=True)
    if out.returncode:
        raise SystemExit("vlmfig failed: " + out.stderr)
    return json.loads(out.stdout)["points"][0]


def vlm_extrapolated(tmp, shape, aspect, taper, alpha, h=None):
    f = [run(tmp, shape, aspect, taper, "vortex_lattice", alpha, h, n)["CL_potential"] for n in (20, 40, 80)]
    order = math.log2(abs((f[0] - f[1]) / (f[1] - f[2])))
    value = f[2] + (f[2] - f[1]) / (2 ** order - 1)
    return value, abs(f[2] - value)


def trefftz_from_strips(point, area):
    """The lattice's Trefftz-plane induced drag from its strips (right half):
    circulation G = Gamma / (V c_root) (CL_potential = sum 4 G dy / S cos a),
    trailing vortices G_{k-1} - G_k at the strip edges, downwash at the strip
    centres, CDi = sum G w dy / S over the span (flat wake). Also returns
    the lift those strips carry, as a check of the units."""
    half = sorted(point["strips"], key=lambda st: st["y"])
    strips = [(-st["y"], st["width"], st["circulation"]) for st in reversed(half)]
    strips += [(st["y"], st["width"], st["circulation"]) for st in half]
    n = len(strips)
    edges = [y - w / 2 for y, w, _ in strips] + [strips[-1][0] + strips[-1][1] / 2]
    jumps = [(strips[k - 1][2] if k > 0 else 0.0) - (strips[k][2] if k < n else 0.0) for k in range(n + 1)]
    cdi = cl = 0.0
    for y, w, g in strips:
        wt = sum(jk / (2 * math.pi * (yk - y)) for yk, jk in zip(edges, jumps))
        cdi += g * wt * w / area
        cl += 2 * g * w / area
    return cdi, cl


def swept_table(tmp, alpha):
    print("\n## Swept wings: the lifting line against the lattice\n")
    print("Trapezoids with the quarter-chord sweep given (aft positive), alpha = %.1f deg. Lifting line:" % alpha)
    print("the Goates-Hunsaker formulation (default), 80 and 160 sections a half. Lattice: 20 chordwise x 80")
    print("cosine strips, flat wake, `CL_potential`; its Trefftz CDi from its strip circulations (flat wake,")
    print("the same discrete Trefftz sum as the lifting line's). gap = 1 - CL_lattice / CL_lifting_line;")
    print("e = CL^2 / (pi A CDi_trefftz). Phillips-Snyder: the kinked-line formulation, 80 / 160 sections.\n")
    print("| sweep deg | A | taper | CL ll 80 | CL ll 160 / 80 - 1 | CL lattice | gap | A x gap | CDi_T ll | CDi_T lattice | e ll | e lattice | Phillips-Snyder CL 80 / 160 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for sweep in (-30, 0, 20, 30, 45):
        for A in (4, 8, 12):
            for taper in (1.0, 0.4):
                l80 = run(tmp, "trapezoid", A, taper, "lifting_line", alpha, sections=80, sweep=sweep)
                l160 = run(tmp, "trapezoid", A, taper, "lifting_line", alpha, sections=160, sweep=sweep)
                p80 = run(tmp, "trapezoid", A, taper, "lifting_line", alpha, sections=80, sweep=sweep,
                          formulation="phillips_snyder")
                p160 = run(tmp, "trapezoid", A, taper, "lifting_line", alpha, sections=160, sweep=sweep,
                           formulation="phillips_snyder")
                v = run(tmp, "trapezoid", A, taper, "vortex_lattice", alpha, sections=80, chordwise=20, sweep=sweep)
                area = A * ((1 + taper) / 2) ** 2
                cdi_v, cl_strips = trefftz_from_strips(v, area)
                if abs(cl_strips * math.cos(math.radians(alpha)) / v["CL_potential"] - 1) > 0.01:
                    raise SystemExit("lattice strip circulations do not carry its lift: units changed?")
                cl, clv = l80["CL"], v["CL_potential"]
                gap = 1 - clv / cl
                e_l = cl ** 2 / (math.pi * A * l80["CDi_trefftz"])
                e_v = clv ** 2 / (math.pi * A * cdi_v)
                print("| %+d | %d | %.1f | %.5f | %+.1e | %.5f | %+.4f | %+.3f | %.5f | %.5f | %.3f | %.3f | %.4f / %.4f |" % (
                    sweep, A, taper, cl, l160["CL"] / cl - 1, clv, gap, A * gap, l80["CDi_trefftz"], cdi_v, e_l, e_v,
                    p80["CL"], p160["CL"]))
    print("""
What the difference is (docs/lifting-line.md, "Swept wings"):
- **Unswept**, the lifting line lies above the lattice by A x gap ~ 0.43 to 0.5: a section theory puts the
  whole chord's load on one line and misses the chordwise loading of the tip regions (the table above).
- **Aft sweep** widens the gap (A x gap up to ~0.7 at 20-45 deg, A = 12), **forward sweep** narrows it (to
  ~0 at A = 12, -30 deg): each control point sees a blended line that is straight through itself, so
  the root's centre effect (aft sweep: the other half's bound vortex downwashes and unloads the root;
  forward: it upwashes and loads it) is only partly there. That part is what the blending distance
  (MachUpX's default, 1) sets; it is the formulation's, not a discretisation error (converged to 2e-4).
- **Span efficiency**: the lifting line's e lies up to ~11 % below the lattice's on aft-swept untapered
  wings (more load outboard, where the lattice's tip chords unload) and within ~2 % on forward-swept ones.
- **Phillips-Snyder** (the bound vortices on the kinked line, streamwise sections) has no limit: its CL
  moves by several per cent per doubling, both ways; vlmfig warns when it is used on a swept wing.
- tests/lifting_line `LiftingLineSwept.*` asserts the convergence (80 -> 160 sections < 0.3 %), a finite
  root section, and the band -0.1/A < gap < 0.75/A, 0.85 < e_ll / e_lattice < 1.05 (lattice 12 x 40).""")


def tip_table(tmp):
    print("\n## The outermost section at larger alpha (elliptic wing, A = 8)\n")
    print("On the elliptic wing every section's cl should equal CL. Outermost section's cl / CL - 1 against")
    print("the sections a half and alpha (the next section inboard at N = 160 in the last but one column).")
    print("The outermost control point lies ~ (pi / 2N)^2 s from the tip node, where the tip's trailing leg")
    print("starts (the joint is 0.15 of a chord going to 0); at alpha the leg leaves the wing plane along the")
    print("free stream, and its velocity at that control point, which enters the section's |V|^2 and angle,")
    print("grows with N (with the legs laid in the wing plane instead, the deviation stays ~0.3 % at alpha 5")
    print("and no longer grows with N: docs/lifting-line.md). The deviation grows with alpha (about as")
    print("alpha^2) and with N; it stays in the last one or two sections and the wing's CL converges (last")
    print("column).\n")
    print("| alpha deg | N = 20 | N = 40 | N = 80 | N = 160 | next section inboard, N = 160 | CL(160) / CL(80) - 1 |")
    print("|---|---|---|---|---|---|---|")
    for alpha in (0.5, 2.0, 5.0, 10.0):
        row, cls = [], {}
        for n in (20, 40, 80, 160):
            p = run(tmp, "elliptic", 8, 0, "lifting_line", alpha, sections=n)
            cls[n] = p["CL"]
            row.append("%+.2e" % (p["strips"][-1]["cl"] / p["CL"] - 1))
        inner = p["strips"][-2]["cl"] / p["CL"] - 1
        print("| %.1f | %s | %+.2e | %+.1e |" % (alpha, " | ".join(row), inner, cls[160] / cls[80] - 1))


def main():
    alpha = 2.0
    a = math.radians(alpha)
    with tempfile.TemporaryDirectory() as tmp:
        print("# Lifting line: closed forms and the vortex lattice\n")
        print("Generated by `scripts/lifting_line_report.py` (re-run after changing either engine).")
        print("Lifting line: the Goates-Hunsaker formulation (default), 80 sections per half span, Newton solve.")
        print("Vortex lattice: reference variant, flat wake,")
        print("6 chordwise x 20/40/80 cosine strips, Richardson-extrapolated (the strip error is first order).")
        print("alpha = %.1f deg, section lift slope 2 pi. Tapered wings have a straight unswept quarter-chord line.\n" % alpha)

        print("## Elliptic wing against Prandtl\n")
        print("| A | CL / Prandtl - 1 | CDi / (CL^2 / pi A) - 1 | CDi_trefftz / (CL^2 / pi A) - 1 |")
        print("|---|---|---|---|")
        for A in (4, 6, 8, 10, 14):
            p = run(tmp, "elliptic", A, 0, "lifting_line", alpha)
            pr = 2 * math.pi * a / (1 + 2 / A)
            ci = p["CL"] ** 2 / (math.pi * A)
            print("| %d | %+.2e | %+.2e | %+.2e |" % (A, p["CL"] / pr - 1, p["CDi"] / ci - 1, p["CDi_trefftz"] / ci - 1))

        print("\n## Free air: lift slope, lifting line vs lattice\n")
        print("gap = 1 - CL_lattice / CL_lifting_line. Expected: the lattice below the lifting line by a gap that")
        print("closes like C/A (tests/unit/analytic_test.cpp measured A x gap ~ 0.4 for rectangles): the lifting")
        print("line puts the whole chord's load on one line and lacks the chordwise loading of the tip regions.\n")
        print("| A | taper | CL lifting line | CL lattice (extrap.) | lattice e_disc | gap | A x gap |")
        print("|---|---|---|---|---|---|---|")
        for A in (6, 8, 10, 12, 14):
            for taper in (1.0, 0.4):
                ll = run(tmp, "trapezoid", A, taper, "lifting_line", alpha)["CL"]
                vl, err = vlm_extrapolated(tmp, "trapezoid", A, taper, alpha)
                gap = 1 - vl / ll
                print("| %d | %.1f | %.5f | %.5f | %.1e | %.4f | %.3f |" % (A, taper, ll, vl, err, gap, A * gap))

        print("\n## Ground effect: CL_GE / CL_inf at the same alpha, and CDi_GE / CDi_inf (lifting line)\n")
        print("Height h at the root trailing edge for both engines (the same ground plane). The lattice")
        print("collocates at 3/4 chord and so has the 2-D chordwise ground effect (Pistolesi: lift factor")
        print("1 + (c/4h)^2); the lifting line collocates on the bound vortex and has not. Predicted difference")
        print("of the lift ratios: (CL_alpha / 2 pi)(c_mean / 4h)^2 (tests/lifting_line asserts it).\n")
        print("| A | taper | h/b | CL ratio lifting line | CL ratio lattice | difference | (CL_a/2pi)(c/4h)^2 | CDi ratio lifting line |")
        print("|---|---|---|---|---|---|---|---|")
        for A in (6, 10, 14):
            for taper in (1.0, 0.4):
                ll0 = run(tmp, "trapezoid", A, taper, "lifting_line", alpha)
                vl0 = run(tmp, "trapezoid", A, taper, "vortex_lattice", alpha, None, 40)
                for hb in (0.1, 0.25, 0.5, 1.0):
                    ll = run(tmp, "trapezoid", A, taper, "lifting_line", alpha, hb)
                    vl = run(tmp, "trapezoid", A, taper, "vortex_lattice", alpha, hb, 40)
                    cbar = (1 + taper) / 2
                    e = cbar / (4 * hb * A * cbar)
                    pred = ll0["CL"] / (2 * math.pi * a) * e * e
                    rl, rv = ll["CL"] / ll0["CL"], vl["CL_potential"] / vl0["CL_potential"]
                    cdr = (ll["CDi"] / ll["CL"] ** 2) / (ll0["CDi"] / ll0["CL"] ** 2)
                    print("| %d | %.1f | %.2f | %.4f | %.4f | %.4f | %.4f | %.4f |" % (A, taper, hb, rl, rv, rv - rl, pred, cdr))

        print("\n## Wieselsberger's induced-drag ratio (elliptic wing, A = 8, same CL)\n")
        print("CDi_GE / CDi_inf = 1 - (1 - 1.32 h/b) / (1.05 + 7.4 h/b), stated for 0.033 < h/b < 0.25.")
        print("alpha = 0.5 deg so that the lifting line is at h.\n")
        print("| h/b | lifting line | Wieselsberger |")
        print("|---|---|---|")
        f0 = run(tmp, "elliptic", 8, 0, "lifting_line", 0.5)
        for hb in (0.04, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25):
            g = run(tmp, "elliptic", 8, 0, "lifting_line", 0.5, hb)
            r = (g["CDi"] / g["CL"] ** 2) / (f0["CDi"] / f0["CL"] ** 2)
            print("| %.3f | %.4f | %.4f |" % (hb, r, 1 - (1 - 1.32 * hb) / (1.05 + 7.4 * hb)))

        swept_table(tmp, 5.0)
        tip_table(tmp)


if __name__ == "__main__":
    main()
