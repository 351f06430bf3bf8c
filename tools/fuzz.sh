#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets in build-fuzz/ (clang, PENUMBRA_FUZZ=ON, Release + -g) and runs each
# for SECONDS (default 120). New crash/timeout/oom/leak artifacts are minimised into
# tests/fuzz/regressions/<target>/; the exit status is 1 when one appeared. docs/fuzzing.md.
#
#   tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     TARGET: gltf glb image scene (default: all)
#   PENUMBRA_FUZZ_BUILD_JOBS=N   parallel compile jobs (default 1)
#   PENUMBRA_FUZZ_FLAGS="..."    extra libFuzzer flags, e.g. "-fork=1 -ignore_crashes=1" to go on
#                                past a known bug (libFuzzer otherwise stops at the first crash)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-fuzz"
seconds=${1:-120}
if [[ $# -gt 0 ]]; then shift; fi
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then targets=(gltf glb image scene); fi
assimp=/usr/share/assimp/models/glTF2
max_seed_bytes=262144 # larger seeds make every mutation slow

[[ $seconds =~ ^[0-9]+$ ]] || { echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2; }
for t in "${targets[@]}"; do
  case $t in gltf | glb | image | scene) ;; *) echo "fuzz.sh: unknown target '$t' (gltf glb image scene)" >&2; exit 2 ;; esac
done

nice -n 10 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS=-g -DPENUMBRA_FUZZ=ON -DPENUMBRA_BUILD_TESTS=OFF >/dev/null
nice -n 10 cmake --build "$build" -j"${PENUMBRA_FUZZ_BUILD_JOBS:-1}" --target "${targets[@]/#/fuzz_}"

# Copies each file under a content-hash name, so equal files collapse and names never collide.
add_seeds() {
  local into=$1
  shift
  local f
  for f in "$@"; do
    # open-* regressions are unfixed bugs: as seeds they would stop every run at once.
    [[ -f $f && $(basename "$f") != README.md && $(basename "$f") != open-* ]] || continue
    [[ $(stat -c %s "$f") -le $max_seed_bytes ]] || continue
    cp "$f" "$into/seed-$(sha1sum <"$f" | cut -c1-40)"
  done
}

assimp_seeds() {
  [[ -d $assimp ]] || return 0
  case $1 in
    gltf) find "$assimp" -type f -name '*.gltf' ;;
    glb) find "$assimp" -type f -name '*.glb' ;;
    image) find "$assimp" -type f \( -name '*.png' -o -name '*.jpg' \) ;;
  esac
}

new_artifacts=0
summary=()
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  regressions="$root/tests/fuzz/regressions/$t"
  mkdir -p "$corpus" "$artifacts" "$regressions"
  add_seeds "$corpus" "$root/tests/fuzz/corpus/$t"/* "$regressions"/*
  mapfile -t extra < <(assimp_seeds "$t")
  add_seeds "$corpus" "${extra[@]}"
  before=$(ls "$artifacts")

  log="$build/fuzz-$t.log"
  echo "== fuzz_$t: $seconds s, corpus $corpus ($(ls "$corpus" | wc -l) files), log $log"
  start=$(date +%s)
  set +e
  # shellcheck disable=SC2086 # PENUMBRA_FUZZ_FLAGS is a list of flags
  nice -n 10 "$build/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/" -print_final_stats=1 ${PENUMBRA_FUZZ_FLAGS:-} "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(($(date +%s) - start))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  [[ -n $execs ]] || execs=$(sed -n 's/^#\([0-9]*\).*/\1/p' "$log" | tail -1) # -fork prints no stat::
  summary+=("fuzz_$t: ${elapsed} s, ${execs:-?} executions, exit $rc")

  minimised=0
  for a in "$artifacts"/*; do
    [[ -f $a ]] || continue
    name=$(basename "$a")
    grep -qxF "$name" <<<"$before" && continue
    case $name in crash-* | timeout-* | oom-* | leak-*) ;; *) continue ;; esac
    kind=${name%%-*}
    small="$artifacts/min-$name"
    if [[ $minimised -lt 3 ]]; then # with -fork one bug can leave many artifacts
      # Each minimisation step writes its result, so the time limit keeps the best so far.
      timeout 120 nice -n 10 "$build/fuzz_$t" -minimize_crash=1 -max_total_time=30 -timeout=10 \
        -rss_limit_mb=2048 -exact_artifact_path="$small" "$a" >"$build/minimize-$t.log" 2>&1 || true
      minimised=$((minimised + 1))
    fi
    [[ -s $small ]] || cp "$a" "$small"
    dest="$regressions/$kind-$(sha1sum <"$small" | cut -c1-40)"
    if [[ ! -e $dest ]]; then
      cp "$small" "$dest"
      new_artifacts=1
      summary+=("  NEW $kind: ${dest#"$root"/} (from $a; stack in $log)")
    fi
  done
done

printf '%s\n' "${summary[@]}"
if [[ $new_artifacts -ne 0 ]]; then
  echo "fuzz.sh: new artifacts in tests/fuzz/regressions/; describe them in its README.md" >&2
  exit 1
fi
