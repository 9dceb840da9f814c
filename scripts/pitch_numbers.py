"""The numbers of docs/control.md section 7 and docs/model.md (fuselage pitch): the paper's flight flown by the
reference aircraft with fuselage.pitch = true and a 3 m^2 tail at 6 m, for attitude-loop frequencies w_n.

    PYTHONPATH=src .venv/bin/python scripts/pitch_numbers.py [w_n ...]   (default: 4 6 8 rad/s)
"""

import sys

import numpy as np

from tiltwing.api import simulate
from tiltwing.config import aircraft_from_dict, load_aircraft, load_scenario

TAIL = dict(area_m2=3.0, arm_m=6.0, height_m=1.0, lift_slope_per_rad=4.0, elevator_tau=0.5,
            rotor_thrust_max_N=5000.0)


def pitched_aircraft(omega=None):
    d = load_aircraft().model_dump(mode="json")
    d["fuselage"]["pitch"] = True
    d["tail"].update(TAIL)
    if omega is not None:
        d["pitch_control"]["omega_rad_s"] = omega
    return aircraft_from_dict(d)


def main(omegas):
    for w in omegas:
        ds = simulate(pitched_aircraft(w), load_scenario(), check=False)
        t, a = ds.time.values, ds.attitude.values
        i = int(np.argmax(np.abs(a)))
        end = len(t) - 1
        print(f"w_n = {w:g} rad/s: max |attitude| {abs(a[i]):.2f} deg at {t[i]:.2f} s; at 30 s altitude "
              f"{ds.altitude_ft.values[end]:.2f} ft, speed {ds.speed_kt.values[end]:.2f} kt; peak thrust "
              f"{ds.thrust.values.max() / 1e3:.2f} kN; max |elevator| {np.abs(ds.elevator.values).max():.1f} deg, "
              f"max |tail rotor thrust| {np.abs(ds.tail_rotor_thrust.values).max():.0f} N")


if __name__ == "__main__":
    main([float(x) for x in sys.argv[1:]] or [4.0, 6.0, 8.0])
