"""The results dataset (xarray) of a run, with units and long names on every variable, and its files.

Dimensions: ``time`` (s), ``blade`` (index), ``section`` (Gauss point radius, m). SI variables carry SI units;
a few variables are repeated in the field's customary units (ft, kt, deg) with the unit in their name.
docs/outputs.md lists every variable; ``output_table_markdown`` generates that list.

``results_table`` gives the same variables without xarray (results_table.Table: what ``tiltwing fly`` reads
back, the summary, the criteria, the CSV and the figures); ``build_dataset`` the xarray Dataset of the API.
xarray is imported only by what returns or reads a Dataset (it and pandas cost more than the command's work
outside the flight).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .atomic_files import remove_stale_temporaries, rewrite_atomically
from .config import FT, KT
from .flight_control import PHASES
from .layout import OUT, PITCH_LINK_OUT
from .records import Records  # noqa: F401 (its home; re-exported for the readers of the results)
from .results_table import Column, Table

if TYPE_CHECKING:
    import xarray as xr

RAD2DEG = 180.0 / np.pi


COORD_ATTRS = {
    "time": dict(units="s", long_name="simulated time"),
    "blade": dict(units="1", long_name="blade index (blade k at azimuth psi + 2 pi k / n_blades)"),
    "section": dict(units="m", long_name="radius of the Gauss point"),
    "rotor": dict(units="1", long_name="rotor index (the aircraft file's [[rotors]] order)"),
}
GLOBAL_ATTRS = dict(Conventions="CF-1.10", title="tiltwing simulation results",
                    institution="tiltwing (open-source tilt-wing rotorcraft simulator)",
                    source="tiltwing multibody simulation of a tilt-wing rotorcraft",
                    references="O'Heron et al., AIAA 92-0487; docs/outputs.md", history="written by tiltwing",
                    comment="inertial X forward, Z up; angles in degree unless the units say rad; "
                            "variables listed in docs/outputs.md")

#: CF standard names (CF standard name table, v93) where one means exactly what the variable holds: the
#: fuselage's displacement and velocity from its at-rest position, forward ("surge fore") and up ("heave up").
STANDARD_NAMES = dict(x="platform_surge_fore", u="platform_surge_rate_fore", speed_kt="platform_surge_rate_fore",
                      altitude="platform_heave_up", altitude_ft="platform_heave_up", w="platform_heave_rate_up")


def variable_attrs(name: str, units: str, long_name: str) -> dict:
    """CF attributes of data variable ``name``: units (UDUNITS strings), long_name, standard_name where the
    CF table has one, and the phase as a CF flag variable (flag_values with flag_meanings)."""
    attrs = dict(units=units, long_name=long_name)
    if name in STANDARD_NAMES:
        attrs["standard_name"] = STANDARD_NAMES[name]
    if name == "phase":
        attrs.update(flag_values=np.arange(len(PHASES), dtype=np.int8), flag_meanings=" ".join(PHASES))
    return attrs


def char_attrs(attrs: dict) -> dict:
    """``attrs`` with every text value as a fixed-length UTF-8 string, which h5netcdf writes as a netCDF
    NC_CHAR attribute instead of a variable-length NC_STRING (readers of the classic model need characters;
    xarray and netCDF-C read both back as the same text, non-ASCII included). Other values unchanged."""
    import h5py

    def char(text: str):
        b = text.encode("utf-8")
        return np.array(b, dtype=h5py.string_dtype("utf-8", max(len(b), 1)))

    return {k: char(v) if isinstance(v, str) else v for k, v in attrs.items()}


def cf_encoded(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` as a CF file should hold it, for writing (``cf_encoded(ds).to_netcdf(...)``): global and variable
    text attributes as characters (char_attrs), and no _FillValue on the coordinates (CF 2.5.1 forbids it
    there). A shallow copy: the data are shared; the file reads back as ``ds``."""
    out = ds.copy(deep=False)
    out.attrs = char_attrs(ds.attrs)
    for name, v in out.variables.items():
        v.attrs = char_attrs(ds.variables[name].attrs)
        if name in out.coords:
            v.encoding["_FillValue"] = None
    return out


