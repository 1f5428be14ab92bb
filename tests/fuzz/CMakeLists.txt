# Corpus replay (every build) and the libFuzzer targets (clang, SEDRANS_FUZZ=ON):
# fuzz_scene (scene parser) and fuzz_checkpoint (checkpoint reader).
add_executable(fuzz_scene_replay fuzz_scene.cpp)
target_compile_definitions(fuzz_scene_replay PRIVATE FUZZ_REPLAY_MAIN)
target_link_libraries(fuzz_scene_replay PRIVATE sedrans_scene)
add_test(NAME fuzz.scene_corpus_replay COMMAND fuzz_scene_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus_scene)
set_tests_properties(fuzz.scene_corpus_replay PROPERTIES LABELS "unit;fuzz")

set(FUZZ_CHECKPOINT_SCENE "${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_scene.toml")
add_executable(fuzz_checkpoint_replay fuzz_checkpoint.cpp)
target_compile_definitions(fuzz_checkpoint_replay PRIVATE FUZZ_REPLAY_MAIN FUZZ_CHECKPOINT_SCENE="${FUZZ_CHECKPOINT_SCENE}")
target_link_libraries(fuzz_checkpoint_replay PRIVATE sedrans_scene)
# the replay needs at least 3 valid checkpoints of checkpoint_scene.toml in the corpus
add_test(NAME fuzz.checkpoint_corpus_replay COMMAND fuzz_checkpoint_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus_checkpoint)
set_tests_properties(fuzz.checkpoint_corpus_replay PROPERTIES LABELS "unit;fuzz")

if(SEDRANS_FUZZ)
  add_executable(fuzz_scene fuzz_scene.cpp)
  target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_scene PRIVATE sedrans_scene)
  add_executable(fuzz_checkpoint fuzz_checkpoint.cpp)
  target_compile_definitions(fuzz_checkpoint PRIVATE FUZZ_CHECKPOINT_SCENE="${FUZZ_CHECKPOINT_SCENE}")
  target_compile_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_checkpoint PRIVATE sedrans_scene)
endif()
