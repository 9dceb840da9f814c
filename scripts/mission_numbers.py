"""Every number docs/mission.md (and the "as flown" part of docs/control.md) quotes from the paper's flight.

Flies the packaged flight (``tiltwing.simulate()``: the reference aircraft and ``paper_flight.toml``) and prints
the numbers in markdown, each with how it is measured, so the pages can be regenerated:

    .venv/bin/python scripts/mission_numbers.py                  # the flight (about 15 s, compile cached)
    .venv/bin/python scripts/mission_numbers.py --extra          # + the runs the pages compare with (~1 min)
    .venv/bin/python scripts/mission_numbers.py --nc out/results.nc   # read a results file instead of flying

``--extra`` flies the alternatives the pages argue against: no lag spring (spin-up only), a single constant
tilt rate, and the slower collective gains of docs/control.md section 4 (climb only).
"""

from __future__ import annotations

import argparse

import numpy as np

G = 9.80665
KT = 0.514444  # m/s per knot


def at(ds, name, t):
    return float(np.interp(t, ds.time.values, ds[name].values))


def first(t, mask):
    """First time where mask holds (None if never)."""
    return float(t[np.argmax(mask)]) if np.any(mask) else None


def solidity(ds):
    """Rotor solidity of the aircraft the results file says was flown."""
    import tomllib

    from tiltwing import aircraft_from_dict

    return aircraft_from_dict(tomllib.loads(ds.attrs["aircraft_toml"])).solidity


def rev_period(ds, t0):
    return 2 * np.pi / at(ds, "rotor_speed", t0)


