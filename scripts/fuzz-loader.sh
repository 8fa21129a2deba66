#!/usr/bin/env bash
# Fuzzes the glTF loader with libFuzzer (clang, ASan + UBSan) for SECONDS (default 600).
# The per-input timeout is 60 s: a slow instrumented image decode on a busy machine is not a
# hang (a 120 KB input that timed out at 10 s under load replays in 1.2 s alone).
#
#   bash scripts/fuzz-loader.sh [SECONDS]
#
# Seeds: tests/data, the saved corpus tests/fuzz/corpus, and (when PENUMBRA_SAMPLE_ASSETS is
# set) the self-contained sample models (.glb and data-URI .gltf). New coverage is merged,
# minimised, back into tests/fuzz/corpus; crashes land in build-fuzz/crashes/ — fix them and
# copy each into tests/fuzz/corpus so CTest replays it forever.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target penumbra-fuzz-loader -j "$(nproc)"

work=build-fuzz/work
rm -rf "$work/seeds" "$work/new"
mkdir -p "$work/seeds" "$work/new" build-fuzz/crashes
cp -r tests/data/. "$work/seeds/"
cp -r tests/fuzz/corpus/. "$work/seeds/" 2>/dev/null || true
if [ -n "${PENUMBRA_SAMPLE_ASSETS:-}" ]; then
    # Self-contained files only (external .bin files would not be found by the fuzzer).
    find "$PENUMBRA_SAMPLE_ASSETS/Models" \( -path '*glTF-Binary/*.glb' -o -path '*glTF-Embedded/*.gltf' \) \
        -size -300k -exec cp {} "$work/seeds/" \;
fi

./build-fuzz/bin/penumbra-fuzz-loader "$work/new" "$work/seeds" \
    -max_total_time="$seconds" -max_len=300000 -timeout=60 -rss_limit_mb=2048 \
    -artifact_prefix=build-fuzz/crashes/ -print_final_stats=1

# Keep only inputs that add coverage over what is already saved.
./build-fuzz/bin/penumbra-fuzz-loader -merge=1 tests/fuzz/corpus "$work/new" "$work/seeds" \
    -max_len=300000 2>&1 | tail -2
echo "corpus: $(ls tests/fuzz/corpus | wc -l) files, $(du -sh tests/fuzz/corpus | cut -f1)"
