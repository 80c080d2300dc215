# The numbers and trends of Yan et al., "Test and Simulation Analysis of Soybean Seed Throwing
# Process", Processes 2022, 10(9), 1731 (CC BY 4.0), that `seedtwin validate` compares the
# twin with. Every entry names its source in the paper (section, figure, table). Values are
# as printed; units: mm, deg, %, m/s.
#
# `twin:` says which twin runs give the comparable value: the experiment, the variety and the
# condition. A list in a value's `twin:` (with `reduce: range`) spans the conditions whose
# mean values' range (max - min) is compared. A list in a trend's `twin:` is its axis;
# a list of varieties in a trend gives one series per variety (the trend must hold for each).
#
# Conditions the paper does not state, chosen here (see docs/validation.md):
# - The inclination and orientation tests' drop height is not printed. The 0-deg bounces of
#   JD17 and ZD39 (0.76 and 1.62 mm, section 5.2) are the very values of their vertical
#   impacts (section 5.3), so the inclination test is taken in the vertical orientation; ZD39's
#   1.62 mm at 0 deg is not its 1.85 mm at 150 mm (section 5.1), so it is not the 150 mm drop:
#   we take 100 mm, the lowest height of the paper's range.
# - The height test's orientation is not printed either: vertical, as above.
# - "Almost on one straight line" on the bare belt (section 5.4) is judged as at most 5 % of
#   the seeds deviating from their row line, against 36.67 % on the soil.
# - "Barely changes" (roll with height, section 5.1) is judged as a range of the condition
#   means within 30 % of their mean.
# A twin value "agrees" when it is within `agreement.relative` of the paper's value, or within
# the paper's own simulation's difference from its test (`paper_simulation_difference`) when
# the paper states one: the twin should be as close as the paper's EDEM model was.
version: 1
source: "Yan et al. 2022, Processes 10(9) 1731, doi:10.3390/pr10091731"

replicates:          # the paper's replicate counts
  piling: 3          # section 2.3: "three replicate trials were carried out for each variety"
  throwing: 5        # section 4.1: "the test was replicated five times"
  strip: 3           # section 5.4: "The test was repeated three times"

agreement:
  relative: 0.25     # our choice, not the paper's

# Differences below this (in each value's unit) do not count in a trend: the paper prints its
# numbers to 0.01 mm, deg and %, so a smaller step could not show in them.
resolution: 0.01

