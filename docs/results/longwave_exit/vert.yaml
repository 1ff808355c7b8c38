name: long-wave-exit
dx: 0.02
h_over_dx: 1.5
kernel: wendland_c2
scheme: modern
viscosity: {model: laminar_sps, nu: 1.0e-06, cs: 0.12, ci: 0.0066}
integrator: leapfrog
time: {end: 25.0, cfl: 0.2, snapshot_every: 1.0, probe_every: 0.02}
fluid:
  - {box: [[0.0, 0.0], [8.0, 0.34]], velocity: [1.2, 0.0]}
walls:
  - block: {box: [[-0.22, -0.06], [8.14, 0.0]]}
open_boundaries:
  - {name: inlet, kind: inflow, x: 0.0, z: [0.0, 0.3], velocity: [1.2, 0.0], layers: 4}
  - {name: outlet, kind: outflow, x: 8.0, z: [0.0, 0.6], layers: 4, level: 0.3, mean_velocity: 1.2}
probes:
  - {name: level, kind: surface, x: [0.5, 1.0, 2.0, 3.0, 3.9, 5.0, 6.0, 7.0, 7.8], z: [0.0, 0.6]}
  - {name: q, kind: flux, x: [0.5, 3.9, 7.8], z: [0.0, 0.6]}
damping_zones:
  - {name: zone, x: [4.0, 8.0], beta: 10.0, velocity: [1.2, 0.0], components: vertical}
