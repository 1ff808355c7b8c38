# Verification: transient Couette flow, Morris, Fox & Zhu (1997) J. Comput. Phys. 136:214-226, section 5.1
# (series solution and check values: docs/verification.md, "Reference solutions").
# Plate z = 0 fixed (the first layer of a tank's bottom wall); plate z = L = 1 mm a body (its first layer at z = L)
# moving at V0 = 2.5e-5 m/s from t = 0 (ramp 0), periodic in x (the body moves across the seam), nu = 1e-6,
# laminar viscosity only, no density filter, no gravity, dx = L/20, c0 = 1e-3 m/s (Mach 0.025 on V0).
name: verify-couette
dx: 5.0e-5
h_over_dx: 1.3
gravity: [0.0, 0.0]
rho0: 1000.0
eos: {c0: 1.0e-3}
viscosity: {model: laminar, nu: 1.0e-6}
density_filter: {model: none}
time: {end: 1.0125, snapshot_every: 0.0225, probe_every: 0.0225}
periodic_x: true
domain: [[0.0, 2.5e-5], [5.0e-4, 9.75e-4]]
fluid:
  - box: [[0.0, 2.5e-5], [5.0e-4, 9.75e-4]]
walls:
  - tank: {box: [[0.0, 2.5e-5], [5.0e-4, 9.75e-4]], layers: 3, open_top: true}
bodies:
  - name: plate
    box: [[0.0, 9.75e-4], [5.0e-4, 1.125e-3]]
    layers: 3
    motion: {velocity: [2.5e-5, 0.0], ramp: 0.0}
