"""Tests of the Python package: run with `python -m unittest discover -s python/tests` in an
environment where `pip install ./python` was run."""

import contextlib
import io
import math
import struct
import unittest
from pathlib import Path

import normal_rtl


def regions():
    return dict(normal_rtl.thesis_regions())


def angle_deg(a, b):
    dot = abs(sum(x * y for x, y in zip(a, b)))
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(x * x for x in b))
    return math.degrees(math.acos(min(1.0, dot / (na * nb))))


class TheModel(unittest.TestCase):
    def test_the_thesis_regions(self):
        """Thesis 5.2: every region keeps its nine points; the normal is the f64
        reference's within 0.01 degrees (up to sign, 5.2.3/5.2.4)."""
        hw = normal_rtl.Hardware()
        self.assertEqual(len(regions()), 5)
        for name, pts in regions().items():
            r = hw.untimed(pts)
            ref = hw.reference(pts)
            self.assertEqual((r.status, r.k), ("ok", 9), name)
            self.assertEqual(ref.k, 9, name)
            self.assertLess(angle_deg(r.normal, ref.normal), 0.01, name)
            self.assertEqual(r.cycles, hw.cycles(r.k, r.n), name)

    def test_the_stepped_unit_is_the_untimed_model(self):
        """Thesis 5.3: the centroid is registered on the 104th edge; the clocked run ends
        with the untimed model's bits and cycles."""
        hw = normal_rtl.Hardware()
        pts = regions()["3 clear green"]
        u = hw.unit()
        u.load_points(pts)
        u.tick(103)
        self.assertTrue(u.signal("LOAD_XC"))
        u.tick()
        mean = sum(p[0] for p in pts) / 9
        xc = struct.unpack("<f", struct.pack("<I", u.reg("XC")))[0]
        self.assertAlmostEqual(xc, mean, places=6)
        self.assertEqual(u.state, "D_FETCH")
        self.assertEqual(u.run_to_done(), hw.untimed(pts))
        self.assertTrue(u.done)
        names = {n for n, _, _ in u.names()}
        self.assertIn("NORM_COMPUTATION_EV0.NORM", names)
        self.assertIn(("XC", "register", 32), u.names())

    def test_the_loadable_unit_counts_from_start(self):
        hw = normal_rtl.Hardware(rom_ports=True)
        plain = normal_rtl.Hardware()
        u = hw.unit()
        self.assertEqual(u.state, "IDLE")
        for pts in regions().values():
            u.set_port("ROM_WE", 1)
            for a, (x, y, z) in enumerate(hw.rom_words(pts)):
                u.set_port("ROM_ADDR", a)
                u.set_port("ROM_X", x)
                u.set_port("ROM_Y", y)
                u.set_port("ROM_Z", z)
                u.tick()
            u.set_port("ROM_WE", 0)
            u.set_port("START", 1)
            u.tick()
            u.set_port("START", 0)
            self.assertFalse(u.done)
            self.assertEqual(u.run_to_done(), plain.untimed(pts))

    def test_options_take_the_command_lines_names(self):
        pts = regions()["1 clear blue"]
        default = normal_rtl.Hardware().untimed(pts)
        # N_MAX = 1: one iteration at most.
        self.assertEqual(normal_rtl.Hardware(n_max=1).untimed(pts).n, 1)
        slow = normal_rtl.Hardware(latency={"add": 20}).untimed(pts)
        self.assertGreater(slow.cycles, default.cycles)
        self.assertEqual(
            normal_rtl.Hardware(latency="add=20").untimed(pts), slow
        )
        half = normal_rtl.Hardware(format="binary16", rom_coordinates="relative")
        self.assertEqual(half.untimed(pts).status, "ok")
        self.assertEqual(
            normal_rtl.Hardware(ev0=(1, 1, 1), stop_rule="relative").untimed(pts), default
        )
        self.assertIn("rom_ports", normal_rtl.OPTION_NAMES)


class BadArguments(unittest.TestCase):
    """Bad arguments raise normal_rtl.Error (a ValueError) with the model's message."""

    def test_an_unknown_option_names_the_nearest(self):
        with self.assertRaisesRegex(normal_rtl.Error, "no option named n-maks.*n-max"):
            normal_rtl.Hardware(n_maks=64)

    def test_a_value_out_of_range(self):
        with self.assertRaisesRegex(normal_rtl.Error, "N_MAX must be 1..=256"):
            normal_rtl.Hardware(n_max=999)
        with self.assertRaisesRegex(normal_rtl.Error, "format.*binary32"):
            normal_rtl.Hardware(format="binary64")
        with self.assertRaisesRegex(ValueError, "d_THR"):
            normal_rtl.Hardware(d_thr=-1)

    def test_bad_points(self):
        hw = normal_rtl.Hardware()
        with self.assertRaisesRegex(normal_rtl.Error, "nine .x, y, z."):
            hw.untimed([(0, 0, 0)] * 8)
        with self.assertRaisesRegex(normal_rtl.Error, "point 2"):
            hw.untimed([(0, 0, 0)] * 2 + [("a", 0, 0)] + [(0, 0, 0)] * 6)

    def test_a_misspelt_name(self):
        u = normal_rtl.Hardware().unit()
        with self.assertRaisesRegex(normal_rtl.Error, "did you mean XC"):
            u.reg("XCC")
        with self.assertRaisesRegex(normal_rtl.Error, "--rom-ports"):
            u.set_port("START", 1)

    def test_a_unit_that_waits_for_start(self):
        u = normal_rtl.Hardware(rom_ports=True).unit()
        with self.assertRaisesRegex(normal_rtl.Error, "not done after"):
            u.run_to_done(10)


