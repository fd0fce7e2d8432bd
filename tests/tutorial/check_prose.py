#!/usr/bin/env python3
"""Checks the numbers docs/tutorial.md quotes against the tutorial's results.

    check_prose.py TUTORIAL.md RESULTS_DIR [--update]

Every number the prose quotes from a run is followed by a marker
    0.021<!--= j('elevon_effectiveness_reference.json', 'dCL_ddelta', alpha=16, h=0.1) -->
whose expression is evaluated on the files in RESULTS_DIR (the fresh outputs
of the tutorial's commands). The quoted number must equal the expression's
value rounded to the quoted number of decimals: |quoted - value| <= half a
unit of the last quoted digit (the quote's own printing precision; 1e-12
added for the binary representation of the decimal). A number followed by
'%' is compared with the expression as written (give percentages as
percentages).

Helpers available to the expressions:
    t(file, column, key, value)  a text table of `vlmfig run/trim --format
                                 table`: the row whose column `key` reads
                                 `value` (number, or 'free'), column `column`
    col(file, column)            every row's value of that column (list)
    j(file, quantity, alpha=, h=, i=0)
                                 a JSON result of `vlmfig run`: the point at
                                 alpha_deg / height_over_span (None: free
                                 air); quantity a top-level point field
                                 (CL, CM, ...) or dCL_ddelta, dCM_ddelta,
                                 dCL_dalpha, dCM_dalpha (flap i)
    jcol(file, quantity, alpha=, i=0)
                                 that quantity over the heights of `alpha`,
                                 as a list of (h, value) sorted by h
    fl(file, quantity, step=None) a JSON result of `vlmfig flapping`: a
                                 top-level field, or that field of time
                                 step `step`
    argmax(pairs), argmin(pairs) the h of the largest / smallest value
and min, max, abs, round.

--update rewrites every marked number in TUTORIAL.md with the run's value at
the quoted number of decimals (the prose's numbers are then generated from
the runs; words around them still need a reader: review the diff).

Unmarked numbers: a number with a decimal point in the prose (outside
code blocks and markers) that is not marked fails the check unless it is an
input of the tutorial's case files or listed in ALLOWED with its reason, so
a quoted result cannot be left unchecked.
"""
import json
import math
import os
import re
import sys

ALLOWED = {
    "1.456": "aspect ratio of the 70 deg delta (geometry, tan 70 deg = 4/A)",
    "2e-5": "not a run result: the residual of a Newton iteration described in words",
    "0.01": "input: the wake tolerance in deg (the case files use the default)",
    "3.7": "the report's value (CR-185572 Fig. 3.12, claim C3-20), not a run result",
    "7.5": "input: the central-difference stencil delta -+ flap_step_deg about 8 deg",
    "8.5": "input: the listed DELTE (DATA.FOR)",
    "1.5": "input: a CL target named in the text",
}
# The seed's printed flapping table (AIAA 2013-2921 slides), quoted beside the runs.
ALLOWED.update({n: "the seed's printed flapping table, not a run result" for n in (
    "76.5", "91.2", "92.0", "0.02614", "0.02194", "0.02174", "0.1323", "0.1492", "0.1467")})

MARK = re.compile(r"([-+]?\d+(?:\.\d+)?)(\s*%?)\s*<!--=\s*(.*?)\s*-->")
NUMBER = re.compile(r"(?<![\w.])(\d+\.\d+)(?![\w.])")


FIGREF = re.compile(r"(Figs?\.|Tables?|section|sections|Q|C[23]-|A-)\s*[\d.]+(\s*(-|,|and)\s*[\d.]+)*")


