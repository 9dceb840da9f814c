"""The numbers of docs/control.md section 7 and docs/model.md (fuselage pitch): the paper's flight flown by the
reference aircraft with fuselage.pitch = true and a 3 m^2 tail at 6 m, for attitude-loop frequencies w_n.

    PYTHONPATH=src .venv/bin/python scripts/pitch_numbers.py [w_n ...]   (default: 4 6 8 rad/s)
    PYTHONPATH=src .venv/bin/python scripts/pitch_numbers.py --xc142a     (the XC-142A class with an assumed tail)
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


#: assumed (not from a source): a 15 m^2 tail 9 m behind the CM, 1.5 m above it, a 30 kN tail rotor, the gear's
#: contacts 4 m either side of the CM
XC142A_TAIL = dict(area_m2=15.0, arm_m=9.0, height_m=1.5, lift_slope_per_rad=4.0, elevator_tau=0.5,
                   rotor_thrust_max_N=3.0e4)


def xc142a():
    from importlib.resources import files

    data = files("tiltwing") / "data"
    d = load_aircraft(data / "xc142a_aircraft.toml").model_dump(mode="json")
    d["fuselage"]["pitch"] = True
    d["landing_gear"]["pitch_arm_m"] = 4.0
    d["tail"].update(XC142A_TAIL)
    ds = simulate(aircraft_from_dict(d), load_scenario(data / "xc142a_flight.toml"), check=False)
    t, a = ds.time.values, ds.attitude.values
    i = int(np.argmax(np.abs(a)))
    print(f"XC-142A class with pitch: max |attitude| {abs(a[i]):.2f} deg at {t[i]:.2f} s; speed at the end "
          f"{ds.speed_kt.values[-1]:.1f} kt; max |tail rotor thrust| {np.abs(ds.tail_rotor_thrust.values).max():.0f} N, "
          f"max |elevator| {np.abs(ds.elevator.values).max():.1f} deg")


if __name__ == "__main__":
    if sys.argv[1:] == ["--xc142a"]:
        xc142a()
    else:
        main([float(x) for x in sys.argv[1:]] or [4.0, 6.0, 8.0])
