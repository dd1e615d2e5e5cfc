"""Runs the cocotb bench test_loadable.py on the loadable unit with GHDL, through cocotb's
runner (cocotb_tools.runner): `python hdl/cocotb/run.py DIR`, DIR holding the unit emitted
by `normal-rtl vhdl --out DIR --rom-ports`. hdl/cocotb/run.sh makes the environment."""

import sys
from pathlib import Path

from cocotb_tools.runner import get_results, get_runner

here = Path(__file__).resolve().parent
repo = here.parent.parent
emitted = Path(sys.argv[1]).resolve()


def cores():
    """The core models in hdl/sources.sh's order: packages, the pipeline, the cores."""
    d = repo / "hdl" / "cores"
    first = sorted(d.glob("*pkg*.vhd")) + sorted(d.glob("*pipe*.vhd"))
    rest = [p for p in sorted(d.glob("*.vhd")) if p not in first and not p.name.startswith("tb_")]
    return first + rest


sources = []
for line in (emitted / "compile_order.txt").read_text().splitlines():
    if not line or line.startswith("#"):
        continue
    sources += cores() if line.startswith("../cores/") else [emitted / line]

runner = get_runner("ghdl")
build = emitted / "sim_build"
runner.build(
    sources=sources,
    hdl_toplevel="normal_estimation",
    build_args=["--std=08"],
    build_dir=build,
    always=True,
)
results = runner.test(
    hdl_toplevel="normal_estimation",
    test_module="test_loadable",
    # GHDL's LLVM back end writes the elaborated executable into the folder it runs in,
    # the build folder, and runs it from there; the bench is found on sys.path (here).
    test_dir=build,
    build_dir=build,
    test_args=["--std=08"],
)
tests, failed = get_results(results)
print(f"run.py: {tests - failed} of {tests} cocotb tests passed")
sys.exit(1 if failed or tests == 0 else 0)
