"""Probe and diagnostic series of a run, sampled from the sorted particle state."""

import numpy as np

from . import state as S
from .diagnostics import state_diagnostics
from .probes import SURFACE_THRESHOLD, body_forces, line_fluxes, point_pressures, surface_heights


class Recorder:
    """Probe and diagnostic series, appended at each probe event."""

    def __init__(self, sim):
        self.sim = sim
        case = sim.case
        self.body_index = {b.name: k for k, b in enumerate(case.bodies)}
        self.series = {p.name: {"t": []} for p in case.probes}
        self.diagnostics = {k: [] for k in ("t", "dt", "kinetic_energy", "mass", "max_speed",
                                            "max_density_error")}

    def frame_x(self, frame, x):
        """Absolute x of probe positions x: as given in the fixed frame; for a body frame measured
        from its transom (aft end), positive behind it, i.e. away from the direction of travel.
        Heights are absolute in both frames."""
        x = np.asarray(x, dtype=np.float64)
        if frame == "fixed":
            return x
        k = self.body_index[frame]
        behind = 1.0 if self.sim.bodies[k, 0] <= 0.0 else -1.0
        return self.sim.aft_points[k, 0] + self.sim.body_offset(k)[0] + behind * x

    def sample(self):
        sim = self.sim
        args = (sim.F, sim.I, sim.cell_start, sim.g, sim.gi, sim.prm, sim.iprm)
        forces = None
        for p in sim.case.probes:
            rec = self.series[p.name]
            rec["t"].append(sim.t)
            if p.kind == "surface":
                xs = self.frame_x(p.frame, p.x)
                zs = surface_heights(xs, p.z[0], p.z[1], 0.25 * sim.case.dx, SURFACE_THRESHOLD,
                                     *args)
                rec.setdefault("x_abs", []).append(xs)
                rec.setdefault("z_surface", []).append(zs)
            elif p.kind == "pressure":
                pts = np.array(p.points, dtype=np.float64).reshape(-1, 2)
                pts[:, 0] = self.frame_x(p.frame, pts[:, 0])
                rec.setdefault("p", []).append(point_pressures(pts, *args))
            elif p.kind == "flux":
                xs = self.frame_x(p.frame, p.x)
                rec.setdefault("x_abs", []).append(xs)
                rec.setdefault("q", []).append(line_fluxes(xs, p.z[0], p.z[1], sim.case.dx, sim.F,
                                                           sim.I, sim.prm[S.P_M]))
            else:
                if forces is None:
                    forces = body_forces(sim.F, sim.I, len(sim.case.bodies), sim.prm[S.P_M])
                k = self.body_index[p.body]
                rec.setdefault("fx", []).append(forces[k, 0])
                rec.setdefault("fz", []).append(forces[k, 1])
        ke, mass, vmax, derr = state_diagnostics(sim.F, sim.I, sim.prm[S.P_RHO0], sim.prm[S.P_M])
        for key, value in zip(("t", "dt", "kinetic_energy", "mass", "max_speed",
                               "max_density_error"),
                              (sim.t, sim.clock[S.C_DT], ke, mass, vmax, derr)):
            self.diagnostics[key].append(value)

    def probe_tables(self):
        """{name: (attrs, arrays)} for io.write_result."""
        return probe_tables(self.sim.case, self.series)


def probe_tables(case, series):
    """{name: (attrs, arrays)} for io.write_result, from a run's probe series {name: {key: list}}."""
    out = {}
    for p in case.probes:
        rec = series[p.name]
        attrs = {"kind": p.kind}
        arrays = {"t": np.asarray(rec["t"])}
        if p.kind != "force":
            attrs["frame"] = p.frame
        if p.kind == "surface":
            arrays["x"] = np.asarray(p.x, dtype=np.float64)
            arrays["x_abs"] = np.asarray(rec.get("x_abs", []))
            arrays["z_surface"] = np.asarray(rec.get("z_surface", []))
        elif p.kind == "pressure":
            arrays["points"] = np.asarray(p.points, dtype=np.float64)
            arrays["p"] = np.asarray(rec.get("p", []))
        elif p.kind == "flux":
            arrays["x"] = np.asarray(p.x, dtype=np.float64)
            arrays["z"] = np.asarray(p.z, dtype=np.float64)
            arrays["x_abs"] = np.asarray(rec.get("x_abs", []))
            arrays["q"] = np.asarray(rec.get("q", []))
        else:
            attrs["body"] = p.body
            arrays["fx"] = np.asarray(rec.get("fx", []))
            arrays["fz"] = np.asarray(rec.get("fz", []))
        out[p.name] = (attrs, arrays)
    return out
