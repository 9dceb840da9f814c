"""The paper's 16-coordinate tilt-wing tree (AIAA 92-0487 section 2.1, figures 1-3; docs/theory.md section 2.1),
and its generalisation to several rotors along the wing (docs/multibody.md, "Several rotors").

Bodies and coordinates in the default order ``by_blade`` (body i is moved by coordinate i; ``by_joint`` lists
every flap link, then every pitch link, then every blade, rotor by rotor). The model finds them by name
(layout.py):

    0 carriage     prismatic along inertial X     x (m)       massless intermediate body of the 2 translations
    1 fuselage L   prismatic along Z              z (m)       z = height of the fuselage centre of mass above
                                                             its height with the gear just touching the ground
    2 wing H       revolute about fuselage +Y     delta (rad) pivot at pivot_height above the fuselage CM;
                                                             delta = 0 helicopter mode, delta > 0 tilts forward
    3 hub C,F      revolute about the wing's +Z   psi (rad)   hub at hub_distance along the shaft; rotor turns
                   (the shaft n)                             counter-clockwise seen from +n
    per blade k = 0..n_b-1, at azimuth psi + 2 pi k / n_b (blade 0 points aft, -X, at psi = 0):
    4+3k flap link  revolute about -t at radius e_f   beta_k  (tip toward +n)
    5+3k pitch link revolute about +r at radius e_p   theta_k (leading edge toward +n)
    6+3k blade T    revolute about -n at radius e_l   zeta_k  (lag: back, against the rotation)

Blade frame at zero joint angles: e1 = r (radial out), e2 = t = n x r (toward the leading edge), e3 = n.

Fuselage pitch (``TiltwingMassGeometry.fuselage_pitch``): the carriage is followed by a massless ``heave`` body
(prismatic along Z, coordinate z) and the fuselage turns about -Y through its CM (coordinate ``attitude``, nose
up), carrying the wing; attitude = 0 moves every body as the paper's tree does. model.py builds it when the
aircraft file says fuselage.pitch = true (docs/model.md, "Fuselage pitch").

Several rotors (``TiltwingMassGeometry.rotors``: spanwise station y_r, spin s_r = +1 counter-clockwise seen
from +n or -1 clockwise, blade count): rotor r's hub sits at (0, y_r, hub_distance) in the wing frame, and its
bodies and coordinates carry the rotor's index, ``hub_r``, ``psi_r``, ``flap_link_r_k``, ``beta_r_k`` ...
(names ``rotor_name``; a single rotor keeps the paper's names). A clockwise rotor is the mirror image of a
counter-clockwise one through the plane of its shaft and the wing's chord: its hub turns about -n (psi_r > 0
clockwise seen from +n, blade k at azimuth psi_r + 2 pi k / n_b measured clockwise from aft), and its blade
frame is e1 = -r (toward the root), e2 = -n x r (still toward the leading edge, the direction of rotation),
e3 = n, so that flap (about +e2), pitch (about +e1) and lag (about +e3) keep the senses above (tip toward +n,
leading edge toward +n, back against the rotation) and a blade section sees the same air in its own frame as
the mirrored section of a counter-clockwise rotor. Mirror images cannot be built by rotations alone; this
frame is the proper rotation that makes the two rotors' dynamics exact mirrors (tests/multibody).
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np

from .tree import Body, Tree, TreeModel

COORDINATE_DOC = {
    "x": ("forward position of the fuselage (carriage, prismatic along X)", "m"),
    "z": ("height of the fuselage centre of mass above its height with the gear just touching", "m"),
    "attitude": ("fuselage pitch attitude about its CM, nose up (fuselage_pitch trees only)", "rad"),
    "delta": ("wing tilt about +Y, 0 = helicopter mode (driven)", "rad"),
    "psi": ("rotor azimuth of blade 0, in the rotor's sense (counter-clockwise seen from +n unless clockwise) "
            "(driven)", "rad"),
    "beta": ("flap of blade k, tip toward +n", "rad"),
    "theta": ("pitch of blade k, leading edge up (driven)", "rad"),
    "zeta": ("lag of blade k, back against the rotation", "rad"),
}
"""Meaning and unit of each coordinate (blade joints by their prefix): the layout's documentation."""

ORDERS = ("by_blade", "by_joint")
"""Body orders the builder offers: blade by blade (flap link, pitch link, blade of blade 0, then blade 1, ...),
or joint by joint (every flap link, then every pitch link, then every blade). Both list parents first; nothing
downstream may depend on which is used (the model finds bodies and coordinates by name)."""


def coordinate_names(n_blades: int) -> list[str]:
    """Coordinate names in the default (by_blade) order."""
    return tiltwing_tree(TiltwingMassGeometry(n_blades=n_blades)).coordinate_names


def body_names(n_blades: int) -> list[str]:
    """Body names in the default (by_blade) order."""
    return tiltwing_tree(TiltwingMassGeometry(n_blades=n_blades)).body_names


