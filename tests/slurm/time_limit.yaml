# Overlay for tests/slurm/time_limit.py, after config/config.yaml: the runtime estimate comes
# to nothing (an absurd planning rate), so a simulate job asks for min_runtime_min + 5 = 7 min
# and the SLURM profile's --signal=TERM@300 comes 1-2 min after the job starts.
simulate:
  planning_rate: 1.0e+9
  min_runtime_min: 2
