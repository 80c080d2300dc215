# The strip-width bench for diagnosis studies: the paper's machine (bench/paper_bench.yaml)
# with a 3 m tray, so one pass carries 30 seeds even at 1.5 m/s (two rows, 24 cells at 20
# r/min: one seed per row every 125 ms), at the rigid-soil screening fidelity
# (docs/fidelity.md), with the rigid soil's rolling friction set so that strip seeds roll as
# far as on the DEM bed. The hidden-effect tests and the confusion benchmark generate their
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
  rigid:
    # 0.17 instead of the default 0.3, fitted to the paper's bounce (docs/fidelity.md): it gives
    # the DEM twin's mean strip roll (19.8 mm against 19.5 mm, SN42 at 0.5 m/s, docs/fidelity.md).
    # At 0.3 strip seeds slide to rest about 8 mm after impact whatever their rolling
    # resistance, shape or spin, and those three effects leave no trace in strip data
    # (docs/diagnosis.md, confusion study).
    rolling_friction: 0.17

seeds:
  variety: SN42
  max_count: 30
