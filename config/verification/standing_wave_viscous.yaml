# Verification: linear standing wave (sloshing mode 1) in a rectangular tank, L = 1 m, depth h = 0.5 m:
# eta = A cos(pi x / L) cos(omega t), omega^2 = g k tanh(k h), k = pi/L: T1 = 1.1818 s (Lamb 1932, Hydrodynamics
# section 257; docs/verification.md, "Reference solutions"). A = 0.025 m (kA = 0.079, A/h = 0.05), dx = 0.02,
# laminar viscosity only, MLS. nu = 5e-3: the amplitude decay against the viscous rate (interior 2 nu k^2 plus the Stokes layers of the no-slip walls and bottom).
# Started at rest from the cosine surface (the linear solution at t = 0). Surface gauges at x = 0.1, 0.5, 0.9 m.
name: verify-standing-wave-viscous
dx: 0.02
h_over_dx: 1.3
kernel: cubic_spline
gravity: [0.0, -9.81]
rho0: 1000.0
eos: {gamma: 7, coef_sound: 10}
viscosity: {model: laminar, nu: 5.0e-3}
density_filter: {model: mls, every: 30}
time: {end: 6.0, cfl: 0.2, snapshot_every: 1.0, probe_every: 0.01}
fluid:
  - box: [[0.0, 0.0], [1.0, 0.5]]
    wave: {amplitude: 0.025, wavelength: 2.0, phase_deg: 0.0}
walls:
  - tank: {box: [[0.0, 0.0], [1.0, 0.8]], layers: 3, open_top: true}
probes:
  - {name: level, kind: surface, frame: fixed, x: [0.1, 0.5, 0.9], z: [0.2, 0.7]}
