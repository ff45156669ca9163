add_library(csi_robot STATIC kinematics.cpp mesh_loader.cpp robot_config.cpp robot_model.cpp urdf_loader.cpp urdf_values.cpp)
target_link_libraries(csi_robot
  PUBLIC csi_core csi_math Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM assimp::assimp yaml-cpp tinyxml)
# The shipped robots' home when a tool runs outside the repository (ShippedRobotPath).
target_compile_definitions(csi_robot PRIVATE CSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
