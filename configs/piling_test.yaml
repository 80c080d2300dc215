# The paper's piling test (section 2.3, Figures 2-4): seeds in a loading box on the soil tray
# flow out when the insert plate is lifted at 1 m/s and form a heap; its angle of repose
# (measured: SN42 19.79, JD17 20.32, ZD39 20.96 deg) calibrates the seed-soil sliding and
# rolling friction. Vary them with --set seed_soil.sliding_friction=... or `seedtwin calibrate`.
version: 1
include: bench/paper_bench.yaml

experiment:
  kind: piling_test

piling:
  # The paper does not give the box's size. 40 mm long: the 250 seeds stand about 30 mm high,
  # and when the plate lifts the box drains into one free slope from the back wall out onto
  # the soil (a 60 mm box kept a plateau of seeds inside, whose tallest seed moved the start
  # of the fit: docs/validation.md).
  length_mm: 40
  width_mm: 60
  height_mm: 150
  seed_count: 250
  replicates: 3

run:
  time_limit_s: 4

seeds:
  variety: SN42
