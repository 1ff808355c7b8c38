# Verification: a box floating at rest at draft T = 0.1 m (a body with no motion) in a still tank
# (docs/verification.md, "floating box"): the fluid's force on it is the buoyancy rho0 g T L = 981 N/m
# and the surface beside it stays at the still-water level 0.6 m.
name: verify-floating-box
dx: 0.02
h_over_dx: 1.3
kernel: cubic_spline
gravity: [0.0, -9.81]
rho0: 1000.0
eos: {gamma: 7, coef_sound: 10}
viscosity: {model: laminar_sps, nu: 1.0e-6, cs: 0.12, ci: 0.0066}
density_filter: {model: mls, every: 30}
time: {end: 2.0, cfl: 0.2, snapshot_every: 0.5, probe_every: 0.02}
fluid:
  - box: [[0.0, 0.0], [3.0, 0.6]]
walls:
  - tank: {box: [[0.0, 0.0], [3.0, 1.2]], layers: 3}
bodies:
  - {name: box, box: [[1.0, 0.5], [2.0, 0.9]], layers: 3, motion: {velocity: [0.0, 0.0]}}
probes:
  - {name: lift, kind: force, body: box}
  - {name: level, kind: surface, frame: fixed, x: [0.96, 0.98, 2.02, 2.04], z: [0.3, 1.0]}
