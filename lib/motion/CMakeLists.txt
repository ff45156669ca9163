find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(csi_motion STATIC interop.cpp map_choice.cpp map_inference.cpp quadruped_ik.cpp quality_gates.cpp robot_motion.cpp skeleton_map.cpp retarget_clip.cpp source_frame.cpp spacetime_ik.cpp targets.cpp)
target_include_directories(csi_motion PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_compile_definitions(csi_motion PRIVATE CSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(csi_motion
  PUBLIC csi_core csi_formats csi_mocap csi_robot
  PRIVATE yaml-cpp ${CHOLMOD_LIBRARY})
