# Verification: Lobovsky et al. (2014) J. Fluids Struct. 48:407-434, dam break H = 300 mm: impact pressure at the
# downstream wall, sensor 2 (15 mm above the floor). Geometry from resources/dam_break/lobovsky_2014_H300_geometry_aquagpusph.csv
# (the experimenters' AQUAgpusph set-up): tank 1.610 m x 0.600 m (closed), column 0.600 m x 0.300 m at the left wall.
# dx = 5 mm (H/dx = 60), the largest dx of which 1.610, 0.600 and 0.300 m are whole numbers (with 6 mm the floor's
# row stepped 1.33 dx in the downstream corner, where a modern-scheme particle leaked through: docs/verification.md);
# the paper's model (laminar + SPS, MLS). Sensor 2 is averaged over its face: points at 11, 15 and 19 mm on the wall
# face (x = 1.610 m), sampled at 5 kHz. Run to t = 0.9 s (T = t sqrt(g/H) = 5.1).
# sensor2_bulk: the same heights 3 dx inside the fluid (x = 1.595 m), beyond the wall's first fluid
# layer (an INFO row: sphcore/study/verification/lobovsky.py).
name: verify-lobovsky-h300
dx: 0.005
h_over_dx: 1.3
kernel: cubic_spline
gravity: [0.0, -9.81]
rho0: 1000.0
eos: {gamma: 7, coef_sound: 10}
viscosity: {model: laminar_sps, nu: 1.0e-6, cs: 0.12, ci: 0.0066}
density_filter: {model: mls, every: 30}
time: {end: 0.9, cfl: 0.2, snapshot_every: 0.1, probe_every: 0.0002}
fluid:
  - box: [[0.0, 0.0], [0.6, 0.3]]
walls:
  - tank: {box: [[0.0, 0.0], [1.61, 0.6]], layers: 3, open_top: false}
probes:
  - {name: sensor2, kind: pressure, frame: fixed, points: [[1.61, 0.011], [1.61, 0.015], [1.61, 0.019]]}
  - {name: sensor2_bulk, kind: pressure, frame: fixed, points: [[1.595, 0.011], [1.595, 0.015], [1.595, 0.019]]}
  - {name: sensor1, kind: pressure, frame: fixed, points: [[1.61, 0.003]]}
