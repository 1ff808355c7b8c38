# Verification: transient plane Poiseuille flow, Morris, Fox & Zhu (1997) J. Comput. Phys. 136:214-226, section 5.1
# (series solution and check values: docs/verification.md, "Poiseuille").
# Plates at z = 0 and z = L = 1 mm (the first wall-particle layers: inner box [dx/2, L - dx/2]), periodic in x,
# body force F = 2e-4 m/s^2 along x, nu = 1e-6, laminar viscosity only, no density filter, dx = L/20, c0 = 1e-3 m/s
# (Mach 0.025 on u_max = 2.5e-5 m/s). Snapshots every 0.0225 s hold the profiles at the check times 0.0225, 0.045,
# 0.1125, 0.225 s and at 1.0125 s (steady within 5e-5 of u_max). As tests/core/physics/test_poiseuille.py.
name: verify-poiseuille
dx: 5.0e-5
h_over_dx: 1.3
gravity: [2.0e-4, 0.0]
rho0: 1000.0
eos: {c0: 1.0e-3}
viscosity: {model: laminar, nu: 1.0e-6}
density_filter: {model: none}
time: {end: 1.0125, snapshot_every: 0.0225, probe_every: 0.0225}
periodic_x: true
fluid:
  - box: [[0.0, 2.5e-5], [5.0e-4, 9.75e-4]]
walls:
  - tank: {box: [[0.0, 2.5e-5], [5.0e-4, 9.75e-4]], layers: 3, open_top: false}
