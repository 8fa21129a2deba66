#!/usr/bin/env bash
# The main job on the bundled demo scene: its summary, then one frame rendered headless with
# all three effects (shadow maps, Phong, motion blur from a camera that moves over a 1/4 s
# frame with the shutter open throughout) to out/demo.png.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out
./build/bin/penumbra-info assets/demo/demo.gltf
./build/bin/penumbra-render assets/demo/demo.gltf --time 1.3 --fps 4 --shutter 1 \
    -o out/demo.png --stats
echo "main job: the rendered frame is $(pwd)/out/demo.png"
