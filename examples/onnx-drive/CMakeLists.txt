# onnx-drive: the Bullet robot driven by an exported policy.onnx and its policy.yaml alone.
find_package(OpenCV REQUIRED COMPONENTS core dnn)
add_executable(onnx-drive main.cpp)
target_link_libraries(onnx-drive PRIVATE csi_core csi_deployed_world csi_robot csi_sim ${OpenCV_LIBS})
target_include_directories(onnx-drive PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(onnx-drive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
