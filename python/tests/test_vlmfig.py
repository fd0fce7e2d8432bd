"""Tests of the Python module vlmfig (python/vlmfig_module.cpp, docs/python.md).

Run by ctest (python.vlmfig) with PYTHONPATH = build/python, VLMFIG_CLI =
the vlmfig CLI and VLMFIG_EXAMPLES_DIR = examples/.
"""
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import tomllib
import unittest

import numpy as np

import vlmfig

EXAMPLES = pathlib.Path(os.environ.get("VLMFIG_EXAMPLES_DIR",
                                       pathlib.Path(__file__).resolve().parents[2] / "examples"))
CLI = os.environ.get("VLMFIG_CLI")
# Quick cases: flat-wake sweeps and a relaxed-wake case with flaps.
CASES = ["free_air_sweep.toml", "flap_derivatives.toml", "listed_1990.toml"]

# The module and the CLI run the same library code on the same Case; the
# JSON numbers are written with round-trip precision, so we expect equality.
# 1e-12 relative leaves room only for the last bits of a decimal round trip,
# far below any modelling change (those move results by >= 1e-9).
RTOL_SAME_CODE = 1e-12


def load_toml(name):
    with open(EXAMPLES / name, "rb") as f:
        return tomllib.load(f)


def sweep_size(case):
    """Number of operating points from the case text alone (docs/case-format.md)."""
    def count(v, default=1):
        if v is None:
            return default
        return len(v) if isinstance(v, list) else 1
    flight = case.get("flight", {})
    n = count(flight.get("alpha_deg")) * count(flight.get("height_over_span"))
    for flap in case.get("flaps", []):
        n *= count(flap.get("deflection_deg"))
    return n


