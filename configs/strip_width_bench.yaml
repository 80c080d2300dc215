# The paper's strip-width experiment (section 5.4): SN42 at 0.5 m/s belt speed, i.e. a
# relative throwing speed of 0.57 m/s. This is the built-in default of `seedtwin run`.
# Sweep the speed with --set belt.speed_mps=... or `seedtwin sweep`.
version: 1
include: bench/paper_bench.yaml

belt:
  speed_mps: 0.5

seeds:
  variety: SN42

soil:
  # 1.5 times the soil bed's default step (0.2 of the Rayleigh time), so a seed costs a third
  # less (docs/soil.md, "The strip bench's step"). EDEM's users take 20-40 % (notes section 4).
  # With type-C soil-soil rolling the roll does not move with the step: 12 landings roll
  # -0.1 % +- 10.1 % at 0.4 against 0.2. 0.3 is the largest step tried at which the
  # integration keeps a conservative gas's energy within 0.5 % over 1e5 steps (test
  # SoilBed.ConservativeSystemConservesEnergyAtTheStripBenchsStep; at 0.4 it drifts up to 2 %).
  # The patch is still poured at tray.patch_pour_rayleigh_fraction (0.2), so the seeds land on
  # the same grains as at the default step.
  rayleigh_fraction: 0.3