def dataset_rows(rec) -> list[tuple]:
    """The data variables of the results of ``rec``: (name, dims, data, units, long_name), in order.

    Every row is computed record by record (no variable mixes times), so the rows of a run's records taken
    chunk by chunk are the rows of the whole run: ResultsWriter relies on it."""
    lay = rec.layout
    a, z0 = lay.addr, lay.static_z
    q, qd = rec.y[:, lay.blocks["q"]], rec.y[:, lay.blocks["qdot"]]
    g = rec.diag
    D = OUT._asdict()
    T = ("time",)
    beta, theta, zeta = q[:, a.flap], q[:, a.pitch], q[:, a.lag]
    x, z, tilt, psi = q[:, a.x], q[:, a.z], q[:, a.tilt], q[:, a.azimuth]
    rows = [
        ("x", T, x, "m", "horizontal position of the fuselage (forward)"),
        ("altitude", T, z - z0, "m", "altitude of the fuselage above its start (at rest on the gear)"),
        ("altitude_ft", T, (z - z0) / FT, "ft", "altitude of the fuselage above its start"),
        ("u", T, qd[:, a.x], "m s-1", "forward velocity"),
        ("w", T, qd[:, a.z], "m s-1", "vertical velocity (up)"),
        ("speed_kt", T, qd[:, a.x] / KT, "knot", "forward speed"),
        ("tilt", T, tilt * RAD2DEG, "degree", "wing tilt angle delta (0 = helicopter mode)"),
        ("tilt_rate", T, qd[:, a.tilt] * RAD2DEG, "degree s-1", "wing tilt rate"),
        ("azimuth", T, psi, "rad", "rotor azimuth psi of blade 0 (unwrapped)"),
        ("rotor_speed", T, qd[:, a.azimuth], "rad s-1", "rotor speed Omega"),
        ("collective", T, theta[:, 0] * RAD2DEG, "degree", "collective pitch theta_0 at 0.75 R"),
        ("thrust", T, g[:, D["thrust"]], "N", "rotor thrust along the shaft (blade aerodynamic loads)"),
        ("thrust_command", T, g[:, D["thrust_cmd"]], "N", "commanded thrust T* (limited)"),
        ("thrust_command_raw", T, g[:, D["thrust_raw"]], "N", "commanded thrust before limiting"),
        ("CT", T, g[:, D["CT"]], "1", "thrust coefficient C_T = T / (rho A (Omega R)^2)"),
        ("CT_command", T, g[:, D["CT_cmd"]], "1", "commanded thrust coefficient C_T*"),
        ("induced_velocity", T, g[:, D["v0"]], "m s-1", "uniform induced velocity v0 along -n (Pitt-Peters state)"),
        ("induced_velocity_1c", T, g[:, D["v1c"]], "m s-1",
         "three-state inflow: fore-aft gradient v1c at the tip (v = v0 + (r/R)(v1c cos psi + v1s sin psi); 0 uniform)"),
        ("induced_velocity_1s", T, g[:, D["v1s"]], "m s-1", "three-state inflow: lateral gradient v1s at the tip"),
        ("wake_skew", T, g[:, D["wake_skew"]] * RAD2DEG, "degree", "wake skew angle chi (0 in axial flow)"),
        ("hub_moment_c", T, g[:, D["hub_Mc"]], "N m", "first cosine moment of the thrust distribution M_c"),
        ("hub_moment_s", T, g[:, D["hub_Ls"]], "N m", "first sine moment of the thrust distribution L_s"),
        ("advance_ratio", T, g[:, D["mu"]], "1", "in-plane advance ratio mu = V_ip / (Omega R)"),
        ("axial_velocity", T, g[:, D["V_ax"]], "m s-1", "hub velocity along the shaft relative to the air"),
        ("inplane_velocity", T, g[:, D["V_ip"]], "m s-1", "hub velocity in the disk plane relative to the air"),
        ("rotor_force_x", T, g[:, D["rotor_Fx"]], "N", "rotor aerodynamic force along inertial X"),
        ("rotor_force_z", T, g[:, D["rotor_Fz"]], "N", "rotor aerodynamic force along inertial Z"),
        ("shaft_torque", T, g[:, D["shaft_torque"]], "N m", "rotor shaft torque (multiplier of the azimuth drive)"),
        ("rotor_power", T, g[:, D["rotor_power"]], "W", "shaft power = shaft torque x Omega"),
        ("tilt_torque", T, g[:, D["tilt_torque"]], "N m", "tilt actuator torque (multiplier of the tilt drive)"),
        ("wing_lift", T, g[:, D["wing_lift"]], "N", "wing lift (perpendicular to the flow; sign of its Z part)"),
        ("wing_drag", T, g[:, D["wing_drag"]], "N", "wing drag (along the flow)"),
        ("wing_alpha", T, g[:, D["wing_alpha"]] * RAD2DEG, "degree", "wing angle of attack at the aerodynamic centre"),
        ("wing_airspeed", T, g[:, D["wing_V"]], "m s-1", "air speed at the wing aerodynamic centre"),
        ("wing_immersed_fraction", T, g[:, D["wing_immersed"]], "1", "part of the wing span in the rotor slipstream"),
        ("slipstream_velocity", T, g[:, D["slip_velocity"]], "m s-1", "rotor slipstream velocity at the wing (along -n)"),
        ("wing_alpha_slipstream", T, g[:, D["wing_alpha_slip"]] * RAD2DEG, "degree",
         "angle of attack of the wing part in the slipstream"),
        ("wing_airspeed_slipstream", T, g[:, D["wing_V_slip"]], "m s-1", "air speed of the wing part in the slipstream"),
        ("wing_force_x", T, g[:, D["wing_Fx"]], "N", "wing aerodynamic force along X"),
        ("wing_force_z", T, g[:, D["wing_Fz"]], "N", "wing aerodynamic force along Z"),
        ("fuselage_force_x", T, g[:, D["fus_Fx"]], "N", "fuselage drag along X"),
        ("fuselage_force_z", T, g[:, D["fus_Fz"]], "N", "fuselage drag along Z"),
        ("gear_force_x", T, g[:, D["gear_Fx"]], "N", "landing gear force along X"),
        ("gear_force_z", T, g[:, D["gear_Fz"]], "N", "landing gear force along Z"),
        ("speed_law_weight", T, g[:, D["speed_weight"]], "1", "weight of the speed law in the thrust command"),
        ("collective_limit", T, g[:, D["coll_limit"]], "1", "collective limit active: +1 upper, -1 lower, 0 none"),
        ("collective_acceleration", T, g[:, D["theta0_ddot"]] * RAD2DEG, "degree s-2", "collective acceleration"),
        ("altitude_command", T, g[:, D["yc"]], "m", "desired altitude y_c"),
        ("altitude_command_ft", T, g[:, D["yc"]] / FT, "ft", "desired altitude y_c"),
        ("speed_command", T, rec.y[:, a.control], "m s-1", "filtered cruise-speed command U_c"),
        ("tilt_drift", T, tilt - g[:, D["delta_sched"]], "rad", "driving-constraint drift of the wing tilt"),
        ("azimuth_drift", T, psi - g[:, D["psi_sched"]], "rad", "driving-constraint drift of the azimuth"),
        ("phase", T, g[:, D["phase"]].astype(np.int8), "1", "flight phase (flag_meanings)"),
    ]
    return rows + _pitch_rows(rec) + _blade_rows(rec, beta, theta, zeta) + _rotor_rows(rec)


