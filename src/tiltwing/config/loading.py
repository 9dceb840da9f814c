"""TOML loading, dumping, packaged defaults and cross-file checks."""

from __future__ import annotations

import math
import re
import tomllib
from importlib import resources
from pathlib import Path
from typing import Any, TypeVar

import tomli_w
from pydantic import BaseModel, ValidationError

from ._common import KT
from .aircraft import Aircraft
from .errors import ConfigError, Problem, problems_from_validation_error
from .scenario import DEFAULT_CT_OVER_SIGMA_MAX, Scenario

M = TypeVar("M", bound=BaseModel)

AIRCRAFT_FILE = "reference_aircraft.toml"
SCENARIO_FILE = "paper_flight.toml"
#: the packaged scenarios, loadable by name (load_scenario("round_trip"), tiltwing fly --scenario round_trip)
PACKAGED_SCENARIOS = ("paper_flight", "round_trip", "xc142a_round_trip")

#: highest tip Mach number (hover, and helical in cruise) accepted: the compressible attached-flow model
#: needs beta_M = sqrt(1 - M^2) well above 0, and its airfoil constants stop at M = 0.7-0.8.
MAX_TIP_MACH = 0.95

#: largest step x rate accepted for a stiff structural mode: h omega of a spring (omega = sqrt(k / m_eff)) and
#: h c / m_eff of a damper. Classical RK4 is stable up to h omega = 2.83 (undamped oscillator), h c/m = 2.79
#: (pure decay) and |lambda h| = 2.62 on the ray of the reference blade on its flap stop (lambda = -174 +- 271i
#: 1/s, measured: docs/performance.md "The step"); 2 leaves a margin of 1.3 to the coupling with the
#: aerodynamic, centrifugal and gyroscopic terms. Accuracy is not this rule's business: the convergence study
#: of the mission outputs picks the step (the reference flight at 5 ms is within 0.007 ft of a 0.25 ms run).
#: The reference aircraft at its 5 ms: 1.63 (flap stop damper); the XC-142A at its 2.5 ms: 1.56.
MAX_STEP_X_RATE = 2.0



def _data_dir() -> Path:
    return Path(str(resources.files("tiltwing") / "data"))


def _packaged_text(name: str) -> str:
    return (resources.files("tiltwing") / "data" / name).read_text(encoding="utf-8")


def default_aircraft_toml() -> str:
    """Text of the packaged reference aircraft file (with comments), to copy and edit."""
    return _packaged_text(AIRCRAFT_FILE)


def default_scenario_toml() -> str:
    """Text of the packaged scenario file (the paper's flight, with comments), to copy and edit."""
    return _packaged_text(SCENARIO_FILE)


