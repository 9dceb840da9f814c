"""The flight control system: schedules and the controller that produce the plant's inputs u (glue, compiled).

Apart from the plant (plant.py), as a Drake system with its own state (the speed-command filter, layout block
``control``) and explicit ports: it reads the plant's state y and outputs (w.diag: thrust, C_T, mu, wing and
fuselage forces) and writes u (layout.INPUTS) and its own outputs (thrust command, limits, schedules).

    references(sch, t)                  -> References: the phase table evaluated at t (tilt, azimuth, altitude
                                        command, speed target, collective-law and tilt-vectoring weights)
    controller_output(m, w, t, y, r)    u = (collective, tilt, rotor) accelerations (rad/s^2) and the
                                        scenario's cyclic (rad) into w.u
    controller_rates(m, w, y, r)        d/dt of the controller's states into w.ydot
    pitch_inputs(m, w, y)               with fuselage pitch: the pitch attitude controller (control/pitch.py)
                                        -> u elevator (rad), tail_thrust (N)
    break_times(sch)                    the times where a reference or a mode switches (Python, sorted)

The schedule is a phase table (config/phases.py, compiled by model.schedule_group): per phase its kind, start
and end, start and end altitude command, tilt and speed target, the smooth-ramp times. In phase i:

    altitude  climb: h0 + double-S to h1 (control/schedules.altitude_command_double_s); descent: constant rate
              with smooth ends h0 -> h1; landing: the same to 0 at t_contact; otherwise h1 (C2 at the joins)
    tilt      the last conversion or back-conversion's ramp (ramp_two_rate, constant rate with smooth ends,
              C3), evaluated past its end (its end value); 0 before any
    speed     the phase's target U (a step: the speed-command filter below smooths it, C2 command)
    rotor     the spin-up ramp (one per flight) or held
    law weight (collective law against the ground collective): 0 on the ground, 1 in flight, in a landing
              1 - S((t - t_contact)/t_down) (the collective goes down after gear contact, C2)

Collective modes (Control.mode):
    MODE_FLIGHT      ground collective while the law weight is 0, the collective law (control/collective.py) on
                     the commanded thrust (control/guidance.py) while it is 1, the blend of the two
                     accelerations between (a landing's collective-down);
    MODE_FIXED       a fixed collective, held by a stiff critically damped law;
    MODE_SCHEDULED   a piecewise-linear collective schedule, tracked by the same law;
    MODE_EXTERNAL    u from w.u_external, set from Python (a rig, a linearisation, another controller).
The hold law is theta_ddot = w_n^2 (theta_ref - theta) - 2 w_n theta_dot, exact when on the reference.

Speed command (controller states U_c, U_c_dot): slaved to the flight speed and acceleration,
dU_c/dt = xddot + k (u - U_c), dU_c_dot/dt = k (clip(xddot, +-a_max) - U_c_dot), until the tilt reaches the
end of the altitude hold, so that the speed law starts without a jump; then (and in every phase from a
back-conversion on) the rate-limited filter of control/command_filter.py toward the phase's target.

Tilt: the schedule's acceleration, except from a back-conversion on, where the tilt is a feedback output
(docs/control.md section 7): while the thrust holds the speed (its weight w_s), the wing's lift holds the
altitude through the tilt: the wing must give F_need = M (g + K_ph (y_c - y) + K_vh (y_c' - y')) - T cos delta -
F_fus,Z, and the tilt moves by Delta_h = (F_wing,Z - F_need) / max(q S a_w, W) (more tilt, less angle of
attack), clipped to +-wing_tilt_max; while the thrust holds altitude, its direction holds the speed (thrust vectoring;
control/guidance.thrust_direction gives delta* = atan2(F_x*, F_z*) of the force that holds both), weight
w_v' = 1 - S(delta_s / delta_a), delta* clipped to [wing.tilt_min, delta_a]. The reference
delta_ref = (1 - w_s) (delta_s + w_v' (delta* - delta_s)) + w_s (delta + Delta_h) is tracked by
delta_ddot = f delta_s'' + w_t^2 (delta_ref - delta) + 2 w_t (f delta_s' - delta_dot), f = (1 - w_s)(1 - w_v')
the weight of the schedule itself.

The recorded phase is the kind code of config.phases.PHASE_KINDS (PHASES: 0 is "ground", before and during
the spin-up). Units: SI (s, m, rad, N).
"""

from __future__ import annotations

from collections import namedtuple