#: the pitching fuselage's results (fuselage.pitch only): (name, output of layout.OUTPUTS, factor, units, text)
PITCH_ROWS = (
    ("tail_force_x", "tail_Fx", 1.0, "N", "horizontal tail's aerodynamic force along X"),
    ("tail_force_z", "tail_Fz", 1.0, "N", "horizontal tail's aerodynamic force along Z"),
    ("tail_alpha", "tail_alpha", RAD2DEG, "degree", "tail angle of attack in its local flow (without the elevator)"),
    ("tail_dynamic_pressure", "tail_q", 1.0, "Pa", "dynamic pressure of the tail's local flow"),
    ("tail_downwash", "downwash", 1.0, "m s-1", "the wing's lifting-line downwash velocity at the tail"),
    ("tail_rotor_thrust", "tail_rotor_thrust", 1.0, "N", "tail rotor thrust along the fuselage's Z"),
    ("tail_rotor_thrust_command", "tail_thrust_cmd", 1.0, "N", "tail rotor thrust command"),
    ("elevator", "elevator", RAD2DEG, "degree", "elevator deflection (trailing edge down)"),
    ("pitch_moment_command", "pitch_moment_cmd", 1.0, "N m", "pitch controller's moment demand, nose up"),
    ("gear_pitch_moment", "gear_My", 1.0, "N m", "landing gear's moment on the attitude, nose up"),
)


