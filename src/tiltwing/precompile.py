"""The install-time compile of the flight's kernels, in stages, each in its own process (``tiltwing compile``).

Numba keeps in memory everything it has compiled in a process (each kernel's module, machine code and typing
results), so one process compiling the whole flight peaks at the sum over every kernel. Here each stage
compiles a part of the flight in a child process, in dependency order, into the shared on-disk cache: a stage
loads what the stages before it compiled (the machine code and the module a caller links, not the compiler's
intermediate results), so the peak is the largest stage's, not the sum. The stages call the kernels from Python
with the flight's own argument types, so the caller's compile finds them in the cache:

    checks    the configuration checks' and the model builder's multibody kernels (api.check_inputs)
    rotor     plant.kinematics, plant.rotor_loads (blade aerodynamics and sections)
    airframe  plant.wing_stage, fuselage_stage, structure_stage
    plant     plant.plant_loads, plant_accelerations (the generalized forces, inflow, the driven solve)
    control   flight_control.references, controller_output, controller_rates
    rhs       assembly.rhs (links the above)
    flight    a 0.05 s simulate(): timeloop.advance and its recording, event and health kernels

``python -m tiltwing.precompile STAGE`` runs one stage in this process; run_stages() runs them all in children.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

STAGE_NAMES = ("checks", "rotor", "airframe", "plant", "control", "rhs", "flight")


def _state():
    """The packaged flight's model, work space and initial state."""
    from .config import load_aircraft, load_scenario
    from .timeloop import Simulation

    s = Simulation(load_aircraft(), load_scenario())
    return s.model, s.work, s.y.copy()


def run_stage(name: str) -> None:
    """Compile (or load) the kernels of stage ``name`` in this process (module docstring)."""
    from . import plant
    from .config import load_aircraft, load_scenario

    if name == "checks":
        from .api import check_inputs

        check_inputs(load_aircraft(), load_scenario())
        return
    if name == "flight":
        from .api import simulate

        simulate(None, {"solver": {"end_time_s": 0.05}}, check=False)
        return
    m, w, y = _state()
    a = m.addr
    if name == "rotor":
        plant.kinematics(m, w, y)
        plant.rotor_loads(m, w, y, w.ydot[a.aero:a.inflow])
    elif name == "airframe":
        plant.kinematics(m, w, y)
        plant.wing_stage(m, w, y)
        plant.fuselage_stage(m, w)
        plant.structure_stage(m, w, y)
    elif name == "plant":
        plant.plant_loads(m, w, y)
        plant.plant_accelerations(m, w, y, w.u)
    elif name == "control":
        from .flight_control import controller_output, controller_rates, references

        r = references(m.schedule, 0.0)
        controller_output(m, w, 0.0, y, r)
        controller_rates(m, w, y, r)
    elif name == "rhs":
        from .assembly import rhs

        rhs(m, w, 0.0, y)
    else:
        raise ValueError(f"unknown compile stage {name!r}: one of {', '.join(STAGE_NAMES)}")


def stage_process(name: str, env: dict | None = None) -> tuple[float, float, float]:
    """Run stage ``name`` in a child process: (wall s, CPU s, peak resident MB of the child)."""
    package_parent = str(Path(__file__).resolve().parents[1])  # the child imports this very package
    env = dict(os.environ if env is None else env)
    env["PYTHONPATH"] = os.pathsep.join([package_parent] + [p for p in [env.get("PYTHONPATH")] if p])
    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, "-m", "tiltwing.precompile", name], env=env)
    _, status, ru = os.wait4(p.pid, 0)
    if status != 0:
        raise RuntimeError(f"the compile stage {name!r} failed (exit status {os.waitstatus_to_exitcode(status)})")
    return time.perf_counter() - t0, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024


def run_stages(env: dict | None = None, report=None) -> dict[str, tuple[float, float, float]]:
    """Every stage in its own child, in order; ``report(name, (wall, cpu, peak))`` after each."""
    out = {}
    for name in STAGE_NAMES:
        out[name] = stage_process(name, env)
        if report is not None:
            report(name, out[name])
    return out


if __name__ == "__main__":
    run_stage(sys.argv[1])
