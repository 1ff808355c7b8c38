# The flume tier's Fr_T = 2.5 case (config/flume.yaml, fr_t.window_transient_periods: 1) written by
# sphcore.study.transom.write_case, then boundary.velocity no_slip -> free_slip and time.end 11.72 -> 6.0.
# Run: sphcore run THIS -o OUT --threads 1 (docs/verification.md, "The settled flume wave against the
# conservation laws"); rows: flume_lid_FrT2.50_Tdx4_freeslip.csv.
name: FrT2.50
dx: 0.0125
h_over_dx: 1.5
kernel: wendland_c2
gravity:
- 0.0
- -9.81
rho0: 1000.0
eos:
  gamma: 7.0
  coef_sound: 10.0
viscosity:
  model: laminar_sps
  nu: 1.0e-06
  cs: 0.12
  ci: 0.0066
scheme: modern
density_filter:
  model: none
density_diffusion:
  model: fourtakas
  delta: 0.1
boundary:
  model: mdbc
  velocity: free_slip
shifting:
  model: none
integrator: leapfrog
time:
  end: 6.0
  cfl: 0.2
  snapshot_every: 1.125379
  probe_every: 0.045015
fluid:
- box:
  - - 0.0
    - 0.0
  - - 0.5
    - 0.65
  velocity:
  - 1.8968
  - 0.0
- box:
  - - 0.5
    - 0.0
  - - 8.1875
    - 0.65
  velocity:
  - 1.750893
  - 0.0
walls:
- block:
    box:
    - - -0.1375
      - -0.0375
    - - 8.275
      - 0.0
- block:
    box:
    - - -0.1375
      - 0.6
    - - 0.0
      - 0.6375
bodies:
- name: hull
  box:
  - - 0.0
    - 0.6
  - - 0.5
    - 0.85
  layers: 3
  trim_deg: 0.0
  motion:
    velocity:
    - 0.0
    - 0.0
probes:
- name: wake
  kind: surface
  frame: hull
  x:
  - 0.0125
  - 0.03125
  - 0.05
  - 0.06875
  - 0.0875
  - 0.10625
  - 0.125
  - 0.14375
  - 0.1625
  - 0.18125
  - 0.2
  - 0.21875
  - 0.2375
  - 0.25625
  - 0.275
  - 0.29375
  - 0.3125
  - 0.33125
  - 0.35
  - 0.36875
  - 0.3875
  - 0.40625
  - 0.425
  - 0.44375
  - 0.4625
  - 0.48125
  - 0.5
  - 0.51875
  - 0.5375
  - 0.55625
  - 0.575
  - 0.59375
  - 0.6125
  - 0.63125
  - 0.65
  - 0.66875
  - 0.6875
  - 0.70625
  - 0.725
  - 0.74375
  - 0.7625
  - 0.78125
  - 0.8
  - 0.81875
  - 0.8375
  - 0.85625
  - 0.875
  - 0.89375
  - 0.9125
  - 0.93125
  - 0.95
  - 0.96875
  - 0.9875
  - 1.00625
  - 1.025
  - 1.04375
  - 1.0625
  - 1.08125
  - 1.1
  - 1.11875
  - 1.1375
  - 1.15625
  - 1.175
  - 1.19375
  - 1.2125
  - 1.23125
  - 1.25
  - 1.26875
  - 1.2875
  - 1.30625
  - 1.325
  - 1.34375
  - 1.3625
  - 1.38125
  - 1.4
  - 1.41875
  - 1.4375
  - 1.45625
  - 1.475
  - 1.49375
  - 1.5125
  - 1.53125
  - 1.55
  - 1.56875
  - 1.5875
  - 1.60625
  - 1.625
  - 1.64375
  - 1.6625
  - 1.68125
  - 1.7
  - 1.71875
  - 1.7375
  - 1.75625
  - 1.775
  - 1.79375
  - 1.8125
  - 1.83125
  - 1.85
  - 1.86875
  - 1.8875
  - 1.90625
  - 1.925
  - 1.94375
  - 1.9625
  - 1.98125
  - 2.0
  - 2.01875
  - 2.0375
  z:
  - 0.5
  - 0.85
- name: drag
  kind: force
  body: hull
open_boundaries:
- name: inlet
  kind: inflow
  x: 0.0
  z:
  - 0.0
  - 0.6
  velocity:
  - 1.8968
  - 0.0
  layers: 4
  level: 0.622873
- name: outlet
  kind: outflow
  x: 8.1875
  z:
  - 0.0
  - 0.85
  layers: 4
  level: 0.65