def _pitch_rows(rec) -> list[tuple]:
    """The attitude, its rate and the tail's rows of dataset_rows (none without fuselage pitch)."""
    lay = rec.layout
    if not lay.pitch:
        return []
    T, D = ("time",), OUT._asdict()
    rows = [("attitude", T, rec.q("attitude") * RAD2DEG, "degree", "fuselage pitch attitude, nose up"),
            ("attitude_rate", T, rec.qdot("attitude") * RAD2DEG, "degree s-1", "fuselage pitch rate, nose up")]
    return rows + [(n, T, rec.diag[:, D[o]] * f, u, text) for n, o, f, u, text in PITCH_ROWS]


#: per-rotor results (several rotors only): (name, output of layout.ROTOR_OUTPUTS, units, long name)
ROTOR_ROWS = (
    ("rotor_thrust", "thrust", "N", "thrust of each rotor along its shaft"),
    ("rotor_CT", "CT", "1", "thrust coefficient of each rotor"),
    ("rotor_shaft_torque", "shaft_torque", "N m", "shaft torque of each rotor (multiplier of its azimuth drive)"),
    ("rotor_shaft_power", "power", "W", "shaft power of each rotor"),
    ("rotor_induced_velocity", "v0", "m s-1", "uniform induced velocity v0 of each rotor"),
    ("rotor_roll_moment", "Mx", "N m", "aerodynamic moment of each rotor about the wing pivot, along X"),
    ("rotor_pitch_moment", "My", "N m", "aerodynamic moment of each rotor about the wing pivot, along Y"),
    ("rotor_yaw_moment", "Mz", "N m", "aerodynamic moment of each rotor about the wing pivot, along Z"),
    ("rotor_drive_torque_z", "Qz", "N m", "reaction torque of each rotor's drive on the wing, along Z"),
)


def _rotor_rows(rec) -> list[tuple]:
    """The per-rotor rows of dataset_rows (none for a single rotor: the paper's records)."""
    lay = rec.layout
    if lay.n_rotors == 1:
        return []
    idx = {o: [lay.rotor_output(r, o) for r in range(lay.n_rotors)] for _, o, _, _ in ROTOR_ROWS}
    return [(name, ("time", "rotor"), rec.diag[:, idx[o]], units, text) for name, o, units, text in ROTOR_ROWS]


def _blade_rows(rec, beta, theta, zeta) -> list[tuple]:
    """The per-blade and per-section rows of dataset_rows."""
    nb = rec.layout.n_blades
    g = rec.diag
    dims_b, dims_bs = ("time", "blade"), ("time", "blade", "section")
    return [
        ("flap", dims_b, beta * RAD2DEG, "degree", "flap angle beta (tip toward +n)"),
        ("lag", dims_b, zeta * RAD2DEG, "degree", "lag angle zeta (back, against the rotation)"),
        ("pitch", dims_b, theta * RAD2DEG, "degree", "blade pitch theta (leading edge up)"),
        ("pitch_drift", dims_b, (theta - theta[:, :1]), "rad", "pitch driving-constraint drift from blade 0"),
        ("pitch_link_moment", dims_b, g[:, PITCH_LINK_OUT:PITCH_LINK_OUT + nb], "N m", "pitch-link moment (pitch drive multiplier)"),
        ("section_alpha", dims_bs, rec.sec[..., 0] * RAD2DEG, "degree", "section angle of attack"),
        ("section_speed", dims_bs, rec.sec[..., 1], "m s-1", "section speed relative to the air"),
        ("section_CN", dims_bs, rec.sec[..., 2], "1", "section normal-force coefficient"),
        ("section_CC", dims_bs, rec.sec[..., 3], "1", "section chord-force coefficient"),
        ("section_normal_force", dims_bs, rec.sec[..., 5], "N m-1", "section normal force per unit span"),
    ]


