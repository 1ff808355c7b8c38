# FrL1.00_trim4.0 of config/config.yaml with fr_l.depth_m = 0.35, fr_l.window_body_lengths = 1, resolution.fr_l_draft_over_dx = 2, probes.snapshots_per_window = 2 (sphcore.study.transom); docs/verification.md, "The Fr_L cases' bow spray"
name: FrL1.00_trim4.0
dx: 0.025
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
  - 0.025
  - 0.0625
  - 0.1
  - 0.1375
  - 0.175
  - 0.2125
  - 0.25
  - 0.2875
  - 0.325
  - 0.3625
  - 0.4
  - 0.4375
  - 0.475
  - 0.5125
  - 0.55
  - 0.5875
  - 0.625
  - 0.6625
  - 0.7
  - 0.7375
  - 0.775
  - 0.8125
  - 0.85
  - 0.8875
  - 0.925
  - 0.9625
  - 1.0
  - 1.0375
  - 1.075
  - 1.1125
  - 1.15
  - 1.1875
  - 1.225
  - 1.2625
  - 1.3
  - 1.3375
  - 1.375
  - 1.4125
  - 1.45
  - 1.4875
  - 1.525
  - 1.5625
  - 1.6
  - 1.6375
  - 1.675
  - 1.7125
  - 1.75
  - 1.7875
  - 1.825
  - 1.8625
  - 1.9
  - 1.9375
  - 1.975
  - 2.0125
  z:
  - 0.2
  - 0.75
- name: drag
  kind: force
  body: hull