def main(doc_path, results, update=False):
    text = open(doc_path, encoding="utf-8").read()
    tables, jsons = {}, {}

    def table(f):
        if f not in tables:
            lines = open(os.path.join(results, f), encoding="utf-8").read().splitlines()
            header, rows = None, []
            for ln in lines:
                cells = ln.split()
                if header is None:
                    if cells and cells[0] in ("alpha", "h/b"):
                        header = cells
                    continue
                if len(cells) >= len(header) - 1 and cells:
                    rows.append(cells)
            if header is None:
                raise ValueError(f"{f}: no table header")
            tables[f] = (header, rows)
        return tables[f]

    def num(s):
        return float(s)

    def t(f, column, key, value):
        header, rows = table(f)
        ki, ci = header.index(key), header.index(column)
        for r in rows:
            cell = r[ki]
            if (value == "free" and cell == "free") or (value != "free" and cell != "free" and
                                                        abs(float(cell) - float(value)) < 1e-9):
                return num(r[ci])
        raise KeyError(f"{f}: no row with {key} = {value}")

    def col(f, column):
        header, rows = table(f)
        ci = header.index(column)
        return [num(r[ci]) for r in rows]

    def doc(f):
        if f not in jsons:
            jsons[f] = json.load(open(os.path.join(results, f), encoding="utf-8"))
        return jsons[f]

    def qty(p, quantity, i):
        if quantity in p:
            return p[quantity]
        d = p["derivatives"]
        key = quantity + "_per_deg"
        v = d[key]
        return v[i] if isinstance(v, list) else v

    def j(f, quantity, alpha, h=None, i=0):
        for p in doc(f)["points"]:
            ph = p.get("height_over_span")
            if abs(p["alpha_deg"] - alpha) < 1e-9 and ((h is None and ph is None) or
                                                       (h is not None and ph is not None and abs(ph - h) < 1e-9)):
                return qty(p, quantity, i)
        raise KeyError(f"{f}: no point alpha {alpha} h/b {h}")

    def jcol(f, quantity, alpha, i=0):
        out = [(p.get("height_over_span"), qty(p, quantity, i)) for p in doc(f)["points"]
               if abs(p["alpha_deg"] - alpha) < 1e-9 and p.get("height_over_span") is not None]
        return sorted(out)

    def fl(f, quantity, step=None):
        d = doc(f)
        return d[quantity] if step is None else d["time_steps_data"][step][quantity]

    def argmax(pairs):
        return max(pairs, key=lambda x: x[1])[0]

    def argmin(pairs):
        return min(pairs, key=lambda x: x[1])[0]

    env = {"t": t, "col": col, "j": j, "jcol": jcol, "fl": fl, "argmax": argmax, "argmin": argmin, "min": min,
           "max": max, "abs": abs, "round": round, "__builtins__": {}}

    # Inputs of the case files are not results.
    inputs = set()
    cases = os.path.join(os.path.dirname(os.path.abspath(doc_path)), "tutorial", "cases")
    for name in sorted(os.listdir(cases)) if os.path.isdir(cases) else []:
        inputs.update(re.findall(r"\d+\.\d+", open(os.path.join(cases, name), encoding="utf-8").read()))

    failures, checked = [], 0
    in_code = False
    out_lines = []
    for lineno, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            in_code = not in_code
            out_lines.append(line)
            continue
        if in_code:
            out_lines.append(line)
            continue
        if update:
            def repl(m):
                quoted, expr = m.group(1), m.group(3)
                decimals = len(quoted.split(".")[1]) if "." in quoted else 0
                try:
                    value = eval(expr, env)  # noqa: S307
                except Exception:
                    return m.group(0)
                new = f"{value:.{decimals}f}"
                if quoted.startswith("+") and not new.startswith("-"):
                    new = "+" + new
                if new in ("-0", "-0." + "0" * decimals):
                    new = new[1:]
                return new + m.group(0)[len(quoted):]
            line = MARK.sub(repl, line)
        out_lines.append(line)
        for m in MARK.finditer(line):
            quoted, pct, expr = m.group(1), m.group(2).strip(), m.group(3)
            try:
                value = eval(expr, env)  # noqa: S307 - the project's own document
            except Exception as e:  # a missing file or point is a failure, not a crash
                failures.append(f"line {lineno}: {expr}: {type(e).__name__}: {e}")
                continue
            decimals = len(quoted.split(".")[1]) if "." in quoted else 0
            half = 0.5 * 10.0 ** (-decimals) + 1e-12
            checked += 1
            if not (isinstance(value, (int, float)) and math.isfinite(value)) or abs(float(quoted) - value) > half:
                failures.append(f"line {lineno}: the prose says {quoted}{pct}, the run gives {value!r} "
                                f"(allowed: +-{half:.3g}, the quote's last digit) for {expr}")
        rest = MARK.sub("", line)
        rest = re.sub(r"`[^`]*`", "", rest)  # inline code: commands, file names
        rest = FIGREF.sub("", rest)  # figure, section and quirk numbers
        for n in NUMBER.findall(rest):
            if n in inputs or n in ALLOWED:
                continue
            failures.append(f"line {lineno}: {n} is quoted without a <!--= ... --> marker (a result must be "
                            "checked; an input must appear in docs/tutorial/cases)")
    if update:
        with open(doc_path, "w", encoding="utf-8") as fh:
            fh.write("\n".join(out_lines) + ("\n" if text.endswith("\n") else ""))
    for f in failures:
        print("check_prose: " + f, file=sys.stderr)
    print(f"check_prose: {checked} quoted numbers checked, {len(failures)} problems")
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4) or (len(sys.argv) == 4 and sys.argv[3] != "--update"):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2], len(sys.argv) == 4))
