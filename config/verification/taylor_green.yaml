# Verification: 2D Taylor-Green vortex (Taylor & Green 1937; the standard SPH form, e.g. Adami, Hu & Adams 2013,
# J. Comput. Phys. 241:292-307, section 4.1; formulas: docs/verification.md, "Taylor-Green").
# Periodic square L = 1 m, U = 1 m/s, nu = 0.01 m^2/s (Re = 100), dx = L/50, no walls, no gravity.
# u = -U cos(kx) sin(kz), w = U sin(kx) cos(kz), k = 2 pi / L: the kinetic energy decays as exp(-4 nu k^2 t)
# = exp(-16 pi^2 nu t / L^2) (rate 1.579 1/s). The initial velocity and pressure come from the `initial` field
# taylor_green (sphcore/initial.py): p = -(rho0 U^2/4)(cos 2kx + cos 2kz), rho = rho0 (1 + p/B)^(1/gamma).
# c0 = 10 U (Mach 0.1); background pressure = B = rho0 c0^2 / gamma (keeps the total pressure positive: no
# tensile instability; it is added to P in the momentum equation only).
# Run by `sphcore run` (rule verify_simulate, per scheme); /diagnostics every probe_every give the decay series.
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
initial: {field: taylor_green, speed: 1.0, length: 1.0}
