# The sharded sweep on real schedulers (issue 18). Each test runs a small deterministic sweep
# (tests/cluster/common.sh) in shards and checks that `multigoal merge` gives the same runs as
# the sweep run in one process:
#   cluster_slurm     a private one-node SLURM on loopback (slurm-wlm and its own munged) runs
#                     scripts/sweep.sbatch as a job array with the dependent merge job, a
#                     cancelled and resubmitted shard, and the script's bad-input errors;
#                     needs root, about 1 minute on 2 cores
#   cluster_parallel  GNU parallel runs 3 shards; about 20 s on 2 cores
# Both print their shards' run times. They are skipped (exit 77) where the packages are missing
# (scripts/setup-deps installs them) or, for SLURM, without root. `ctest -L cluster` runs just
# these, `ctest -LE cluster` everything else. MULTIGOAL_CLUSTER_SLOTS=1 keeps them to one shard
# at a time (default: one per core).
add_test(NAME cluster_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:multigoal>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME cluster_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_test.sh $<TARGET_FILE:multigoal>)
# RUN_SERIAL: they time their shards, use every core, and the SLURM one runs daemons. Each
# script stops itself (and its daemons) before its TIMEOUT: SLURM at 240 s, parallel at 90 s.
set_tests_properties(cluster_slurm cluster_parallel PROPERTIES
                     LABELS cluster
                     RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77
                     ENVIRONMENT "MULTIGOAL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
set_tests_properties(cluster_slurm PROPERTIES TIMEOUT 300)
set_tests_properties(cluster_parallel PROPERTIES TIMEOUT 120)
# cluster_sbatch_env: scripts/sweep.sbatch refuses hostile or malformed numbers from the
# environment (SLURM_ARRAY_TASK_*, SHARDS, JOBS) before bash arithmetic can evaluate them, one
# line and exit 2, nothing run or written. Needs neither SLURM nor the build; under a second.
add_test(NAME cluster_sbatch_env
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbatch_env_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_sbatch_env PROPERTIES LABELS cluster TIMEOUT 60)
