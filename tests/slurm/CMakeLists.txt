# penumbra-slurm against a real Slurm: a one-node cluster on 127.0.0.1 (Debian's munge,
# slurmctld and slurmd, which scripts/setup.sh installs) started in the build tree as a CTest
# fixture and stopped afterwards, also when a test fails. A cluster that does not start fails
# the fixture test with the daemons' logs, and the farm tests with it; nothing is skipped.
# Labelled no-asan: they exercise Slurm and the script; the C++ they reach (--check-frames,
# --skip-existing, --merge-junit, the atomic image writes) is tested under ASan elsewhere.
set(cluster "${CMAKE_CURRENT_BINARY_DIR}/cluster")
set(cluster_script "${CMAKE_CURRENT_SOURCE_DIR}/local-cluster.sh")
set(farm_test "${CMAKE_CURRENT_SOURCE_DIR}/FarmTest.sh")
set(bin "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

add_test(NAME "slurm: start a one-node cluster" COMMAND bash ${cluster_script} start ${cluster})
add_test(NAME "slurm: stop the cluster" COMMAND bash ${cluster_script} stop ${cluster})
add_test(NAME "slurm: 48 frames in 8 array tasks, one killed mid-frame, equal one process"
    COMMAND bash ${farm_test} render ${cluster} ${bin} ${PENUMBRA_ASSET_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/render)
add_test(NAME "slurm: a suite in 2 array tasks merges into one JUnit report"
    COMMAND bash ${farm_test} suite ${cluster} ${bin} ${PENUMBRA_ASSET_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/suite)
set_tests_properties("slurm: start a one-node cluster" PROPERTIES
    FIXTURES_SETUP slurm_cluster LABELS "slurm;no-asan" TIMEOUT 60)
set_tests_properties("slurm: stop the cluster" PROPERTIES
    FIXTURES_CLEANUP slurm_cluster LABELS "slurm;no-asan" TIMEOUT 60)
# Serial: the tasks share the machine's cores with nothing else, so the run stays short.
set_tests_properties("slurm: 48 frames in 8 array tasks, one killed mid-frame, equal one process"
    "slurm: a suite in 2 array tasks merges into one JUnit report" PROPERTIES
    FIXTURES_REQUIRED slurm_cluster LABELS "slurm;no-asan" RUN_SERIAL TRUE TIMEOUT 240)