def index(name: str) -> int:
    """Index of a fixed coordinate ('x', 'z', 'delta', 'psi') in the default order."""
    return coordinate_names(1).index(name)


def beta_index(k: int) -> int:
    """Index of blade k's flap coordinate in the default order (tests and benchmarks of the bare tree)."""
    return coordinate_names(k + 1).index(f"beta_{k}")


def theta_index(k: int) -> int:
    return coordinate_names(k + 1).index(f"theta_{k}")


def zeta_index(k: int) -> int:
    return coordinate_names(k + 1).index(f"zeta_{k}")


@dataclass
class TiltwingMassGeometry:
    """Plain data the builder needs (SI). model.py fills it from the aircraft configuration."""

    n_blades: int = 4
    fuselage_mass: float = 1604.0
    fuselage_inertia: np.ndarray = field(default_factory=lambda: np.diag([1500.0, 4000.0, 4000.0]))
    wing_mass: float = 250.0
    wing_inertia: np.ndarray = field(default_factory=lambda: np.diag([1300.0, 35.0, 1300.0]))
    wing_cm: tuple = (0.0, 0.0, 0.0)  # from the pivot, wing frame (m)
    pivot_height: float = 1.2  # pivot above the fuselage CM (m)
    hub_mass: float = 80.0
    hub_polar_inertia: float = 20.0
    hub_transverse_inertia: float = 10.0
    hub_distance: float = 1.6  # hub from the pivot along the shaft (m)
    flap_hinge: float = 0.25  # e_f (m)
    pitch_bearing: float = 0.30  # e_p (m)
    lag_hinge: float = 0.35  # e_l (m)
    flap_link_mass: float = 2.0
    pitch_link_mass: float = 3.0
    link_inertia: float = 0.01  # isotropic (kg m^2)
    blade_mass: float = 40.0
    blade_cm_radius: float = 2.675  # from the shaft (m)
    blade_inertia: tuple = (0.53, 73.6, 73.6)  # principal about the CM along (e1, e2, e3) (kg m^2)
    rotors: tuple = ()  # RotorPlace per rotor; () = the paper's single rotor (station 0, +1, n_blades)
    fuselage_pitch: bool = False  # the fuselage pitches about its CM (coordinate attitude); False = the paper's

    def places(self) -> tuple:
        """The rotors' places: ``rotors``, or the paper's single counter-clockwise rotor on the wing's centre."""
        return tuple(self.rotors) or (RotorPlace(0.0, 1, self.n_blades),)


RotorPlace = namedtuple("RotorPlace", ["station", "spin", "n_blades"])
"""Where a rotor sits and how it turns: spanwise station y_r of its hub in the wing frame (m, +Y left), spin
s_r (+1 counter-clockwise seen from +n, -1 clockwise), number of blades."""


def rotor_name(base: str, r: int, n_rotors: int, k: int | None = None) -> str:
    """The name of rotor r's body or coordinate ``base`` (blade k's if k is given): the paper's names for a
    single rotor (hub, psi, beta_k), the rotor's index after the base for several (hub_1, psi_1, beta_1_k)."""
    name = base if n_rotors == 1 else f"{base}_{r}"
    return name if k is None else f"{name}_{k}"


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def build_tiltwing_tree(g: TiltwingMassGeometry, order: str = "by_blade") -> TreeModel:
    """Compile the tilt-wing tree of the module docstring from plain mass and geometry data."""
    return tiltwing_tree(g, order).compile()


def tiltwing_tree(g: TiltwingMassGeometry, order: str = "by_blade") -> Tree:
    """The tilt-wing tree, named and not yet compiled: bodies and coordinates carry the names of the module
    docstring, in the given order (ORDERS)."""
    if order not in ORDERS:
        raise ValueError(f"order must be one of {ORDERS}, got {order!r}")
    t = Tree()
    t.add(Body("carriage", -1, "prismatic", (1.0, 0.0, 0.0), coordinate="x"))
    if g.fuselage_pitch:  # a massless heave body, then the fuselage turning nose-up about its CM (about -Y)
        heave = t.add(Body("heave", 0, "prismatic", (0.0, 0.0, 1.0), coordinate="z"))
        fus = t.add(Body("fuselage", heave, "revolute", (0.0, -1.0, 0.0), mass=g.fuselage_mass,
                         inertia=np.asarray(g.fuselage_inertia, float), coordinate="attitude"))
    else:
        fus = t.add(Body("fuselage", 0, "prismatic", (0.0, 0.0, 1.0), mass=g.fuselage_mass,
                         inertia=np.asarray(g.fuselage_inertia, float), coordinate="z"))
    wing = t.add(Body("wing", fus, "revolute", (0.0, 1.0, 0.0), origin=(0.0, 0.0, g.pivot_height),
                      mass=g.wing_mass, com=tuple(g.wing_cm), inertia=np.asarray(g.wing_inertia, float),
                      coordinate="delta"))
    places = g.places()
    for r, place in enumerate(places):
        _add_rotor(t, g, wing, r, len(places), place, order)
    return t


