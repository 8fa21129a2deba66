#!/usr/bin/env bash
# Penumbra's frame time against three.js's on the same rasterizer, at equal work: the three.js
# harness's camera, sun and ground, materials reduced to base colour (make_equal_scene.py --plain
# against the harness's --material phong), 1280x720, a 2048 shadow map rendered every frame
# (--no-skip), no blur, textures filtered trilinearly (--anisotropy 1: three.js's Texture.anisotropy
# is 1 unless a page raises it, and the harness does not). Each pair runs Penumbra then three.js, interleaved; the ratio of a pair
# is Penumbra's per-frame wall time over three.js's median frame time of the same minute, and
# the script prints each model's median ratio with shadows on and off. Needs Chromium and the
# peer harness, so it is not part of the CTest run.
#
#   scripts/speed-vs-threejs.sh --peers DIR [--pairs N] [--frames N] [--out DIR] MODEL...
#
# DIR: a writable copy of ../shared/peers with `npm ci` run in DIR/threejs (Chromium from apt).
# MODEL: a name under $PENUMBRA_SAMPLE_ASSETS/Models (glTF/ first, then glTF-Binary/).
# Penumbra's per-frame time: the wall time of one process rendering 1 + FRAMES frames
# (--repeat) minus that of one rendering 1 frame, over FRAMES, so start-up and loading cancel.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
samples=${PENUMBRA_SAMPLE_ASSETS:-$repo/../shared/gltf-samples}
bin=${PENUMBRA_BIN:-$repo/build/bin}
peers=""
pairs=3
frames=40
out=$repo/build/speed-vs-threejs
models=()
while [ $# -gt 0 ]; do
    case $1 in
    --peers) peers=$2; shift 2 ;;
    --pairs) pairs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h | --help) sed -n 2,15p "$0"; exit 0 ;;
    *) models+=("$1"); shift ;;
    esac
done
[ -n "$peers" ] || { echo "give --peers DIR (a copy of ../shared/peers with npm ci run in threejs/)" >&2; exit 2; }
[ ${#models[@]} -gt 0 ] || { echo "give at least one MODEL" >&2; exit 2; }
for tool in penumbra-render penumbra-info; do
    [ -x "$bin/$tool" ] || { echo "$bin/$tool is missing: build it first" >&2; exit 2; }
done
mkdir -p "$out"

entry() {
    local m=$1 f
    for f in "$samples/Models/$m/glTF/"*.gltf "$samples/Models/$m/glTF-Binary/"*.glb; do
        [ -f "$f" ] && { echo "$f"; return; }
    done
}
now() { date +%s.%N; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

echo "| model | shadows | Penumbra ms/frame (median) | three.js ms/frame (median) | Penumbra / three.js (median of $pairs pairs, min..max) |"
echo "|---|---|---:|---:|---|"
for m in "${models[@]}"; do
    file=$(entry "$m")
    [ -n "$file" ] || { echo "$m: no glTF or GLB" >&2; continue; }
    work=$out/$m
    rm -rf "$work"
    bounds=$("$bin/penumbra-info" "$file" 2>/dev/null | sed -n 's/^bounds: *min (\([^)]*\)) max (\([^)]*\)).*/\1;\2/p' | head -1 | tr -d ' ')
    python3 "$peers/equal/make_equal_scene.py" "$file" "${bounds%;*}" "${bounds#*;}" "$work" --plain >/dev/null
    python3 -c "
import json, sys
g = json.load(open(sys.argv[1])); g['cameras'][-1]['name'] = 'EqualCamera'
json.dump(g, open(sys.argv[1], 'w'))" "$work/scene.gltf"
    camera=$("$bin/penumbra-info" "$work/scene.gltf" | sed -n '/^cameras:/,/^[a-z]/p' | grep '^  - ' |
        grep -n 'EqualCamera:' | cut -d: -f1)
    camera=$((camera - 1))
    for shadows in on off; do
        penumbraFlags=(--camera "$camera" --width 1280 --height 720 --no-blur --no-skip --shadow-size 2048
            --anisotropy 1)
        threeFlags=(--material phong --frames "$frames" --width 1280 --height 720)
        if [ $shadows = off ]; then
            penumbraFlags+=(--no-shadows)
            threeFlags+=(--no-shadows)
        fi
        : >"$work/ratios" && : >"$work/ours" && : >"$work/theirs"
        for _ in $(seq "$pairs"); do
            t0=$(now)
            "$bin/penumbra-render" "$work/scene.gltf" "${penumbraFlags[@]}" --stats --repeat $((frames + 1)) -o "$work/penumbra.png" >/dev/null 2>&1
            t1=$(now)
            "$bin/penumbra-render" "$work/scene.gltf" "${penumbraFlags[@]}" -o "$work/penumbra.png" >/dev/null 2>&1
            t2=$(now)
            ours=$(awk -v a="$t0" -v b="$t1" -v c="$t2" -v n="$frames" 'BEGIN {print (b - a - (c - b)) * 1000 / n}')
            theirs=$(cd "$peers/threejs" && node bench.mjs --scene "$file" "${threeFlags[@]}" 2>&1 |
                sed -n 's/^frame ms over .*median \([0-9.]*\).*/\1/p')
            [ -n "$theirs" ] || { echo "$m: three.js printed no frame time" >&2; exit 1; }
            echo "$ours" >>"$work/ours"
            echo "$theirs" >>"$work/theirs"
            awk -v a="$ours" -v b="$theirs" 'BEGIN {print a / b}' >>"$work/ratios"
        done
        printf '| %s | %s | %.1f | %.1f | %.2f (%.2f..%.2f) |\n' "$m" "$shadows" \
            "$(median <"$work/ours")" "$(median <"$work/theirs")" "$(median <"$work/ratios")" \
            "$(sort -g "$work/ratios" | head -1)" "$(sort -g "$work/ratios" | tail -1)"
    done
done
