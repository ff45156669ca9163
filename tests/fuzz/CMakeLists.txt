# The parsers' fuzz targets (README.md here). With CSI_FUZZ (clang; `make fuzz`) each becomes
# a libFuzzer binary fuzz_TARGET, sanitized like the libraries it calls; otherwise each is
# built with replay_main.cpp into fuzz_replay_TARGET, and the test fuzz/TARGET replays the
# kept corpus (corpus/TARGET: inputs that once crashed, hung or ballooned a reader, and seeds).
set(fuzz_targets
  artifact:csi_formats npy:csi_formats zip:csi_formats
  bvh:csi_mocap fbx:csi_mocap keypoints:csi_mocap asf_amc:csi_mocap
  urdf:csi_robot robot_yaml:csi_robot
  map_yaml:csi_motion frames_json:csi_motion
  manifest:csi_skills
  checkpoint_header:csi_formats config_yaml:csi_core command_script:csi_command
  tokenizer:csi_language wordnet:csi_language deploy_config:csi_deployed_world)
foreach(entry IN LISTS fuzz_targets)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 target)
  list(GET parts 1 library)
  if(CSI_FUZZ)
    add_executable(fuzz_${target} ${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE ${library})
  else()
    add_executable(fuzz_replay_${target} ${target}.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${target} PRIVATE ${library})
    add_test(NAME fuzz/${target} COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endif()
endforeach()
