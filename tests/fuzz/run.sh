#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, in build-fuzz/) and runs each for a bounded time,
# side by side, from the seed corpus: the sample scenes, the bad-scene table, the
# invariant scenes and tests/fuzz/seeds/ for the scene loader; tiny images of each format
# for the image loading; and every earlier finding (tests/data/fuzz_regressions/).
# Fails on any finding: crash, sanitizer report, leak (scene loader), hang, or a limit
# that lets a file make the loader allocate past libFuzzer's 2 GB. The input is kept in
# build-fuzz/run/<target>/findings/; a person adds it to tests/data/fuzz_regressions/<target>/
# with the fix, so that test_fuzz_regressions replays it from then on.
#   RT_FUZZ_SECONDS  time per target (default 60)
#   RT_FUZZ_SEED     libFuzzer's random seed (default 1: CI runs the same mutations each time)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${RT_FUZZ_SECONDS:-60}
seed=${RT_FUZZ_SEED:-1}

cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz

run=build-fuzz/run
rm -rf "$run"
for target in scene_loader image_loading; do
  mkdir -p "$run/$target/corpus" "$run/$target/findings"
done
# The corpora are copies: what the fuzzer adds stays in build-fuzz/, out of the repository.
cp scenes/*.json tests/data/bad_scenes/*.json tests/data/invariants/*.json tests/fuzz/seeds/scenes/*.json \
  tests/data/fuzz_regressions/scene_loader/* "$run/scene_loader/corpus/"
cp tests/fuzz/seeds/images/* tests/data/scene_loader/quad.png tests/data/bad_scenes/*.png \
  tests/data/fuzz_regressions/image_loading/* "$run/image_loading/corpus/"

common=(-max_total_time="$seconds" -seed="$seed" -timeout=25 -rss_limit_mb=2048 -print_final_stats=1)
# Whole stacks, so that the suppressions of third-party leaks match (Qt has no frame pointers).
ASAN_OPTIONS=fast_unwind_on_malloc=0 LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp \
  build-fuzz/fuzz_scene_loader "${common[@]}" -dict=tests/fuzz/scene.dict \
  -artifact_prefix="$run/scene_loader/findings/" "$run/scene_loader/corpus" >"$run/scene_loader/log" 2>&1 &
scene_pid=$!
# Leaks are not checked here, neither per input nor at exit: OpenImageIO's decoders leak on
# their error paths (libpng's longjmp past a std::string, and more), third-party code the
# project cannot fix; every crash, overflow and undefined behaviour is still caught.
ASAN_OPTIONS=detect_leaks=0 build-fuzz/fuzz_image_loading "${common[@]}" -detect_leaks=0 \
  -artifact_prefix="$run/image_loading/findings/" "$run/image_loading/corpus" >"$run/image_loading/log" 2>&1 &
image_pid=$!

status=0
for target in scene_loader image_loading; do
  pid=$scene_pid
  [ "$target" = image_loading ] && pid=$image_pid
  rc=0
  wait "$pid" || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/$target/log")
  echo "fuzz_$target: ${runs:-0} inputs in ${seconds} s, exit status $rc"
  if [ "$rc" -ne 0 ] || [ -n "$(ls -A "$run/$target/findings")" ]; then
    grep -E "ERROR|SUMMARY|Test unit written" "$run/$target/log" || tail -20 "$run/$target/log"
    status=1
  fi
done
exit $status
