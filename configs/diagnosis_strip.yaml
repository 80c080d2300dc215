# The strip-width bench for diagnosis studies: the paper's machine (bench/paper_bench.yaml)
# with a 3 m tray, so one pass carries 30 seeds even at 1.5 m/s (two rows, 24 cells at 20
# r/min: one seed per row every 125 ms), at the rigid-soil screening fidelity
# (docs/fidelity.md). The hidden-effect tests and the confusion benchmark generate their
# "measured" data on it.
version: 1
include: bench/paper_bench.yaml

run:
  # Twice the default flight step: on the rigid soil the bounce of the effective
  # restitution (0.092) moves by 5 % and the mean roll by 0.4 % (SN42 at 1 m/s), at 25 % less
  # cost per run.
  flight_step_s: 2.0e-4
  time_limit_s: 5

tray:
  length_mm: 3000
  width_mm: 300
  soil_model: rigid

seeds:
  variety: SN42
  max_count: 30