def results_table(rec, attrs: dict | None = None) -> Table:
    """The results of ``rec`` (Records) as a Table: the coordinates, every row of dataset_rows with its CF
    attributes (variable_attrs), the global attributes GLOBAL_ATTRS, complete=1 and ``attrs`` (None values
    left out)."""
    lay = rec.layout
    coords = dict(time=Column(("time",), rec.t, COORD_ATTRS["time"]),
                  blade=Column(("blade",), np.arange(lay.n_blades), COORD_ATTRS["blade"]),
                  section=Column(("section",), lay.section_radii, COORD_ATTRS["section"]))
    if lay.n_rotors > 1:
        coords["rotor"] = Column(("rotor",), np.arange(lay.n_rotors), COORD_ATTRS["rotor"])
    data_vars = {name: Column(dims, data, variable_attrs(name, units, long_name))
                 for name, dims, data, units, long_name in dataset_rows(rec)}
    table = Table(coords, data_vars, dict(GLOBAL_ATTRS, complete=1))
    table.attrs.update({k: v for k, v in (attrs or {}).items() if v is not None})
    return table


def build_dataset(rec, attrs: dict | None = None) -> xr.Dataset:
    """The results of ``rec`` as an xarray Dataset (the columns of results_table)."""
    return as_dataset(results_table(rec, attrs))


def as_dataset(table: Table) -> xr.Dataset:
    """``table`` as an xarray Dataset: the same arrays (shared), attributes and order, the dimension
    coordinates first and without a _FillValue (CF 2.5.1: xarray would give float coordinates NaN)."""
    import xarray as xr

    no_fill = {"_FillValue": None}
    variables = {name: xr.Variable(c.dims, c.values, attrs=c.attrs, encoding=no_fill)
                 for name, c in table.coords.items()}
    variables.update((name, xr.Variable(c.dims, c.values, attrs=c.attrs)) for name, c in table.data_vars.items())
    ds = xr.Dataset(variables)
    ds.attrs.update(table.attrs)
    return ds


def write_netcdf(ds: xr.Dataset, path: Path) -> None:
    """Write ``ds`` to ``path`` atomically (rewrite_atomically): an existing file is replaced whole or not at all;
    raises OSError when it could not be written (the old file, if any, is left as it was)."""
    note = rewrite_atomically(cf_encoded(ds), Path(path))
    if note:
        raise OSError(note)


#: ``reason`` of a results file while its run is going (and after a hard kill that left no time to say more)
REASON_RUNNING = "in progress (or the run was killed without a chance to close the file)"


