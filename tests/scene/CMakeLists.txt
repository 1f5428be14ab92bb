sedrans_add_boost_test(test_scene SOURCES test_scene.cpp LIBS sedrans_scene SUITES scene_validation LABELS unit)
add_test(NAME cli.end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:sedrans> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.end_to_end PROPERTIES LABELS "unit;cli")
