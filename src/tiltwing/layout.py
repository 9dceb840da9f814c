"""The layout of the assembled model: every body, coordinate, state block, input and output, by name.

Built once by model.py from the named tree and from the state count each module declares, as MuJoCo's
address arrays (``jnt_qposadr``, ``name2id``) and OpenFAST's per-module state declarations. Nothing else in
the package writes a literal body, coordinate or state index: the compiled stages read ``Addresses`` (a
namedtuple of ints and int arrays, the compiled face of the layout), Python reads ``Layout``.

State vector (blocks in this order, offsets from the declared sizes):

    y = [ q (n_q) | qdot (n_q) | aero (n_b n_p 8) | inflow (n_r x (1 or 3)) | tail (0 or 2) | control (2)
          | wing_aero ((1 + n_r) x 8) | gear (1) | pitch_control (0 or 1) ]

    q, qdot   joint coordinates and rates, in the tree's body order (names: x, z, delta, psi, beta_k,
              theta_k, zeta_k; with several rotors psi_r, beta_r_k, ..., multibody/tiltwing_tree.rotor_name);
              units m, rad and m/s, rad/s
    aero      Beddoes-Leishman section states of blade k, Gauss point j, state s at aero + 8 (k n_p + j) + s
              (the count aero/section.py declares, N_SECTION_STATES; dimensionless; aero/section.py and
              aero/dynamic_stall.py); n_b counts the blades of every rotor, rotor by rotor (rotor r's blades
              are rotor_blade[r] .. rotor_blade[r + 1] - 1)
    inflow    per rotor r at inflow + r n_inflow: uniform induced velocity v0 (m/s; inflow/pitt_peters.py), or
              the three Pitt-Peters states v0, v1c, v1s (m/s, shaft axes; inflow/three_state.py)
    tail      with fuselage pitch: the tail rotor's thrust T_t (N) and the elevator delta_e (rad; aero/tail.py)
    control   speed command U_c (m/s) and its rate U_c_dot (m/s^2) (control/command_filter.py)
    wing_aero section states of the wing's parts (free, then the part immersed in rotor r's slipstream),
              N_SECTION_STATES each (the count aero/wing.py declares, wing_aero_states(n_r)); 0 unless
              wing.dynamic_stall is on
    gear      the landing gear's brake anchor x_a (m; structure.py, GEAR_STATES): where the brake spring is
              anchored, frozen on the ground and carried with the fuselage in the air
    pitch_control  with fuselage pitch: the attitude error's integral (rad s; control/pitch.py)

Plant inputs u (INPUTS): the accelerations of the driving constraints, rad/s^2 --
``collective`` drives every blade's pitch theta_k, ``tilt`` the wing tilt delta, ``rotor`` every rotor's azimuth
psi_r (the rotors are cross-shafted: one speed) -- the swashplate cyclic angles ``cyclic_c``, ``cyclic_s`` (rad:
theta_k = theta0 + theta1c cos psi_k + theta1s sin psi_k, tracked by the pitch drive on top of the collective
acceleration; plant.cyclic_pitch_drive), and ``collective_diff`` (rad/s^2), the differential collective
acceleration, added to rotor r's blades times its gain (plant.Rotor.differential; 0 for the paper's rotor).
With fuselage pitch, ``elevator`` (rad) and ``tail_thrust`` (N) are the commands of the elevator servo and of the
tail rotor (first-order lags, aero/tail.py), acting on the free coordinate ``attitude`` through the tail's loads. A coordinate is free, clamped (a rig holds it: zero acceleration) or driven by one input (``Addresses.drive``).

Outputs (OUTPUTS): the diagnostics of one evaluation, in ``Work.diag``; then the pitch-link moment of each
blade; then ROTOR_OUTPUTS for each rotor (rotor r's output j at rotor_out + N_ROTOR_OUT r + j). With several
rotors the OUTPUTS thrust, rotor_Fx, rotor_Fz, rotor_H, shaft_torque and rotor_power are totals over the
rotors, CT is the mean rotor's (of the mean thrust) and mu the mean; the other rotor outputs are rotor 0's.
Their units are in results.py.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np

from .aero.section import N_SECTION_STATES
from .aero.wing import wing_aero_states, wing_parts
from .multibody.tiltwing_tree import rotor_name
from .structure import GEAR_STATES

BLOCK_DOC = {
    "q": ("joint coordinates (table below)", "m, rad"),
    "qdot": ("their rates", "m/s, rad/s"),
    "aero": ("Beddoes-Leishman section states, blade-major: blade k, point j, state s at aero + 8 (n_p k + j) + s; "
             "s = xi1, xi2 (dimensionless angles), x3 (rad s), eta4 (rad), then the separated flow: C_N', 1 - f'', "
             "C_N^v (dimensionless), tau_v (semichords; 0 unless dynamic stall is on)", "see aerodynamics.md"),
    "inflow": ("per rotor, rotor by rotor: uniform induced velocity v0, positive along -n (the hover downwash); "
               "with the three-state model then v1c, v1s (shaft axes: v = v0 + (r/R)(v1c cos psi + v1s sin psi))", "m/s"),
    "tail": ("tail rotor thrust T_t along the fuselage's Z, then the elevator deflection delta_e (aero/tail.py; "
             "fuselage pitch only)", "N, rad"),
    "control": ("speed command U_c, then its rate U_c_dot", "m/s, m/s^2"),
    "wing_aero": ("section states of the wing's parts, part-major: the free part, then the part in each "
                  "rotor's slipstream, the same 8 states as a blade section's (held at 0 unless wing.dynamic_stall is "
                  "on)", "see aerodynamics.md"),
    "gear": ("the brake anchor x_a: where the gear's brake spring is anchored (frozen on the ground, carried "
             "with the fuselage in the air)", "m"),
    "pitch_control": ("integral of the attitude error (control/pitch.py; fuselage pitch only)", "rad s"),
}

INPUTS = ("collective", "tilt", "rotor", "cyclic_c", "cyclic_s", "collective_diff", "elevator", "tail_thrust")
Inputs = namedtuple("Inputs", INPUTS)
IN = Inputs(*range(len(INPUTS)))
"""Input addresses: IN.collective, IN.tilt, IN.rotor (rad/s^2), IN.cyclic_c, IN.cyclic_s (rad),
IN.collective_diff (rad/s^2), IN.elevator (rad), IN.tail_thrust (N, the tail rotor's thrust command)."""
INPUT_UNITS = ("rad/s^2", "rad/s^2", "rad/s^2", "rad", "rad", "rad/s^2", "rad", "N")

DRIVE_FREE, DRIVE_CLAMPED = -1, -2
"""``Addresses.drive`` of a free coordinate and of one a rig clamps; >= 0 is the input that drives it."""

OUTPUTS = (
    # rotor
    "thrust", "CT", "v0", "mu", "V_ax", "V_ip", "rotor_Fx", "rotor_Fz", "rotor_H",
    "v1c", "v1s", "wake_skew", "wake_azimuth", "hub_Mc", "hub_Ls",
    # airframe and gear
    "wing_lift", "wing_drag", "wing_alpha", "wing_V", "wing_Fx", "wing_Fz", "fus_Fx", "fus_Fz",
    "wing_alpha_slip", "wing_V_slip", "wing_immersed", "slip_velocity",
    "gear_Fx", "gear_Fz",
    # tail and pitch (zero unless the fuselage pitches)
    "tail_Fx", "tail_Fz", "tail_alpha", "tail_q", "downwash", "tail_rotor_thrust", "gear_My", "elevator",
    "tail_thrust_cmd", "pitch_moment_cmd", "wing_My",
    # drives (Lagrange multipliers)
    "tilt_torque", "shaft_torque", "rotor_power",
    # flight control
    "thrust_cmd", "thrust_raw", "CT_cmd", "speed_weight", "coll_limit", "theta0_ddot", "yc", "yc_dot",
    "delta_sched", "psi_sched", "omega_sched", "phase",
)
Outputs = namedtuple("Outputs", OUTPUTS)
OUT = Outputs(*range(len(OUTPUTS)))
"""Output addresses in Work.diag: OUT.thrust, ... (compile-time constants in the kernels)."""
N_OUT = len(OUTPUTS)
PITCH_LINK_OUT = N_OUT
"""Work.diag[PITCH_LINK_OUT + k] is the pitch-link moment of blade k."""

ROTOR_OUTPUTS = ("thrust", "CT", "shaft_torque", "power", "v0", "V_ax", "V_ip", "hub_Mc", "hub_Ls", "wake_azimuth",
                 "Fx", "Fy", "Fz", "Mx", "My", "Mz", "Qx", "Qy", "Qz")
"""Per rotor: thrust along its shaft (N), C_T, shaft torque (its azimuth drive's multiplier, N m), shaft power (W),
v0, V_ax, V_ip (m/s), hub moments M_c, L_s (N m), the azimuth of its wake (rad); its aerodynamic force F (N)
and moment M about the wing pivot (N m), world; and the reaction torque of its drive on the wing, Q = -lambda_psi u_psi (N m, world)."""
RotorOutputs = namedtuple("RotorOutputs", ROTOR_OUTPUTS)
ROUT = RotorOutputs(*range(len(ROTOR_OUTPUTS)))
N_ROTOR_OUT = len(ROTOR_OUTPUTS)

#: declared state counts of the modules (aero: per section point; inflow: per rotor; control: the flight
#: controller's speed-command filter)
AERO_STATES_PER_POINT = N_SECTION_STATES
INFLOW_STATES = (1, 3)  # the uniform model, the three-state model
CONTROL_STATES = 2
TAIL_STATES = 2  # the tail rotor's thrust and the elevator (with fuselage pitch)
PITCH_CONTROL_STATES = 1  # the attitude error's integral (with fuselage pitch)

Addresses = namedtuple(
    "Addresses",
    ["fuselage", "wing", "hub", "blade",  # bodies (hub: rotor 0's; blade: (n_b,) int64, every rotor's)
     "x", "z", "tilt", "azimuth", "flap", "pitch", "lag",  # coordinates (azimuth: rotor 0's; flap, pitch, lag:
     #                                                       (n_b,) int64, every rotor's blades)
     "drive", "driven",  # (n_q,) int64: input per coordinate (DRIVE_*); 1 where driven or clamped
     "q", "qdot", "aero", "inflow", "control", "wing_aero", "gear", "n_y",  # state block offsets and size
     "n_inflow",  # inflow states per rotor: 1 (uniform) or 3 (three-state Pitt-Peters)
     "hubs", "azimuths", "rotor_blade",  # (n_r,) hub bodies and azimuths; (n_r + 1,) first blade of each rotor
     "rotor_out",  # offset of the per-rotor outputs in Work.diag
     "attitude", "tail", "pitch_control"],  # fuselage pitch: its coordinate and the two state blocks' offsets
    #                                         (-1 without pitch)
)


@dataclass(frozen=True)
class Layout:
    """Names, sizes and offsets of the assembled model (module docstring); ``addr`` is its compiled face."""

    bodies: tuple
    coordinates: tuple
    n_blades: int
    n_points: int
    clamped: tuple = ()
    section_radii: np.ndarray = field(default=None, compare=False)  #: Gauss point radii (m): the section axis
    static_z: float = 0.0  #: z of the fuselage at rest on the gear (m): the origin of the altitude output
    n_inflow: int = 1  #: inflow states per rotor (1 or 3)
    rotor_blades: tuple = ()  #: blades of each rotor (they sum to n_blades); () = one rotor
    pitch: bool = False  #: the fuselage pitches (coordinate attitude; the tail and pitch_control blocks)
    blocks: dict = field(default_factory=dict, compare=False)
    addr: Addresses = field(default=None, compare=False)

    @classmethod
    def build(cls, bodies, coordinates, n_blades: int, n_points: int, clamped=(), section_radii=None,
              static_z: float = 0.0, n_inflow: int = 1, rotor_blades=(), pitch: bool = False) -> "Layout":
        """n_blades: every rotor's blades together; rotor_blades: the blades of each rotor (() = one rotor)."""
        if n_inflow not in INFLOW_STATES:
            raise ValueError(f"n_inflow = {n_inflow}: the inflow models have {INFLOW_STATES} states")
        rotor_blades = tuple(int(n) for n in rotor_blades) or (int(n_blades),)
        if sum(rotor_blades) != n_blades:
            raise ValueError(f"rotor_blades {rotor_blades} do not sum to n_blades = {n_blades}")
        bodies, coordinates = tuple(bodies), tuple(coordinates)
        nq = len(coordinates)
        sizes = dict(q=nq, qdot=nq, aero=AERO_STATES_PER_POINT * n_blades * n_points,
                     inflow=n_inflow * len(rotor_blades), tail=TAIL_STATES if pitch else 0,
                     control=CONTROL_STATES, wing_aero=wing_aero_states(len(rotor_blades)), gear=GEAR_STATES,
                     pitch_control=PITCH_CONTROL_STATES if pitch else 0)
        blocks, start = {}, 0
        for name, n in sizes.items():
            blocks[name] = slice(start, start + n)
            start += n
        radii = np.zeros(n_points) if section_radii is None else np.asarray(section_radii, float)
        lay = cls(bodies, coordinates, n_blades, n_points, tuple(clamped), radii, float(static_z), int(n_inflow),
                  rotor_blades, bool(pitch), blocks)
        object.__setattr__(lay, "addr", lay._addresses(start))
        return lay

    def body(self, name: str) -> int:
        return _find(self.bodies, name, "body")

    def coordinate(self, name: str) -> int:
        return _find(self.coordinates, name, "coordinate")

    @property
    def n_rotors(self) -> int:
        return len(self.rotor_blades)

    def rotor_names(self, base: str) -> list[str]:
        """Rotor r's name of ``base`` (hub, psi), r = 0..n_r-1 (multibody/tiltwing_tree.rotor_name)."""
        return [rotor_name(base, r, self.n_rotors) for r in range(self.n_rotors)]

    def blade_names(self, base: str) -> list[str]:
        """Every blade's name of ``base`` (beta, theta, zeta, blade), rotor by rotor."""
        return [rotor_name(base, r, self.n_rotors, k) for r, nb in enumerate(self.rotor_blades) for k in range(nb)]

    def blade_coordinates(self, joint: str) -> np.ndarray:
        """Indices of beta_k, theta_k or zeta_k of every blade, rotor by rotor (joint = 'beta', 'theta', 'zeta')."""
        return np.array([self.coordinate(n) for n in self.blade_names(joint)], np.int64)

    def rotor_output(self, r: int, name: str) -> int:
        """Index in Work.diag of rotor r's output ``name`` (ROTOR_OUTPUTS)."""
        return self.addr.rotor_out + N_ROTOR_OUT * r + ROTOR_OUTPUTS.index(name)

    def q_index(self, name: str):
        """Index of a coordinate by name, or the indices (n_b,) of a blade joint ('beta', 'theta', 'zeta')."""
        if name in ("beta", "theta", "zeta"):
            return self.blade_coordinates(name)
        return self.coordinate(name)

    def qdot_index(self, name: str):
        """Index (or indices) in y of the rate of coordinate(s) ``name`` (as q_index)."""
        return self.blocks["qdot"].start + self.q_index(name)

    @property
    def n_q(self) -> int:
        return len(self.coordinates)

    @property
    def n_y(self) -> int:
        return self.addr.n_y

    @property
    def n_diag(self) -> int:
        return N_OUT + self.n_blades + N_ROTOR_OUT * self.n_rotors

    def _addresses(self, n_y: int) -> Addresses:
        nq = self.n_q
        drive = np.full(nq, DRIVE_FREE, np.int64)
        drive[self.blade_coordinates("theta")] = IN.collective
        drive[self.coordinate("delta")] = IN.tilt
        azimuths = np.array([self.coordinate(n) for n in self.rotor_names("psi")], np.int64)
        drive[azimuths] = IN.rotor
        for name in self.clamped:
            drive[self.coordinate(name)] = DRIVE_CLAMPED
        b = self.blocks
        hubs = np.array([self.body(n) for n in self.rotor_names("hub")], np.int64)
        return Addresses(
            fuselage=self.body("fuselage"), wing=self.body("wing"), hub=int(hubs[0]),
            blade=np.array([self.body(n) for n in self.blade_names("blade")], np.int64),
            x=self.coordinate("x"), z=self.coordinate("z"), tilt=self.coordinate("delta"),
            azimuth=int(azimuths[0]), flap=self.blade_coordinates("beta"),
            pitch=self.blade_coordinates("theta"), lag=self.blade_coordinates("zeta"),
            drive=drive, driven=(drive != DRIVE_FREE).astype(np.int64),
            q=b["q"].start, qdot=b["qdot"].start, aero=b["aero"].start, inflow=b["inflow"].start,
            control=b["control"].start, wing_aero=b["wing_aero"].start, gear=b["gear"].start, n_y=n_y,
            n_inflow=self.n_inflow, hubs=hubs, azimuths=azimuths,
            rotor_blade=np.concatenate([[0], np.cumsum(self.rotor_blades)]).astype(np.int64),
            rotor_out=N_OUT + self.n_blades,
            attitude=self.coordinate("attitude") if self.pitch else -1,
            tail=b["tail"].start if self.pitch else -1,
            pitch_control=b["pitch_control"].start if self.pitch else -1)

    def state_names(self) -> list[str]:
        """A readable name for every component of y."""
        names = list(self.coordinates) + [f"{c}_dot" for c in self.coordinates]
        for k in range(self.n_blades):
            for j in range(self.n_points):
                names += [f"aero state {s} of blade {k} at point {j}" for s in range(AERO_STATES_PER_POINT)]
        for r in range(self.n_rotors):
            of = "" if self.n_rotors == 1 else f" of rotor {r}"
            names += [f"induced velocity v0{of}"]
            if self.n_inflow == 3:
                names += [f"induced velocity cosine harmonic v1c{of}", f"induced velocity sine harmonic v1s{of}"]
        if self.pitch:
            names += ["tail rotor thrust T_t", "elevator deflection delta_e"]
        names += ["speed command U_c", "speed command rate U_c_dot"]
        parts = ["free"] + (["immersed"] if self.n_rotors == 1 else
                            [f"rotor {r}'s immersed" for r in range(self.n_rotors)])
        for p in parts:
            names += [f"wing aero state {s} of the {p} part" for s in range(N_SECTION_STATES)]
        names += ["brake anchor x_a"]
        if self.pitch:
            names += ["attitude error integral"]
        return names

    def wing_aero_states(self, y: np.ndarray) -> np.ndarray:
        """The wing_aero block of y (..., n_y) as (..., 1 + n_r parts, N_SECTION_STATES), a view."""
        a = y[..., self.blocks["wing_aero"]]
        return a.reshape(a.shape[:-1] + (wing_parts(self.n_rotors), N_SECTION_STATES))

    def output_names(self) -> list[str]:
        return (list(OUTPUTS) + [f"pitch_link_moment[{k}]" for k in range(self.n_blades)]
                + [f"rotor{r}_{o}" for r in range(self.n_rotors) for o in ROTOR_OUTPUTS])

    def aero_states(self, y: np.ndarray) -> np.ndarray:
        """The aero block of y (..., n_y) as (..., n_b, n_p, AERO_STATES_PER_POINT), a view."""
        a = y[..., self.blocks["aero"]]
        return a.reshape(a.shape[:-1] + (self.n_blades, self.n_points, AERO_STATES_PER_POINT))


def layout_markdown(layout: Layout, coordinate_doc: dict) -> str:
    """The state blocks and the coordinates of a layout as two markdown tables (docs/model.md is generated from
    it: ``python -m tiltwing.layout``)."""
    rotors = "" if layout.n_rotors == 1 else f" on {layout.n_rotors} rotors"
    lines = [f"n_y = {layout.n_y} for {layout.n_blades} blades{rotors} and {layout.n_points} Gauss points.", "",
             "| block | index | size | content | unit |", "|---|---|---|---|---|"]
    for name, sl in layout.blocks.items():
        if sl.stop == sl.start:  # an empty block (tail, pitch_control without fuselage pitch)
            continue
        content, unit = BLOCK_DOC[name]
        lines.append(f"| `{name}` | `{sl.start}:{sl.stop}` | {sl.stop - sl.start} | {content} | {unit} |")
    lines += ["", "| q index | name | meaning | unit |", "|---|---|---|---|"]
    for i, name in enumerate(layout.coordinates):
        meaning, unit = coordinate_doc[name.split("_")[0]]
        if layout.n_rotors > 1 and name.count("_") >= 1 and name.split("_")[0] in ("psi", "beta", "theta", "zeta"):
            meaning = f"rotor {name.split('_')[1]}: {meaning}"
        lines.append(f"| `{i}` | `{name}` | {meaning} | {unit} |")
    lines += ["", "| input | drives | unit |", "|---|---|---|"]
    for i, name in enumerate(INPUTS):
        driven = [c for c, d in zip(layout.coordinates, layout.addr.drive) if d == i]
        if name.startswith("cyclic") or name == "collective_diff":
            driven = [c for c in layout.coordinates if c.startswith("theta")]
        if name in ("elevator", "tail_thrust"):
            driven = ["attitude"] if layout.pitch else []
        lines.append(f"| `{name}` | {', '.join(f'`{c}`' for c in driven)} | {INPUT_UNITS[i]} |")
    return "\n".join(lines) + "\n"


def _find(names: tuple, name: str, what: str) -> int:
    try:
        return names.index(name)
    except ValueError:
        raise KeyError(f"no {what} named {name!r}; the model has {', '.join(names)}") from None
