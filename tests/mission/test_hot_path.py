"""The compiled time loop allocates nothing per step: Numba's own allocation counter over 200 and over 4000
steps gives the same count (the few allocations are the unboxing of the arguments at the call)."""

import json
import os
import subprocess
import sys

CHILD = r"""
import json
from numba.core.runtime import rtsys
from tiltwing.config import load_aircraft, load_scenario
from tiltwing.timeloop import Simulation
sim = Simulation(load_aircraft(), load_scenario())
sim.run_chunk(7000)  # rotor at speed, controller on
counts = []
for n in (200, 4000):
    a = rtsys.get_allocation_stats().alloc
    sim.run_chunk(n)
    counts.append(rtsys.get_allocation_stats().alloc - a)
print(json.dumps(counts))
"""


def test_no_allocation_per_step():
    env = dict(os.environ, NUMBA_NRT_STATS="1")
    out = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True, check=True)
    few, many = json.loads(out.stdout.strip().splitlines()[-1])
    assert many == few  # independent of the number of steps (and of the 20x more records written)
    assert few < 200  # argument unboxing only