class ResultsWriter:
    """The results file written as the run goes (netCDF-4, laid out with h5py as netCDF-C and h5netcdf lay it
    out; docs/reliability.md).

    The file is created at the start with every variable of results_table (units, long names) and the global
    attributes complete=0, reason=REASON_RUNNING. Its ``time`` dimension is a fixed one, as long as the records
    written: every variable is an HDF5 dataset that can grow up to ``max_records`` (the run's capacity), and
    ``append(records)`` grows them all by the new records and flushes the HDF5 file, so the file on disk is
    always a readable dataset of the run up to the last chunk written, and quick to open (an unlimited
    dimension would make h5netcdf size it by visiting every variable, at every variable created and opened).
    ``close(complete, reason, attrs)`` sets the final attributes (complete=1 only for a run that reached its
    end time) and closes it; the file is then final as it stands, with nothing rewritten.

    Without ``overwrite`` the file is created exclusively: an existing file raises FileExistsError.
    """

    def __init__(self, path: Path, layout, max_records: int, attrs: dict | None = None, overwrite: bool = False,
                 chunk_records: int = 100):
        import h5py

        self.path = Path(path)
        if self.path.is_symlink():  # h5py would write through the link, outside the output folder
            raise FileExistsError(f"{self.path} is a symbolic link (to {os.readlink(self.path)}); tiltwing does "
                                  "not write through links: remove it or choose another --out")
        remove_stale_temporaries(self.path)
        # locking=False: a reader (tiltwing plot, xarray) can open the live file between chunks; one writer
        # only, which the exclusive create ("x") and the link check above ensure
        self._h5 = h5py.File(self.path, "w" if overwrite else "x", track_order=True, locking=False)
        self.rewrite_note = ""  #: after a close that had to salvage the file: what happened
        self.dataset = None  #: after a clean close given the records: the results the file holds (a Table)
        self.max_records = int(max_records)
        try:
            table = results_table(Records.empty(layout))
            self._dsets = _lay_out(self._h5, table, self.max_records, max(1, min(chunk_records, self.max_records)))
            self.attrs = dict(table.attrs)
            self.attrs.update({k: v for k, v in (attrs or {}).items() if v is not None})
            self.attrs.update(complete=0, reason=REASON_RUNNING)
            _set_attrs(self._h5.attrs, self.attrs)
            _provenance(self._h5)
            self.n = 0
            self.failed = ""  #: why a write failed ("" while none did)
            self.flush()
        except BaseException:
            self._h5.close()
            raise

    def flush(self) -> None:
        self._h5.flush()

    def append(self, rec) -> None:
        """Append the records of a chunk (simulate.Records) and flush. A failed write (a full disk, a file-size
        limit) shrinks the variables back to the records before the chunk and raises ResultsWriteError."""
        n0, n1 = self.n, self.n + len(rec.t)
        if n1 == n0:
            return
        if n1 > self.max_records:
            raise ValueError(f"{self.path}: {n1} records exceed the {self.max_records} the file was laid out for")
        data = dict(time=rec.t)
        data.update((name, d) for name, _dims, d, _u, _l in dataset_rows(rec))
        try:
            self._write(data, n0, n1)
            self.attrs["simulated_time_s"] = float(rec.t[-1])
            _set_attrs(self._h5.attrs, dict(simulated_time_s=self.attrs["simulated_time_s"]))
            self.flush()
        except Exception as e:
            self.failed = f"writing the records from t = {float(rec.t[0]):.2f} s failed: {_os_reason(e)}"
            self._shrink(n0)
            raise ResultsWriteError(f"{self.path}: {self.failed}") from e
        self.n = n1

    __call__ = append

    def _write(self, data: dict, n0: int, n1: int) -> None:
        from h5py import h5s

        for name, dset in self._dsets.items():  # h5py datasets of the time-dependent variables
            # low-level h5py (5x faster than dset.resize + dset[...] = for ~60 small writes a chunk)
            a = np.ascontiguousarray(data[name], dtype=dset.dtype)
            rest = a.shape[1:]
            dset.id.set_extent((n1, *rest))
            fspace = dset.id.get_space()
            fspace.select_hyperslab((n0,) + (0,) * len(rest), a.shape)
            dset.id.write(h5s.create_simple(a.shape), fspace, a)

    def _shrink(self, n: int) -> None:
        """Back to n records after a failed write (best effort: the close salvages the file otherwise)."""
        for dset in self._dsets.values():
            try:
                dset.id.set_extent((n, *dset.shape[1:]))
            except Exception:  # noqa: BLE001
                pass

    def set_attrs(self, **attrs) -> None:
        a = {k: v for k, v in attrs.items() if v is not None}
        self.attrs.update(a)
        _set_attrs(self._h5.attrs, a)
        self.flush()

    def close(self, complete: bool, reason: str, attrs: dict | None = None, records=None) -> None:
        """Final attributes and close (idempotent).

        ``records`` (all the records appended, e.g. kept in memory by the run) are what the file holds: after
        a clean close they become ``dataset`` (its readers, the CSV and the figures, need not open the file
        again). If the file could not be written or closed cleanly (a full disk) and does not hold them bit
        for bit, it is replaced by them (salvage) and ``rewrite_note`` says so: whatever happens, the file
        holds the records appended, readable.
        """
        if self._h5 is None:
            return
        a = {k: v for k, v in dict(attrs or {}).items() if v is not None}
        a.update(complete=int(bool(complete)), reason=reason)
        self.attrs.update(a)
        try:
            _set_attrs(self._h5.attrs, a)
            self.flush()
        except Exception as e:  # noqa: BLE001
            self.failed = self.failed or f"closing the file failed: {_one_line(e)}"
        finally:
            self._dsets = {}
            try:
                self._h5.close()
            except Exception as e:  # noqa: BLE001
                self.failed = self.failed or f"closing the file failed: {_one_line(e)}"
            self._h5 = None
        if records is None or len(records.t) != self.n:
            return
        if not self.failed:
            self.dataset = results_table(records, attrs=self.attrs)
            return
        ds = build_dataset(records, attrs=self.attrs)
        if not faithful(self.path, ds):
            self.rewrite_note = salvage(ds, self.path)