def assert_close(test, a, b, path="result"):
    """Recursive comparison of JSON-like values; floats to RTOL_SAME_CODE."""
    if isinstance(a, dict):
        test.assertIsInstance(b, dict, path)
        test.assertEqual(sorted(a), sorted(b), path)
        for k in a:
            assert_close(test, a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        test.assertIsInstance(b, list, path)
        test.assertEqual(len(a), len(b), path)
        for i, (x, y) in enumerate(zip(a, b)):
            assert_close(test, x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        test.assertTrue(math.isclose(a, b, rel_tol=RTOL_SAME_CODE, abs_tol=1e-300), f"{path}: {a} vs {b}")
    else:
        test.assertEqual(a, b, path)


# Keys the CLI adds from its own context, not from the library's result:
# case_fingerprint hashes the case file's bytes (a dict has none).
CLI_ONLY_KEYS = {"case_fingerprint"}


def cli_result(text):
    return {k: v for k, v in json.loads(text).items() if k not in CLI_ONLY_KEYS}


def without_arrays(result):
    return {k: v for k, v in result.items() if k != "arrays"}


class VersionTest(unittest.TestCase):
    def test_version_is_the_project_version(self):
        top = (pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
        expected = re.search(r"project\(vlmfig VERSION ([0-9.]+)", top).group(1)
        self.assertEqual(vlmfig.__version__, expected)


class RunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.by_path = {name: vlmfig.run(EXAMPLES / name) for name in CASES}

    def test_dict_and_path_give_identical_results(self):
        for name in CASES:
            with self.subTest(case=name):
                by_dict = vlmfig.run(load_toml(name))
                by_str = vlmfig.run(str(EXAMPLES / name))
                ref = self.by_path[name]
                # Same Case (the dict is read by the same parser): bit-identical.
                self.assertEqual(without_arrays(by_dict), without_arrays(ref))
                self.assertEqual(without_arrays(by_str), without_arrays(ref))
                for k, arr in ref["arrays"].items():
                    np.testing.assert_array_equal(by_dict["arrays"][k], arr, err_msg=k)

    def test_numpy_values_in_the_dict(self):
        case = load_toml("free_air_sweep.toml")
        case["flight"]["alpha_deg"] = np.asarray(case["flight"]["alpha_deg"], dtype=np.float64)
        case["lattice"] = {k: np.int64(v) if isinstance(v, int) else v for k, v in case.get("lattice", {}).items()}
        self.assertEqual(without_arrays(vlmfig.run(case)), without_arrays(self.by_path["free_air_sweep.toml"]))

    @unittest.skipUnless(CLI, "VLMFIG_CLI not set")
    def test_results_equal_the_cli_json(self):
        for name in CASES:
            with self.subTest(case=name):
                out = subprocess.run([CLI, "run", str(EXAMPLES / name), "--format", "json"],
                                     check=True, capture_output=True, text=True).stdout
                assert_close(self, without_arrays(self.by_path[name]), cli_result(out))

    @unittest.skipUnless(CLI, "VLMFIG_CLI not set")
    def test_variant_override_equals_the_cli_option(self):
        out = subprocess.run([CLI, "run", str(EXAMPLES / "free_air_sweep.toml"), "--format", "json",
                              "--variant", "legacy"], check=True, capture_output=True, text=True).stdout
        r = vlmfig.run(EXAMPLES / "free_air_sweep.toml", variant="legacy")
        self.assertEqual(r["variant"], "legacy")
        assert_close(self, without_arrays(r), cli_result(out))

    def test_arrays_shapes_and_values(self):
        for name in CASES:
            with self.subTest(case=name):
                case = load_toml(name)
                r = self.by_path[name]
                n = sweep_size(case)
                nflaps = len(case.get("flaps", []))
                self.assertEqual(len(r["points"]), n)
                a = r["arrays"]
                for k in ["alpha_deg", "height_over_span", "CL_potential", "CL_vortex", "CL", "CM_potential",
                          "CM_vortex", "CM", "Kp", "Kv", "wake_residual_deg", "CD", "CDi", "CDi_trefftz",
                          "CL_vortex_side", "Kv_se"]:
                    self.assertEqual(a[k].dtype, np.float64, k)
                    self.assertEqual(a[k].shape, (n,), k)
                    np.testing.assert_array_equal(a[k][~a["free_air"]] if k == "height_over_span" else a[k],
                                                  [p[k] if k in p else p["wake"]["residual_deg"]
                                                   for p in r["points"]
                                                   if k != "height_over_span" or p[k] is not None], err_msg=k)
                # L/D and e: NaN in the arrays exactly where the point list has None.
                for k in ["L_over_D", "e"]:
                    for i, p in enumerate(r["points"]):
                        if p[k] is None:
                            self.assertTrue(np.isnan(a[k][i]), k)
                        else:
                            self.assertEqual(a[k][i], p[k], k)
                self.assertEqual(a["free_air"].dtype, np.bool_)
                self.assertEqual(a["wake_iterations"].dtype, np.int64)
                self.assertEqual(a["flap_deflections_deg"].shape, (n, nflaps))
                # Free air: the list form says None, the mask True, the column +inf (no NaN anywhere).
                for i, p in enumerate(r["points"]):
                    self.assertEqual(a["free_air"][i], p["height_over_span"] is None)
                    if p["height_over_span"] is None:
                        self.assertEqual(a["height_over_span"][i], math.inf)
                    np.testing.assert_array_equal(a["flap_deflections_deg"][i], p["flap_deflections_deg"])
                for k, arr in a.items():
                    if arr.dtype == np.float64:
                        self.assertFalse(np.isnan(arr).any(), k)
                # CL = CL_p + CL_v (loads.hpp), an identity of the columns:
                # one rounding of the sum (1e-14 relative, 1e-15 absolute near 0).
                np.testing.assert_allclose(a["CL"], a["CL_potential"] + a["CL_vortex"], rtol=1e-14, atol=1e-15)
                want_da = case.get("derivatives", {}).get("alpha", False)
                want_dd = case.get("derivatives", {}).get("flaps", False) and nflaps > 0
                self.assertEqual("dCL_dalpha_per_deg" in a, want_da)
                self.assertEqual("dCL_ddelta_per_deg" in a, want_dd)
                if want_dd:
                    self.assertEqual(a["dCL_ddelta_per_deg"].shape, (n, nflaps))

    def test_sweep_order(self):
        # flap deflections outermost, alpha innermost (docs/case-format.md).
        r = self.by_path["flap_derivatives.toml"]
        case = load_toml("flap_derivatives.toml")
        np.testing.assert_array_equal(r["arrays"]["flap_deflections_deg"][:, 0], case["flaps"][0]["deflection_deg"])


class LiftingLineArraysTest(unittest.TestCase):
    def test_lifting_line_arrays_carry_its_drag(self):
        # The lifting line's CDi, CDi_trefftz and CD_profile, one entry per
        # point, equal to the point list's values (the same doubles).
        r = vlmfig.run(EXAMPLES / "lifting_line_rectangle_ground.toml")
        a = r["arrays"]
        for k in ["CDi", "CDi_trefftz", "CD_profile"]:
            self.assertEqual(a[k].shape, (len(r["points"]),), k)
            np.testing.assert_array_equal(a[k], [p[k] for p in r["points"]], err_msg=k)
        self.assertTrue((a["CDi_trefftz"] > 0).all())  # lifting wing, alpha 2 and 4 deg


class PitchRateTest(unittest.TestCase):
    # Issue 28: the pitch-rate derivatives as arrays, equal to the list form.
    def test_pitch_rate_arrays(self):
        case = {"lattice": {"chordwise": 4, "spanwise": 4}, "wake": {"model": "flat"},
                "flight": {"alpha_deg": [5.0, 10.0]}, "reference": {"moment_x": 0.5},
                "derivatives": {"pitch_rate": True}}
        r = vlmfig.run(case)
        a = r["arrays"]
        for k in ("dCL_dqhat", "dCM_dqhat"):
            self.assertEqual(a[k].shape, (2,))
            for i, p in enumerate(r["points"]):
                self.assertEqual(a[k][i], p["derivatives"][k], k)
        self.assertTrue((a["dCL_dqhat"] > 0).all())  # AVL's sign: a nose-up rate lifts
        self.assertNotIn("dCL_dqhat", vlmfig.run({"flight": {"alpha_deg": 5.0}, "wake": {"model": "flat"},
                                                  "lattice": {"chordwise": 4, "spanwise": 4}})["arrays"])


class ErrorTest(unittest.TestCase):
    def assert_case_error(self, case, key, fragment=None):
        with self.assertRaises(ValueError) as cm:
            vlmfig.run(case)
        self.assertIsInstance(cm.exception, vlmfig.CaseError)
        self.assertEqual(cm.exception.key, key)
        self.assertIn(key, str(cm.exception))
        if fragment:
            self.assertIn(fragment, str(cm.exception))
        return str(cm.exception)

    def test_bad_value_names_the_key(self):
        self.assert_case_error({"lattice": {"chordwise": 0}}, "lattice.chordwise")
        self.assert_case_error({"flight": {"alpha_deg": [10.0, 95.0]}}, "flight.alpha_deg[1]")
        self.assert_case_error({"lattice": {"chordwise": "five"}}, "lattice.chordwise", "integer")
        # Issue 28: the 1990 program has no pitch rate and no flight path.
        self.assert_case_error({"model": {"variant": "legacy"}, "flight": {"alpha_deg": 10.0},
                                "derivatives": {"pitch_rate": True}}, "derivatives.pitch_rate", "legacy")
        self.assert_case_error({"model": {"variant": "legacy"}, "flight": {"alpha_deg": 10.0, "flight_path_deg": -3.0}},
                               "flight.flight_path_deg", "legacy")

    def test_self_referential_and_deep_values_are_refused(self):
        # Issue 26: these crashed the interpreter (C stack overflow).
        loop = [10.0]
        loop.append(loop)
        table = {"chordwise": 4}
        table["self"] = table
        deep = 10.0
        for _ in range(200000):
            deep = [deep]
        for case, where in [({"flight": {"alpha_deg": loop}}, "flight.alpha_deg[1][1][1]"),
                            ({"lattice": table}, "lattice.self.self.self"),
                            ({"flight": {"alpha_deg": deep}}, "flight.alpha_deg[0][0][0]")]:
            with self.assertRaises(vlmfig.CaseError) as cm:
                vlmfig.run(case)
            self.assertIn(where, str(cm.exception))
            self.assertIn("nested more than 32 levels deep", str(cm.exception))

    def test_interrupt_stops_a_sweep_promptly(self):
        # Issue 26: KeyboardInterrupt came only after the whole sweep. A
        # relaxed-wake sweep of 100 points on 16 x 16 panels takes many
        # seconds (about 0.1 s a point); the interrupt arrives 0.3 s in and
        # must end the call within about a point.
        import _thread
        import threading
        import time
        case = {"lattice": {"chordwise": 16, "spanwise": 16},
                "flight": {"alpha_deg": [4.0 + 0.2 * k for k in range(100)], "height_over_span": 0.5}}
        t0 = time.monotonic()
        full = None
        timer = threading.Timer(0.3, _thread.interrupt_main)
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                full = vlmfig.run(case)
        finally:
            timer.cancel()
        self.assertIsNone(full)
        # 0.3 s until the interrupt, then at most one point or wake pass
        # (about 0.1 s here) before it is seen: 2 s is a wide margin that the
        # whole sweep (100 points) does not fit in.
        self.assertLess(time.monotonic() - t0, 2.0)

    def test_unknown_key_names_the_key(self):
        self.assert_case_error({"planform": {"leading_edge_sweep": 70.0}}, "planform.leading_edge_sweep",
                               "leading_edge_sweep_deg")
        self.assert_case_error({"flaps": [{"hinge": [[0.8, 0.0], [0.8, 0.2]], "deflection": 5.0}]},
                               "flaps[0].deflection")

    def test_dict_and_file_errors_are_identical(self):
        for case, text in [({"lattice": {"spanwise": -3}}, "[lattice]\nspanwise = -3\n"),
                           ({"wake": {"model": "curly"}}, '[wake]\nmodel = "curly"\n'),
                           ({"flaps": [{"edge": "trailing"}]}, '[[flaps]]\nedge = "trailing"\n')]:
            with self.subTest(text=text), tempfile.TemporaryDirectory() as d:
                path = pathlib.Path(d) / "bad.toml"
                path.write_text(text)
                with self.assertRaises(vlmfig.CaseError) as from_file:
                    vlmfig.run(path)
                with self.assertRaises(vlmfig.CaseError) as from_dict:
                    vlmfig.run(case)
                self.assertEqual(str(from_dict.exception), str(from_file.exception))
                self.assertEqual(from_dict.exception.key, from_file.exception.key)

    def test_values_without_toml_form(self):
        self.assert_case_error({"flight": {"alpha_deg": None}}, "flight.alpha_deg", "None")
        self.assert_case_error({"flight": {"alpha_deg": {1, 2}}}, "flight.alpha_deg", "set")

    def test_wing_below_the_ground_is_an_input_error(self):
        # Notched 70 deg delta (TE sweep 20 deg) at alpha 30 deg: the tip TE
        # is the lowest point; report p. 27: min h/b = (x_tip,TE - c0) sin a / b
        # = y_tip tan(20) sin(30) / (2 y_tip) = tan(20 deg) / 4.
        case = {"planform": {"leading_edge_sweep_deg": 70.0, "trailing_edge_sweep_deg": 20.0},
                "flight": {"alpha_deg": 30.0, "height_over_span": 0.01}}
        with self.assertRaises(ValueError) as cm:
            vlmfig.run(case)
        self.assertIsInstance(cm.exception, vlmfig.InputError)
        self.assertIn("flight.height_over_span", str(cm.exception))
        printed = float(re.search(r"minimum h/b .* is ([0-9.eE+-]+)", str(cm.exception)).group(1))
        # The message prints 6 significant digits.
        self.assertAlmostEqual(printed, math.tan(math.radians(20.0)) / 4.0, delta=1e-6)

    def test_missing_file_and_bad_type(self):
        with self.assertRaises(ValueError):
            vlmfig.run("/nonexistent/case.toml")
        with self.assertRaises(TypeError):
            vlmfig.run(42)

    def test_bad_variant(self):
        with self.assertRaises(ValueError) as cm:
            vlmfig.run({"flight": {"alpha_deg": 10.0}}, variant="modern")
        self.assertIn("variant", str(cm.exception))


class SolvePointTest(unittest.TestCase):
    CASE = {"planform": {"leading_edge_sweep_deg": 70.0},
            "lattice": {"chordwise": 4, "spanwise": 5},
            "wake": {"model": "flat", "nodes": 6, "node_spacing": 0.25},
            "flight": {"alpha_deg": [5.0, 10.0]},
            "model": {"variant": "legacy"}}

    def test_shapes(self):
        s = vlmfig.solve_point(self.CASE, alpha_deg=10.0)
        nchord, nspan, nodes = 4, 5, 6
        self.assertEqual((s["nchord"], s["nspan"]), (nchord, nspan))
        self.assertEqual(s["circulation"].shape, (nchord * nspan,))
        self.assertEqual(s["circulation_grid"].shape, (nspan, nchord))
        self.assertEqual(s["control_points"].shape, (nchord * nspan, 3))
        self.assertEqual(s["wake_te"].shape, (2 * nspan, 3))
        self.assertEqual(s["wake_nodes_per_line"], nodes + 1)
        self.assertEqual(s["wake_nodes"].shape, (2 * nspan * (nodes + 1), 3))
        self.assertEqual(s["wake_nodes_final"].shape, (2 * nspan * (nodes + 1), 3))
        self.assertEqual(s["loads"]["strips"]["circulation"].shape, (nspan,))

    def test_flat_wake_geometry(self):
        # Legacy flat wake (ZWAKEIN, NCOUNT = 0): node k at x_TE + WAKDEL*k,
        # y and z of the trailing-edge point (wake.hpp); lengths in root
        # chords. The listing accumulates x by repeated addition of WAKDEL:
        # 1e-12 covers those few roundings.
        s = vlmfig.solve_point(self.CASE, alpha_deg=10.0)
        nodes = s["wake_nodes"].reshape(-1, 7, 3)
        k = np.arange(1, 8)
        te = s["wake_te"]
        np.testing.assert_allclose(nodes[:, :, 0], te[:, None, 0] + 0.25 * k[None, :], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(nodes[:, :, 1], np.repeat(te[:, None, 1], 7, axis=1))
        np.testing.assert_array_equal(nodes[:, :, 2], np.repeat(te[:, None, 2], 7, axis=1))
        # The flat model stops after one pass, which still moves the nodes:
        # the final geometry is not the flat one, the trailing edges stay.
        self.assertGreater(np.abs(s["wake_nodes_final"][:, 2] - s["wake_nodes"][:, 2]).max(), 1e-6)

    def test_strip_sums_of_the_circulation(self):
        # G_j = sum of Gamma over strip j (loads.hpp), from the raw circulation
        # (flat index k + nchord*i); CL_p = sum 4 DELY_j G_j / S cos^2 a.
        s = vlmfig.solve_point(self.CASE, alpha_deg=10.0)
        strips = s["loads"]["strips"]
        # nchord terms summed in another order: a few ulps (1e-13 relative).
        np.testing.assert_allclose(s["circulation_grid"].sum(axis=1), strips["circulation"], rtol=1e-13, atol=1e-15)
        area = vlmfig.run(self.CASE)["geometry"]["area"]  # root chord 1: case units = root chords
        cl_p = np.sum(4.0 * strips["width"] * strips["circulation"] / area) * math.cos(math.radians(10.0)) ** 2
        # Summation order differs from the library's: a few ulps.
        self.assertAlmostEqual(s["loads"]["CL_potential"], cl_p, delta=1e-13 * abs(cl_p))

    def test_equals_the_sweep_point(self):
        # solve_point and run (analyze, which may reuse factorisations) on the
        # same point: same model, same equations; 1e-10 relative allows for a
        # reused factorisation solving the other right-hand side.
        run = vlmfig.run(self.CASE)
        for p in run["points"]:
            s = vlmfig.solve_point(self.CASE, alpha_deg=p["alpha_deg"])
            for k in ["CL_potential", "CL_vortex", "CL", "CM_potential", "CM_vortex", "CM", "Kp", "Kv"]:
                self.assertTrue(math.isclose(s["loads"][k], p[k], rel_tol=1e-10, abs_tol=1e-14), k)

    def test_ground_and_flaps(self):
        case = load_toml("flap_derivatives.toml")
        s = vlmfig.solve_point(case, flap_deflections_deg=[5.0])
        self.assertEqual(s["height_over_span"], 0.3)
        self.assertEqual(s["flap_deflections_deg"], [5.0])
        run = vlmfig.run(case)
        p = [p for p in run["points"] if p["flap_deflections_deg"] == [5.0]][0]
        self.assertTrue(math.isclose(s["loads"]["CL"], p["CL"], rel_tol=1e-10))  # as in test_equals_the_sweep_point
        free = vlmfig.solve_point(case, flap_deflections_deg=[5.0], free_air=True)
        self.assertIsNone(free["height_over_span"])
        self.assertNotEqual(free["loads"]["CL"], s["loads"]["CL"])

    def test_point_values_are_validated(self):
        with self.assertRaises(vlmfig.CaseError) as cm:
            vlmfig.solve_point(self.CASE, alpha_deg=95.0)
        self.assertIn("flight.alpha_deg", str(cm.exception))
        with self.assertRaises(vlmfig.CaseError) as cm:
            vlmfig.solve_point(self.CASE, alpha_deg=10.0, height_over_span=-0.1)
        self.assertIn("flight.height_over_span", str(cm.exception))
        with self.assertRaises(vlmfig.CaseError) as cm:
            vlmfig.solve_point(self.CASE, alpha_deg=10.0, flap_deflections_deg=[1.0])
        self.assertEqual(cm.exception.key, "flap_deflections_deg")
        with self.assertRaises(ValueError) as cm:
            vlmfig.solve_point(self.CASE)  # two alphas in the case, none given
        self.assertIn("alpha_deg", str(cm.exception))
        # Only the swept quantity still missing is named.
        sweep = tomllib.loads((EXAMPLES / "ground_effect_sweep.toml").read_text())
        n_heights = len(sweep["flight"]["height_over_span"])
        self.assertGreater(n_heights, 1)
        with self.assertRaises(ValueError) as cm:
            vlmfig.solve_point(sweep, alpha_deg=15.0)
        msg = str(cm.exception)
        self.assertIn("give height_over_span or free_air=True (the case sweeps %d heights)" % n_heights, msg)
        self.assertNotIn("give alpha_deg", msg)
        self.assertNotIn("flap_deflections_deg", msg)


class ImportTest(unittest.TestCase):
    def test_missing_numpy_fails_at_import_naming_the_interpreter(self):
        # An interpreter that cannot import numpy (here: numpy blocked in
        # sys.modules) must fail at `import vlmfig`, not at vlmfig.run.
        code = "import sys; sys.modules['numpy'] = None; import vlmfig"
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env=dict(os.environ), timeout=120)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("ImportError", r.stderr)
        self.assertIn("NumPy cannot be imported by this interpreter, " + sys.executable, r.stderr)
        self.assertIn("the module was built for ", r.stderr)


if __name__ == "__main__":
    unittest.main()
