"""The flight control system: schedules and the controller that produce the plant's inputs u (glue, compiled).

Apart from the plant (plant.py), as a Drake system with its own state (the speed-command filter, layout block
``control``) and explicit ports: it reads the plant's state y and outputs (w.diag: thrust, C_T, mu, wing and
fuselage forces) and writes u (layout.INPUTS) and its own outputs (thrust command, limits, schedules).

    references(sch, t)                  -> References: tilt delta(t), azimuth psi(t), altitude y_c(t), phase
    controller_output(m, w, t, y, r)    u = (collective, tilt, rotor) accelerations (rad/s^2) and the
                                        scenario's cyclic (rad) into w.u
    controller_rates(m, w, y)           d/dt of the controller's states into w.ydot
    pitch_inputs(m, w, y)               with fuselage pitch: the pitch attitude controller (control/pitch.py)
                                        -> u elevator (rad), tail_thrust (N)

Collective modes (Control.mode):
    MODE_FLIGHT      the paper's: ground collective until the climb, then the collective law (control/
                     collective.py) on the commanded thrust (control/guidance.py);
    MODE_FIXED       a fixed collective, held by a stiff critically damped law;
    MODE_SCHEDULED   a piecewise-linear collective schedule, tracked by the same law;
    MODE_EXTERNAL    u from w.u_external, set from Python (a rig, a linearisation, another controller).
The hold law is theta_ddot = w_n^2 (theta_ref - theta) - 2 w_n theta_dot, exact when on the reference.

Speed command (controller states U_c, U_c_dot): slaved to the flight speed and acceleration,
dU_c/dt = xddot + k (u - U_c), dU_c_dot/dt = k (clip(xddot, +-a_max) - U_c_dot), until the tilt reaches the
end of the altitude hold, so that the speed law starts without a jump; then the rate-limited filter of
control/command_filter.py toward the cruise target.

Phases: 0 ground and spin-up, 1 climb, 2 hover, 3 conversion, 4 cruise (from the scenario's times).
Units: SI (s, m, rad, N).
"""

from __future__ import annotations

from collections import namedtuple

from numba import njit

from .control.collective import collective_accel, thrust_coefficient
from .control.command_filter import speed_command_rate
from .control.guidance import thrust_command
from .control.pitch import pitch_moment_demand, pitch_split
from .control.schedules import altitude_command_double_s, ramp_two_rate, spin_up_azimuth
from .layout import IN, OUT
from .plant import mean_pitch

MODE_FLIGHT, MODE_FIXED, MODE_SCHEDULED, MODE_EXTERNAL = 0, 1, 2, 3
PHASES = ("ground", "climb", "hover", "conversion", "cruise")

Schedule = namedtuple("Schedule", [
    "t_spin0", "t_spin1", "omega_f", "rotor_held",  # spin-up (s, s, rad/s) or rotor held at omega_f
    "t_climb0", "t_climb1", "h_climb", "climb_r", "climb_rm",  # double-S climb (s, s, m, s, s)
    "t_conv0", "t_knee", "t_conv1", "delta_knee", "delta_f", "tilt_blend", "tilt_locked",  # tilt (s, rad)
    "t_cruise0",
])
Control = namedtuple("Control", [
    "mode", "thrust_law", "collective_law", "speed_filter_omega", "speed_filter_zeta", "U_target", "a_max",
    "slave_rate", "theta_ground", "theta_fixed", "schedule", "hold_omega", "cyclic_c", "cyclic_s",
])
"""mode (MODE_*); control.ThrustLaw; control.CollectiveLaw; the speed-command filter (rad/s, 1, m/s, m/s^2);
slave_rate (1/s) of the speed command until the speed law's blend starts (thrust_law.delta_a); ground and fixed collectives (rad); the
collective schedule ((n, 2): s, rad); hold_omega (rad/s) of the hold law; the scenario's swashplate cyclic
theta1c, theta1s (rad), passed to the plant's cyclic inputs."""

References = namedtuple("References", ["tilt", "tilt_rate", "tilt_acc", "azimuth", "rotor_speed", "rotor_acc",
                                       "yc", "yc_rate", "yc_acc", "phase"])


@njit(cache=True, _nrt=False)
def flight_phase(sch, t):
    """0 ground/spin-up, 1 climb, 2 hover, 3 conversion, 4 cruise."""
    if t < sch.t_climb0:
        return 0
    if t < sch.t_climb1:
        return 1
    if t < sch.t_conv0:
        return 2
    if t < sch.t_cruise0:
        return 3
    return 4