def _lay_out(h5, table: Table, max_records: int, chunk: int) -> dict:
    """Create every variable of ``table`` in the open HDF5 file ``h5`` as netCDF-4 lays it out (what h5netcdf
    writes, without its per-variable bookkeeping: 0.2 s for the 66 variables): each dimension coordinate a
    dimension scale with its ``_Netcdf4Dimid``, each variable attached to the scales of its dimensions with
    its ``_Netcdf4Coordinates``, then its attributes. The time-dependent variables start empty, chunked by
    ``chunk`` records, able to grow to ``max_records`` (a fixed dimension: not unlimited). Returns them."""
    ids = {name: np.array(i, dtype=np.int32) for i, name in enumerate(table.coords)}
    growing = {}
    for name, c in table.variables.items():
        rest = tuple(table.sizes[d] for d in c.dims[1:])
        if c.dims[0] == "time":
            d = h5.create_dataset(name, (0, *rest), dtype=c.dtype, maxshape=(max_records, *rest),
                                  chunks=(chunk, *rest), track_order=True)
            growing[name] = d
        else:
            d = h5.create_dataset(name, data=c.values, track_order=True)
        if name in table.coords:
            d.attrs["_Netcdf4Dimid"] = ids[name]
            d.make_scale(name)
        else:
            for axis, dim in enumerate(c.dims):
                d.dims[axis].attach_scale(h5[dim])
        d.attrs["_Netcdf4Coordinates"] = np.array([ids[dim] for dim in c.dims], dtype=np.int32)
        _set_attrs(d.attrs, c.attrs)
    return growing


def _provenance(h5) -> None:
    """The netCDF-4 provenance attribute (``_NCProperties``, ASCII characters) that netCDF-C and h5netcdf write
    in the files they create."""
    import h5py

    from . import __version__

    text = f"version=2,tiltwing={__version__},hdf5={h5py.version.hdf5_version},h5py={h5py.__version__}"
    h5.attrs["_NCProperties"] = np.array(text.encode("ascii"), dtype=h5py.string_dtype("ascii", len(text)))


def _set_attrs(h5attrs, attrs: dict) -> None:
    """Attributes as netCDF-4 stores them: text as characters (char_attrs), other scalars as 1-element arrays
    (as netCDF-C and h5netcdf write them)."""
    for k, v in char_attrs(attrs).items():
        h5attrs[k] = np.atleast_1d(v) if np.isscalar(v) else v


class ResultsWriteError(OSError):
    """The results file could not be written (full disk, quota, file-size limit, I/O error): exit code 5."""


def _one_line(e: BaseException) -> str:
    text = " ".join(str(e).split())
    return f"{type(e).__name__}: {text}" if text else type(e).__name__


def _os_reason(e: BaseException) -> str:
    """The operating system's reason inside an HDF5 error ("error message = 'No space left on device'")."""
    import re

    m = re.search(r"errno = (\d+), error message = '([^']*)'", str(e))
    if m:
        return f"{m.group(2)} (errno {m.group(1)})"
    return getattr(e, "strerror", None) or _one_line(e)


def faithful(path: Path, ds: xr.Dataset) -> bool:
    """The file opens and holds exactly the data of ``ds`` (every variable, bit for bit): after a failed write
    HDF5 can leave a readable file whose last flushed chunks were never stored (a full disk)."""
    import xarray as xr

    try:
        with xr.open_dataset(path, engine="h5netcdf") as f:
            if f.sizes.get("time", -1) != ds.sizes["time"]:
                return False
            return all(np.array_equal(f[n].values, v.values, equal_nan=v.dtype.kind == "f")
                       for n, v in ds.data_vars.items())
    except Exception:  # noqa: BLE001
        return False


def salvage(ds: xr.Dataset, path: Path) -> str:
    """Replace a damaged results file by ``ds`` (in memory) where it was: its space is freed first, so this
    fits where the rewrite did not; the bytes are made in memory and written with plain file writes (HDF5
    failing while it writes can take the process down). Returns what happened."""
    try:
        data = cf_encoded(ds).to_netcdf(engine="h5netcdf")
        Path(path).unlink(missing_ok=True)
        with open(path, "wb") as f:
            f.write(data)
        return "the streamed file was damaged by the failed write; rewritten from the records in memory"
    except Exception as e:  # noqa: BLE001
        return f"could not save the records ({_one_line(e)})"


