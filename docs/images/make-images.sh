#!/usr/bin/env bash
# Makes every picture in docs/images again from the project's own programs, so that the
# pictures show what the programs do today:
#   headless renders      raytrace --render, bounce_demo --render, strips by frame_strip
#   window screenshots    test_ray_window and test_bounce_window under Xvfb: the windows'
#                         own frames (grabFramebuffer), saved by the tests
#   plots                 raytrace --bench (accuracy, scaling sweep, glass mesh)
# Every PNG is copied without its text chunks (oiiotool --nosoftwareattrib, all
# attributes erased), so that no picture carries a command line or a path.
#
# Usage, from anywhere, after a build (./test.sh or cmake --build build):
#   docs/images/make-images.sh [--quick] [--only NAME,...] [BUILD_DIR]
#     --quick   leave out the benchmark plots (scaling.png, mesh_glass_knot.png and
#               accuracy_plot.png: minutes, and their tables in the docs come from the same runs)
#     --only    make only these groups: renders, windows, bounce, plots
#     BUILD_DIR the build folder (default build)
# The benchmarks' own outputs (CSV, Markdown tables) stay in BUILD_DIR/make-images/ for the
# docs' tables; scaling.csv and mesh.csv are copied to docs/data/.
set -euo pipefail
cd "$(dirname "$0")/../.."

quick=0
only="renders,windows,bounce,plots"
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --only) only="$2"; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) build="$1" ;;
  esac
  shift
done
bin="$build/bin"
images=docs/images
work="$build/make-images"
for program in raytrace bounce_demo frame_strip test_ray_window test_bounce_window; do
  [ -x "$bin/$program" ] || { echo "make-images: $bin/$program is missing: build first" >&2; exit 2; }
done
command -v oiiotool >/dev/null || { echo "make-images: oiiotool is missing (openimageio-tools)" >&2; exit 2; }
rm -rf "$work"
mkdir -p "$work"
wants() { [[ ",$only," == *",$1,"* ]]; }

# keep SRC NAME: SRC becomes docs/images/NAME, without any text chunk.
keep() {
  [ -f "$1" ] || { echo "make-images: $1 was not made" >&2; exit 1; }
  oiiotool --nosoftwareattrib "$1" --eraseattrib ".*" -o "$images/$2"
  echo "  $images/$2"
}

# A window test under its own Xvfb, with the test's name choosing its output folder.
window_test() {
  local test="$1" display="$2"
  echo "$test under Xvfb (its screenshots go to $build/test-output/make-images-$test/)"
  rm -rf "$build/test-output/make-images-$test"
  QT_QPA_PLATFORM=xcb RT_TEST_NAME="make-images-$test" \
    xvfb-run -a -n "$display" -s "-screen 0 1280x720x24" "$bin/$test" >"$work/$test.log" 2>&1 || {
    echo "make-images: $test failed (log: $work/$test.log); its pictures are not taken" >&2
    tail -20 "$work/$test.log" >&2
    exit 1
  }
}

if wants renders; then
  echo "headless renders"
  "$bin/raytrace" --render scenes/default.json -o "$work/default_scene.png" --size 640x480
  keep "$work/default_scene.png" default_scene.png
  "$bin/raytrace" --render scenes/mirror_rounded_cube.json -o "$work/mirror_rounded_cube.png" --size 640x480
  keep "$work/mirror_rounded_cube.png" mirror_rounded_cube.png
  "$bin/raytrace" --render scenes/bouncing_ball.json --size 240x180 --sequence 5 1.2 -o "$work/frames/ball_%02d.png"
  "$bin/frame_strip" "$work/bouncing_ball_strip.png" "$work"/frames/ball_*.png
  keep "$work/bouncing_ball_strip.png" bouncing_ball_strip.png
fi

if wants bounce; then
  echo "bounce_demo"
  "$bin/bounce_demo" --render "$work/bounce_window.png" --size 960x540 --material 2 --light-angle 300 --time 0.4
  keep "$work/bounce_window.png" bounce_window.png
  for material in 1 2 3 4 5; do
    "$bin/bounce_demo" --render "$work/material_$material.png" --size 240x180 --material "$material" --time 0
  done
  "$bin/frame_strip" "$work/bounce_materials.png" "$work"/material_[1-5].png
  keep "$work/bounce_materials.png" bounce_materials.png
  window_test test_bounce_window 170
  keep "$build/test-output/make-images-test_bounce_window/help.png" bounce_help.png
fi

if wants windows; then
  window_test test_ray_window 150
  for name in window_default window_info window_help window_help_zh_CN window_info_zh_CN window_heatmap \
    window_split window_accuracy window_reload_error window_moving; do
    keep "$build/test-output/make-images-test_ray_window/$name.png" "$name.png"
  done
fi

if wants plots && [ "$quick" -eq 0 ]; then
  echo "raytrace --bench: accuracy (about a minute)"
  "$bin/raytrace" --bench scenes/default.json scenes/soft_shadows.json scenes/many_balls.json --out "$work/bench"
  keep "$work/bench/bench.png" accuracy_plot.png
  echo "raytrace --bench --scaling (several minutes; the shader cache off, as a first start)"
  MESA_SHADER_CACHE_DISABLE=true "$bin/raytrace" --bench --scaling --rounds 3 --out "$work/scaling"
  keep "$work/scaling/scaling.png" scaling.png
  cp "$work/scaling/scaling.csv" docs/data/scaling.csv
  echo "raytrace --bench --mesh (minutes)"
  MESA_SHADER_CACHE_DISABLE=true "$bin/raytrace" --bench --mesh --rounds 3 --out "$work/mesh"
  "$bin/frame_strip" "$work/mesh_glass_knot.png" "$work/mesh/images/mesh-100050-raytrace.png" \
    "$work/mesh/images/mesh-100050-povray.png"
  keep "$work/mesh_glass_knot.png" mesh_glass_knot.png
  cp "$work/mesh/mesh.csv" docs/data/mesh_glass_knot.csv
  echo "The benchmarks' tables: $work/bench/bench.md, $work/scaling/scaling.md, $work/mesh/mesh.md"
  echo "(docs/accuracy-costs.md, docs/performance.md and the README quote them: update those with the machine and date)."
fi
echo "done: look at every picture before committing it."
