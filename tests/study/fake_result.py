"""A fake sphcore result writer (tests only): the HDF5 layout of docs/interfaces.md, filled
with a known wake so that the analysis can be checked against exact numbers.

A towed case's transom moves with its body; a flume's (body at rest) stays, its speed that of
the stream behind the step. Surface: z_s(t, xi) = still + zeta(xi) + a sin(omega t - k xi) with
zeta the linear dry-transom wave -T cos(k xi) (k = 2 pi / wavelength) unless ``profile`` is
given; force fx = drag; the fluid's mass m0 (1 - mass_loss t / t_end); in the snapshots the
fluid fills the dx lattice behind the transom to still level (or, with ``depth_rate``, to
still + depth_rate (t - t_end), its top row over that fraction of its columns, spread evenly) and moves at the
stream's speed in a flume, rests in a towed tank.
"""

from __future__ import annotations

import json
import math

import h5py
import numpy as np
import yaml

FAKE_MASS = 500.0  # kg/m of fluid at t = 0


def write_fake_result(path, case_text: str, *, wavelength=None, amplitude=0.0, period=0.5,
                      drag=12.0, profile=None, steps=100, wall_time_s=1.5, threads=1,
                      mass_loss=0.0, depth_rate=0.0):
    case = yaml.safe_load(case_text)
    body = case["bodies"][0]
    (xb0, zb0), (xb1, zb1) = body["box"]
    still = case["fluid"][0]["box"][1][1]
    draft = still - zb0
    towed = body["motion"]["velocity"][0] != 0.0   # else the flume: the stream behind the step
    stream = case["fluid"][-1]   # a warm flume's stream has a velocity field (sphcore.study.warm)
    speed = (-body["motion"]["velocity"][0] if towed else stream["velocity"][0] if "velocity" in stream
             else float(np.median(stream["velocity_field"]["u"])))
    ramp = body["motion"].get("ramp", 0.0)
    wake = next(p for p in case["probes"] if p["kind"] == "surface")
    end, every = case["time"]["end"], case["time"]["probe_every"]
    t = np.arange(0.0, end + 0.5 * every, every)
    xi = np.asarray(wake["x"], dtype=float)
    lam = wavelength or 2 * math.pi * speed**2 / 9.81
    k = 2 * math.pi / lam
    zeta = profile(xi) if profile else -draft * np.cos(k * xi)
    z = still + zeta[None, :] + amplitude * np.sin(2 * math.pi * t[:, None] / period - k * xi[None, :])
    d = np.where(t < ramp, 0.5 * t - ramp / (2 * math.pi) * np.sin(math.pi * t / max(ramp, 1e-9)),
                 t - 0.5 * ramp)
    x_transom = xb1 - speed * d if towed else np.full_like(t, xb1)
    x_abs = x_transom[:, None] + xi[None, :]
    n_snap = int(end / case["time"]["snapshot_every"]) + 1
    dx, stream_x1 = case["dx"], stream["box"][1][0]
    with h5py.File(path, "w") as f:
        m = f.create_group("meta").attrs
        m["case_yaml"] = case_text
        m.update({"case_sha256": "0" * 64, "sphcore_version": "fake", "git_revision": "fake",
                  "packages": json.dumps({}), "units": json.dumps({}), "complete": True,
                  "n_fluid": 1000, "n_wall": 100, "n_body": 50, "h": 1.3 * case["dx"],
                  "c0": 10.0, "dx": case["dx"], "steps": steps, "wall_time_s": wall_time_s,
                  "mls_fallbacks": 0})
        if threads is not None:        # None: as `sphcore partial` writes it, without threads
            m["threads"] = threads
        dg = f.create_group("diagnostics")
        for name in ("t", "dt", "kinetic_energy", "mass", "max_speed", "max_density_error"):
            dg[name] = t if name == "t" else np.ones_like(t)
        dg["mass"][...] = FAKE_MASS * (1.0 - mass_loss * t / end)
        g = f.create_group("probes/" + wake["name"])
        g.attrs.update({"kind": "surface", "frame": wake["frame"]})
        g["t"], g["x"], g["x_abs"], g["z_surface"] = t, xi, x_abs, z
        fp = next(p for p in case["probes"] if p["kind"] == "force")
        g = f.create_group("probes/" + fp["name"])
        g.attrs.update({"kind": "force", "body": fp["body"]})
        g["t"], g["fx"], g["fz"] = t, np.full_like(t, drag), np.full_like(t, 400.0)
        for i in range(n_snap):
            ts = i * case["time"]["snapshot_every"]
            xt = float(np.interp(ts, t, x_transom))
            # the water behind the transom on the dx lattice up to still level, and 10 body particles
            rows, part = divmod((still + depth_rate * (ts - end)) / dx, 1.0)
            cols = np.arange(xt + 0.5 * dx, stream_x1, dx)
            wx, wz = np.meshgrid(cols, (np.arange(int(rows)) + 0.5) * dx)
            j = np.arange(cols.size)   # that fraction of the columns, spread evenly along the row
            top = cols[np.floor((j + 1) * part + 1e-9) > np.floor(j * part + 1e-9)]
            wx, wz = np.concatenate([wx.ravel(), top]), np.concatenate([wz.ravel(), np.full(top.size, (rows + 0.5) * dx)])
            n = wx.size
            xs = np.concatenate([wx, np.linspace(xt - 1, xt, 10)])
            zs = np.concatenate([wz, np.full(10, zb0)])
            s = f.create_group(f"snapshots/{i:05d}")
            s.attrs["t"] = ts
            u = np.concatenate([np.full(n, 0.0 if towed else speed), np.zeros(10)])
            for name, v in (("x", xs), ("z", zs), ("u", u), ("w", np.zeros(n + 10)),
                            ("rho", np.full(n + 10, 1000.0)), ("p", np.zeros(n + 10))):
                s[name] = v
            s["kind"] = np.concatenate([np.zeros(n), np.full(10, 2)]).astype(np.int8)
    return {"still": still, "draft": draft, "speed": speed, "wavelength": lam, "t": t, "xi": xi}