values:
  - id: angle_of_repose.SN42
    what: angle of repose, SN42
    paper: 19.79
    unit: deg
    source: "section 2.3 (piling test); Figure 6"
    paper_simulation_difference: 0.68   # section 3.4
    twin: {experiment: piling, variety: SN42, measure: angle}
  - id: angle_of_repose.JD17
    what: angle of repose, JD17
    paper: 20.32
    unit: deg
    source: "section 2.3 (piling test); Figure 6"
    paper_simulation_difference: 0.9    # section 3.4
    twin: {experiment: piling, variety: JD17, measure: angle}
  - id: angle_of_repose.ZD39
    what: angle of repose, ZD39
    paper: 20.96
    unit: deg
    source: "section 2.3 (piling test); Figure 6"
    paper_simulation_difference: 0.05   # section 3.4
    twin: {experiment: piling, variety: ZD39, measure: angle}

  - id: bounce_at_0deg.SN42
    what: bounce on the 0 deg soil plane, SN42
    paper: 1.13
    unit: mm
    source: "section 5.2; Figure 11a"
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: bounce}
  - id: bounce_at_0deg.JD17
    what: bounce on the 0 deg soil plane, JD17
    paper: 0.76
    unit: mm
    source: "section 5.2; Figure 11b"
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: bounce}
  - id: bounce_at_0deg.ZD39
    what: bounce on the 0 deg soil plane, ZD39
    paper: 1.62
    unit: mm
    source: "section 5.2; Figure 11c"
    twin: {experiment: throwing, variety: ZD39, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: bounce}
  - id: bounce_max.ZD39_at_150mm
    what: bounce from 150 mm (ZD39's largest over the heights)
    paper: 1.85
    unit: mm
    source: "section 5.1; Figure 9c"
    twin: {experiment: throwing, variety: ZD39, height_mm: 150, inclination_deg: 0, orientation: vertical, measure: bounce}

  - id: roll_at_0deg.SN42
    what: roll on the 0 deg soil plane, SN42
    paper: 5.09
    unit: mm
    source: "section 5.2; Figure 12a"
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: roll}
  - id: roll_at_0deg.JD17
    what: roll on the 0 deg soil plane, JD17
    paper: 6.25
    unit: mm
    source: "section 5.2; Figure 12b"
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: roll}
  - id: roll_at_0deg.ZD39
    what: roll on the 0 deg soil plane, ZD39
    paper: 8.55
    unit: mm
    source: "section 5.2; Figure 12c"
    twin: {experiment: throwing, variety: ZD39, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: roll}
  - id: roll_at_15deg.SN42
    what: roll on the 15 deg soil plane, SN42
    paper: 43.16
    unit: mm
    source: "section 5.2; Figure 12a"
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: 15, orientation: vertical, measure: roll}
  - id: roll_at_15deg.JD17
    what: roll on the 15 deg soil plane, JD17
    paper: 25.41
    unit: mm
    source: "section 5.2; Figure 12b"
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 15, orientation: vertical, measure: roll}
  - id: roll_at_15deg.ZD39
    what: roll on the 15 deg soil plane, ZD39
    paper: 36.2
    unit: mm
    source: "section 5.2; Figure 12c"
    twin: {experiment: throwing, variety: ZD39, height_mm: 100, inclination_deg: 15, orientation: vertical, measure: roll}

  - id: roll_orientation_range.SN42
    what: roll, largest minus smallest over the impact orientations, SN42
    paper: 1.94
    unit: mm
    source: "section 5.3; Figure 15a"
    paper_simulation_difference: 1.64   # section 5.3, the largest, at the vertical impact
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: roll, reduce: range}
  - id: roll_orientation_range.JD17
    what: roll, largest minus smallest over the impact orientations, JD17
    paper: 2.16
    unit: mm
    source: "section 5.3; Figure 15b"
    paper_simulation_difference: 1.61   # section 5.3, the largest, at the vertical impact
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: roll, reduce: range}
  - id: roll_orientation_range.ZD39
    what: roll, largest minus smallest over the impact orientations, ZD39
    paper_text: "not printed (Figure 15c)"
    unit: mm
    source: "section 5.3; Figure 15c"
    twin: {experiment: throwing, variety: ZD39, height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: roll, reduce: range}
  - id: bounce_vertical.ZD39
    what: bounce of a vertical impact, ZD39 (its largest over the orientations)
    paper: 1.62
    unit: mm
    source: "section 5.3; Figure 14c"
    twin: {experiment: throwing, variety: ZD39, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: bounce}
  - id: bounce_vertical.JD17
    what: bounce of a vertical impact, JD17 (its smallest over the orientations)
    paper: 0.76
    unit: mm
    source: "section 5.3; Figure 14b"
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: bounce}
  - id: roll_height.JD17_at_100mm
    what: roll from 100 mm, JD17 (where the paper's simulation was worst, 4.23 mm off)
    paper_text: "test value not printed (Figure 10b)"
    unit: mm
    source: "section 5.1; Figure 10b"
    paper_simulation_difference: 4.23
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 0, orientation: vertical, measure: roll}
  - id: roll_height.ZD39_at_150mm
    what: roll from 150 mm, ZD39 (where the paper's simulation was worst, 4.23 mm off)
    paper_text: "test value not printed (Figure 10c)"
    unit: mm
    source: "section 5.1; Figure 10c"
    paper_simulation_difference: 4.23
    twin: {experiment: throwing, variety: ZD39, height_mm: 150, inclination_deg: 0, orientation: vertical, measure: roll}

  - id: deviating_share.SN42_soil_0.5mps
    what: share of seeds deviating from their row line, SN42 on the soil tray at 0.5 m/s
    paper: 36.67
    unit: "%"
    source: "section 5.4; Figure 18b"
    twin: {experiment: strip, variety: SN42, surface: soil, belt_speed_mps: 0.5, measure: deviating_share}
  - id: bare_belt_lateral_sd.SN42
    what: lateral SD of the final positions on the bare belt, SN42 at 0.5 m/s
    paper_text: "seeds lie almost on one straight line (Figure 18a)"
    unit: mm
    source: "section 5.4; Figure 18a"
    twin: {experiment: strip, variety: SN42, surface: bare_belt, belt_speed_mps: 0.5, measure: lateral_sd}
  - id: bare_belt_lateral_sd.JD17
    what: lateral SD of the final positions on the bare belt, JD17 at 0.5 m/s
    paper_text: "also the case for JD17 (section 5.4)"
    unit: mm
    source: "section 5.4"
    twin: {experiment: strip, variety: JD17, surface: bare_belt, belt_speed_mps: 0.5, measure: lateral_sd}
  - id: bare_belt_lateral_sd.ZD39
    what: lateral SD of the final positions on the bare belt, ZD39 at 0.5 m/s
    paper_text: "also the case for ZD39 (section 5.4)"
    unit: mm
    source: "section 5.4"
    twin: {experiment: strip, variety: ZD39, surface: bare_belt, belt_speed_mps: 0.5, measure: lateral_sd}
  - id: soil_lateral_sd.SN42
    what: lateral SD of the final positions on the soil tray, SN42 at 0.5 m/s (beside the bare belt)
    paper_text: "much more dispersed than on the belt (Figure 18b)"
    unit: mm
    source: "section 5.4; Figure 18b"
    twin: {experiment: strip, variety: SN42, surface: soil, belt_speed_mps: 0.5, measure: lateral_sd}

trends:
  - id: strip_width_grows.SN42
    statement: "SN42: the relative width grows with the relative throwing speed (0.57-1.57 m/s)"
    source: "section 5.4; Figure 21a"
    judge: increasing
    x: {name: relative throwing speed, unit: m/s, values: [0.57, 0.82, 1.07, 1.32, 1.57]}
    twin: {experiment: strip, variety: SN42, surface: soil, belt_speed_mps: [0.5, 0.75, 1.0, 1.25, 1.5], measure: relative_width}
  - id: strip_width_grows.ZD39
    statement: "ZD39: the relative width grows with the relative throwing speed (0.57-1.57 m/s)"
    source: "section 5.4; Figure 21c"
    judge: increasing
    x: {name: relative throwing speed, unit: m/s, values: [0.57, 0.82, 1.07, 1.32, 1.57]}
    twin: {experiment: strip, variety: ZD39, surface: soil, belt_speed_mps: [0.5, 0.75, 1.0, 1.25, 1.5], measure: relative_width}
  - id: strip_width_grows_overall.JD17
    statement: "JD17: the relative width grows overall with the relative throwing speed"
    source: "section 5.4; Figure 21b"
    judge: overall_increasing
    x: {name: relative throwing speed, unit: m/s, values: [0.57, 0.82, 1.07, 1.32, 1.57]}
    twin: {experiment: strip, variety: JD17, surface: soil, belt_speed_mps: [0.5, 0.75, 1.0, 1.25, 1.5], measure: relative_width}
  - id: strip_width_dip.JD17
    statement: "JD17 shows a slight dip at 1.32 m/s (in the test)"
    source: "section 5.4; Figure 21b"
    judge: {dip_at: 1.32}
    x: {name: relative throwing speed, unit: m/s, values: [0.57, 0.82, 1.07, 1.32, 1.57]}
    twin: {experiment: strip, variety: JD17, surface: soil, belt_speed_mps: [0.5, 0.75, 1.0, 1.25, 1.5], measure: relative_width}
  - id: bare_belt_line
    statement: "on the bare belt the seeds lie almost on one straight line (all three varieties)"
    source: "section 5.4; Figure 18a"
    judge: {at_most: 5}
    twin: {experiment: strip, variety: [SN42, JD17, ZD39], surface: bare_belt, belt_speed_mps: 0.5, measure: deviating_share}
  - id: roll_grows_with_height.SN42
    statement: "SN42: the roll grows with the drop height over 100-200 mm"
    source: "section 5.1; Figure 10a"
    judge: increasing
    x: {name: drop height, unit: mm, values: [100, 150, 200]}
    twin: {experiment: throwing, variety: SN42, height_mm: [100, 150, 200], inclination_deg: 0, orientation: vertical, measure: roll}
  - id: roll_flat_with_height
    statement: "JD17 and ZD39: the roll barely changes with the drop height"
    source: "section 5.1; Figure 10b,c"
    judge: {nearly_constant: 0.3}
    x: {name: drop height, unit: mm, values: [100, 150, 200]}
    twin: {experiment: throwing, variety: [JD17, ZD39], height_mm: [100, 150, 200], inclination_deg: 0, orientation: vertical, measure: roll}
  - id: roll_grows_with_inclination
    statement: "the roll grows with the soil plane's inclination, all varieties"
    source: "section 5.2; Figure 12"
    judge: increasing
    x: {name: inclination, unit: deg, values: [0, 5, 10, 15]}
    twin: {experiment: throwing, variety: [SN42, JD17, ZD39], height_mm: 100, inclination_deg: [0, 5, 10, 15], orientation: vertical, measure: roll}
  - id: bounce_shrinks_with_inclination
    statement: "JD17 and ZD39: the bounce shrinks as the inclination grows"
    source: "section 5.2; Figure 11b,c"
    judge: decreasing
    x: {name: inclination, unit: deg, values: [0, 5, 10, 15]}
    twin: {experiment: throwing, variety: [JD17, ZD39], height_mm: 100, inclination_deg: [0, 5, 10, 15], orientation: vertical, measure: bounce}
  - id: bounce_dips_with_inclination.SN42
    statement: "SN42: the bounce first decreases, then increases with the inclination"
    source: "section 5.2; Figure 11a"
    judge: minimum_inside
    x: {name: inclination, unit: deg, values: [0, 5, 10, 15]}
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: [0, 5, 10, 15], orientation: vertical, measure: bounce}
  - id: roll_orientation_extremes.SN42
    statement: "SN42: the roll is largest for a vertical and smallest for a lateral impact"
    source: "section 5.3; Figure 15a"
    judge: {largest: vertical, smallest: lateral}
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: roll}
  - id: roll_orientation_extremes
    statement: "JD17 and ZD39: the roll is largest for a vertical and smallest for a horizontal impact"
    source: "section 5.3; Figure 15b,c"
    judge: {largest: vertical, smallest: horizontal}
    twin: {experiment: throwing, variety: [JD17, ZD39], height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: roll}
  - id: bounce_orientation_extremes.ZD39
    statement: "ZD39: the bounce is largest for a vertical impact"
    source: "section 5.3; Figure 14c"
    judge: {largest: vertical}
    twin: {experiment: throwing, variety: ZD39, height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: bounce}
  - id: bounce_orientation_extremes.JD17
    statement: "JD17: the bounce is smallest for a vertical impact"
    source: "section 5.3; Figure 14b"
    judge: {smallest: vertical}
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 0, orientation: [horizontal, lateral, vertical], measure: bounce}
  - id: orientation_effect_grows_as_sphericity_falls
    statement: "the less spherical the seed (SN42 94.78 %, JD17 86.86 %, ZD39 80.6 %), the more its roll varies with the impact orientation"
    source: "section 5.3 (last paragraph); section 6, conclusion 3"
    judge: increasing
    x: {name: sphericity, unit: "%", values: [94.78, 86.86, 80.6]}
    values: [roll_orientation_range.SN42, roll_orientation_range.JD17, roll_orientation_range.ZD39]
