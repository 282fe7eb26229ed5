#!/usr/bin/env bash
# Installs what is missing (Debian 12), builds, and runs the whole test suite through ctest.
set -euo pipefail
cd "$(dirname "$0")"
.ci/install-deps
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
ctest --test-dir build --output-on-failure -j2 "$@"
