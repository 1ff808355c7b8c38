# Overlay for the SLURM smoke test (tests/slurm/smoke_slurm.py), given after config/smoke.yaml
# to both the local and the SLURM run: a checkpoint every 1.2 s, so that the short smoke cases
# can be interrupted after a checkpoint, and a solver killed without warning (SIGKILL) has a
# recent one to resume from. Checkpoints do not change the results: the local run, never
# interrupted, is the reference the SLURM run is compared with.
simulate:
  checkpoint_minutes: 0.02
