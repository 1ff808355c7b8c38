# transom-sph verification suite: the cases, their reference data, the analysis parameters and the
# TOLERANCES, each with its reason. Read by workflow/rules/verification.smk (target `verification`) and
# sphcore.study.verification. A tolerance is set from the physics and the reference's own uncertainty
# (written next to it) and is never loosened to make a case pass; a failing comparison stays in
# results/verification/table.csv as FAIL. How to run and the results: docs/verification.md.

threads: 2                     # threads of each SPH run (jobs run one at a time on 2 cores)
schemes: [paper, modern]       # every case runs with each (sphcore.registry.SCHEME; the table's scheme
                               # column); the tolerances are the same for both
base_study_config: config/config.yaml   # the transom cases are this study's cases (quick resolution)

references:                    # files under resources/ (source, table/figure and provenance in each header)
  martin_moyce: resources/dam_break/martin_moyce_1952_table2.csv
  residual_height: resources/dam_break/martin_moyce_1952_residual_height.csv
  koshizuka_oka: resources/verification/koshizuka_oka_1996_front_experiment_pysph.csv
  lobovsky_sensor2: resources/verification/lobovsky_2014_H300_pressure_sensor2_percentiles_aquagpusph.csv

still_water:                   # config/verification/still_water.yaml
  depth_m: 0.5
  length_m: 1.0
  dx_m: 0.02
  window_start_s: 2.0          # settled window 2-3 s (the start lattice relaxes in the first ~1.5 s)
  tolerances:
    pressure_rel: 0.04         # the SPH pressure gradient on a disordered set at h = 1.3 dx is not exactly
                               # grad P (lattice consistency sum 1.0105, tests/core/test_kernels.py); a missing
                               # term or a wrong g or B is off by far more (tests/core/physics/test_still_water.py)
    level_over_dx: 0.25        # the gauge threshold was calibrated to read still water within dx/4
    max_speed_over_sqrt_gh: 0.06   # square-lattice relaxation peaks at ~0.06 sqrt(gH) (tests/core/physics/test_still_water.py)
    rms_speed_over_sqrt_gh: 0.015  # an unbalanced pressure or a sign error gives O(sqrt(gH))
    ke_end_over_peak: 0.5      # the relaxation's energy must decay: at the end at most half its peak
    min_wall_distance_over_dx: 0.5 # fluid starts 1 dx from the wall particles; closer than dx/2 (the
                               # spacing below which particle generation drops fluid) = boundary penetration
    near_wall_drift_over_dx: 0.5   # wall-layer fluid may jiggle, not migrate: rms drift < half a spacing

floating_box:                  # config/verification/floating_box.yaml: a 1 m box at rest, draft 0.1 m
  draft_m: 0.1
  length_m: 1.0
  dx_m: 0.02
  still_water_z_m: 0.6
  window_start_s: 1.0          # after the start's acoustic transient (~10 L / c0)
  tolerances:
    buoyancy_rel: 0.01         # Archimedes is exact; the SPH pressure integral over the body's particles
                               # carries the ~1 % lattice consistency error of the pressure gradient
    level_over_dx: 0.25        # the gauge reads still water within dx/4 (its calibration)

uniform_stream:                # config/verification/uniform_stream.yaml: inflow at x = 0, outflow at x = 6 m
  depth_m: 0.5
  speed_m_per_s: 1.0
  length_m: 6.0                # inflow to outflow: one flow-through time is 6 s
  dx_m: 0.02
  flow_throughs: 3             # the run: 18 s
  window_flow_throughs: 2      # the last two flow-through times (after the start has left the domain)
  tolerances:
    level_over_dx: 0.25        # the gauge was calibrated to read still water within dx/4 (it reads ~0.18 dx high)
    velocity_rel: 0.02         # the floor's boundary layer (laminar + SPS over dynamic boundaries) slows
                               # only the lowest rows; 2 % at mid-depth is the issue's target
    count_rel: 0.01            # a steady stream holds a fixed count; one lattice column is 25 of 7500 particles
                               # (0.3 %), so 1 % leaves room for the discrete crossing of the lines only
    flux_rel: 0.01             # mass balance: flux out = flux in; the slab flux is exact on the lattice and its
                               # sampling noise averages over ~600 samples of 5 lines