import math

import numpy as np
from numba import njit

from ._jit import inner
from .config.phases import PHASE_KINDS
from .control.collective import collective_accel, thrust_coefficient
from .control.command_filter import speed_command_rate
from .control.guidance import blend_weight, thrust_command, thrust_direction
from .control.pitch import pitch_moment_demand, pitch_split
from .control.schedules import (
    altitude_command_double_s,
    phase_index,
    ramp_constant_rate,
    ramp_two_rate,
    smooth_step,
    spin_up_azimuth,
)
from .layout import IN, OUT
from .plant import mean_pitch

MODE_FLIGHT, MODE_FIXED, MODE_SCHEDULED, MODE_EXTERNAL = 0, 1, 2, 3
PHASES = ("ground",) + PHASE_KINDS[1:]
(K_SPIN_UP, K_CLIMB, K_HOVER, K_CONVERSION, K_CRUISE, K_BACK_CONVERSION, K_ACCELERATION, K_DECELERATION,
 K_DESCENT, K_LANDING, K_HOLD) = range(len(PHASE_KINDS))

Schedule = namedtuple("Schedule", [
    "t_spin0", "t_spin1", "omega_f", "rotor_held",  # spin-up (s, s, rad/s) or rotor held at omega_f
    "climb_r", "climb_rm", "tilt_locked", "delta_hold",  # double-S transitions (s, s); whirl tower; delta_a (rad)
    # the phase table, one entry per phase (model.schedule_group from config.phases.Segment):
    "kind", "t0", "t1", "h0", "h1", "d0", "d1", "t_knee", "d_knee", "blend", "speed", "a_max", "flying",
    "speed_by_tilt", "t_contact", "t_down", "tilt_src",
])
"""Phase table arrays: kind (int), times t0, t1, t_knee, t_contact, t_down, blend (s); altitude h0, h1 (m);
tilt d0, d1, d_knee (rad); speed target (m/s) and its rate limit a_max (m/s^2); flying, speed_by_tilt (0/1);
tilt_src (int): the phase whose tilt ramp holds in this one (-1: none, tilt 0)."""
Control = namedtuple("Control", [
    "mode", "thrust_law", "collective_law", "speed_filter_omega", "speed_filter_zeta", "slave_rate",
    "theta_ground", "theta_fixed", "schedule", "hold_omega", "cyclic_c", "cyclic_s", "tilt_min", "tilt_omega",
    "wing_lift_slope_area", "wing_kp", "wing_kv", "wing_tilt_max",
])
"""mode (MODE_*); control.ThrustLaw; control.CollectiveLaw; the speed-command filter (rad/s, 1); slave_rate
(1/s) of the speed command until the speed law's blend starts (thrust_law.delta_a); ground and fixed
collectives (rad); the collective schedule ((n, 2): s, rad); hold_omega (rad/s) of the hold law; the
scenario's swashplate cyclic theta1c, theta1s (rad), passed to the plant's cyclic inputs; the lowest tilt of
the thrust-vectoring law (rad) and its tracking frequency (rad/s); the wing-borne altitude hold: the wing's
lift slope times its area (m^2/rad), its gains (1/s^2, 1/s) and its largest tilt correction (rad)."""

References = namedtuple("References", ["tilt", "tilt_rate", "tilt_acc", "azimuth", "rotor_speed", "rotor_acc",
                                       "yc", "yc_rate", "yc_acc", "phase", "speed", "a_max", "law_weight",
                                       "vector_weight", "speed_by_tilt"])


@njit(cache=True, _nrt=False)
def flight_phase(sch, t):
    """The kind code of the phase at t (0, "ground", before the first phase)."""
    i = phase_index(sch.t0, t, sch.t0.shape[0])
    return 0 if i < 0 else sch.kind[i]


@njit(cache=True, _nrt=False)
def _tilt(sch, i, t):
    """(delta, delta_dot, delta_ddot) of phase i: the ramp of the last tilt phase at or before it."""
    j = sch.tilt_src[i] if i >= 0 else -1
    if sch.tilt_locked or j < 0:
        return 0.0, 0.0, 0.0
    # a conversion or back-conversion: two rates with a knee, or one (t_knee = -1: ramp_two_rate is then
    # ramp_constant_rate itself)
    return ramp_two_rate(t, sch.t0[j], sch.t_knee[j], sch.t1[j], sch.d0[j], sch.d_knee[j], sch.d1[j], sch.blend[j])


