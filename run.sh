#!/usr/bin/env bash
# Installs what is missing (Debian 12), builds, and runs raytrace on its built-in scene:
# the window where a display exists; without one, a headless render to an image.
set -euo pipefail
cd "$(dirname "$0")"
.ci/install-deps
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build
exec build/bin/raytrace "$@"