poiseuille:                    # config/verification/poiseuille.yaml; Morris et al. 1997
  gap_m: 1.0e-3
  nu: 1.0e-6
  dx_m: 5.0e-5
  force_m_per_s2: 2.0e-4
  check_times_s: [0.0225, 0.045, 0.1125, 0.225, 1.0125]
  tolerances:
    l2_over_uref: 0.03         # O(dx^2) error of the viscous operator and the wall representation at
                               # L/dx = 20 (a factor error in the viscous term doubles u_max; a slipping
                               # wall raises it by ~10 %) (tests/core/physics/test_poiseuille.py)
    mid_over_uref: 0.02        # the series is exact; 2 % of u_max is the discretisation budget at L/dx = 20

couette:                       # config/verification/couette.yaml; Morris et al. 1997
  gap_m: 1.0e-3
  nu: 1.0e-6
  dx_m: 5.0e-5
  plate_speed_m_per_s: 2.5e-5
  check_times_s: [0.0225, 0.045, 0.1125, 0.225, 1.0125]
  tolerances:
    l2_over_uref: 0.03         # as Poiseuille (same operator and resolution), u_ref = V0
    mid_over_uref: 0.02

taylor_green:                  # config/verification/taylor_green.yaml (initial: taylor_green, U = 1 m/s)
  length_m: 1.0                # as the case's initial.length and viscosity.nu (tests/test_initial_conditions.py)
  nu: 0.01
  fit_window_s: [0.1, 1.5]     # after the first acoustic transient (L / c0 = 0.1 s)
  tolerances:
    rate_rel: 0.05             # O(h^2) error of the SPH viscous operator at (k h)^2 = (2 pi 0.026)^2 = 2.7 %,
                               # plus the particle disorder a WCSPH vortex develops; the Mach-0.1
                               # compressibility is O(Ma^2) = 1 %

dam_break:                     # config/verification/dam_break_dx{0.04,0.02,0.01}.yaml
  resolutions: ["0.04", "0.02", "0.01"]   # dx halved twice (r = 2)
  column_width_m: 1.0
  slope_window_T: [1.4, 2.7]   # front speed fit, before the far wall (Z = 4 at T ~ 3.3)
  shift_window_T: [0.8, 2.7]
  ko_slope_window_T: [1.4, 3.1]
  height_max_tau: 3.06         # later M&M heights are a thin residual layer (see the file's header)
  convergence_T: 2.5           # the front position Z(T = 2.5) for the grid convergence
  tolerances:
    front_speed_rel: 0.10      # the table's T are good to +-0.02 (slope over 1.3 in T: +-3 %), its Z to a
                               # quarter inch; the shallow-water value 2 and a missing sqrt(2) in g are both
                               # far outside (tests/core/physics/test_dam_break.py)
    max_shift_T: 0.35          # the experiment's gate takes time to lift: SPH (instantaneous release) leads by
                               # an offset in T (Lethe adds 0.175 for the gate; docs/verification.md)
    front_residual_Z: 0.15     # once shifted, the shape: about 2 SPH sampling steps in Z at the front's speed
    height_eta: 0.06           # one gauge mark of the table (a quarter inch over 2a = 0.056 in eta)
    ko_front_speed_rel: 0.24   # M&M's slope over this window is 20 % above K&O's (1.30 vs 1.08: two experiments
                               # of the same n^2 = 2 collapse disagree), plus +-4 % of digitisation (+-0.03 Z
                               # over 1.6 in T, 30 frame/s video)
    ko_front_residual_Z: 0.30  # K&O and M&M themselves differ by up to 0.3 in Z for T > 2.3 (docs/verification.md)

