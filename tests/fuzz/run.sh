#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, in build-fuzz/) and runs each, side by side, from
# the seed corpus: the sample scenes, the bad-scene table, the
# invariant scenes and tests/fuzz/seeds/ for the scene loader; tiny images of each format
# for the image loading; hand-written OBJ files (tests/fuzz/seeds/obj/ and the bad scenes')
# for the meshes' OBJ files; and every earlier finding (tests/data/fuzz_regressions/).
# Fails on any finding: crash, sanitizer report, leak (scene loader), hang, or a limit
# that lets a file make the loader allocate past libFuzzer's 2 GB. The input is kept in
# build-fuzz/run/<target>/findings/; a person adds it to tests/data/fuzz_regressions/<target>/
# with the fix, so that test_fuzz_regressions replays it from then on.
# CI runs a fixed number of inputs per target with a fixed seed: every machine runs the
# same mutations, so a pass on one machine is a pass on another (a time limit would run
# more or fewer inputs on a faster or busier machine). A longer hunt is time-boxed and
# takes a fresh seed unless one is given (docs/numerical-stability.md):
#   tests/fuzz/run.sh                                    CI: RT_FUZZ_RUNS inputs, seed 1
#   RT_FUZZ_SECONDS=3600 tests/fuzz/run.sh               an hour per target, random seed
#   RT_FUZZ_RUNS     inputs per target (default 10000 for the scene loader, 400 for images,
#                    8000 for OBJ files)
#   RT_FUZZ_SECONDS  run for this long per target instead of a fixed number of inputs
#   RT_FUZZ_SEED     libFuzzer's random seed (default 1 for fixed runs, 0 = random for hunts)
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ -n "${RT_FUZZ_SECONDS:-}" ]; then
  budget_scene=(-max_total_time="$RT_FUZZ_SECONDS")
  budget_image=(-max_total_time="$RT_FUZZ_SECONDS")
  budget_obj=(-max_total_time="$RT_FUZZ_SECONDS")
  seed=${RT_FUZZ_SEED:-0}
else
  budget_scene=(-runs="${RT_FUZZ_RUNS:-10000}")
  budget_image=(-runs="${RT_FUZZ_RUNS:-400}")
  budget_obj=(-runs="${RT_FUZZ_RUNS:-8000}")
  seed=${RT_FUZZ_SEED:-1}
fi

cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz

run=build-fuzz/run
rm -rf "$run"
for target in scene_loader image_loading obj_file; do
  mkdir -p "$run/$target/corpus" "$run/$target/findings"