@njit(cache=True, _nrt=False)  # not inner: references.py_func (the tests) calls it from Python
def _altitude(sch, i, t):
    """(y_c, y_c_dot, y_c_ddot) of phase i (m, m/s, m/s^2)."""
    if i < 0:
        return sch.h0[0], 0.0, 0.0
    k = sch.kind[i]
    if k == K_CLIMB:
        y, v, a = altitude_command_double_s(t, sch.t0[i], sch.t1[i], sch.h1[i] - sch.h0[i], sch.climb_r,
                                            sch.climb_rm)
        return sch.h0[i] + y, v, a
    if k == K_DESCENT:
        return ramp_constant_rate(t, sch.t0[i], sch.t1[i], sch.h0[i], sch.h1[i], sch.blend[i])
    if k == K_LANDING:
        return ramp_constant_rate(t, sch.t0[i], sch.t_contact[i], sch.h0[i], 0.0, sch.blend[i])
    return sch.h1[i], 0.0, 0.0


@njit(cache=True, _nrt=False)
def references(sch, t):
    """The scheduled references at time t (module docstring)."""
    i = phase_index(sch.t0, t, sch.t0.shape[0])
    d, dd, ddd = _tilt(sch, i, t)
    if sch.rotor_held:
        psi, om, om_d = sch.omega_f * t, sch.omega_f, 0.0
    else:
        psi, om, om_d = spin_up_azimuth(t, sch.t_spin0, sch.t_spin1, sch.omega_f, 0.0)
    yc, yc_d, yc_dd = _altitude(sch, i, t)
    if i < 0:
        return References(d, dd, ddd, psi, om, om_d, yc, yc_d, yc_dd, 0, 0.0, sch.a_max[0], 0.0, 0.0, 0.0)
    law = sch.flying[i]
    if sch.kind[i] == K_LANDING:
        law = 1.0 - smooth_step(t, sch.t_contact[i], sch.t_contact[i] + sch.t_down[i])[0]
    wv = 0.0
    if sch.speed_by_tilt[i] > 0.0:
        wv = 1.0 - blend_weight(d, 0.0, sch.delta_hold)
    return References(d, dd, ddd, psi, om, om_d, yc, yc_d, yc_dd, sch.kind[i], sch.speed[i], sch.a_max[i], law,
                      wv, sch.speed_by_tilt[i])


def break_times(sch) -> np.ndarray:
    """The times (s, sorted, unique) where the references or the modes switch: each phase's start and end, and
    inside it the joins of its smooth pieces (the climb's double-S transitions, the ramps' blends and knee, a
    landing's gear contact and collective-down), the spin-up ramp's ends. Between two of them every reference
    is smooth (C-infinity: polynomials), so an integrator may step up to them."""
    out = [float(sch.t_spin0), float(sch.t_spin1)] if not sch.rotor_held else []
    for i in range(len(sch.t0)):
        t0, t1, k, tb = float(sch.t0[i]), float(sch.t1[i]), int(sch.kind[i]), float(sch.blend[i])
        out += [t0, t1]
        if k == K_CLIMB:
            q = 0.25 * (t1 - t0)
            r, rm, tm = min(sch.climb_r, q), min(sch.climb_rm, q), 0.5 * (t0 + t1)
            out += [t0 + r, tm - rm, tm + rm, t1 - r]
        elif k in (K_CONVERSION, K_BACK_CONVERSION, K_DESCENT) and not (k != K_DESCENT and sch.tilt_locked):
            tk = float(sch.t_knee[i])
            if k != K_DESCENT and t0 < tk < t1:
                b = min(tb, 0.5 * (tk - t0), 0.5 * (t1 - tk))
                out += [t0 + b, tk - 0.5 * b, tk + 0.5 * b, t1 - b]
            else:
                b = min(tb, 0.5 * (t1 - t0))
                out += [t0 + b, t1 - b]
        elif k == K_LANDING:
            tc = float(sch.t_contact[i])
            b = min(tb, 0.5 * (tc - t0))
            out += [t0 + b, tc - b, tc, tc + float(sch.t_down[i])]
    return np.unique(np.array(out, float))


