"""The Numba options of the glue kernels that only other compiled kernels call (plant.py, flight_control.py).

Numba compiles, beside every kernel, a Python wrapper that unboxes each argument from its Python object and
boxes the result, and a C wrapper for first-class function calls. For a kernel taking the model and its work
space (assembly.Model, assembly.Work: nested named tuples of 1059 scalars and array fields once flattened)
the Python wrapper is some 3000 LLVM instructions against the few of the kernel itself, and it is compiled,
optimised and kept in memory once per kernel. ``inner`` leaves both wrappers out: the kernel's own code and
its calls from other kernels are unchanged, so the compiled flight is the same bit for bit.

A kernel without its Python wrapper cannot be called from Python: Numba gives it a null entry point and the
interpreter crashes. tests/reliability/test_inner_kernels.py checks that every ``inner`` kernel is called only
from inside compiled kernels, in the package, the tests, the benchmarks and the scripts.
"""

from numba import njit


def inner(fn):
    """``fn`` compiled (cached, without the reference-counting runtime) for calls from compiled kernels only."""
    return njit(cache=True, _nrt=False, no_cpython_wrapper=True, no_cfunc_wrapper=True)(fn)
