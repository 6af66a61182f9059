# The batch layer (scripts/sweep, scripts/batch/) under Debian's /usr/bin/python3; each test gets
# the jointsim executable. Kept small: the runs are 2-3 simulated seconds.
function(jointsim_batch_test name script timeout)
  add_test(NAME batch_${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:jointsim>)
  set_tests_properties(batch_${name} PROPERTIES LABELS batch TIMEOUT ${timeout} ${ARGN})
endfunction()

jointsim_batch_test(units units_test.py 120)
jointsim_batch_test(bad_sweeps bad_sweeps_test.py 300)
jointsim_batch_test(realism_study realism_study_test.py 120)
# These run simulations two at a time; RESOURCE_LOCK keeps them from running together.
jointsim_batch_test(ci_suite suite_test.py 900 RESOURCE_LOCK batch_runs)
jointsim_batch_test(resume resume_test.py 600 RESOURCE_LOCK batch_runs)
# A real single-node Slurm (scripts/slurm-local up/down, as root): fails when it cannot start.
jointsim_batch_test(slurm_matches_local slurm_test.py 900 RESOURCE_LOCK batch_runs RUN_SERIAL TRUE)
