"""Where a cold compile's memory goes: assembly.rhs compiled alone in this process, the resident set at the end of
each code library's finalize (Numba's per-function compile), what gc and malloc_trim give back, and the size of
what the libraries keep (optimised bitcode, machine code). With --toy first: the LLVM instructions of a one-line
kernel taking the model and its work space, and of the Python wrapper Numba compiles beside it, and how
many arguments the two are once flattened.

    PYTHONPATH=<checkout>/src NUMBA_CACHE_DIR=$(mktemp -d) .venv/bin/python benchmarks/probe_rhs_compile.py [--toy]

Run on an empty NUMBA_CACHE_DIR (else it loads instead of compiling). Reads private attributes of Numba's code
libraries (numba.core.codegen), for measurement only.
"""

import ctypes
import gc
import sys
import time

from numba import njit
from numba.core import codegen
from numba.core.registry import CPUDispatcher


def rss_mb() -> float:
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:")) / 1024


GROWTH = []  # (library, MB before its finalize, MB after)
_finalize = codegen.CPUCodeLibrary.finalize


def _recorded_finalize(self):
    before = rss_mb()
    _finalize(self)
    GROWTH.append((self.name, before, rss_mb()))


def flattened(value) -> int:
    """How many LLVM arguments Numba passes for ``value`` (named tuples and arrays flattened into their fields)."""
    from numba import typeof
    from numba.core.registry import cpu_target

    def count(t):
        return sum(count(x) for x in t) if isinstance(t, tuple) else 1

    return count(cpu_target.target_context.data_model_manager[typeof(value)].get_argument_type())


def toy(model, work) -> None:
    print(f"arguments once flattened: the model {flattened(model)}, the work space {flattened(work)}")

    @njit(_nrt=False)
    def leaf(m, w, i):
        w.ydot[i] = m.air.rho

    leaf(model, work, 0)
    module = leaf.overloads[leaf.signatures[0]].library._final_module
    for f in module.functions:
        if not f.is_declaration:
            n = sum(len(list(b.instructions)) for b in f.blocks)
            kind = "Python wrapper" if f.name.startswith("_ZN7cpython") else "C wrapper" if f.name.startswith(
                "cfunc") else "kernel"
            print(f"toy {kind:15s} {n:6d} LLVM instructions")


if __name__ == "__main__":
    import tiltwing
    from tiltwing.assembly import rhs
    from tiltwing.timeloop import Simulation

    sim = Simulation(tiltwing.load_aircraft(), tiltwing.load_scenario())
    if "--toy" in sys.argv:
        toy(sim.model, sim.work)
    codegen.CPUCodeLibrary.finalize = _recorded_finalize
    start, t0 = rss_mb(), time.process_time()
    rhs(sim.model, sim.work, 0.0, sim.y.copy())
    cpu, end = time.process_time() - t0, rss_mb()
    print(f"rhs compiled: {cpu:.1f} s CPU, {len(GROWTH)} libraries finalized, resident {start:.0f} -> {end:.0f} MB")
    steps = sorted(((b - (GROWTH[i - 1][2] if i else start)) + (a - b), n) for i, (n, b, a) in enumerate(GROWTH))
    print("largest growth per library (MB, with the typing and lowering before it):",
          ", ".join(f"{n} {d:.0f}" for d, n in steps[::-1][:8]))
    libc = ctypes.CDLL("libc.so.6")
    gc.collect()
    libc.malloc_trim(0)
    print(f"after gc.collect and malloc_trim: {rss_mb():.0f} MB")
    libraries = [c.library for d in gc.get_objects() if type(d) is CPUDispatcher for c in d.overloads.values()]
    bitcode = sum(len(L._final_module.as_bitcode()) for L in libraries if L._final_module is not None)
    machine = sum(len(L._compiled_object or b"") for L in libraries if hasattr(L, "_compiled_object"))
    print(f"{len(libraries)} libraries keep {bitcode / 1e6:.1f} MB of optimised bitcode, {machine / 1e6:.1f} MB of "
          "machine code")
