#!/usr/bin/env bash
# The main job on the bundled demo scene: print its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/bin/penumbra-info assets/demo/demo.gltf
