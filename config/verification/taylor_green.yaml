# Verification: 2D Taylor-Green vortex (Taylor & Green 1937; the standard SPH form, e.g. Adami, Hu & Adams 2013,
# J. Comput. Phys. 241:292-307, section 4.1; formulas: docs/verification.md).
# Periodic square L = 1 m, U = 1 m/s, nu = 0.01 m^2/s (Re = 100), dx = L/50, no walls, no gravity.
# u = -U cos(kx) sin(kz), w = U sin(kx) cos(kz), k = 2 pi / L: the kinetic energy decays as exp(-4 nu k^2 t)
# = exp(-16 pi^2 nu t / L^2) (rate 1.579 1/s). The initial velocity and pressure are not settable from a case file:
# sphcore.study.verification.run_taylor_green sets them on the Simulation (rows U, W, RHO) before the run.
# c0 = 10 U (Mach 0.1); background pressure = B = rho0 c0^2 / gamma (keeps the total pressure positive: no
# tensile instability; it is added to P in the momentum equation only).
name: verify-taylor-green
dx: 0.02
h_over_dx: 1.3
kernel: cubic_spline
gravity: [0.0, 0.0]
rho0: 1000.0
eos: {gamma: 7, c0: 10.0, background_pressure: 14285.714285714286}
viscosity: {model: laminar, nu: 0.01}
density_filter: {model: none}
time: {end: 1.5, cfl: 0.2, snapshot_every: 0.5, probe_every: 0.01}
periodic_x: true
periodic_z: true
domain: [[0.0, 0.0], [1.0, 1.0]]
fluid:
  - box: [[0.0, 0.0], [1.0, 1.0]]
