# The paper's seed-throwing test (section 4.1, Figure 7): a vacuum nozzle drops one seed at
# rest onto the soil tray; bounce and roll are recorded, 5 replicates per condition. The
# paper's conditions: heights 100, 150, 200 mm; soil plane 0-15 deg; orientations
# horizontal, lateral, vertical. Run a grid of them with, for example,
#   seedtwin run configs/throwing_test.yaml --grid throwing.height_mm=100,150,200 \
#       --grid throwing.inclination_deg=0,15 --grid seeds.variety=SN42,JD17,ZD39
version: 1
include: bench/paper_bench.yaml

experiment:
  kind: throwing_test

throwing:
  height_mm: 150
  inclination_deg: 0
  orientation: horizontal
  replicates: 5

seeds:
  variety: SN42

tray:
  # The five replicates land on five pours of the soil patch (the paper's "different bed
  # locations"), so a condition's mean is not one arrangement of grains.
  patch_pours: 5
  # The tilled soil's relief, carved into the DEM bed (the rigid soil ignores it). On the
  # flat-topped bed SN42 runs away down 15 degrees; 1.5 mm RMS over 5 mm stops all five drops
  # after 22-70 mm (paper 43.16 mm), where 1 mm lets one run away and 1.25 mm lets one roll
  # 173 mm (type-C soil rolling; docs/diagnosis.md, "The relief re-fitted on type-C soil").
  relief:
    amplitude_mm: 1.5
    correlation_length_mm: 5
