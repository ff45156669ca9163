add_library(csi_retarget STATIC retarget.cpp)
target_link_libraries(csi_retarget PUBLIC csi_core csi_motion PRIVATE csi_formats csi_mocap csi_robot)
