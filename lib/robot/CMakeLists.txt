add_library(csi_robot STATIC kinematics.cpp mesh_loader.cpp robot_config.cpp robot_model.cpp urdf_loader.cpp)
target_link_libraries(csi_robot
  PUBLIC csi_core csi_math Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM assimp::assimp yaml-cpp tinyxml)