def one_per_rev(t, psi, flap, t0, t1):
    """1/rev amplitude of the flap over [t0, t1): a least-squares fit a0 + a1 (t - tm) + c cos(psi) + s sin(psi)
    over each whole revolution in the window (the linear term takes the drift of the mean out); returns the
    mean of sqrt(c^2 + s^2) over those revolutions and their (min, max)."""
    amps = []
    m = (t >= t0) & (t < t1)
    tw, pw, fw = t[m], psi[m], flap[m]
    p0 = pw[0]
    n_rev = int((pw[-1] - p0) // (2 * np.pi))
    for k in range(n_rev):
        r = (pw >= p0 + 2 * np.pi * k) & (pw < p0 + 2 * np.pi * (k + 1))
        tt, pp, ff = tw[r], pw[r], fw[r]
        A = np.column_stack([np.ones_like(tt), tt - tt.mean(), np.cos(pp), np.sin(pp)])
        c, *_ = np.linalg.lstsq(A, ff, rcond=None)
        amps.append(np.hypot(c[2], c[3]))
    amps = np.array(amps)
    return amps.mean(), amps.min(), amps.max()


def flight_numbers(ds):
    t = ds.time.values
    M = float(ds.attrs["total_mass_kg"])
    W = M * G
    alt = ds.altitude_ft.values
    spd = ds.speed_kt.values
    T = ds.thrust.values
    tilt = ds.tilt.values
    wing_z = ds.wing_force_z.values
    psi = ds.azimuth.values
    flap0 = ds.flap.values[:, 0]
    target = float(ds.attrs.get("cruise_speed_kt", 200.0))

    print("## Checks: the flight's headline numbers\n")
    print(f"- altitude at 12 s: {at(ds, 'altitude_ft', 12.0):.2f} ft; at 30 s: {at(ds, 'altitude_ft', 30.0):.1f} ft;"
          f" speed at 30 s: {at(ds, 'speed_kt', 30.0):.2f} kt; peak thrust {T.max() / 1e3:.2f} kN")
    print(f"- total mass {M:.0f} kg, weight W = {W / 1e3:.2f} kN\n")

    print("## Table 1 as flown\n")
    print(f"- rotor speed at 5 s: {at(ds, 'rotor_speed', 5.0):.3f} rad/s; max |altitude| up to 6 s: "
          f"{np.abs(ds.altitude.values[t <= 6.0]).max() * 1e3:.2f} mm (on the gear)")
    lift_off = first(t, (t >= 6.0) & (ds.altitude.values > 0.01))
    print(f"- lift-off (altitude above its start > 1 cm, as tests/mission): {lift_off:.2f} s; gear force first zero: "
          f"{first(t, (t >= 6.0) & (ds.gear_force_z.values <= 0.0)):.2f} s")
    h = (t >= 10.0) & (t <= 12.0)
    print(f"- hover 10-12 s: altitude {alt[h].min():.1f} to {alt[h].max():.1f} ft; at 12 s {at(ds, 'altitude_ft', 12.0):.1f} ft")
    t75 = first(t, tilt >= 75.0 - 1e-9)
    print(f"- tilt reaches 75 deg at {t75:.2f} s; tilt at 26 s {at(ds, 'tilt', 26.0):.3f} deg; peak tilt rate "
          f"12-21 s {ds.tilt_rate.values[(t > 12) & (t < 21)].max():.2f} deg/s; rate at 23.5 s "
          f"{at(ds, 'tilt_rate', 23.5):.2f} deg/s (mean 22-25 s {ds.tilt_rate.values[(t >= 22) & (t <= 25)].mean():.2f})")
    print(f"- tilt reaches 79 deg (the end of the blend to the speed law) at {first(t, tilt >= 79.0):.2f} s")
    hold = (t >= 12.0) & (t <= t75)
    print(f"- altitude hold, 12 s to 75 deg: {alt[hold].min():.2f} to {alt[hold].max():.2f} ft; max |altitude - 200 ft| "
          f"from 10 s to 75 deg: {np.abs(alt[(t >= 10.0) & (t <= t75)] - 200.0).max():.2f} ft")
    for f in (0.985, 0.99):
        tf = first(t, spd >= f * target)
        print(f"- speed first >= {f * target:.0f} kt ({f:.1%}): {tf:.2f} s")
    uc = ds.speed_command.values / KT
    t99c = first(t, uc >= 0.99 * target)
    print(f"- speed command: {uc.max():.1f} kt at most; first >= 99 % ({0.99 * target:.0f} kt) at "
          f"{t99c:.2f} s" if t99c is not None else f"- speed command: {uc.max():.1f} kt at most")
    print(f"- at 30 s: {at(ds, 'speed_kt', 30.0):.1f} kt, {at(ds, 'altitude_ft', 30.0):.1f} ft, collective "
          f"{at(ds, 'collective', 30.0):.1f} deg, thrust {at(ds, 'thrust', 30.0) / 1e3:.1f} kN\n")

    print("## Figure 4: flight path\n")
    i = int(np.argmax(wing_z > 0.5 * W))
    print(f"- wing carries half the weight (wing_force_z > W/2) first at {t[i]:.2f} s: tilt {tilt[i]:.1f} deg, "
          f"{spd[i]:.1f} kt, wing alpha {ds.wing_alpha.values[i]:.1f} deg")
    i = int(np.argmax(wing_z > W))
    print(f"- wing carries the full weight first at {t[i]:.2f} s: tilt {tilt[i]:.1f} deg, {spd[i]:.1f} kt, wing alpha "
          f"{ds.wing_alpha.values[i]:.1f} deg")
    print(f"- wing alpha at 26 s {at(ds, 'wing_alpha', 26.0):.1f} deg, at 30 s {at(ds, 'wing_alpha', 30.0):.1f} deg; "
          f"wing Z force / W at 30 s {at(ds, 'wing_force_z', 30.0) / W:.2f}")
    m = (t >= 12.5) & (t <= t75) & (ds.wing_airspeed.values > 1.0)
    print(f"- wing alpha, 12.5 s to 75 deg of tilt: {ds.wing_alpha.values[m].max():.0f} falling to "
          f"{ds.wing_alpha.values[m].min():.0f} deg\n")

    print("## Figure 5: required thrust\n")
    i = int(np.argmax(T))
    print(f"- peak thrust {T[i] / 1e3:.1f} kN = {T[i] / W:.2f} W at {t[i]:.2f} s")
    tc = ds.thrust_command.values
    on = tc >= tc.max() - 1e-6
    ct_sigma = tc.max() / W  # printed as weights; C_T/sigma follows from the config default
    print(f"- thrust command at its limit T_max = {tc.max() / 1e3:.1f} kN ({ct_sigma:.2f} W) from {t[on].min():.2f} s "
          f"to {t[on].max():.2f} s ({t[on].max() - t[on].min() + (t[1] - t[0]):.2f} s of records)")
    i = int(np.argmin(T))
    print(f"- minimum thrust {T[i] / 1e3:.1f} kN = {T[i] / W:.2f} W at {t[i]:.2f} s")
    yc = ds.altitude_command.values
    dt = t[1] - t[0]
    acc = np.gradient(np.gradient(yc, dt), dt)
    c = (t >= 6.0) & (t <= 10.0)
    print(f"- climb command y_c: peak acceleration +{acc[c].max() / G:.2f} g, {acc[c].min() / G:.2f} g (so T/W = "
          f"{1 + acc[c].max() / G:.2f} .. {1 + acc[c].min() / G:.2f} for a point mass); peak climb rate "
          f"{ds.w.values.max():.1f} m/s")
    hv = (t >= 11.0) & (t <= 12.0)
    sigma = solidity(ds)
    print(f"- hover 11-12 s: mean thrust {T[hv].mean() / 1e3:.1f} kN ({T[hv].mean() / W:.3f} W), C_T/sigma "
          f"{ds.CT.values[hv].mean() / sigma:.3f} (sigma = {sigma:.4f})")
    print("- conversion, thrust averaged over one revolution centred at t:\n")
    print("| t (s) | tilt (deg) | speed (kt) | T/W | wing Z force / W | wing alpha (deg) | collective (deg) |")
    print("|---|---|---|---|---|---|---|")
    for tc_ in np.arange(12.0, 30.01, 1.0):
        P = rev_period(ds, tc_)
        w = (t > tc_ - P / 2) & (t <= tc_ + P / 2)
        print(f"| {tc_:.0f} | {at(ds, 'tilt', tc_):.1f} | {at(ds, 'speed_kt', tc_):.0f} | {T[w].mean() / W:.2f} | "
              f"{wing_z[w].mean() / W:.2f} | {at(ds, 'wing_alpha', tc_):.1f} | {at(ds, 'collective', tc_):.1f} |")
    print()
    conv = (t >= 12.0) & (t <= 26.0)
    low = conv & (T < 0.1 * W)
    j = int(np.argmin(np.where(conv, T, np.inf)))
    print(f"- conversion minimum: {T[j] / 1e3:.1f} kN at {t[j]:.2f} s, tilt {tilt[j]:.1f} deg, wing alpha "
          f"{ds.wing_alpha.values[j]:.1f} deg; thrust below 0.1 W from {t[low].min():.2f} to {t[low].max():.2f} s "
          f"(tilt {tilt[low].min():.1f}-{tilt[low].max():.1f} deg)")
    d = (t >= t[j] - 0.5) & (t <= t[j] + 0.5)
    k = int(np.argmin(np.where(d, tc, np.inf)))
    print(f"- thrust command within 0.5 s of that minimum: lowest {tc[k] / 1e3:.1f} kN at {t[k]:.2f} s; wing Z force "
          f"{wing_z[j] / W:.2f} W at the thrust minimum; speed-law weight there {ds.speed_law_weight.values[j]:.2f}")
    fall = conv & (t <= t[j]) & (t >= t[j] - 1.0) & (T > W)
    if np.any(fall):
        k = np.where(fall)[0][-1]
        print(f"- the fall from 1 W to the minimum: {t[k]:.2f} to {t[j]:.2f} s, wing alpha {ds.wing_alpha.values[k]:.1f}"
              f" to {ds.wing_alpha.values[j]:.1f} deg")
    for a, b in ((60.0, 70.0),):
        m = conv & (tilt >= a) & (tilt <= b)
        print(f"- tilt {a:.0f}-{b:.0f} deg: thrust {T[m].mean() / W:.2f} W on average ({T[m].min() / W:.2f} to "
              f"{T[m].max() / W:.2f} W sample by sample)")
    m = (t >= 22.0) & (t <= 27.0)
    print(f"- 22-27 s: thrust {T[m].mean() / 1e3:.1f} kN on average ({T[m].min() / 1e3:.1f} to {T[m].max() / 1e3:.1f})")
    m = t >= 29.8
    print(f"- last 0.2 s: thrust {T[m].mean() / 1e3:.1f} kN, collective {ds.collective.values[m].mean():.1f} deg\n")

    print("## Figure 6: flap of blade 0\n")
    print("Per second of flight [t, t + 1 s): means of speed, thrust and flap; half the peak-to-peak of the flap "
          "over that second; and the 1/rev amplitude, sqrt(c^2 + s^2) of a least-squares fit "
          "a0 + a1 (t - t_mid) + c cos(psi) + s sin(psi) over each whole revolution in the second (mean, and "
          "range over the revolutions).\n")
    print("| t (s) | speed (kt) | thrust (kN) | flap mean (deg) | half peak-to-peak (deg) | 1/rev amplitude (deg) |")
    print("|---|---|---|---|---|---|")
    for t0 in (14, 16, 18, 20, 22, 24, 26, 28, 29):
        m = (t >= t0) & (t < t0 + 1.0)
        a, lo, hi = one_per_rev(t, psi, flap0, t0, t0 + 1.0)
        print(f"| {t0} | {spd[m].mean():.0f} | {T[m].mean() / 1e3:.1f} | {flap0[m].mean():.1f} | "
              f"{0.5 * np.ptp(flap0[m]):.1f} | {a:.2f} ({lo:.2f}-{hi:.2f}) |")
    print()
    late = [one_per_rev(t, psi, flap0, t0, t0 + 1.0) for t0 in range(22, 30)]
    print(f"- 1/rev amplitude per revolution, 22-30 s: {min(x[1] for x in late):.2f} to {max(x[2] for x in late):.2f} deg;"
          f" 29-30 s: {late[-1][0]:.2f} deg")
    fl = ds.flap.values
    print(f"- at rest (t < 1 s): flap {fl[t < 1.0].min():.3f} to {fl[t < 1.0].max():.3f} deg (droop stop "
          f"-2 deg)")
    m = (t >= 8.0) & (t <= 11.0)
    on = (fl[m] <= -1.99).any(axis=1)
    if np.any(on):
        print(f"- 8-11 s: some blade at or below -1.99 deg from {t[m][on].min():.2f} to {t[m][on].max():.2f} s "
              f"(minimum {fl[m].min():.2f} deg)")
    print(f"- peak flap (any blade, whole flight): {fl.max():.2f} deg at {t[np.argmax(fl.max(axis=1))]:.2f} s\n")

    print("## The angle of attack over the disk (section_alpha, one revolution ending at t, every blade)\n")
    r = ds.section.values
    print("| t (s) | " + " | ".join(f"r = {x:.2f} m" for x in r) + " |")
    print("|---|" + "---|" * len(r))
    for tc_ in (11.0, 20.0, 30.0):
        P = rev_period(ds, tc_)
        m = (t >= tc_ - P) & (t <= tc_)
        a = ds.section_alpha.values[m]
        print(f"| {tc_:.0f} | " + " | ".join(f"{lo:.1f} .. {hi:.1f}" for lo, hi in zip(a.min(axis=(0, 1)),
                                                                                  a.max(axis=(0, 1)))) + " |")
    print()

    print("## Lag\n")
    lag = ds.lag.values
    s = (t >= 1.0) & (t < 6.0)
    k = int(np.argmax(np.abs(lag[s]).max(axis=1)))
    print(f"- spin-up 1-6 s: max |lag| {np.abs(lag[s]).max():.2f} deg at {t[s][k]:.2f} s (Omega "
          f"{at(ds, 'rotor_speed', t[s][k]):.1f} rad/s); mean 5.5-6 s {lag[(t >= 5.5) & (t < 6.0)].mean():.3f} deg")
    k = int(np.argmax(np.abs(lag).max(axis=1)))
    print(f"- whole flight: max |lag| {np.abs(lag).max():.2f} deg at {t[k]:.2f} s\n")


def extra_numbers():
    import tiltwing

    print("## Alternatives (--extra)\n")
    ac = tiltwing.aircraft_from_dict({"rotor": {"lag_spring_N_m_per_rad": 0.0}})
    ds = tiltwing.simulate(ac, tiltwing.scenario_from_dict({"solver": {"end_time_s": 6.0}}))
    t = ds.time.values
    lag = ds.lag.values
    k = int(np.argmax(np.abs(lag).max(axis=1)))
    print(f"- no lag spring, spin-up to 6 s: max |lag| {np.abs(lag).max():.1f} deg at {t[k]:.2f} s")

    ds = tiltwing.simulate(None, tiltwing.scenario_from_dict({"solver": {"end_time_s": 24.0},
                                                             "conversion": {"knee_s": None}}))
    t = ds.time.values
    t75 = first(t, ds.tilt.values >= 75.0)
    print(f"- single constant tilt rate (knee_s = None): 75 deg at {t75:.2f} s, {at(ds, 'speed_kt', t75):.0f} kt")

    ds = tiltwing.simulate(None, tiltwing.scenario_from_dict({"solver": {"end_time_s": 12.0},
                                                             "controller": {"tau_s": 0.15, "gain": 0.15}}))
    t = ds.time.values
    m = t >= 8.0
    print(f"- collective gains tau = 0.15 s, K = 0.15: peak altitude {ds.altitude_ft.values[m].max():.1f} ft "
          f"(overshoot {ds.altitude_ft.values[m].max() - 200.0:.1f} ft), altitude at 12 s {at(ds, 'altitude_ft', 12.0):.1f} ft")
    ds0 = tiltwing.simulate(None, tiltwing.scenario_from_dict({"solver": {"end_time_s": 12.0}}))
    lag_t = []
    for d in (ds0, ds):
        tt, T, Tc = d.time.values, d.thrust.values, d.thrust_command.values
        m = (tt >= 7.0) & (tt <= 9.5)
        lags = np.arange(0, 61)  # records of 10 ms
        err = [np.mean((T[m] - np.interp(tt[m] - 0.01 * n, tt, Tc)) ** 2) for n in lags]
        lag_t.append(0.01 * lags[int(np.argmin(err))])
    print(f"- thrust lag behind the command, 7-9.5 s (best time shift): {lag_t[0]:.2f} s packaged gains, "
          f"{lag_t[1]:.2f} s with tau = 0.15 s, K = 0.15\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nc", help="read this results file instead of flying the packaged flight")
    ap.add_argument("--extra", action="store_true", help="also fly the alternatives the pages compare with")
    args = ap.parse_args()
    if args.nc:
        import xarray

        ds = xarray.load_dataset(args.nc, engine="h5netcdf")
    else:
        import tiltwing

        ds = tiltwing.simulate()
    print("Generated by `python scripts/mission_numbers.py" + (" --extra" if args.extra else "") + "`\n")
    flight_numbers(ds)
    if args.extra:
        extra_numbers()


if __name__ == "__main__":
    main()