@njit(cache=True, _nrt=False)
def references(sch, t):
    """The scheduled references at time t: wing tilt, rotor azimuth and speed, desired altitude, phase."""
    if sch.tilt_locked:
        d, dd, ddd = 0.0, 0.0, 0.0
    else:
        d, dd, ddd = ramp_two_rate(t, sch.t_conv0, sch.t_knee, sch.t_conv1, 0.0, sch.delta_knee, sch.delta_f,
                                   sch.tilt_blend)
    if sch.rotor_held:
        psi, om, om_d = sch.omega_f * t, sch.omega_f, 0.0
    else:
        psi, om, om_d = spin_up_azimuth(t, sch.t_spin0, sch.t_spin1, sch.omega_f, 0.0)
    yc, yc_d, yc_dd = altitude_command_double_s(t, sch.t_climb0, sch.t_climb1, sch.h_climb, sch.climb_r,
                                                sch.climb_rm)
    return References(d, dd, ddd, psi, om, om_d, yc, yc_d, yc_dd, flight_phase(sch, t))


@njit(cache=True, _nrt=False)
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


@njit(cache=True, _nrt=False)
def thrust_demand(m, w, y, r):
    """The commanded thrust of the phase (control/guidance.py) into w.diag; returns C_T*."""
    a, c, g = m.addr, m.control, w.diag
    yc_d, yc_dd = (r.yc_rate, r.yc_acc) if r.phase < 2 else (0.0, 0.0)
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


@njit(cache=True, _nrt=False)
def collective_pitch(m, y):
    """(theta0, theta0_dot) (rad, rad/s): blade 0's pitch, or the mean over the blades with a cyclic drive."""
    a = m.addr
    if m.rotor.cyclic_omega <= 0.0:
        return y[a.q + a.pitch[0]], y[a.qdot + a.pitch[0]]
    return mean_pitch(a, y)


@njit(cache=True, _nrt=False)
def collective_demand(m, w, t, y, r, CT_cmd):
    """(theta0_ddot [rad/s^2], limit flag) of the collective mode."""
    a, c, g = m.addr, m.control, w.diag
    theta0, theta0_d = collective_pitch(m, y)
    if c.mode == MODE_FLIGHT and r.phase >= 1:
        return collective_accel(theta0, theta0_d, g[OUT.CT], CT_cmd, g[OUT.mu], y[a.qdot + a.azimuth],
                                c.collective_law)
    if c.mode == MODE_SCHEDULED:
        ref = scheduled_collective(c.schedule, t)
    elif c.mode == MODE_FIXED:
        ref = c.theta_fixed
    else:
        ref = c.theta_ground
    wn = c.hold_omega
    return wn * wn * (ref - theta0) - 2.0 * wn * theta0_d, 0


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
        w.u[IN.tilt] = r.tilt_acc
        w.u[IN.rotor] = r.rotor_acc
        w.u[IN.cyclic_c] = m.control.cyclic_c
        w.u[IN.cyclic_s] = m.control.cyclic_s
        pitch_inputs(m, w, y)
    g[OUT.coll_limit] = flag
    g[OUT.theta0_ddot] = w.u[IN.collective]
    g[OUT.delta_sched] = r.tilt
    g[OUT.psi_sched] = r.azimuth
    g[OUT.omega_sched] = r.rotor_speed
    g[OUT.phase] = r.phase


@njit(cache=True, _nrt=False)
def controller_rates(m, w, y):
    """d/dt (U_c, U_c_dot) into w.ydot: slaved to the flight speed, then the speed-command filter."""
    a, c = m.addr, m.control
    U_c, U_c_dot = y[a.control], y[a.control + 1]
    if y[a.q + a.tilt] >= c.thrust_law.delta_a:
        dU, dUd = speed_command_rate(U_c, U_c_dot, c.U_target, c.speed_filter_omega, c.speed_filter_zeta,
                                     c.a_max)
    else:
        xdd = w.qddot[a.x]
        acc = min(max(xdd, -c.a_max), c.a_max)
        dU = xdd + c.slave_rate * (y[a.qdot + a.x] - U_c)
        dUd = c.slave_rate * (acc - U_c_dot)
    w.ydot[a.control] = dU
    w.ydot[a.control + 1] = dUd
    if a.pitch_control >= 0:  # the attitude error's integral (control/pitch.py)
        w.ydot[a.pitch_control] = y[a.q + a.attitude] - m.pitch.attitude_cmd


@njit(cache=True, _nrt=False)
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
