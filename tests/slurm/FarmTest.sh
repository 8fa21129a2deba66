#!/usr/bin/env bash
# penumbra-slurm against the real Slurm cluster that local-cluster.sh started (the CTest
# fixture in tests/slurm/CMakeLists.txt).
#
#   FarmTest.sh render CLUSTER_DIR BIN_DIR ASSET_DIR WORK_DIR
#       a 48-frame path as 8 array tasks, one task killed in the middle of a frame (the
#       PENUMBRA_TEST_KILL_ONCE hook of penumbra-render); every frame must equal a
#       single-process render byte for byte, the killed task must have been requeued, no
#       temporary file may remain, and the assembled video must hold 48 frames
#   FarmTest.sh suite CLUSTER_DIR BIN_DIR ASSET_DIR WORK_DIR
#       the demo suite's 4 cases in 2 tasks; the merged JUnit report must list the cases a
#       single-process run lists, all passing
set -euo pipefail
[ $# -eq 5 ] || {
    echo "usage: FarmTest.sh render|suite CLUSTER_DIR BIN_DIR ASSET_DIR WORK_DIR" >&2
    exit 2
}
mode=$1 cluster=$2 bin=$3 assets=$4 work=$5

fail() {
    echo "FAIL: $*" >&2
    exit 1
}
[ -f "$cluster/env" ] ||
    fail "no Slurm cluster in $cluster: the fixture test 'slurm: start a one-node cluster' did not run or failed"
# shellcheck source=/dev/null
. "$cluster/env"
sinfo -h -o %a >/dev/null 2>&1 || fail "the Slurm cluster in $cluster does not answer (sinfo)"

rm -rf "$work"
mkdir -p "$work"
cd "$work"
started=$(date +%s)

if [ "$mode" = render ]; then
    # The demo orbit (a 12 s loop) at 4 fps: frames 0..47.
    args=(--path "$assets/paths/demo_orbit.json" --fps 4 --width 96 --height 54 --quiet)
    "$bin/penumbra-render" "${args[@]}" -o single/frame_%03d.png >single.log ||
        fail "the single-process render failed: $(cat single.log)"

    # Task 3 renders frames 18..23; its render dies in frame 20, once, leaving a truncated
    # temporary file. Slurm requeues the task, which keeps 18 and 19 and renders 20..23.
    set +e
    PENUMBRA_TEST_KILL_ONCE="20:$work/killed" "$bin/penumbra-slurm" render --frames-per-task 6 \
        --retries 2 --job-dir job --wait -- "${args[@]}" -o farm/frame_%03d.png \
        --video farm/orbit.mp4 >submit.log 2>&1
    status=$?
    set -e
    cat submit.log
    [ "$status" = 0 ] || fail "penumbra-slurm --wait exited $status; the logs: $(tail -n +1 job/logs/*)"

    [ "$(grep -c '^#SBATCH --array=0-7$' job/render.sbatch)" = 1 ] ||
        fail "the render job is not an array of 8 tasks: $(grep array job/render.sbatch)"
    [ -f killed ] || fail "the kill hook never fired, so nothing was retried"
    log3=$(ls job/logs/render_*_3.log)
    grep -q "task 3 attempt 1 failed (exit status 137); requeueing it" "$log3" ||
        fail "task 3's log does not show the kill and the requeue: $(cat "$log3")"
    grep -q "task 3 frames 18..23, attempt 2" "$log3" ||
        fail "task 3 was not run a second time: $(cat "$log3")"
    grep -q "kept 2 existing frame(s)" "$log3" ||
        fail "the retried task did not keep the frames 18 and 19 it had written: $(cat "$log3")"
    assemble_log=$(ls job/logs/assemble_*.log)
    grep -q "removed 1 temporary file(s)" "$assemble_log" ||
        fail "the assembly did not find the killed frame's temporary file: $(cat "$assemble_log")"
    grep -q "all 48 frames 0..47 are present" "$assemble_log" ||
        fail "the assembly did not check the 48 frames: $(cat "$assemble_log")"

    for f in $(seq -f %03g 0 47); do
        cmp -s "single/frame_$f.png" "farm/frame_$f.png" ||
            fail "farm/frame_$f.png differs from the single-process render (or is missing)"
    done
    others=$(find farm -mindepth 1 ! -name 'frame_0[0-4][0-9].png' ! -name orbit.mp4)
    [ -z "$others" ] || fail "unexpected files beside the frames: $others"
    [ "$(find farm -name 'frame_*.png' | wc -l)" = 48 ] || fail "not 48 frames in farm/"
    frames=$(ffprobe -v error -count_frames -select_streams v:0 \
        -show_entries stream=nb_read_frames -of csv=p=0 farm/orbit.mp4) ||
        fail "ffprobe cannot read farm/orbit.mp4"
    [ "$frames" = 48 ] || fail "farm/orbit.mp4 has $frames frames, not 48"
    echo "PASS: 48 frames in 8 tasks (task 3 killed in frame 20 and requeued) equal the single-process render; orbit.mp4 has 48 frames ($(($(date +%s) - started)) s)"
elif [ "$mode" = suite ]; then
    suite=$assets/suites/demo_suite.json
    "$bin/penumbra-render" --suite "$suite" --output-dir single --junit single/junit.xml >single.log ||
        fail "the single-process suite run failed: $(cat single.log)"
    set +e
    "$bin/penumbra-slurm" suite --cases-per-task 2 --job-dir job --wait -- --suite "$suite" \
        --output-dir farm --junit farm/junit.xml >submit.log 2>&1
    status=$?
    set -e
    cat submit.log
    [ "$status" = 0 ] || fail "penumbra-slurm suite --wait exited $status; the logs: $(tail -n +1 job/logs/*)"
    if [ ! -f job/junit/task_0.xml ] || [ ! -f job/junit/task_1.xml ] || [ -e job/junit/task_2.xml ]; then
        fail "not the 2 task reports expected: $(ls job/junit)"
    fi
    grep -q '<testsuite name="demo" tests="4" failures="0" errors="0"' farm/junit.xml ||
        fail "the merged report does not count 4 passing cases: $(cat farm/junit.xml)"
    # The same test cases, in the same order, as the single run's report.
    cases() { grep -o '<testcase classname="[^"]*" name="[^"]*"' "$1"; }
    [ "$(cases single/junit.xml)" = "$(cases farm/junit.xml)" ] ||
        fail "the merged report lists other cases than a single run: $(cases farm/junit.xml)"
    for png in single/*.png; do
        case "$png" in *.diff.png) continue ;; esac
        cmp -s "$png" "farm/${png#single/}" || fail "farm/${png#single/} differs from $png"
    done
    echo "PASS: the demo suite in 2 tasks merges into one report of 4 passing cases ($(($(date +%s) - started)) s)"
else
    echo "FarmTest.sh: unknown mode $mode" >&2
    exit 2
fi
