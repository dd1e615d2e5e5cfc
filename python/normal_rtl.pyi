"""The golden model of the normal-estimation unit (normal-rtl), for Python and cocotb.

Points are nine (x, y, z) in ROM order: 3 x row + column, the centre at 4. Options take the
command line's names with ``_`` for ``-`` (``n_max=64``, ``rom_ports=True``,
``latency="add=3,DIV4_1=20"`` or ``latency={"add": 3}``, ``ev0=(1, 0, 0)``). Bad arguments
raise :class:`Error` with the model's message.
"""

from typing import Mapping, Optional, Sequence, Tuple, Union

Point = Sequence[float]
Points = Sequence[Point]
OptionValue = Union[str, int, float, bool, Sequence[Union[str, float]], Mapping[str, int]]

#: Every option's name, as :class:`Hardware` takes it.
OPTION_NAMES: list[str]

def thesis_regions() -> list[Tuple[str, list[Tuple[float, float, float]]]]:
    """The test neighbourhoods of thesis 5.2 as (id, points): regions 1 to 4, region 2
    both as printed and as the text says."""

class Error(ValueError):
    """A bad argument: an unknown option or name, a value out of range, a unit that is not
    done. The message is the model's, with the nearest names for a misspelt one."""

class Result:
    """One run's result."""

    #: NX as binary32 bits.
    nx: int
    #: NY as binary32 bits.
    ny: int
    #: NZ as binary32 bits.
    nz: int
    #: K: the points that passed the distance test.
    k: int
    #: N: the iterations run.
    n: int
    #: "ok", "too_few_points", "non_finite", "not_converged" or "singular".
    status: str
    #: Clock cycles from reset (or START, with rom_ports) to DONE.
    cycles: int
    @property
    def normal(self) -> Tuple[float, float, float]:
        """NX, NY, NZ as floats."""
    @property
    def phases(self) -> list[Tuple[str, int]]:
        """The cycles of each phase (centroid, distance, covariance, shift, inverse,
        eigenvector, norm, output)."""
    def __eq__(self, other: object) -> bool: ...

class Reference:
    """The f64 reference of a neighbourhood (nalgebra's eigendecomposition)."""

    #: The unit normal, its largest-magnitude component positive.
    normal: Tuple[float, float, float]
    #: The covariance's eigenvalues, ascending.
    eigenvalues: Tuple[float, float, float]
    #: The points within d_THR of the centroid.
    k: int
    #: The centroid of all nine points.
    centroid: Tuple[float, float, float]
    #: lambda_min / trace.
    curvature: float

class Hardware:
    """One configuration of the unit, by the command line's option names."""

    def __init__(self, **options: OptionValue) -> None: ...
    def untimed(self, points: Points) -> Result:
        """The untimed model: the same bits and cycles as the clocked unit."""
    def reference(self, points: Points) -> Optional[Reference]:
        """The f64 reference, or None when no point is finite."""
    def unit(self) -> "Unit":
        """A cycle-accurate unit just after reset (in IDLE with rom_ports)."""
    def rom_words(self, points: Points) -> list[Tuple[int, int, int]]:
        """The ROM words (x, y, z) this configuration writes for the nine points."""
    def cycles(self, k: int, n: int) -> int:
        """The latency formula: the cycles of a run keeping k points, iterating n times."""
    def stream(
        self,
        width: int,
        height: int,
        front_ii: int = 12,
        trip_ii: int = 2,
        job_fifo: int = 4,
        queue: int = 64,
        rob: int = 2048,
    ) -> "Stream":
        """The streaming unit of this configuration for width x height frames
        (docs/stream.md)."""

class PixelResult:
    """One pixel's result as the streaming unit hands it over."""

    #: NX, NY, NZ as raw bits of the configured format.
    nx: int
    ny: int
    nz: int
    #: K_CNT.
    k: int
    #: N_ITER.
    n_iter: int
    #: "ok", "border", "too_few_points", "not_converged", "non_finite" or "singular".
    status: str
    #: The edge on which it was handed over.
    cycle: int
    #: M_TUSER, M_TLAST.
    user: bool
    last: bool
    #: M_TDATA, 128 bits.
    tdata: int
    def __eq__(self, other: object) -> bool: ...

class Stream:
    """The streaming unit of one configuration and frame size."""

    def run(
        self,
        points: Sequence[Tuple[float, float, float]],
        model: str = "fast",
        gaps: float = 0.0,
        backpressure: float = 0.0,
        seed: int = 1,
        clock_mhz: float = 200.0,
    ) -> Tuple[list[PixelResult], dict]:
        """A frame (raster order) on the "fast" or "clocked" model, with random S_TVALID
        gaps and M_TREADY stalls: the results and the report (`stream --json`'s keys)."""
    def unit(self) -> "StreamUnit":
        """The clocked model just after reset."""

class StreamUnit:
    """The streaming unit's clocked model, one rising edge at a time."""

    def tick(self) -> Optional[PixelResult]:
        """One rising edge; the result handed over on it, if any."""
    def reset(self) -> None:
        """RESET: every buffer empty, the edge count back to 0."""
    def set_input(
        self,
        valid: bool,
        x: float = 0.0,
        y: float = 0.0,
        z: float = 0.0,
        user: bool = False,
        last: bool = False,
    ) -> None:
        """S_TVALID, S_TDATA's x, y, z, S_TUSER and S_TLAST for the next edge."""
    m_tready: bool
    def value(self, name: str) -> int:
        """A name's value now, up to 128 bits ("S_TREADY", "M_TDATA", "ADD1_q")."""
    def signal(self, name: str) -> bool:
        """A one-bit name's value now."""
    def names(self) -> list[Tuple[str, str, int]]:
        """Every name the lookups take, as (name, kind, width)."""
    @property
    def cycle(self) -> int:
        """Rising edges since reset."""
    @property
    def finished(self) -> bool:
        """Whether every result of the frame has been handed over."""

class Unit:
    """The cycle-accurate unit, one rising clock edge at a time."""

    def tick(self, edges: int = 1) -> None:
        """Rising clock edges."""
    def reset(self) -> None:
        """RESET: S0 (IDLE with rom_ports), the cycle count back to 0."""
    def reg(self, name: str) -> int:
        """A register's word by thesis name ("XC", "NORM_COMPUTATION_EV0.NORM")."""
    def signal(self, name: str) -> bool:
        """A control or status signal by thesis name ("LOAD_XC", "I_EQS_9")."""
    def counter(self, name: str) -> int:
        """A counter's value ("I_CNT")."""
    def component(self, name: str) -> int:
        """Any named block's output (register, core, counter, comparator, ROM, multiplexer)."""
    def names(self) -> list[Tuple[str, str, int]]:
        """Every name the lookups take, as (name, kind, width)."""
    @property
    def state(self) -> str:
        """The controller state's name."""
    @property
    def done(self) -> bool:
        """Whether the controller is in DONE."""
    @property
    def cycles(self) -> int:
        """Cycles since reset (or START), stopping at DONE."""
    def load_points(self, points: Points) -> None:
        """Loads the ROMs with nine points directly."""
    def set_port(self, name: str, value: int) -> None:
        """Drives an input port of the loadable unit (rom_ports=True): START, ROM_WE,
        ROM_ADDR, ROM_X, ROM_Y, ROM_Z, for the following edges."""
    def run_to_done(self, max_cycles: int = 1_000_000) -> Result:
        """Ticks until DONE (at most max_cycles edges) and returns the result."""
    def output(self) -> Result:
        """The result as it stands (final once done)."""
