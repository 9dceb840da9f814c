"""The conversion corridor: where steady flight exists over wing tilt and speed, and why it ends (glue).

At each point (tilt delta, speed V) of a grid the collective is trimmed for vertical balance a_z = 0 with the
rotor periodic (trim.solve_collective); what is left is the horizontal acceleration available
a_x(delta, V) (trim.py). Steady level flight is the contour a_x = 0; a_x > 0 is steadily accelerating flight,
a_x < 0 decelerating. A point lies outside the corridor, with the first reason found, when

    no vertical balance : the trim does not exist within the collective limits (trim.TrimError)
    collective limit    : theta_0 outside [collective_min_deg, collective_max_deg] (scenario controller)
    thrust limit        : C_T / sigma > DEFAULT_CT_OVER_SIGMA_MAX (config/scenario.py; the rotor's stall)
    power               : shaft power P > P_available (an input: the aircraft file holds no engine)
    flap stops          : a blade reaches its droop or up stop within the revolution
    wing stall          : |alpha_wing| > alpha_stall, the wing airfoil table's angle of maximum C_l

The first five end steady flight ("exists"); wing stall does not (the stalled wing still carries its drag
and some lift; without the rotor slipstream over the wing, the paper's model and the packaged default, nothing
keeps it unstalled through the conversion), so it is drawn as a boundary inside the region ("inside" excludes
it). The chart is the one drawn for the
CL-84 and XC-142 (tilt against speed, the wing-stall boundary on the low-speed side and the power boundary on
the high-speed side; e.g. McCormick, Aerodynamics of V/STOL Flight, 1967,
ch. 7). Rows of constant tilt are continued in speed from the last point, and run side by side on Dask (the
sweep engine's local cluster of processes, or a client the caller gives).
Units: SI inside; the dataset in kt, deg, kW, g (labelled).
"""

from __future__ import annotations

import os

import numpy as np
import xarray as xr

from . import periodic
from .layout import OUT
from .trim import DEG, KT, Condition, TrimError, aircraft_omega, solve_collective

REASONS = ("inside", "no vertical balance", "collective limit", "thrust limit", "power", "flap stops",
           "wing stall")
CORRIDOR_ACCEL_TOL = 1e-2  # m/s^2: enough for a chart (1e-3 g)
CORRIDOR_STEP_S = 1.8e-3  # s: below the 2.29 ms stability limit; the periodic loads do not depend on the step
FIELDS = ("collective_deg", "CT_over_sigma", "power_kW", "wing_alpha_deg", "flap_max_deg", "accel_x_g",
          "wing_lift_share")


def wing_stall_angle(aircraft) -> float:
    """The wing airfoil table's angle of maximum C_l at its lowest Mach number, in (0, 30) deg (rad)."""
    from .model import wing_group

    af = wing_group(aircraft).airfoil
    sel = (af.alpha > 0) & (af.alpha < 30 * DEG)
    return float(af.alpha[sel][np.argmax(af.cl[0][sel])])


def _point(aircraft, rig, cond, y):
    """(fields, reason, state) of one corridor point; y is the warm start (or None)."""
    try:
        t = solve_collective(aircraft, cond, rig=rig, y=y, tol=CORRIDOR_ACCEL_TOL)
    except (TrimError, FloatingPointError):
        return {k: np.nan for k in FIELDS}, "no vertical balance", None
    d, a = t.mean.diag, rig.layout.addr
    X = t.mean.states
    vt = cond.omega * aircraft.rotor.radius_m
    ct_s = d[OUT.thrust] / (aircraft.air.density_kg_m3 * aircraft.disk_area_m2 * vt * vt * aircraft.solidity)
    beta = X[:, a.q + a.flap]
    fields = dict(collective_deg=t.collective / DEG, CT_over_sigma=ct_s, power_kW=d[OUT.rotor_power] / 1e3,
                  wing_alpha_deg=d[OUT.wing_alpha] / DEG, flap_max_deg=float(np.abs(beta).max()) / DEG,
                  accel_x_g=t.mean.accel_x / aircraft.air.gravity_m_s2,
                  wing_lift_share=d[OUT.wing_Fz] / aircraft.weight_N, beta=(beta.min(), beta.max()))
    return fields, None, t.state.copy()


