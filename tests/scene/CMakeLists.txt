sedrans_add_boost_test(test_scene SOURCES test_scene.cpp LIBS sedrans_scene SUITES scene_validation LABELS unit)