# ---------------------------------------------------------------------------------------------------------
_HEADER = re.compile(r"^\[\[?\s*([^\[\]]+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"^([A-Za-z0-9_\-.\"' ]+?)\s*=(.*)$")


def _split_key(k: str) -> tuple[str, ...]:
    return tuple(p.strip().strip("\"'") for p in k.split("."))


def key_lines(text: str) -> dict[tuple[str, ...], int]:
    """Line number (1-based) of each table header and key in a TOML text (best effort, for messages)."""
    out: dict[tuple[str, ...], int] = {}
    table: tuple[str, ...] = ()
    depth = 0
    for i, raw in enumerate(text.splitlines(), 1):
        s = raw.split("#", 1)[0].strip() if '"' not in raw and "'" not in raw else raw.strip()
        if not s or s.startswith("#"):
            continue
        if depth > 0:  # inside a multi-line array
            depth += s.count("[") - s.count("]")
            continue
        m = _HEADER.match(s)
        if m:
            table = _split_key(m.group(1))
            out.setdefault(table, i)
            continue
        m = _KEY.match(s)
        if m:
            out.setdefault(table + _split_key(m.group(1)), i)
            rest = m.group(2)
            depth = max(rest.count("[") - rest.count("]"), 0)
    return out


def _read(path: str | Path, what: str) -> tuple[dict[str, Any], str, Path]:
    try:
        p = Path(path).expanduser()
        file = str(p)
    except (ValueError, RuntimeError) as e:  # e.g. no home directory for "~user"
        file = repr(path)
        raise ConfigError([Problem(file, "", f"not a usable file path ({e})", kind="file")], what) from None
    if not file.isprintable():
        file = repr(file)
    if p.is_dir():
        raise ConfigError([Problem(file, "", "is a folder, not a TOML file", kind="file")], what)
    try:
        text = p.read_text(encoding="utf-8").removeprefix("\ufeff")  # a byte-order mark (Windows editors)
    except FileNotFoundError:
        raise ConfigError([Problem(file, "", f"file not found (cwd {Path.cwd()})", kind="file")], what) from None
    except UnicodeDecodeError as e:
        raise ConfigError([Problem(file, "", f"not UTF-8 text ({e.reason} at byte {e.start})", kind="file")],
                          what) from None
    except OSError as e:
        raise ConfigError([Problem(file, "", f"cannot read the file ({e.strerror or e})", kind="file")],
                          what) from None
    except ValueError as e:  # e.g. a NUL byte in the path ("embedded null byte")
        raise ConfigError([Problem(file, "", f"cannot read the file: not a valid path ({e})", kind="file")],
                          what) from None
    return _parse(text, file, what), text, p.resolve().parent


def _parse(text: str, file: str, what: str) -> dict[str, Any]:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        line = getattr(e, "lineno", None)
        col = getattr(e, "colno", None)
        m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
        if m:
            line, col = int(m.group(1)), int(m.group(2))
        bare = getattr(e, "msg", None) or re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", msg)
        if line is None and "end of document" in msg:
            line = text.count("\n") + 1
        lines = text.splitlines()
        where = f": {lines[line - 1].strip()!r}" if line is not None and 0 < line <= len(lines) and \
            lines[line - 1].strip() else ""
        raise ConfigError([Problem(file, "", f"TOML syntax error: {bare}{where}", line=line, column=col,
                                   kind="syntax")], what) from None


def _validate(cls: type[M], data: Any, file: str, base_dir: Path | None, text: str | None, what: str) -> M:
    try:
        return cls.model_validate(data, context={"base_dir": base_dir})
    except ValidationError as e:
        problems = problems_from_validation_error(e, cls, file, key_lines(text) if text else None)
        raise ConfigError(problems, what) from None


def load_aircraft(path: str | Path | None = None) -> Aircraft:
    """Read an aircraft TOML file (None: the packaged reference aircraft). Raises ConfigError."""
    if path is None:
        text = default_aircraft_toml()
        file = str(_data_dir() / AIRCRAFT_FILE)
        return _validate(Aircraft, _parse(text, file, "aircraft configuration"), file, _data_dir(), text,
                         "aircraft configuration")
    data, text, base = _read(path, "aircraft configuration")
    return _validate(Aircraft, data, str(path), base, text, "aircraft configuration")


def load_scenario(path: str | Path | None = None) -> Scenario:
    """Read a scenario TOML file (None: the packaged paper flight; a name of PACKAGED_SCENARIOS, not a file
    here: that packaged scenario). Raises ConfigError."""
    name = str(path) if path is not None else None
    if path is None or (name in PACKAGED_SCENARIOS and not Path(name).exists()):
        file_name = SCENARIO_FILE if path is None else f"{name}.toml"
        text = _packaged_text(file_name)
        file = str(_data_dir() / file_name)
        return _validate(Scenario, _parse(text, file, "scenario"), file, _data_dir(), text, "scenario")
    data, text, base = _read(path, "scenario")
    return _validate(Scenario, data, str(path), base, text, "scenario")


def aircraft_from_dict(d: dict[str, Any], source: str = "<dict>", base_dir: str | Path | None = None) -> Aircraft:
    """Validate a dict shaped like the aircraft TOML. Relative airfoil paths resolve against ``base_dir``
    (default: the working directory). Raises ConfigError."""
    return _validate(Aircraft, d, source, Path(base_dir) if base_dir else None, None, "aircraft configuration")


def scenario_from_dict(d: dict[str, Any], source: str = "<dict>") -> Scenario:
    """Validate a dict shaped like the scenario TOML. Raises ConfigError."""
    return _validate(Scenario, d, source, None, None, "scenario")


def dump_toml(model: BaseModel) -> str:
    """TOML text of a configuration model (optional fields left unset are omitted): load(dump(x)) == x."""
    data = model.model_dump(mode="python", exclude_none=True)
    return f"# {type(model).__name__} written by tiltwing.config.dump_toml\n\n" + tomli_w.dumps(data)


# ---------------------------------------------------------------------------------------------------------
def thrust_limit_N(aircraft: Aircraft, scenario: Scenario) -> float:
    """The thrust command limit: controller.thrust_max_N, or C_T/sigma = DEFAULT_CT_OVER_SIGMA_MAX (0.16) at the spin-up rotor speed."""
    if scenario.controller.thrust_max_N is not None:
        return scenario.controller.thrust_max_N
    return aircraft.thrust_at_N(DEFAULT_CT_OVER_SIGMA_MAX, scenario.rotor_speed_rad_s)


def effective_wind_m_s(aircraft: Aircraft, scenario: Scenario) -> tuple[float, float, float]:
    """rig.wind_m_s when given, else air.wind_m_s."""
    w = scenario.rig.wind_m_s
    return w if w is not None else aircraft.air.wind_m_s


#: the stiff springs and dampers check_compatible bounds against the step: (field path, unit, kind, symbol of the
#: effective inertia, its unit, what it is, the Aircraft property giving it)
_STIFF_MODES = (
    ("rotor.stop_stiffness_N_m_per_rad", "N m/rad", "spring", "I_beta", "kg m^2",
     "the flap inertia of links and blade about the flap hinge", "flap_inertia_kg_m2"),
    ("rotor.stop_damping_N_m_s_per_rad", "N m s/rad", "damper", "I_beta", "kg m^2",
     "the flap inertia of links and blade about the flap hinge", "flap_inertia_kg_m2"),
    ("rotor.lag_spring_N_m_per_rad", "N m/rad", "spring", "I_zeta", "kg m^2",
     "the blade inertia about the lag hinge", "lag_inertia_kg_m2"),
    ("rotor.lag_damper_N_m_s_per_rad", "N m s/rad", "damper", "I_zeta", "kg m^2",
     "the blade inertia about the lag hinge", "lag_inertia_kg_m2"),
    ("landing_gear.stiffness_z_N_per_m", "N/m", "spring", "m", "kg", "the total mass", "total_mass_kg"),
    ("landing_gear.damping_z_N_s_per_m", "N s/m", "damper", "m", "kg", "the total mass", "total_mass_kg"),
    ("landing_gear.stiffness_x_N_per_m", "N/m", "spring", "m", "kg", "the total mass", "total_mass_kg"),
    ("landing_gear.damping_x_N_s_per_m", "N s/m", "damper", "m", "kg", "the total mass", "total_mass_kg"),
)


def _mass_source(aircraft: Aircraft, prop: str) -> str:
    """The mass fields an effective inertia comes from, with their values (a too-light blade names itself)."""
    b = aircraft.blade
    if prop == "total_mass_kg":
        return (f"from fuselage.mass_kg = {aircraft.fuselage.mass_kg:g}, wing.mass_kg = {aircraft.wing.mass_kg:g}, "
                f"hub.mass_kg = {aircraft.hub.mass_kg:g}, blade.mass_kg = {b.mass_kg:g} kg")
    links = f", blade.flap_link_mass_kg = {b.flap_link_mass_kg:g} kg" if prop == "flap_inertia_kg_m2" else ""
    return f"from blade.mass_kg = {b.mass_kg:g} kg{links}"


def _field(model: BaseModel, path: str) -> Any:
    for part in path.split("."):
        model = getattr(model, part)
    return model


def step_rates(aircraft: Aircraft, scenario: Scenario) -> dict[str, float]:
    """step x rate of each stiff mode check_compatible bounds: h omega of the springs, h c / m_eff of the
    dampers (keys: the aircraft field paths; the gear only in free flight); unless in vacuum, h gamma Omega / 8,
    the aerodynamic flap damping of a blade at the spin-up rotor speed (key "flap_aero"). The blade sections'
    attached-flow states are not bounded: the time loop integrates them exactly (timeloop.py)."""
    h = scenario.solver.step_s
    out = {}
    for path, _, kind, _, _, _, prop in _STIFF_MODES:
        if path.startswith("landing_gear.") and scenario.rig.mode != "free":
            continue  # fuselage clamped on the whirl tower: the gear never acts
        v, m = _field(aircraft, path), getattr(aircraft, prop)
        out[path] = h * math.sqrt(v / m) if kind == "spring" else h * v / m
    if not scenario.rig.vacuum:
        out["flap_aero"] = h * aircraft.lock_number * scenario.rotor_speed_rad_s / 8.0
    return out


def check_compatible(aircraft: Aircraft, scenario: Scenario, aircraft_source: str = "<aircraft>",
                     scenario_source: str = "<scenario>") -> None:
    """Checks that need both files. Raises ConfigError listing every problem. Problems are reported in the
    scenario file, naming the aircraft value they conflict with, except the stiff springs and dampers against
    the step (explicit RK4 stability), which are reported in the aircraft file, naming the step."""
    problems: list[Problem] = []
    r, w, rig = aircraft.rotor, aircraft.wing, scenario.rig

    def add(path: str, value: Any, expected: str, file: str = scenario_source) -> None:
        problems.append(Problem(file, path, expected, value, kind="compatibility"))

    n = r.blades
    for name in ("initial_flap_deg", "initial_lag_deg"):
        v = getattr(rig, name)
        if len(v) not in (0, n):
            add(f"rig.{name}", list(v), f"{n} angles, one per blade (rotor.blades = {n} in {aircraft_source}), "
                "or [] for 0 on every blade")
    bad = [a for a in rig.initial_flap_deg if not r.droop_stop_deg <= a <= r.up_stop_deg]
    if bad:
        add("rig.initial_flap_deg", list(rig.initial_flap_deg),
            f"angles between rotor.droop_stop_deg = {r.droop_stop_deg:g} and rotor.up_stop_deg = "
            f"{r.up_stop_deg:g} deg ({aircraft_source})")
    for path, tilt in phase_values(scenario, "tilt_deg", "conversion.tilt_deg"):
        if not w.tilt_min_deg <= tilt <= w.tilt_max_deg:
            add(path, tilt, f"within the tilt joint's range [wing.tilt_min_deg, wing.tilt_max_deg] = "
                f"[{w.tilt_min_deg:g}, {w.tilt_max_deg:g}] deg ({aircraft_source})")
    omega = scenario.rotor_speed_rad_s
    a = aircraft.air.speed_of_sound_m_s
    tip = r.tip_speed(omega)
    if tip / a >= MAX_TIP_MACH:
        add(phase_path(scenario, 0, "rotor_speed_rad_s", "spin_up.rotor_speed_rad_s"), omega,
            f"hover tip Mach Omega R / a < {MAX_TIP_MACH} "
            f"(got {tip / a:.3f} with rotor.radius_m = {r.radius_m:g} m, air.speed_of_sound_m_s = {a:g} m/s in "
            f"{aircraft_source})")
    for path, v_kt in phase_values(scenario, "speed_kt", "cruise.speed_kt"):
        helical = math.hypot(tip, v_kt * KT) / a
        if helical >= MAX_TIP_MACH:
            add(path, v_kt, f"helical tip Mach sqrt((Omega R)^2 + V^2) / a < {MAX_TIP_MACH} (got {helical:.3f} "
                f"with the rotor of {aircraft_source})")
    if (scenario.rig.mode == "free" and scenario.controller.thrust_max_N is not None
            and scenario.controller.thrust_max_N <= aircraft.weight_N):
        add("controller.thrust_max_N", scenario.controller.thrust_max_N,
            f"> the weight {aircraft.weight_N:.0f} N ({aircraft_source}): the aircraft must be able to climb")

    _step_problems(aircraft, scenario, add, aircraft_source, scenario_source)
    if problems:
        raise ConfigError(problems, "aircraft and scenario combination")


def phase_path(scenario: Scenario, i: int, field: str, table1_path: str) -> str:
    """The field's path in the file: ``phases[i].field (kind)`` or, in the Table 1 form, its section's."""
    if scenario.table1:
        return table1_path
    return f"phases[{i}].{field} ({scenario.flight[i].kind})"


def phase_values(scenario: Scenario, field: str, table1_path: str) -> list[tuple[str, float]]:
    """(path, value) of every phase that sets ``field`` (the Table 1 form: its one section's)."""
    if scenario.table1:
        section, name = table1_path.split(".")
        return [(table1_path, getattr(getattr(scenario, section), name))]
    return [(phase_path(scenario, i, field, table1_path), getattr(p, field)) for i, p in enumerate(scenario.flight)
            if getattr(p, field) is not None]


def _step_problems(aircraft: Aircraft, scenario: Scenario, add, aircraft_source: str, scenario_source: str) -> None:
    """The explicit RK4 stability of the stiff modes at the chosen step (part of check_compatible)."""
    r = aircraft.rotor
    h = scenario.solver.step_s
    rates = step_rates(aircraft, scenario)
    step = f"for solver.step_s = {h:g} s ({scenario_source})"
    for path, unit, kind, sym, m_unit, what, prop in _STIFF_MODES:
        x = rates.get(path)
        if x is None or x <= MAX_STEP_X_RATE:
            continue
        m = getattr(aircraft, prop)
        if kind == "spring":
            limit = MAX_STEP_X_RATE**2 * m / h**2
            rule, got = f"step x omega <= {MAX_STEP_X_RATE:g}, omega = sqrt(k / {sym})", "step x omega"
        else:
            limit = MAX_STEP_X_RATE * m / h
            rule, got = f"step x c / {sym} <= {MAX_STEP_X_RATE:g}", f"step x c / {sym}"
        add(path, _field(aircraft, path),
            f"<= {limit:.3g} {unit} {step} ({rule}; {sym} = {m:.4g} {m_unit}, {what} (Aircraft.{prop}), "
            f"{_mass_source(aircraft, prop)}; got {got} = {x:.3g}: the explicit RK4 step diverges beyond about "
            "2.8); soften it, take a shorter step, or check the masses", file=aircraft_source)
    x = rates.get("flap_aero")
    if x is not None and x > MAX_STEP_X_RATE:
        omega, gamma = scenario.rotor_speed_rad_s, aircraft.lock_number
        add("solver.step_s", h,
            f"<= {MAX_STEP_X_RATE * 8.0 / (gamma * omega):.3g} s for the aerodynamic flap damping of the blades, "
            f"gamma Omega / 8 = {gamma * omega / 8.0:.4g} 1/s with spin_up.rotor_speed_rad_s = {omega:g} rad/s and "
            f"the Lock number gamma = rho a c R^4 / I_beta = {gamma:.4g} (air.density_kg_m3 = "
            f"{aircraft.air.density_kg_m3:g} kg/m^3, I_beta = {aircraft.flap_inertia_kg_m2:.4g} kg m^2 "
            f"{_mass_source(aircraft, 'flap_inertia_kg_m2')} in {aircraft_source}) (step x gamma Omega / 8 <= {MAX_STEP_X_RATE:g}; got {x:.3g}: the explicit RK4 "
            "step diverges beyond about 2.8)")
