"""The optimised LLVM IR of the right-hand side and of the time loop as compiled (or loaded from the cache) by the
checkout on PYTHONPATH, with the names that change from one compile to the next normalised: two checkouts whose
outputs are the same file run the same machine code (a change of Numba options shown not to cost speed).

    PYTHONPATH=<checkout A>/src .venv/bin/python benchmarks/kernel_ir.py a.ll
    PYTHONPATH=<checkout B>/src .venv/bin/python benchmarks/kernel_ir.py b.ll
    cmp a.ll b.ll

Normalised: mangled function names (they carry Numba's compile counter and its option flags), the names of
constants and exception buffers, and the version numbers of Numba's inlined variables. Reads Numba's linking
module of each kernel (a private attribute of its code library).
"""

import re
import sys

import tiltwing
from tiltwing import timeloop
from tiltwing.assembly import rhs

NAMES = [(r"_ZN[0-9A-Za-z_$]+", "SYM"), (r"cfunc\.SYM", "SYM"), (r"picklebuf\.[0-9a-f]+(\.[0-9]+)*", "PB"),
         (r"\.const\.[A-Za-z0-9_.$]+", "CONST"), (r"\.bytes\.-?[0-9]+", "BYTES"), (r"_v[0-9]+_", "_vN_")]


def normalised_ir(dispatcher) -> str:
    """The kernel's module, one function after another in the order of their normalised text."""
    module = dispatcher.overloads[dispatcher.signatures[0]].library._shared_module
    texts = []
    for f in module.functions:
        if not f.is_declaration:
            text = str(f)
            for pattern, name in NAMES:
                text = re.sub(pattern, name, text)
            texts.append(text)
    return "\n".join(sorted(texts))


if __name__ == "__main__":
    sim = timeloop.Simulation(tiltwing.load_aircraft(), tiltwing.load_scenario())
    rhs(sim.model, sim.work, 0.0, sim.y.copy())
    sim.run_chunk(5)
    with open(sys.argv[1], "w") as out:
        for d in (rhs, timeloop.advance):
            out.write(normalised_ir(d) + "\n")
