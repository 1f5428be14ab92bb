# Validation drivers: one executable per claim or figure (STYLE.md, "A
# validation driver"). `make validate` runs every validate_* found here.
add_library(sedrans_validation STATIC driver.cpp reference_curves.cpp peer_profiles.cpp)
target_include_directories(sedrans_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sedrans_validation PUBLIC sedrans_core sedrans_fluid)
# --list-runs (make validate-jobs) writes command lines that call this build's `sedrans`.
target_compile_definitions(sedrans_validation PRIVATE SEDRANS_BINARY="$<TARGET_FILE:sedrans>")
add_dependencies(sedrans_validation sedrans)

# `make validate` builds this target only (the drivers and the `sedrans`
# executable two of them run), not the tests and benches.
add_custom_target(validation_drivers)
add_dependencies(validation_drivers sedrans)

function(sedrans_add_driver name)
  add_executable(validate_${name} validate_${name}.cpp)
  add_dependencies(validation_drivers validate_${name})
  target_link_libraries(validate_${name} PRIVATE sedrans_validation ${ARGN})
  target_compile_definitions(validate_${name} PRIVATE SEDRANS_DATA_DIR="${SEDRANS_DATA_DIR}")
  set_target_properties(validate_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/validation)
endfunction()

sedrans_add_driver(figUwall sedrans_fluid)
sedrans_add_driver(fig_z0 sedrans_fluid)
sedrans_add_driver(work_precision sedrans_fluid sedrans_scene)

# Blessed curves of a reduced transport run (needs the scene layer).
# transport_sweep.cpp: the helpers of the transport drivers (transport_sweep.hpp).
add_library(sedrans_validation_transport STATIC transport_reference.cpp transport_sweep.cpp)
target_link_libraries(sedrans_validation_transport PUBLIC sedrans_validation sedrans_scene)
target_compile_definitions(sedrans_validation_transport PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bless_reference_curves bless_reference_curves.cpp)
target_link_libraries(bless_reference_curves PRIVATE sedrans_validation sedrans_validation_transport sedrans_fluid)
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short HEAD OUTPUT_VARIABLE SEDRANS_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SEDRANS_COMMIT)
  set(SEDRANS_COMMIT "unknown")
endif()
target_compile_definitions(bless_reference_curves PRIVATE SEDRANS_COMMIT="${SEDRANS_COMMIT}")
set_target_properties(bless_reference_curves PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/validation)
sedrans_add_driver(bedload_flume sedrans_models)
sedrans_add_driver(collisions sedrans_dem sedrans_scene)
target_compile_definitions(validate_collisions PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
sedrans_add_driver(saturation sedrans_validation_transport sedrans_scene sedrans_coupling)
# part (b) runs the [inflow] scenes through the `sedrans` executable (cli_run.hpp)
target_compile_definitions(validate_saturation PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SEDRANS_BINARY="$<TARGET_FILE:sedrans>")
add_dependencies(validate_saturation sedrans)
sedrans_add_driver(density_sweep sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_density_sweep PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
sedrans_add_driver(transport_water sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_transport_water PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
sedrans_add_driver(transport_air sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_transport_air PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Drivers that run the `sedrans` executable itself (exit status, messages, files).
sedrans_add_driver(extremes sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_extremes PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SEDRANS_BINARY="$<TARGET_FILE:sedrans>")
add_dependencies(validate_extremes sedrans)
sedrans_add_driver(work_precision_transport sedrans_validation_transport sedrans_scene sedrans_models)
target_compile_definitions(validate_work_precision_transport PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SEDRANS_BINARY="$<TARGET_FILE:sedrans>")
add_dependencies(validate_work_precision_transport sedrans)
# Open-channel bed load on a slope (issue 35): clear water, Frey 2014, the Yade peer scene.
sedrans_add_driver(channel sedrans_validation_transport sedrans_scene sedrans_models)
target_compile_definitions(validate_channel PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SEDRANS_BINARY="$<TARGET_FILE:sedrans>")
add_dependencies(validate_channel sedrans)
# What the paper's own equations give for its own numbers (no simulation).
sedrans_add_driver(paper_open sedrans_models)

# make validate-jobs: the drivers' listed runs as GNU parallel and Slurm job files.
add_executable(job_files job_files.cpp)
target_link_libraries(job_files PRIVATE sedrans_scene)
set_target_properties(job_files PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/validation)
add_dependencies(validation_drivers job_files)
# What the paper leaves unsaid, and how much it matters (ensembles of small runs).
sedrans_add_driver(sensitivity sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_sensitivity PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Saltation over a non-erodible bed fed by a finite stock, beside the erodible bed (issue 34).
sedrans_add_driver(nonerodible sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_nonerodible PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Runs that stop at the error asked for, and sweeps by continuation, against fixed runs from rest.
sedrans_add_driver(adaptive sedrans_validation_transport sedrans_scene)
target_compile_definitions(validate_adaptive PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The drivers without a simulation run in a second: run them as tests, so a
# table or figure they cannot write fails make test, not the report.
add_test(NAME validate.paper_open COMMAND validate_paper_open --out ${CMAKE_BINARY_DIR}/test_validate_paper_open)
set_tests_properties(validate.paper_open PROPERTIES LABELS unit)
# The fluid's turbulent fluctuations ([fluctuations]): q_sat and Theta_d with and without, suspension against Rouse.
sedrans_add_driver(fluctuations sedrans_validation_transport sedrans_scene sedrans_models)
target_compile_definitions(validate_fluctuations PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# sedrans against published experiments: reads what transport_water and
# transport_air wrote in the same report folder (report.mk runs it after them).
sedrans_add_driver(experiments sedrans_models)
# Run alone, without the transport drivers' folders beside it, it names the
# missing inputs and exits 2 (the report's "crashed": make validate RESUME=1
# runs it again).
set(_exp_dir ${CMAKE_BINARY_DIR}/test_validate_experiments)
add_test(NAME validate.experiments_without_inputs
         COMMAND sh -c "rm -rf '${_exp_dir}' && mkdir -p '${_exp_dir}' && '$<TARGET_FILE:validate_experiments>' --out '${_exp_dir}/experiments' 2> '${_exp_dir}/err'; rc=$?; cat '${_exp_dir}/err'; [ $rc = 2 ] && grep -q 'transport_water/sweep.dat' '${_exp_dir}/err' && grep -q skipped '${_exp_dir}/err'")
set_tests_properties(validate.experiments_without_inputs PROPERTIES LABELS unit)
