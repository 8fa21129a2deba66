#!/usr/bin/env bash
# Penumbra next to three.js (MeshStandardMaterial, the glTF PBR model) for the sample models:
# both render each model with the three.js harness's camera, sun and background, no ground;
# penumbra-compare-peer measures the pixels the model covers; writes a Markdown table and a
# contact sheet. Needs Chromium and the peer harness, so it is not part of the CTest run
# (tests/gl/PeerComparisonGLTest.cpp keeps committed three.js pictures of a few models instead).
#
#   scripts/compare-threejs.sh [--peers DIR] [--size 640x360] [--out DIR] [--page FILE]
#       [--threejs-from DIR2] [--penumbra-arg ARG]... [MODEL...]
#
# DIR: a writable copy of ../shared/peers with `npm ci` run in DIR/threejs (Chromium from apt).
# DIR2: an earlier run's --out; its MODEL/threejs.png (same size) is used instead of running
# Chromium again, e.g. to compare a Penumbra setting (--penumbra-arg --specular-lobes
# --penumbra-arg 2) against the same three.js pictures.
# MODEL: names under $PENUMBRA_SAMPLE_ASSETS/Models (default: every model with a glTF or GLB).
# Ambient: three.js's AmbientLight(0.6) reflects 0.6 / pi of the base colour (Lambert), so
# Penumbra gets --ambient 0.6/pi; its sun (intensity 2.5) is the scene's own light in both.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
# The Khronos models: a clone of glTF-Sample-Assets, or ../shared/gltf-samples beside the clone.
samples=${PENUMBRA_SAMPLE_ASSETS:-$repo/../shared/gltf-samples}
peers=""
size=640x360
out=$repo/build/threejs-comparison
page=""
threejs_from=""
penumbra_args=()
models=()
while [ $# -gt 0 ]; do
    case $1 in
    --peers) peers=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --page) page=$2; shift 2 ;;
    --threejs-from) threejs_from=$2; shift 2 ;;
    --penumbra-arg) penumbra_args+=("$2"); shift 2 ;;
    -h | --help) sed -n 2,18p "$0"; exit 0 ;;
    *) models+=("$1"); shift ;;
    esac
