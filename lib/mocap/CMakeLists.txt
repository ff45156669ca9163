add_library(csi_mocap STATIC asf_amc.cpp assimp_import.cpp bvh_check.cpp clip.cpp fbx_bounds.cpp joint_names.cpp keypoint_text.cpp mocap_io.cpp)
target_link_libraries(csi_mocap PUBLIC csi_core csi_math Eigen3::Eigen PRIVATE assimp::assimp)
