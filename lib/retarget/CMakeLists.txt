find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(csi_retarget STATIC interop.cpp quadruped_ik.cpp retarget.cpp robot_motion.cpp skeleton_map.cpp spacetime_ik.cpp
  targets.cpp)
target_include_directories(csi_retarget PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(csi_retarget
  PUBLIC csi_core csi_formats csi_mocap csi_robot
  PRIVATE yaml-cpp ${CHOLMOD_LIBRARY})