@inner
def scheduled_collective(tab, t):
    """Collective (rad) of the piecewise-linear schedule tab (n, 2) = (t [s], theta [rad]), held at the ends."""
    n = tab.shape[0]
    if t <= tab[0, 0]:
        return tab[0, 1]
    for i in range(1, n):
        if t <= tab[i, 0]:
            s = (t - tab[i - 1, 0]) / (tab[i, 0] - tab[i - 1, 0])
            return tab[i - 1, 1] + s * (tab[i, 1] - tab[i - 1, 1])
    return tab[n - 1, 1]


@inner
def thrust_demand(m, w, y, r):
    """The commanded thrust of the phase (control/guidance.py) into w.diag; returns C_T*."""
    a, c, g = m.addr, m.control, w.diag
    yc_d, yc_dd = r.yc_rate, r.yc_acc
    T_cmd, T_raw, wspd = thrust_command(
        c.thrust_law, y[a.q + a.tilt], r.yc, yc_d, yc_dd, y[a.q + a.z], y[a.qdot + a.z], y[a.control],
        y[a.control + 1], y[a.qdot + a.x], g[OUT.wing_Fx] + g[OUT.fus_Fx], g[OUT.wing_Fz] + g[OUT.fus_Fz])
    # the mean rotor's share of the commanded thrust (OUT.CT is the mean rotor's)
    CT_cmd = thrust_coefficient(T_cmd / len(a.hubs), m.air.rho, m.rotor.radius, y[a.qdot + a.azimuth])
    g[OUT.thrust_cmd] = T_cmd
    g[OUT.thrust_raw] = T_raw
    g[OUT.CT_cmd] = CT_cmd
    g[OUT.speed_weight] = wspd
    g[OUT.yc] = r.yc
    g[OUT.yc_dot] = yc_d
    return CT_cmd


@inner
def collective_pitch(m, y):
    """(theta0, theta0_dot) (rad, rad/s): blade 0's pitch, or the mean over the blades with a cyclic drive."""
    a = m.addr
    if m.rotor.cyclic_omega <= 0.0:
        return y[a.q + a.pitch[0]], y[a.qdot + a.pitch[0]]
    return mean_pitch(a, y)


@inner
def collective_demand(m, w, t, y, r, CT_cmd):
    """(theta0_ddot [rad/s^2], limit flag) of the collective mode."""
    a, c, g = m.addr, m.control, w.diag
    theta0, theta0_d = collective_pitch(m, y)
    wn = c.hold_omega
    if c.mode == MODE_FLIGHT and r.law_weight > 0.0:
        acc, flag = collective_accel(theta0, theta0_d, g[OUT.CT], CT_cmd, g[OUT.mu], y[a.qdot + a.azimuth],
                                     c.collective_law)
        if r.law_weight >= 1.0:
            return acc, flag
        hold = wn * wn * (c.theta_ground - theta0) - 2.0 * wn * theta0_d
        return r.law_weight * acc + (1.0 - r.law_weight) * hold, flag
    if c.mode == MODE_SCHEDULED:
        ref = scheduled_collective(c.schedule, t)
    elif c.mode == MODE_FIXED:
        ref = c.theta_fixed
    else:
        ref = c.theta_ground
    return wn * wn * (ref - theta0) - 2.0 * wn * theta0_d, 0


@inner
def tilt_demand(m, w, y, r):
    """delta_ddot (rad/s^2): the schedule's, or from a back-conversion on (r.speed_by_tilt) the tracking law
    toward the schedule corrected by the wing-borne altitude hold and the thrust vectoring (module docstring)."""
    if r.speed_by_tilt <= 0.0:
        return r.tilt_acc
    a, c, g = m.addr, m.control, w.diag
    ws = g[OUT.speed_weight]
    wv = r.vector_weight * (1.0 - ws)  # vectoring only where the thrust holds the altitude
    d_now = y[a.q + a.tilt]
    d_ref = r.tilt
    if ws > 0.0:  # speed hold: the wing's lift holds the altitude, through its angle of attack
        law = c.thrust_law
        u = y[a.qdot + a.x]
        dL = max(0.5 * m.air.rho * u * u * c.wing_lift_slope_area, law.M_total * law.g)
        need = (law.M_total * (law.g + c.wing_kp * (r.yc - y[a.q + a.z]) + c.wing_kv * (r.yc_rate - y[a.qdot + a.z]))
                - g[OUT.thrust] * math.cos(d_now) - g[OUT.fus_Fz])
        dd = (g[OUT.wing_Fz] - need) / dL  # more tilt, less angle of attack, less lift
        dd = min(max(dd, -c.wing_tilt_max), c.wing_tilt_max)
        d_ref = (1.0 - ws) * r.tilt + ws * (d_now + dd)
    if wv > 0.0:  # altitude hold by the thrust: its direction holds the speed
        d_star = thrust_direction(c.thrust_law, r.yc, r.yc_rate, r.yc_acc, y[a.q + a.z], y[a.qdot + a.z],
                                  y[a.control], y[a.control + 1], y[a.qdot + a.x],
                                  g[OUT.wing_Fx] + g[OUT.fus_Fx], g[OUT.wing_Fz] + g[OUT.fus_Fz])
        d_star = min(max(d_star, c.tilt_min), c.thrust_law.delta_a)
        d_ref += wv * (d_star - r.tilt)
    wt, ff = c.tilt_omega, (1.0 - ws) * (1.0 - r.vector_weight)  # ff: the weight of the schedule itself
    return ff * r.tilt_acc + wt * wt * (d_ref - d_now) + 2.0 * wt * (ff * r.tilt_rate - y[a.qdot + a.tilt])


