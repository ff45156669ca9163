add_library(csi_inspect STATIC inspect.cpp)
target_link_libraries(csi_inspect PUBLIC csi_core PRIVATE csi_formats csi_robot csi_mocap csi_motion csi_onnx_summary)