def estimated_bytes(layout, n_records: int, chunk_records: int = 100) -> int:
    """Size of a results file of n_records (streamed: whole chunks of chunk_records), bytes, with 200 kB for the
    attributes and the HDF5 metadata (measured: about 100 kB)."""
    ds = results_table(Records.empty(layout))
    per = sum(v.dtype.itemsize * int(np.prod([ds.sizes[d] for d in v.dims if d != "time"]))
              for v in ds.variables.values() if "time" in v.dims)
    n = -(-max(n_records, 1) // chunk_records) * chunk_records
    return per * n + 200_000


def write_csv(ds: xr.Dataset, path: Path) -> None:
    """Time series as one CSV: scalar variables, then per-blade variables as name_k; units in the header."""
    cols, header = [ds["time"].values], ["time [s]"]
    for name, v in ds.data_vars.items():
        if v.dims == ("time",):
            cols.append(v.values)
            header.append(f"{name} [{v.attrs.get('units', '')}]")
        elif v.dims == ("time", "blade"):
            for k in range(v.shape[1]):
                cols.append(v.values[:, k])
                header.append(f"{name}_{k} [{v.attrs.get('units', '')}]")
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(header), comments="")


def output_table_markdown(ds: xr.Dataset) -> str:
    lines = ["| variable | dims | units | meaning | CF standard name |", "|---|---|---|---|---|"]
    for name, v in ds.data_vars.items():
        meaning = v.attrs.get("long_name", "")
        if "flag_meanings" in v.attrs:
            meaning += ": " + ", ".join(f"{int(k)} {m}" for k, m in zip(v.attrs["flag_values"],
                                                                        str(v.attrs["flag_meanings"]).split()))
        lines.append(f"| {name} | {', '.join(v.dims)} | {v.attrs.get('units', '')} | {meaning} | "
                     f"{v.attrs.get('standard_name', '')} |")
    return "\n".join(lines)


OUTPUTS_HEADER = """# Outputs

`tiltwing fly` writes `results.nc` (netCDF-4, h5netcdf engine; optionally `results.csv`) into its output
folder, with the figures beside it. `tiltwing.simulate(...)` returns the same xarray Dataset.
`tiltwing animate results.nc` draws the flight as a video (docs/mission.md, "Animation").

Dimensions: `time` (s, at the scenario's output step), `blade` (blade k sits at azimuth psi + 2 pi k / n_b),
`section` (radius of each Gauss point, m). Global attributes: `status`, `complete`, `wall_time_s`, `step_s`,
`total_mass_kg`, `cruise_speed_kt`, the tiltwing version, and the full aircraft and scenario as TOML
(`aircraft_toml`, `scenario_toml`), so a results file says what was flown.

Sign conventions: inertial X forward, Z up; the multipliers (shaft torque, tilt torque, pitch-link moments) are
the generalized forces the actuators apply on their coordinates, positive pushing the coordinate positive
(docs/multibody.md). Angles in degrees where the units do not say rad; SI elsewhere.

## CF conventions

The file follows the CF conventions 1.10 (`Conventions = "CF-1.10"`, with `title`, `institution`, `source`,
`history`, `references`, `comment`): units are UDUNITS-2 strings (`degree`, `m s-1`, `degree s-1`, `knot`,
`ft`, `N m-1`, ...); text attributes are written as netCDF characters (NC_CHAR), not netCDF-4 strings
(`results.cf_encoded`, `results.char_attrs`); the coordinates carry no `_FillValue`; the phase is a CF flag variable
(`flag_values` 0..4 with `flag_meanings`); the fuselage's displacement and velocity from its at-rest position
carry the CF standard names `platform_surge_fore` / `platform_heave_up` and their rates. One deliberate
departure: `time` is the elapsed simulated time in `s`, without the `since <epoch>` a CF time coordinate
takes, because the flight has no calendar date and an epoch would make xarray and other readers decode it to
dates. `tests/outputs/test_cf.py` runs the IOOS compliance checker (`compliance-checker`, suite cf:1.10,
offline) on a results file and allows only the message about that.

This table is generated: `.venv/bin/python -m tiltwing.results docs/outputs.md`.

"""


def write_outputs_doc(path) -> None:
    from .config import load_aircraft, load_scenario
    from .model import build_model

    _, layout = build_model(load_aircraft(), load_scenario())
    ds = build_dataset(Records.empty(layout))
    Path(path).write_text(OUTPUTS_HEADER + output_table_markdown(ds) + "\n")


if __name__ == "__main__":
    import sys

    write_outputs_doc(sys.argv[1] if len(sys.argv) > 1 else "docs/outputs.md")