@njit(cache=True, _nrt=False)
def controller_output(m, w, t, y, r):
    """u into w.u from the references r and the plant's outputs; the controller's outputs into w.diag."""
    g = w.diag
    CT_cmd = thrust_demand(m, w, y, r)
    if m.control.mode == MODE_EXTERNAL:
        for i in range(w.u.shape[0]):
            w.u[i] = w.u_external[i]
        flag = 0
    else:
        w.u[IN.collective], flag = collective_demand(m, w, t, y, r, CT_cmd)
        w.u[IN.tilt] = tilt_demand(m, w, y, r)
        w.u[IN.rotor] = r.rotor_acc
        w.u[IN.cyclic_c] = m.control.cyclic_c
        w.u[IN.cyclic_s] = m.control.cyclic_s
        pitch_inputs(m, w, y)
    g[OUT.coll_limit] = flag
    g[OUT.theta0_ddot] = w.u[IN.collective]
    # the tilt's reference: the schedule, or under feedback (from a back-conversion on) the tilt itself, as no
    # position is prescribed there (the driving-constraint drift check of health.py has nothing to compare)
    g[OUT.delta_sched] = r.tilt if r.speed_by_tilt <= 0.0 else y[m.addr.q + m.addr.tilt]
    g[OUT.psi_sched] = r.azimuth
    g[OUT.omega_sched] = r.rotor_speed
    g[OUT.phase] = r.phase


@njit(cache=True, _nrt=False)
def controller_rates(m, w, y, r):
    """d/dt (U_c, U_c_dot) into w.ydot: slaved to the flight speed, then the speed-command filter toward the
    phase's target r.speed."""
    a, c = m.addr, m.control
    U_c, U_c_dot = y[a.control], y[a.control + 1]
    if y[a.q + a.tilt] >= c.thrust_law.delta_a or r.speed_by_tilt > 0.0:
        dU, dUd = speed_command_rate(U_c, U_c_dot, r.speed, c.speed_filter_omega, c.speed_filter_zeta,
                                     r.a_max)
    else:
        xdd = w.qddot[a.x]
        acc = min(max(xdd, -r.a_max), r.a_max)
        dU = xdd + c.slave_rate * (y[a.qdot + a.x] - U_c)
        dUd = c.slave_rate * (acc - U_c_dot)
    w.ydot[a.control] = dU
    w.ydot[a.control + 1] = dUd
    if a.pitch_control >= 0:  # the attitude error's integral (control/pitch.py)
        w.ydot[a.pitch_control] = y[a.q + a.attitude] - m.pitch.attitude_cmd


@inner
def pitch_inputs(m, w, y):
    """The pitch attitude controller (control/pitch.py) into u: tail rotor thrust and elevator commands, from
    the attitude, its rate, the error's integral and the tail's dynamic pressure (zero without fuselage pitch)."""
    a, g = m.addr, w.diag
    if a.attitude < 0:
        w.u[IN.tail_thrust] = 0.0
        w.u[IN.elevator] = 0.0
        return
    M_c = pitch_moment_demand(m.pitch, y[a.q + a.attitude], y[a.qdot + a.attitude], y[a.pitch_control])
    w.u[IN.tail_thrust], w.u[IN.elevator] = pitch_split(m.pitch, M_c, g[OUT.tail_q])
    g[OUT.pitch_moment_cmd] = M_c
    g[OUT.tail_thrust_cmd] = w.u[IN.tail_thrust]
