sedrans_add_boost_test(test_scene SOURCES test_scene.cpp test_output.cpp test_table.cpp test_physical.cpp LIBS sedrans_scene
  SUITES scene_validation core_output named_table physical_units LABELS unit)
add_test(NAME cli.end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.end_to_end PROPERTIES LABELS "unit;cli")
# The scene-file reference in validation/scenes/REFERENCE.md is `sedrans keys`
# verbatim; regenerate it with: ./build/sedrans keys > validation/scenes/REFERENCE.md
add_test(NAME cli.keys_reference_is_current
         COMMAND sh -c "$<TARGET_FILE:sedrans> keys | diff -u ${CMAKE_SOURCE_DIR}/validation/scenes/REFERENCE.md - >&2")
set_tests_properties(cli.keys_reference_is_current PROPERTIES LABELS "unit;cli")
# Checkpoint container and resume: format checks and a few-second
# stop/resume/blow-up round trip of a 200-grain water run.
sedrans_add_boost_test(test_checkpoint SOURCES test_checkpoint.cpp LIBS sedrans_scene
  SUITES checkpoint_format checkpoint_resume LABELS unit)
# sedrans plot DIR (app/plot.cpp): gnuplot figures of a run; skipped without gnuplot
add_test(NAME cli.plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.plot PROPERTIES LABELS "unit;cli" SKIP_RETURN_CODE 77)
# Scenes in SI ([physical], docs/units.md): `check` and a short `run` (stopped
# and resumed) echo the conversion; summary.json gives the results in SI.
add_test(NAME cli.physical_units COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/units_cli_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.physical_units PROPERTIES LABELS "unit;cli")
# sedrans sweep + collect (docs/sweeps.md): job files run with GNU parallel and
# under a stand-in sbatch (tests/slurm_standin), tiny scenes (~5 s in all).
add_test(NAME cli.sweep_parallel_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.sweep_parallel_slurm PROPERTIES LABELS "unit;cli")
# Runs that never lie (issue 30) and messages that name real keys (issue 32,
# item 5): threaded resume, output folders, check against run, memory,
# names and values. About a minute (the threaded resume runs 16 small runs).
# inflow_scene: a transport scene with [inflow] (q(x), its keys, no resume).
sedrans_add_boost_test(test_runs SOURCES test_runs.cpp test_inflow_scene.cpp LIBS sedrans_scene
  SUITES threaded_resume output_folders check_matches_run memory names_and_values message_keys inflow_scene LABELS unit)
# The same through the executable (cli_runs_test.sh): help and usage errors,
# names, folders and their lock, signals, stale temporaries, memory (quick,
# ~20 s); kill -9 and SIGTERM pairs during runs at 2 and 4 threads, resumed
# and compared bit for bit (slow, about a minute: ctest -L slow -R cli.runs).
add_test(NAME cli.runs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_runs_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR} quick)
set_tests_properties(cli.runs PROPERTIES LABELS "unit;cli")
add_test(NAME cli.runs_fault_injection COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_runs_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR} slow)
set_tests_properties(cli.runs_fault_injection PROPERTIES LABELS "slow;cli" TIMEOUT 300)
