"""cocotb bench of the loadable unit (`normal-rtl vhdl --rom-ports`), the Python package
`normal_rtl` its scoreboard: the thesis's regions (5.2) and COUNT (default 240) drawn
neighbourhoods (planes, noisy planes, outliers, steps, degenerate ones), one after another
without RESET. For each: nine ROM writes, a START pulse; DONE must be low after the edge
that sampled START and rise exactly `Hardware.untimed(points).cycles` edges after it, with
NX, NY, NZ bit for bit, K and N_ITER the model's. Run by hdl/cocotb/run.py.
"""

import math
import os
import random

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, First, RisingEdge, Timer
from cocotb.utils import get_sim_time

import normal_rtl

PERIOD_NS = 5


def plane(rng, noise=0.0):
    """A 3 x 3 grid on a plane of random orientation and spacing around a random centre."""
    c = [rng.uniform(-5, 5) for _ in range(3)]
    u = [rng.uniform(-1, 1) for _ in range(3)]
    v = [rng.uniform(-1, 1) for _ in range(3)]
    s = rng.uniform(0.02, 0.12)
    return [
        tuple(
            c[a] + s * ((i // 3 - 1) * u[a] + (i % 3 - 1) * v[a]) + rng.gauss(0, noise)
            for a in range(3)
        )
        for i in range(9)
    ]


def drawn(rng, n):
    """n neighbourhoods: planes, noisy planes, outliers, steps and degenerate ones."""
    out = []
    for i in range(n):
        kind = i % 8
        pts = plane(rng, noise=0.002 if kind in (1, 2) else 0.0)
        if kind == 2:  # an outlier pushed off the plane
            j = rng.randrange(9)
            pts[j] = tuple(x + rng.uniform(0.4, 1.5) for x in pts[j])
        elif kind == 3:  # a step: the first row higher
            h = rng.uniform(0.3, 1.0)
            pts = [(x, y, z + h) if k < 3 else (x, y, z) for k, (x, y, z) in enumerate(pts)]
        elif kind == 4:  # all nine points equal
            pts = [pts[4]] * 9
        elif kind == 5:  # collinear
            d = [rng.uniform(-0.05, 0.05) for _ in range(3)]
            pts = [tuple(pts[4][a] + k * d[a] for a in range(3)) for k in range(9)]
        elif kind == 6:  # too few points: six far away
            far = rng.uniform(1.0, 3.0)
            pts = [(x + far, y, z) if k in (0, 1, 2, 6, 7, 8) else (x, y, z) for k, (x, y, z) in enumerate(pts)]
        elif kind == 7 and i % 16 == 15:  # a NaN coordinate
            pts[rng.randrange(9)] = (math.nan, 0.0, 0.0)
        out.append((f"drawn_{i}_{['plane', 'noisy', 'outlier', 'step', 'coincident', 'collinear', 'too_few', 'plane'][kind]}", pts))
    return out


async def run_one(dut, hw, name, pts):
    """Loads `pts`, pulses START, waits for DONE; returns the problems found."""
    want = hw.untimed(pts)
    problems = []
    for a, (x, y, z) in enumerate(hw.rom_words(pts)):
        await FallingEdge(dut.CLOCK)
        dut.ROM_WE.value = 1
        dut.ROM_ADDR.value = a
        dut.ROM_X.value = x
        dut.ROM_Y.value = y
        dut.ROM_Z.value = z
    await FallingEdge(dut.CLOCK)
    dut.ROM_WE.value = 0
    dut.START.value = 1
    await RisingEdge(dut.CLOCK)
    t_start = get_sim_time("ns")
    await FallingEdge(dut.CLOCK)
    dut.START.value = 0
    if dut.DONE.value != 0:
        problems.append("DONE still high after the edge that sampled START")
    limit = Timer((want.cycles + 10) * PERIOD_NS, "ns")
    fired = await First(RisingEdge(dut.DONE), limit)
    if fired is limit:
        return problems + [f"no DONE within {want.cycles + 10} edges of START"]
    edges = round((get_sim_time("ns") - t_start) / PERIOD_NS)
    if edges != want.cycles:
        problems.append(f"DONE {edges} edges after START, the model {want.cycles}")
    await FallingEdge(dut.CLOCK)
    got = (int(dut.NX.value), int(dut.NY.value), int(dut.NZ.value), int(dut.K.value), int(dut.N_ITER.value))
    exp = (want.nx, want.ny, want.nz, want.k, want.n)
    if got != exp:
        problems.append(
            "NX, NY, NZ, K, N_ITER = ({:08X}, {:08X}, {:08X}, {}, {}), the model ({:08X}, {:08X}, {:08X}, {}, {})".format(*got, *exp)
        )
    return problems


@cocotb.test()
async def loadable_unit_against_the_model(dut):
    """The thesis's regions and the drawn neighbourhoods, back to back."""
    hw = normal_rtl.Hardware()
    count = int(os.environ.get("COUNT", "240"))
    rng = random.Random(int(os.environ.get("SEED", "24")))
    cases = normal_rtl.thesis_regions() + drawn(rng, count)
    dut.RESET.value = 1
    dut.START.value = 0
    dut.ROM_WE.value = 0
    dut.ROM_ADDR.value = 0
    dut.ROM_X.value = 0
    dut.ROM_Y.value = 0
    dut.ROM_Z.value = 0
    cocotb.start_soon(Clock(dut.CLOCK, PERIOD_NS, unit="ns").start(start_high=False))
    await Timer(PERIOD_NS / 2, "ns")
    dut.RESET.value = 0
    failures = []
    statuses = {}
    for name, pts in cases:
        problems = await run_one(dut, hw, name, pts)
        status = hw.untimed(pts).status
        statuses[status] = statuses.get(status, 0) + 1
        for p in problems:
            dut._log.error("%s: %s", name, p)
        if problems:
            failures.append(name)
    dut._log.info(
        "test_loadable: %d of %d neighbourhoods matched the model (statuses: %s)",
        len(cases) - len(failures),
        len(cases),
        ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())),
    )
    assert not failures, f"{len(failures)} neighbourhoods differ from the model: {failures[:5]}"
