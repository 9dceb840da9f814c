"""The XC-142A-class aircraft's flight numbers quoted in docs/model.md ("The XC-142A-class aircraft").

    PYTHONPATH=src .venv/bin/python scripts/xc142a_numbers.py

Flies data/xc142a_aircraft.toml through data/xc142a_flight.toml and prints the hover power against momentum
theory and the installed power, and the cruise power at 200 kt scaled to the published maximum speed.
"""

from importlib.resources import files

import numpy as np

from tiltwing.config import KT, load_aircraft, load_scenario
from tiltwing.timeloop import simulate

HP = 745.7  # W per shaft horsepower
INSTALLED_W = 4 * 2850.0 * HP  # four T64-GE-1 of 2,850 shp (Jane's 1966-67)
V_MAX_KT, RHO_20KFT = 375.0, 0.6527  # published maximum level speed at 20,000 ft; ISA density there (kg/m^3)

d = files("tiltwing") / "data"
ac = load_aircraft(d / "xc142a_aircraft.toml")
ds = simulate(ac, load_scenario(d / "xc142a_flight.toml"))
t = ds.time.values
h, c = (t >= 17.0) & (t <= 20.0), t >= 65.0
T, P = ds.thrust.values[h].mean(), ds.rotor_power.values[h].mean()
rho = ac.air.density_kg_m3
ideal = T * np.sqrt(T / (2.0 * rho * ac.n_rotors * ac.disk_area_m2))
print(f"hover at 50 ft: thrust {T / 1e3:.1f} kN (weight {ac.weight_N / 1e3:.1f} kN), shaft power {P / 1e6:.2f} MW "
      f"= {P / INSTALLED_W:.0%} of the installed {INSTALLED_W / 1e6:.2f} MW; ideal {ideal / 1e6:.2f} MW, "
      f"figure of merit {ideal / P:.2f}; disk loading {T / (ac.n_rotors * ac.disk_area_m2):.0f} N/m^2; at a "
      f"figure of merit 0.75: {ideal / 0.75 / 1e6:.2f} MW = {ideal / 0.75 / INSTALLED_W:.0%} of the installed")
V, Pc = ds.speed_kt.values[c].mean(), ds.rotor_power.values[c].mean()
scaled = Pc * (V_MAX_KT / V) ** 3 * RHO_20KFT / rho
print(f"cruise: {V:.1f} kt at sea level with {Pc / 1e6:.2f} MW; scaled as rho V^3 to {V_MAX_KT:.0f} kt at "
      f"20,000 ft: {scaled / 1e6:.2f} MW = {scaled / INSTALLED_W:.0%} of the installed sea-level power")
print(f"peak shaft power {ds.rotor_power.values.max() / 1e6:.2f} MW, peak thrust {ds.thrust.values.max() / ac.weight_N:.2f} "
      f"weights, altitude after 20 s {ds.altitude_ft.values[t >= 20].min():.1f} to {ds.altitude_ft.values[t >= 20].max():.1f} ft, "
      f"speed at 70 s {ds.speed_kt.values[-1]:.1f} kt ({ds.speed_kt.values[-1] * KT:.1f} m/s)")
