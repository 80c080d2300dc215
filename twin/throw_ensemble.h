#pragma once
// Throws paired by landing (docs/soil.md, "Active window"; docs/fidelity.md, seed shape). A
// single oblique throw on 1 mm grains is chaotic (a speed changed by one part in a billion
// moves its rest point by 0.4 mm), so an effect on the roll is measured over an ensemble of
// throws that land on different grains, throw k of every arm on the same grains: the arms
// differ only in the layout overrides they add.

#include "twin/soil_patch_cache.h"
#include "twin/strip_twin.h"

#include <string>
#include <vector>

namespace seedtwin {

// The override that makes the whole window dynamic: an active region of 100 seed diameters
// (more than half a metre) covers any window the ensembles use, so every grain is integrated. The
// "fully dynamic" arm of the active-region check (docs/soil.md) adds it to its overrides.
inline constexpr const char* kFullyDynamicBedOverride = "soil.active_radius_seed_diameters=100";

// Throw k: one seed of the layout's variety released 150 mm above the tray at
// (250 + 0.37 k, 0.23 k) mm with 0.3 m/s along travel, landing flat (impact along its T axis;
// the orientation drawn from random seed 5). The long test
// StripTwin.ActiveRegionGivesTheRestPositionOfAFullyDynamicBed throws 59-158 (until 23 Dec
// 2026 it threw throw 0 alone).
PlannedSeed ensembleThrow(int throw_index);

// Runs throw k of the built-in bench with `overrides` on top of the ensemble's own (a 1.5 s
// time limit and a 2 x 2-tile window, 32 mm, so each throw takes one to two minutes). At the
// default active region of 3 seed diameters the region covers that whole window: an arm that
// compares regions must add "tray.window_tiles=4" (the twin's window), as the long test does.
StripRunResult runEnsembleThrow(const std::vector<std::string>& overrides, int throw_index,
                                const PatchProvider& patches, int threads);

} // namespace seedtwin
