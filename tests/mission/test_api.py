"""The Python API: simulate() is a pure function of picklable inputs, so flights can run side by side."""

import multiprocessing as mp
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import tiltwing


def _fly(args):
    aircraft, scenario = args
    ds = tiltwing.simulate(aircraft, scenario)
    return ds.altitude.values, ds.flap.values


def test_simulate_in_worker_processes_matches_in_process():
    ac = tiltwing.load_aircraft()
    cases = [tiltwing.scenario_from_dict({"solver": {"end_time_s": 6.5}}),
             tiltwing.scenario_from_dict({"solver": {"end_time_s": 6.5}, "controller": {"altitude_omega_rad_s": 2.5}})]
    inputs = [pickle.loads(pickle.dumps((ac, sc))) for sc in cases]
    assert inputs[0][0] == ac and inputs[0][1] == cases[0]
    with ProcessPoolExecutor(max_workers=2, mp_context=mp.get_context("spawn")) as pool:
        remote = list(pool.map(_fly, inputs))
    for (alt_r, flap_r), args in zip(remote, inputs):
        alt, flap = _fly(args)
        assert np.array_equal(alt_r, alt) and np.array_equal(flap_r, flap)
    # the two scenarios differ, so the runs really were separate (no shared state)
    assert not np.array_equal(remote[0][0], remote[1][0])


def test_import_compiles_nothing():
    import subprocess
    import sys

    code = ("import tiltwing, tiltwing.assembly as a, tiltwing.timeloop as s; "
            "print(len(a.rhs.signatures) + len(s.advance.signatures))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "0"
