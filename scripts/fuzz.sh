#!/usr/bin/env bash
# Builds the glTF loader's libFuzzer target (clang, ASan + UBSan + libFuzzer)
# in build-fuzz/ and fuzzes it for a bounded time. A finding fails the script:
# the input is saved under build-fuzz/findings/ and printed (base64), ready to
# become a regression test in tests/scenes/.
#   BVHSIM_SKIP_FUZZ=1        skip all of it (e.g. locally)
#   BVHSIM_FUZZ_SECONDS=N     fuzzing time (default 90)
# Inputs that once failed (tests/scenes/fuzz_regressions/) are replayed first.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${BVHSIM_SKIP_FUZZ:-0}" = "1" ]; then
  echo "fuzz: skipped (BVHSIM_SKIP_FUZZ=1)"
  exit 0
fi
seconds="${BVHSIM_FUZZ_SECONDS:-90}"
bash scripts/setup_deps.sh

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc)"
fuzzer=build-fuzz/fuzz_gltf_loader

# Seed corpus: the hand-written seeds, the default scene, the small shared
# scenes (large ones slow every execution and add little: the loader's paths
# are the same). New inputs the fuzzer finds stay in build-fuzz/corpus.
corpus=build-fuzz/corpus
findings=build-fuzz/findings
rm -rf "$findings.previous"
if [ -d "$findings" ]; then mv "$findings" "$findings.previous"; fi  # keep the last run's, do not report them again
mkdir -p "$corpus" "$findings"
cp tests/fuzz/seeds/*.gltf tests/fuzz/seeds/*.glb scenes/data/default.glb "$corpus"/
if [ -d ../shared/scenes ]; then
  find ../shared/scenes -maxdepth 1 -name '*.glb' -size -300k -exec cp {} "$corpus"/ \;
  # the animated ones too (the target also runs the animated loader)
  find ../shared/scenes/animated -maxdepth 1 -name '*.glb' -size -300k -exec cp {} "$corpus"/ \; 2>/dev/null || true
fi

report() {  # a finding: save, print, fail
  echo "fuzz: FAILED. Inputs in $findings/:" >&2
  for f in "$findings"/*; do
    [ -f "$f" ] || continue
    echo "--- $f ($(stat -c %s "$f") bytes), base64:" >&2
    base64 -w 76 "$f" | head -n 200 >&2
  done
  exit 1
}

# Regressions: each once (given files, the fuzzer runs them and exits; it
# saves no artifact then, so a failing one is copied to the findings).
shopt -s nullglob
regressions=(tests/scenes/fuzz_regressions/*)
echo "fuzz: replaying ${#regressions[@]} regression input(s)"
for f in "${regressions[@]}"; do
  if ! "$fuzzer" -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=1024 "$f" >build-fuzz/replay.log 2>&1; then
    tail -n 40 build-fuzz/replay.log >&2
    cp "$f" "$findings"/
    report
  fi
done

# -timeout: an input slower than this is a finding (the loader is linear in
# its input); -rss_limit_mb/-malloc_limit_mb: so is one that needs gigabytes.
echo "fuzz: fuzzing the glTF loader for ${seconds} s on $(ls "$corpus" | wc -l) seed(s)"
if ! "$fuzzer" -dict=tests/fuzz/gltf.dict -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
     -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" >build-fuzz/fuzz.log 2>&1; then
  tail -n 60 build-fuzz/fuzz.log >&2
  report
fi
grep -E '^(#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added|stat::peak_rss_mb)' \
  build-fuzz/fuzz.log || tail -n 5 build-fuzz/fuzz.log
echo "fuzz: no findings"