done
# The corpora are copies: what the fuzzer adds stays in build-fuzz/, out of the repository.
cp scenes/*.json tests/data/bad_scenes/*.json tests/data/invariants/*.json tests/fuzz/seeds/scenes/*.json \
  tests/data/fuzz_regressions/scene_loader/* "$run/scene_loader/corpus/"
cp tests/fuzz/seeds/images/* tests/data/scene_loader/quad.png tests/data/bad_scenes/*.png \
  tests/data/fuzz_regressions/image_loading/* "$run/image_loading/corpus/"
# The bad scenes' OBJ files but the one of 4112 triangles (for the triangle limit): its
# mutations would cost the fixed step many times what they find.
cp tests/fuzz/seeds/obj/* tests/data/scene_loader/*.obj "$run/obj_file/corpus/"
find tests/data/bad_scenes -name '*.obj' -size -4k -exec cp {} "$run/obj_file/corpus/" \;
if [ -d tests/data/fuzz_regressions/obj_file ]; then
  cp tests/data/fuzz_regressions/obj_file/* "$run/obj_file/corpus/"
fi

# What else would make two machines' runs of one seed differ: libFuzzer's table of recent
# comparisons feeds compared values (pointers, which ASLR moves; scratch paths, which carry
# the process id) back into its mutations, so fixed runs go without it (-use_cmp=0
# -use_memmem=0) and without address randomisation (setarch -R). Hunts keep both.
# And the paths the targets see (they reach messages, and their lengths the coverage
# counts): fixed runs read copies of their data at one fixed path and write scratch files
# there, whatever folder the clone is in. The machine's load reaches no coverage either:
# the build's image budget does not age, and the child-process code has no coverage
# counters (tests/fuzz/CMakeLists.txt).
# A slow input is no finding: libFuzzer writes one of 10 s or more to the findings as a
# slow-unit file, which a busy machine's load alone produced (25 s under a load of 22);
# the threshold goes past -timeout, which still reports a hang.
timeout_s=25
common=(-seed="$seed" -timeout="$timeout_s" -report_slow_units=$((timeout_s + 1)) -rss_limit_mb=2048 -print_final_stats=1)
launch=()
if [ -z "${RT_FUZZ_SECONDS:-}" ]; then
  common+=(-use_cmp=0 -use_memmem=0)
  launch=(setarch "$(uname -m)" -R)
  fixed=/tmp/raytrace-fuzz-fixed
  rm -rf "$fixed"
  mkdir -p "$fixed"
  cp -r tests/data/scene_loader "$fixed/scene_loader"
  cp -r skyboxes "$fixed/skyboxes"
  export RT_FUZZ_SCENE_BASE_DIR="$fixed/scene_loader" RAYTRACE_SKYBOX_DIR="$fixed/skyboxes"
  export RT_FUZZ_SCRATCH_DIR="$fixed/image-scratch" RT_FUZZ_OBJ_SCRATCH_DIR="$fixed/obj-scratch"
fi
# Whole stacks, so that the suppressions of third-party leaks match (Qt has no frame pointers).
ASAN_OPTIONS=fast_unwind_on_malloc=0 LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp \
  "${launch[@]}" build-fuzz/fuzz_scene_loader "${common[@]}" "${budget_scene[@]}" -dict=tests/fuzz/scene.dict \
  -artifact_prefix="$run/scene_loader/findings/" "$run/scene_loader/corpus" >"$run/scene_loader/log" 2>&1 &
scene_pid=$!
# Leaks are not checked here, neither per input nor at exit: OpenImageIO's decoders leak on
# their error paths (libpng's longjmp past a std::string, and more), third-party code the
# project cannot fix; every crash, overflow and undefined behaviour is still caught.
# An allocation over the memory limit of a child-process decoder (app/image/
# IsolatedDecode.cpp through app/platform/posix/) throws std::bad_alloc there, which the
# child reports as its refusal, rather than printing a sanitizer report; one in this
# process would escape the loader as an exception and still be a finding.
ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 "${launch[@]}" build-fuzz/fuzz_image_loading "${common[@]}" "${budget_image[@]}" -detect_leaks=0 \
  -artifact_prefix="$run/image_loading/findings/" "$run/image_loading/corpus" >"$run/image_loading/log" 2>&1 &
image_pid=$!
# The meshes' OBJ files, checked for leaks as the scene loader is. Three runs on CI's two
# cores: this one's inputs are quick, so it adds about half its own time to the step.
ASAN_OPTIONS=fast_unwind_on_malloc=0 LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp \
  "${launch[@]}" build-fuzz/fuzz_obj_file "${common[@]}" "${budget_obj[@]}" -dict=tests/fuzz/obj.dict \
  -artifact_prefix="$run/obj_file/findings/" "$run/obj_file/corpus" >"$run/obj_file/log" 2>&1 &
obj_pid=$!

status=0
for target in scene_loader image_loading obj_file; do
  pid=$scene_pid
  [ "$target" = image_loading ] && pid=$image_pid
  [ "$target" = obj_file ] && pid=$obj_pid
  rc=0
  wait "$pid" || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/$target/log")
  time_s=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$run/$target/log")
  echo "fuzz_$target: ${runs:-0} inputs in ${time_s:-?} s (seed $seed), exit status $rc"
  if [ "$rc" -ne 0 ] || [ -n "$(ls -A "$run/$target/findings")" ]; then
    grep -E "ERROR|SUMMARY|Test unit written" "$run/$target/log" || tail -20 "$run/$target/log"
    status=1
  fi
done
exit $status