lobovsky:                      # config/verification/lobovsky_h300.yaml
  depth_m: 0.3
  arrival_level: 0.5           # p* at which the impact counts as arrived
  peak_window_T: [2.3, 3.0]
  peak_info_average_s: 0.01    # an INFO row: the peak of the run and of the experiments' curves averaged over
                               # 10 ms, which spreads the weakly compressible contact spike (~ rho0 c0 u_n, twice
                               # as high at twice c0) and keeps the impact's hump (docs/verification.md)
  plateau_window_T: [3.0, 5.0]
  tolerances:
    arrival_slack_T: 0.0012    # the SPH probe interval (2e-4 s = 0.0011 in T)
    # peak and plateau: the band of the repeated runs' 2.5 % and 97.5 % curves (no extra slack)

standing_wave:                 # config/verification/standing_wave_{inviscid,viscous}.yaml
  length_m: 1.0
  depth_m: 0.5
  amplitude_m: 0.025
  nu_inviscid: 1.0e-6
  nu_viscous: 5.0e-3
  tolerances:
    period_rel: 0.02           # nonlinear correction at kA = 0.079 ~ 0.1 %; the wall's position within the
                               # dynamic-boundary layer (dx/2 of L) moves T1 by ~0.5 %; the rest is the
                               # discretisation budget at 25 particles a depth
    period_viscous_rel: 0.04   # as above, plus the Stokes layers' lowering of omega by ~gamma_w (2 %)
    decay_rel: 0.20            # the boundary-layer estimate needs delta = sqrt(2 nu/omega) = 0.043 m << h
                               # (here 0.09 h) and resolves it with ~2 particles; interior rate exact

transom:                       # the towed transom (cases generated by sphcore.study.transom from the
                               # base study config; only the resolution or the physics changed)
  convergence:
    froude_t: 2.0
    # three grids at a constant ratio r ABOUT THE BASE STUDY's T/dx (resolution.fr_t_draft_over_dx):
    # base/r, base, base*r. The quick study's value is the MEDIUM grid (its uncertainty: gci_medium).
    # The draft must be a whole number of spacings (the plan refuses a rounding of more than 5 %), so
    # r = 2: T/dx = 1, 2, 4 at the quick 2.0 (r = sqrt(2) gave 1.41 and 2.83, drafts 29 % and 6 % off).
    # The coarse draft is one particle spacing; the fine grid costs 8x the medium (T/dx = 4: about
    # 20 min on 2 threads). Roache asks r >= 1.3.
    ratio: 2.0
  ablation:
    froude_t: [1.5, 2.5]
    variants:                  # merged into the study config's physics section
      full: {}
      no_sps: {viscosity: {model: laminar, nu: 1.0e-6}}
      no_mls: {density_filter: {model: none}}
      no_laminar: {viscosity: {model: laminar_sps, nu: 1.0e-12, cs: 0.12, ci: 0.0066}}  # SPS only (nu must be > 0)
      artificial: {viscosity: {model: artificial, alpha: 0.01}}   # neither laminar nor SPS: Monaghan alpha = 0.01
      modern: {scheme: modern}  # mDBC + delta-SPH + shifting against the paper's scheme (full)
  gap:                         # the towed transom with each scheme: does the flow leave the dry transom at
    froude_t: 2.5              # its lower edge? (dynamic boundaries hold the fluid about h off the body)
    draft_over_dx: 4
    tolerances:
      gap_over_dx: 0.5         # the first gauge column is 1 dx behind the transom, where the free streamline
                               # has dropped by (1 dx)^2 / (2 U^2/g) = 0.003 dx at Fr_T = 2.5; the gauge
                               # reads within dx/4; half a spacing is the budget
  bootstrap: {n_boot: 1000, seed: 0, level: 0.95}
  linear_theory_cases: ["convergence_finest", "FrT2.50_full"]   # the finest Fr_T = 2 grid
  tolerances:
    wavelength_rel: 0.10       # linear theory omits the Stokes dispersion (ka)^2 <= 6 % at the linear
                               # amplitude (S = 0.08 at Fr_T = 2); the gauge columns are 1.5 dx apart (3-4 % of
                               # lambda); the finite-depth lambda (not 2 pi U^2/g, 5 % shorter) is the reference
    crest_rel: 0.10            # the same budget for the first crest at lambda/2 (tau = 0: the flow leaves the
                               # transom horizontally)
