#!/usr/bin/env bash
# Runs the fuzz targets one after the other, SECONDS each, on seed corpora written at run time
# into a temporary directory (from the shared corpus and the built-in head: make_seeds), and
# prints one line per target: seconds, executions, result. Crashing inputs are kept in
# $FAE_FUZZ_ARTIFACTS (default ./fuzz-artifacts). Exit 1 when a target crashed.
#   fuzz/run.sh FUZZ_BUILD_DIR MAKE_SEEDS SECONDS [TARGET...]      (docs/fuzzing.md)
set -euo pipefail
if (($# < 3)); then
  echo "usage: fuzz/run.sh FUZZ_BUILD_DIR MAKE_SEEDS SECONDS [TARGET...]" >&2
  exit 2
fi
build=$1 make_seeds=$2 seconds=$3
shift 3
targets=("$@")
((${#targets[@]})) || targets=(fba fap_text obj vrml ply semantics feature_points fdp xface_fdp rule_cache)
here=$(cd "$(dirname "$0")" && pwd)
corpus=${FAE_CORPUS_DIR:-$here/../../shared/corpus}
artifacts=${FAE_FUZZ_ARTIFACTS:-$PWD/fuzz-artifacts}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$make_seeds" "$work/seeds" "$corpus"
export FAE_FUZZ_HEAD_OBJ=$work/seeds/semantics-mesh/head.obj  # the mesh of fuzz_semantics and fuzz_feature_points
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

failed=0
printf '%-15s %8s %12s  %s\n' target seconds executions result
for t in "${targets[@]}"; do
  mkdir -p "$work/found/$t" "$work/crash/$t"
  log=$work/$t.log
  start=$(date +%s)
  if "$build/fuzz/fuzz_$t" "$work/found/$t" "$work/seeds/$t" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/crash/$t/" >"$log" 2>&1; then
    result="no crash"
  else
    result="CRASH (log and input kept in $artifacts/$t)"
    failed=1
    mkdir -p "$artifacts/$t"
    cp "$log" "$work"/crash/"$t"/* "$artifacts/$t/" 2>/dev/null || true
    tail -n 30 "$log" >&2
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  printf '%-15s %8s %12s  %s\n' "$t" "$(($(date +%s) - start))" "${runs:-?}" "$result"
done
exit $failed
