# FrL1.00_trim4.0 of config/config.yaml with fr_l.depth_m = 0.35, fr_l.window_body_lengths = 1, resolution.fr_l_draft_over_dx = 4, probes.snapshots_per_window = 2 (sphcore.study.transom); docs/verification.md, "The Fr_L cases' bow spray"
name: FrL1.00_trim4.0
dx: 0.0125
h_over_dx: 1.3
kernel: cubic_spline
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
scheme: paper
density_filter:
  model: mls
  every: 30
density_diffusion:
  model: none
time:
  end: 1.356921
  cfl: 0.2
  snapshot_every: 0.159638
  probe_every: 0.001596
fluid:
- box:
  - - 0.0
    - 0.0
  - - 5.55
    - 0.35
walls:
- tank:
    box:
    - - 0.0
      - 0.0
    - - 5.55
      - 2.35
    layers: 3
    open_top: true
bodies:
- name: hull
  box:
  - - 4.35
    - 0.3
  - - 5.35
    - 0.75
  layers: 3
  trim_deg: 4.0
  motion:
    velocity:
    - -3.132092
    - 0.0
    ramp: 0.159638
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
  z:
  - 0.2
  - 0.75
- name: drag
  kind: force
  body: hull
