add_library(csi_skills STATIC cmu_index.cpp label.cpp manifest.cpp)
target_link_libraries(csi_skills PUBLIC csi_core csi_formats PRIVATE csi_motion csi_mocap csi_robot yaml-cpp)