done
[ -n "$peers" ] || { echo "give --peers DIR (a copy of ../shared/peers with npm ci run in threejs/)" >&2; exit 2; }
width=${size%x*}
height=${size#*x}
bin=$repo/build/bin
for tool in penumbra-render penumbra-info penumbra-compare-peer; do
    [ -x "$bin/$tool" ] || { echo "$bin/$tool is missing: build it first" >&2; exit 2; }
done
if [ ${#models[@]} -eq 0 ]; then
    for d in "$samples"/Models/*/; do models+=("$(basename "$d")"); done
fi
mkdir -p "$out"

# The model's entry file: glTF/ first, then glTF-Binary/.
entry() {
    local m=$1 f
    for f in "$samples/Models/$m/glTF/"*.gltf "$samples/Models/$m/glTF-Binary/"*.glb; do
        [ -f "$f" ] && { echo "$f"; return; }
    done
}

# The rest pose: a copy of the scene without animations.
drop_animations() {
    python3 -c "
import json, sys
g = json.load(open(sys.argv[1])); g.pop('animations', None)
json.dump(g, open(sys.argv[1], 'w'))" "$1"
}

table=$out/table.md
: >"$table"
pairs=()
for m in "${models[@]}"; do
    file=$(entry "$m")
    [ -n "$file" ] || { echo "$m: no glTF or GLB, skipped" >&2; continue; }
    work=$out/$m
    rm -rf "$work"
    mkdir -p "$work"
    # The harness plays no animation: skinned and animated models stand in their nodes' rest
    # pose, which is what both sides frame and draw. So the bounds come from a first copy of the
    # model without its animations: "bounds:      min (x, y, z) max (x, y, z)" from penumbra-info
    # (every vertex as drawn, as three.js's Box3.setFromObject(model, true) measures).
    if ! python3 "$peers/equal/make_equal_scene.py" "$file" 0,0,0 1,1,1 "$work/rest" --no-ground >"$work/equal.log" 2>&1; then
        echo "| $m | - | - | - | - | - | make_equal_scene.py: $(tail -1 "$work/equal.log") |" >>"$table"
        continue
    fi
    drop_animations "$work/rest/scene.gltf"
    bounds=$("$bin/penumbra-info" "$work/rest/scene.gltf" 2>/dev/null | sed -n 's/^bounds: *min (\([^)]*\)) max (\([^)]*\)).*/\1;\2/p' | head -1 | tr -d ' ' || true)
    if [ -z "$bounds" ]; then
        why=$("$bin/penumbra-info" "$work/rest/scene.gltf" 2>&1 | grep -m1 error || true)
        echo "| $m | - | - | - | - | - | Penumbra: ${why:-no bounds} |" >>"$table"
        continue
    fi
    rm -rf "$work/rest"
    python3 "$peers/equal/make_equal_scene.py" "$file" "${bounds%;*}" "${bounds#*;}" "$work/scene" --no-ground >/dev/null
    # Name the equal camera (make_equal_scene.py appends it) and find its index in Penumbra's
    # camera order, which penumbra-info lists.
    drop_animations "$work/scene/scene.gltf"
    python3 -c "
import json, sys
g = json.load(open(sys.argv[1])); g['cameras'][-1]['name'] = 'EqualCamera'
json.dump(g, open(sys.argv[1], 'w'))" "$work/scene/scene.gltf"
    camera=$("$bin/penumbra-info" "$work/scene/scene.gltf" | sed -n '/^cameras:/,/^[a-z]/p' | grep '^  - ' |
        grep -n 'EqualCamera:' | cut -d: -f1)
    camera=$((camera - 1))
    if ! "$bin/penumbra-render" "$work/scene/scene.gltf" --camera "$camera" --width "$width" --height "$height" \
        --no-blur --no-default-light --ambient 0.190986 0.190986 0.190986 --background 0.55 0.6 0.66 \
        ${penumbra_args[@]+"${penumbra_args[@]}"} --output "$work/penumbra.png" >"$work/penumbra.log" 2>&1; then
        echo "| $m | - | - | - | - | - | Penumbra: $(tail -1 "$work/penumbra.log") |" >>"$table"
        continue
    fi
    if [ -n "$threejs_from" ] && [ -f "$threejs_from/$m/threejs.png" ]; then
        cp "$threejs_from/$m/threejs.png" "$work/threejs.png"
    elif ! (cd "$peers/threejs" && timeout 300 node bench.mjs --scene "$file" --gl llvmpipe --width "$width" \
        --height "$height" --frames 1 --warmup 0 --no-ground --out "$work/threejs.png") >"$work/threejs.log" 2>&1; then
        echo "| $m | - | - | - | - | - | three.js: $(grep -m1 -i error "$work/threejs.log" || tail -1 "$work/threejs.log") |" >>"$table"
        continue
    fi
    figures=$("$bin/penumbra-compare-peer" "$work/penumbra.png" "$work/threejs.png" --pair "$work/pair.png")
    echo "$m $figures"
    get() { echo "$figures" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
    echo "| $m | $(get luminance) | $(get r) | $(get g) | $(get b) | $(get ssim) | |" >>"$table"
    pairs+=("$work/pair.png")
done
if [ ${#pairs[@]} -gt 0 ]; then
    "$bin/penumbra-compare-peer" --sheet "$out/contact-sheet.png" --columns 4 --half "${pairs[@]}"
fi
if [ -n "$page" ]; then
    {
        echo "| model | luminance ratio | R ratio | G ratio | B ratio | masked SSIM | note |"
        echo "|---|---:|---:|---:|---:|---:|---|"
        cat "$table"
    } >"$page"
fi
echo "table: $table; contact sheet: $out/contact-sheet.png"
