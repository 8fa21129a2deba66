#!/usr/bin/env bash
# Per-pass GPU times of penumbra-render --stats --repeat FRAMES (warm frames after the first),
# per configuration the median over RUNS processes of each process's per-pass median and, in
# brackets, the minimum over all frames (the least disturbed by other load on the machine), as
# a markdown table with the frame's ratio to the bare Phong frame (--no-shadows --no-blur).
# Speed only; quality is the benchmark's (apps/bench).
#
#   scripts/measure-passes.sh                      # the default sweep on the bundled scene
#   RUNS=7 scripts/measure-passes.sh "hw|--pcf hw" "grid16 full|--pcf grid16 --no-adaptive-pcf"
#
# Each argument is "label|penumbra-render flags"; the bare frame is always measured first.
# Environment: RUNS (3), FRAMES (9), BIN (build/bin/penumbra-render), SCENE (the bundled scene), WIDTH,
# HEIGHT (1280x720), TIME (1), EXTRA (--no-skip: every pass runs every frame, as in a scene
# where something moves, instead of reusing the shadow maps of the identical warm frames).
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-3}
FRAMES=${FRAMES:-9}
BIN=${BIN:-build/bin/penumbra-render}
WIDTH=${WIDTH:-1280}
HEIGHT=${HEIGHT:-720}
TIME=${TIME:-1}
read -r -a EXTRA <<<"${EXTRA---no-skip}"
SCENE_ARGS=()
[[ -n "${SCENE:-}" ]] && SCENE_ARGS=("$SCENE")
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

if [[ $# -eq 0 ]]; then
    set -- \
        "naive: grid16, 12 taps|--no-adaptive-pcf --blur-taps-per-pixel 0 --blur-tile 0" \
        "defaults|" \
        "hw, full|--pcf hw --blur-taps-per-pixel 0 --blur-tile 0"
fi

median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "-"; else if (NR % 2) printf "%.2f", a[(NR+1)/2]; else printf "%.2f", (a[NR/2]+a[NR/2+1])/2}'; }

# run LABEL FLAGS...: RUNS runs, one file of "pass ms" lines per run.
run() {
    local label=$1; shift
    for ((i = 0; i < RUNS; ++i)); do
        "$BIN" "${SCENE_ARGS[@]}" --width "$WIDTH" --height "$HEIGHT" --time "$TIME" --stats \
            --repeat "$FRAMES" -o "$OUT/frame.png" "${EXTRA[@]}" "$@" |
            awk '/^gpu /{m = $3; if (match($0, /min [0-9.]+/)) m2 = substr($0, RSTART + 4, RLENGTH - 4); else m2 = m; print $2, m, m2}' >"$OUT/$label.$i"
    done
}

# value LABEL PASS: the median over the runs of the per-run medians; pass: "median (min)".
value() { cat "$OUT/$1".* | awk -v p="$2" '$1 == p {print $2}' | median; }
minimum() { cat "$OUT/$1".* | awk -v p="$2" '$1 == p {print $3}' | sort -g | head -1; }
pass() { local m; m=$(value "$1" "$2"); [[ $m == - ]] && { echo -; return; }; echo "$m ($(minimum "$1" "$2"))"; }

run bare --no-shadows --no-blur
bare=$(value bare total)
bareMin=$(minimum bare total)
echo "$("$BIN" --width 16 --height 16 --stats -o "$OUT/probe.png" | sed -n 's/^context: //p')"
echo "${WIDTH}x${HEIGHT}, --time $TIME, GPU ms per pass: median of $RUNS runs x $FRAMES warm frames (minimum)"
echo
echo "| configuration | flags | shadow | main | motion-blur | display | frame | / bare |"
echo "|---|---|---|---|---|---|---|---|"
echo "| bare Phong | \`--no-shadows --no-blur\` | - | $(pass bare main) | - | $(pass bare display) | $(pass bare total) | 1.00 (1.00) |"
n=0
for config in "$@"; do
    label=${config%%|*}
    flags=${config#*|}
    n=$((n + 1))
    # shellcheck disable=SC2086 # the flags are words
    run "c$n" $flags
    total=$(pass "c$n" total)
    ratio=$(awk -v t="$(value "c$n" total)" -v b="$bare" -v tm="$(minimum "c$n" total)" \
        -v bm="$bareMin" 'BEGIN {printf "%.2f (%.2f)", t / b, tm / bm}')
    echo "| $label | \`${flags:-(defaults)}\` | $(pass "c$n" shadow) | $(pass "c$n" main) | $(pass "c$n" motion-blur) | $(pass "c$n" display) | $total | $ratio |"
done
