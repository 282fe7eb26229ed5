#!/usr/bin/env bash
# CI's check that the GLSL is OpenGL's and not only llvmpipe's: every program of the
# covering set (tools/shader_variants: each pair of the feature table's effects, each
# view, each effect off), in every GLSL version the shaders are written for, through
# Khronos' reference compiler. Fails on any error, and when the compiler is missing.
#   validate_shader_variants.sh SHADER_VARIANTS_PROGRAM OUT_DIR
set -euo pipefail
program=$1
out=$2
if ! command -v glslangValidator >/dev/null; then
  echo "glslangValidator is missing (Debian package glslang-tools, .ci/install-deps)"
  exit 1
fi
rm -rf "$out"
"$program" "$out"
status=0
checked=0
for folder in "$out"/glsl*; do
  for file in "$folder"/*.vert "$folder"/*.frag; do
    if ! log=$(glslangValidator "$file" 2>&1); then
      echo "FAILED $file:"
      echo "$log" | grep -v "^$file$" | head -20
      status=1
    fi
    checked=$((checked + 1))
  done
  echo "$(basename "$folder"): $(ls "$folder" | wc -l) shaders validated"
done
echo "glslangValidator $(glslangValidator --version | sed -n 's/^Glslang Version: *//p'): $checked shaders, $([ $status -eq 0 ] && echo "all valid" || echo "errors above")"
exit $status
