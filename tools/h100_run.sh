#!/bin/sh
# SPDX-License-Identifier: MIT
# The GPU figures of issue 7, run on the device machine from the repository root with the bundle
# carried (tools/make_bundle.sh; see docs/bundle.md). Writes $OUT/h100.tgz after every stage, so
# a run cut short still returns what it measured. Usage: tools/h100_run.sh [SECONDS_BUDGET]
B=out/bundle/run.sh
R=/tmp/r
budget=${1:-400}
start=$(date +%s)
left() { echo $((budget - ($(date +%s) - start))); }
mkdir -p $R/1920x1080 $R/1280x720
pack() { tar czf "$OUT/h100.tgz" -C /tmp r; }
{ nvidia-smi --query-gpu=name,driver_version --format=csv; $B --list-devices; } > $R/devices.txt 2>&1
for s in 1920x1080 1280x720; do
  for args in "--scene default" "--scene lights" "--scene lights --set lights.count=65536"; do
    echo "== $args $s"
    timeout 60 $B --headless $args --frames 300 --size $s --time 10
  done
done > $R/runs.txt 2>&1
pack
for s in 1920x1080 1280x720; do
  for e in lights raster-compute quality shadows shadow-bias gerstner tonemap; do
    t=$(left); [ "$t" -gt 20 ] || break 2
    echo "== $e $s (budget ${t}s)"
    if [ $e = quality ]; then
      for scene in default terrain; do
        timeout "$t" $B --bench quality --scene $scene --out $R/$s/quality-$scene --size $s --save-profile
      done
      cp out/bundle/resources/profiles/quality.json $R/quality-profile.json
    else
      timeout "$t" $B --bench $e --out $R/$s --size $s
    fi
    pack
  done
done > $R/bench.txt 2>&1
pack
