#!/usr/bin/env bash
# Cost of the strip-width twin on the DEM soil (issue "strip-width twin", benchmark):
#   1. the default run (the built-in bench: SN42, 0.5 m/s, two rows, the full 500 x 500 x 8 mm
#      tray of 1 mm soil) on 2 threads: wall time per seed and in all, peak memory, against the
#      targets 10 s per seed, 5 minutes in all, 2 GB;
#   2. time per seed against tray area (250, 500, 1000 mm square trays, the same seeds):
#      the target is flat within 10 %;
#   3. time per seed against seed count (1, 2, 4 seeds on one row): the target is linear.
#   bench/twin_cost.sh [path/to/seedtwin] [--skip-default]   (or: ninja -C build bench_twin)
# Figures are wall clock on a shared machine: the load average is printed with them. The
# default run alone takes minutes; parts 2 and 3 take about ten.
set -euo pipefail

seedtwin=build/twin/seedtwin
skip_default=false
for argument in "$@"; do
  case $argument in
    --skip-default) skip_default=true ;;
    *) seedtwin=$argument ;;
  esac
done
work=$(mktemp -d /tmp/seedtwin-bench-twin.XXXXXX)
trap 'rm -rf "$work"' EXIT

# summary FIELD FOLDER: one number of a run's summary.json.
summary() {
  python3 -c "import json, sys; print(json.load(open(sys.argv[2] + '/summary.json'))[sys.argv[1]])" \
    "$1" "$2"
}

# run LABEL SEEDTWIN-ARGS...: a strip run on 2 threads into $work/LABEL.
run() {
  local label=$1; shift
  "$seedtwin" -q --threads 2 run "$@" --out "$work/$label" > "$work/$label.log" 2>&1
}

verdict() { awk "BEGIN { print ($1) ? \"meets\" : \"MISSES\" }"; }

echo "seedtwin twin cost benchmark, $(date -u +%FT%TZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"

if [ "$skip_default" = false ]; then
  run default
  seeds=$(summary seeds "$work/default")
  wall=$(summary wall_s "$work/default")
  rss=$(summary peak_rss_mb "$work/default")
  per_seed=$(awk "BEGIN { printf \"%.1f\", $wall / $seeds }")
  echo "default run: $seeds seeds, $(printf %.1f "$wall") s wall in all ($(verdict "$wall < 300") the 300 s target)," \
       "$per_seed s per seed ($(verdict "$per_seed < 10") the 10 s target)," \
       "peak memory $(printf %.0f "$rss") MB ($(verdict "$rss < 2048") the 2 GB target)," \
       "up to $(summary active_particles_max "$work/default") active soil particles"
  # Where the time goes: the soil sphere-steps the DEM integrated, per seed and per second of wall.
  sphere_steps=$(summary soil_sphere_steps "$work/default")
  echo "  soil sphere-steps: $(awk "BEGIN { printf \"%.3g in all, %.3g per seed, %.1f M per second of wall\", $sphere_steps, $sphere_steps / $seeds, $sphere_steps / $wall / 1e6 }")"
fi

# One row, the first seeds of the pass; the same seeds land on the same soil whatever the
# tray's size, so only the tray area differs.
few=(--set wheel.rows_y_mm=[0])
echo "time per seed against tray area (3 seeds):"
reference=
for size in 500 250 1000; do
  run "area$size" "${few[@]}" --set seeds.max_count=3 --set tray.length_mm=$size --set tray.width_mm=$size
  per_seed=$(awk "BEGIN { print $(summary wall_s "$work/area$size") / $(summary seeds "$work/area$size") }")
  reference=${reference:-$per_seed}
  echo "  ${size} x ${size} mm: $(printf %.1f "$per_seed") s per seed," \
       "$(awk "BEGIN { printf \"%+.1f\", 100 * ($per_seed / $reference - 1) }") % against 500 mm"
done

echo "time per seed against seed count (500 mm tray):"
for count in 1 2 4; do
  run "count$count" "${few[@]}" --set seeds.max_count=$count
  wall=$(summary wall_s "$work/count$count")
  sphere_steps=$(summary soil_sphere_steps "$work/count$count")
  echo "  $count seeds: $(printf %.1f "$wall") s wall, $(awk "BEGIN { printf \"%.1f\", $wall / $count }") s per seed," \
       "$(awk "BEGIN { printf \"%.3g\", $sphere_steps / $count }") soil sphere-steps per seed"
done