def _reason(fields, limits) -> str:
    if not np.isfinite(fields["collective_deg"]):
        return "no vertical balance"
    lo, hi = limits["collective_deg"]
    if not lo <= fields["collective_deg"] <= hi:
        return "collective limit"
    if fields["CT_over_sigma"] > limits["CT_over_sigma"]:
        return "thrust limit"
    if fields["power_kW"] > limits["power_kW"]:
        return "power"
    b_lo, b_hi = fields["beta"]
    if b_lo <= limits["flap_rad"][0] or b_hi >= limits["flap_rad"][1]:
        return "flap stops"
    if abs(fields["wing_alpha_deg"]) > limits["wing_alpha_deg"]:
        return "wing stall"
    return "inside"


def corridor_row(aircraft, tilt_deg: float, speeds_kt, limits, omega: float):
    """One row of constant tilt, continued in speed: (n_speeds, len(FIELDS)) values and reasons."""
    rig = periodic.make_rig(aircraft, omega, max_step=CORRIDOR_STEP_S, periodic_tol=1e-3, max_rev=20)
    vals, reasons, y = np.full((len(speeds_kt), len(FIELDS)), np.nan), [], None
    for i, v in enumerate(speeds_kt):
        cond = Condition(speed=v * KT, climb=0.0, tilt=tilt_deg * DEG, omega=omega)
        if y is not None:
            y[rig.layout.addr.qdot + rig.layout.addr.x] = cond.speed
        fields, why, y = _point(aircraft, rig, cond, y)
        vals[i] = [fields[k] for k in FIELDS]
        reasons.append(why or _reason(fields, limits))
    return vals, reasons


def corridor_limits(aircraft, power_available_kW: float) -> dict:
    from .config import DEFAULT_CT_OVER_SIGMA_MAX, load_scenario

    c = load_scenario().controller
    r = aircraft.rotor
    return dict(collective_deg=(c.collective_min_deg, c.collective_max_deg), CT_over_sigma=DEFAULT_CT_OVER_SIGMA_MAX,
                power_kW=power_available_kW, wing_alpha_deg=wing_stall_angle(aircraft) / DEG,
                flap_rad=(r.droop_stop_deg * DEG, r.up_stop_deg * DEG))


def corridor(aircraft=None, tilts_deg=None, speeds_kt=None, power_available_kW: float | None = None,
             workers: int | None = None, rotor_speed_rad_s: float | None = None, client=None) -> xr.Dataset:
    """The corridor dataset over tilts_deg x speeds_kt (defaults: 0-90 deg by 10, 0-220 kt by 20).
    power_available_kW: the installed power (default: twice the trimmed hover power, an assumption the
    dataset records). workers: processes of the local Dask cluster (default: the cores); client: a
    distributed.Client to run the rows on instead (a cluster's scheduler)."""
    from .config import load_aircraft

    aircraft = aircraft or load_aircraft()
    tilts = np.arange(0.0, 90.1, 10.0) if tilts_deg is None else np.asarray(tilts_deg, float)
    speeds = np.arange(0.0, 220.1, 20.0) if speeds_kt is None else np.asarray(speeds_kt, float)
    omega = rotor_speed_rad_s or aircraft_omega(aircraft)
    for d in tilts:
        if not 0.0 <= d <= 90.0:
            raise TrimError(f"tilt_deg = {d:g}: the wing tilt must be within [0, 90] deg", "tilt_deg", d, 90.0)
    from .trim import check_condition

    for v in (speeds.min(), speeds.max()):
        check_condition(aircraft, Condition(speed=v * KT, tilt=0.0, omega=omega))
    if power_available_kW is None:
        hover = solve_collective(aircraft, Condition(omega=omega))
        power_available_kW = 2.0 * hover.mean.diag[OUT.rotor_power] / 1e3
    limits = corridor_limits(aircraft, power_available_kW)
    rows = _run_rows(aircraft, tilts, speeds, limits, omega, workers, client)
    return _dataset(tilts, speeds, rows, limits)