def _add_rotor(t: Tree, g: TiltwingMassGeometry, wing: int, r: int, n_rotors: int, place, order: str) -> None:
    """Rotor r's hub and blades on the wing (module docstring); s = -1 builds the clockwise mirror image."""
    s, nb = (1.0 if place.spin > 0 else -1.0), place.n_blades

    def name(base, k=None):
        return rotor_name(base, r, n_rotors, k)

    hub = t.add(Body(name("hub"), wing, "revolute", (0.0, 0.0, s), origin=(0.0, place.station, g.hub_distance),
                     mass=g.hub_mass,
                     inertia=np.diag([g.hub_transverse_inertia, g.hub_transverse_inertia, g.hub_polar_inertia]),
                     coordinate=name("psi")))
    li = g.link_inertia * np.eye(3)

    def flap_link(k):
        # joint frame of the flap hinge: e1 radial = Rz(pi + 2 pi k / n) X, so blade 0 points along -X; the
        # clockwise rotor's e1 = -r: Rz(-2 pi k / n) X with the blade at -e1 (hub turning about -n)
        R0 = rot_z(math.pi + 2.0 * math.pi * k / nb) if s > 0 else rot_z(-2.0 * math.pi * k / nb)
        return t.add(Body(name("flap_link", k), hub, "revolute", (0.0, -s, 0.0),
                          origin=tuple(R0 @ np.array([s * g.flap_hinge, 0.0, 0.0])), rotation=R0,
                          mass=g.flap_link_mass, com=(s * 0.5 * (g.pitch_bearing - g.flap_hinge), 0.0, 0.0),
                          inertia=li, coordinate=name("beta", k)))

    def pitch_link(k, flap):
        return t.add(Body(name("pitch_link", k), flap, "revolute", (1.0, 0.0, 0.0),
                          origin=(s * (g.pitch_bearing - g.flap_hinge), 0.0, 0.0), mass=g.pitch_link_mass,
                          com=(s * 0.5 * (g.lag_hinge - g.pitch_bearing), 0.0, 0.0), inertia=li,
                          coordinate=name("theta", k)))

    def blade(k, pitch):
        return t.add(Body(name("blade", k), pitch, "revolute", (0.0, 0.0, -s),
                          origin=(s * (g.lag_hinge - g.pitch_bearing), 0.0, 0.0), mass=g.blade_mass,
                          com=(s * (g.blade_cm_radius - g.lag_hinge), 0.0, 0.0), inertia=np.diag(g.blade_inertia),
                          coordinate=name("zeta", k)))

    if order == "by_blade":
        for k in range(nb):
            blade(k, pitch_link(k, flap_link(k)))
    else:
        flaps = [flap_link(k) for k in range(nb)]
        pitches = [pitch_link(k, flaps[k]) for k in range(nb)]
        for k in range(nb):
            blade(k, pitches[k])


HingeMoments = namedtuple("HingeMoments", ["S_beta", "I_beta", "S_zeta", "I_zeta"])
"""First (kg m) and second (kg m^2) mass moments of what a blade's flap and lag hinges carry, about them."""


def hinge_moments(g: TiltwingMassGeometry) -> HingeMoments:
    """The blade's hinge mass moments, from the compiled tree itself at zero joint angles.

    I_j = Mhat[j, j] (the inertia of everything outboard of hinge j about its axis), S_j = |Q_j| / a for a unit
    acceleration field a normal to the hinge axis and the blade (the static moment that gravity or the
    centrifugal field acts through): along the shaft for the flap hinge, along the blade's in-plane tangent
    for the lag hinge. These are the numbers of the Lock number and the flap and lag frequencies, so they
    describe the very bodies the simulation flies.
    """
    from dataclasses import replace

    from .system import MultibodySystem

    tree = tiltwing_tree(replace(g, rotors=()))  # every rotor's blades are alike: the paper's rotor
    names = tree.coordinate_names
    sys_ = MultibodySystem(tree.compile(), gravity=(0.0, 0.0, 0.0))
    q = np.zeros(len(names))
    M = sys_.mass_matrix(q)
    b, z = names.index("beta_0"), names.index("zeta_0")
    t0 = np.cross([0.0, 0.0, 1.0], rot_z(math.pi) @ np.array([1.0, 0.0, 0.0]))  # blade 0's tangent t = n x r
    Q_b = sys_.generalized_forces(q, np.zeros_like(q), gravity=(0.0, 0.0, -1.0))[b]
    Q_z = sys_.generalized_forces(q, np.zeros_like(q), gravity=tuple(t0))[z]
    return HingeMoments(S_beta=abs(Q_b), I_beta=M[b, b], S_zeta=abs(Q_z), I_zeta=M[z, z])