class TheDocs(unittest.TestCase):
    def test_the_worked_example_runs(self):
        """docs/verification.md's Python example, run as the page shows it."""
        page = Path(__file__).resolve().parents[2] / "docs" / "verification.md"
        text = page.read_text()
        section = text[text.index("## Python and cocotb"):]
        start = section.index("```python\n") + len("```python\n")
        code = section[start:section.index("```", start)]
        self.assertIn("hw.untimed(pts)", code)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, str(page), "exec"), {})
        self.assertIn("did you mean XC", out.getvalue())


class TheStreamingUnit(unittest.TestCase):
    """The streaming unit (docs/stream.md) against the thesis unit, from Python."""

    W, H = 7, 6

    def frame(self):
        pts = []
        for r in range(self.H):
            for c in range(self.W):
                z = 1.0 + 0.05 * c + 0.02 * r + (0.4 if (r, c) == (2, 4) else 0.0)
                pts.append((0.1 * c, 0.1 * r, z))
        pts[self.W + 1] = (float("nan"), 0.0, 1.0)
        return pts

    def test_every_pixel_is_the_units_and_both_models_agree(self):
        hw = normal_rtl.Hardware()
        s = hw.stream(self.W, self.H, rob=8, queue=40)
        pts = self.frame()
        fast, report = s.run(pts, gaps=0.3, backpressure=0.3, seed=3)
        clocked, report2 = s.run(pts, model="clocked", gaps=0.3, backpressure=0.3, seed=3)
        self.assertEqual(fast, clocked)
        self.assertEqual(report, report2)
        self.assertEqual(report["pixels"], self.W * self.H)
        for key in ("frame_cycles", "fp_cores", "thesis_fp_cores", "utilisation", "buffer_bits"):
            self.assertIn(key, report)
        for q, res in enumerate(fast):
            r, c = divmod(q, self.W)
            if r in (0, self.H - 1) or c in (0, self.W - 1):
                self.assertEqual((res.status, res.nx, res.k), ("border", 0, 0), q)
                continue
            hood = [pts[(r + n // 3 - 1) * self.W + c + n % 3 - 1] for n in range(9)]
            if any(math.isnan(v) for p in hood for v in p):
                self.assertEqual(res.status, "non_finite", q)
                continue
            want = hw.untimed(hood)
            self.assertEqual(
                (res.nx, res.ny, res.nz, res.k, res.n_iter, res.status),
                (want.nx, want.ny, want.nz, want.k, want.n, want.status),
                (r, c),
            )
            # M_TDATA's fields (docs/stream.md): NX in 31..0, K in 99..96, N_ITER in 108..100.
            self.assertEqual(res.tdata & 0xFFFFFFFF, want.nx)
            self.assertEqual((res.tdata >> 96) & 0xF, want.k)
            self.assertEqual((res.tdata >> 100) & 0x1FF, want.n)
        cycles = [res.cycle for res in fast]
        self.assertEqual(cycles, sorted(set(cycles)))

    def test_the_clocked_model_steps_and_reads_by_name(self):
        hw = normal_rtl.Hardware()
        pts = self.frame()
        u = hw.stream(self.W, self.H).unit()
        out = []
        while not u.finished:
            p = u.value("IN_CNT")
            if p < len(pts):
                u.set_input(True, *pts[p], user=p == 0, last=p % self.W == self.W - 1)
            else:
                u.set_input(False)
            r = u.tick()
            if r is not None:
                out.append(r)
            self.assertLess(u.cycle, 100_000)
        fast, _ = hw.stream(self.W, self.H).run(pts)
        self.assertEqual(out, fast)
        self.assertIn(("EN_ADD1", "control signal", 1), u.names())
        with self.assertRaises(normal_rtl.Error) as e:
            u.value("SLOT_BUSY")
        self.assertIn("SLOTS_BUSY", str(e.exception))

    def test_bad_arguments_raise(self):
        hw = normal_rtl.Hardware()
        with self.assertRaises(normal_rtl.Error):
            hw.stream(7, 6, front_ii=12, trip_ii=5)
        s = hw.stream(7, 6)
        with self.assertRaises(normal_rtl.Error):
            s.run([(0.0, 0.0, 0.0)] * 5)
        with self.assertRaises(normal_rtl.Error):
            s.run(self.frame(), model="gate-level")
        with self.assertRaises(normal_rtl.Error):
            s.run(self.frame(), gaps=1.5)


if __name__ == "__main__":
    unittest.main()