def _run_rows(aircraft, tilts, speeds, limits, omega, workers, client=None):
    """The rows, one task each (a row is continued in speed, so it is the unit of work): on the caller's Dask
    client, else on the sweep engine's local cluster (sweep/engine.py) of ``workers`` processes; in this
    process when one worker (or one row) is asked for."""
    args = (speeds, limits, omega)
    if client is not None:
        return client.gather(client.map(corridor_row, [aircraft] * len(tilts), list(tilts),
                                        *[[a] * len(tilts) for a in args], pure=False))
    workers = min(workers or os.cpu_count() or 1, len(tilts))
    if workers <= 1:
        return [corridor_row(aircraft, d, *args) for d in tilts]
    from distributed import Client

    from .sweep.engine import local_cluster

    with local_cluster(workers) as cluster, Client(cluster) as own:
        return _run_rows(aircraft, tilts, speeds, limits, omega, workers, client=own)


UNITS = dict(collective_deg="deg", CT_over_sigma="1", power_kW="kW", wing_alpha_deg="deg", flap_max_deg="deg",
             accel_x_g="g", wing_lift_share="1")


def _dataset(tilts, speeds, rows, limits) -> xr.Dataset:
    dims = ("tilt_deg", "speed_kt")
    data = {k: (dims, np.array([r[0][:, i] for r in rows]), {"units": UNITS[k]}) for i, k in enumerate(FIELDS)}
    reasons = np.array([r[1] for r in rows], dtype=object)
    data["reason"] = (dims, reasons, {"long_name": "inside, or the first limit the point breaks",
                                      "flag_meanings": " ".join(x.replace(" ", "_") for x in REASONS)})
    data["exists"] = (dims, np.isin(reasons, ("inside", "wing stall")),
                      {"long_name": "steady flight within the rotor, collective, power and flap limits"})
    data["inside"] = (dims, reasons == "inside", {"long_name": "steady flight within every limit, wing unstalled"})
    ds = xr.Dataset(data, coords={"tilt_deg": ("tilt_deg", tilts, {"units": "deg"}),
                                  "speed_kt": ("speed_kt", speeds, {"units": "kt"})})
    ds.accel_x_g.attrs["long_name"] = "horizontal acceleration available with a_z = 0 (0: steady level flight)"
    ds.attrs.update(power_available_kW=limits["power_kW"], CT_over_sigma_max=limits["CT_over_sigma"],
                    wing_stall_deg=limits["wing_alpha_deg"], collective_limits_deg=list(limits["collective_deg"]),
                    flap_stops_deg=[x / DEG for x in limits["flap_rad"]])
    return ds


LEVEL_ACCEL_G = 1e-9
"""g: a grid point whose acceleration is below this is level flight itself (its sign is round-off)."""


def level_flight_line(ds: xr.Dataset) -> xr.Dataset:
    """Tilt of steady level flight (a_x = 0) at each speed: linear interpolation of a_x between grid tilts
    (the first sign change from the highest tilt down; NaN where none)."""
    out = np.full(len(ds.speed_kt), np.nan)
    a = ds.accel_x_g.values
    t = ds.tilt_deg.values
    for j in range(len(ds.speed_kt)):
        for i in range(len(t) - 1, 0, -1):
            a0, a1 = a[i - 1, j], a[i, j]
            if np.isfinite(a0) and abs(a0) <= LEVEL_ACCEL_G and np.isfinite(a1):
                out[j] = t[i - 1]  # a grid point is level to round-off (the trimmed hover: a_x ~ 1e-16 g)
                break
            if np.isfinite(a0) and np.isfinite(a1) and (a0 > 0) != (a1 > 0):
                out[j] = t[i - 1] + (t[i] - t[i - 1]) * a0 / (a0 - a1)
                break
    return xr.Dataset({"level_tilt_deg": ("speed_kt", out, {"units": "deg"})}, coords={"speed_kt": ds.speed_kt})
