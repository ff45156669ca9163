# csi-export: trained controllers as deployable ONNX / TorchScript files with a deploy config.
find_package(ONNX REQUIRED)
# Reading any ONNX file's interface needs onnx.proto only (csi-inspect links this, not libtorch).
add_library(csi_onnx_summary STATIC onnx_summary.cpp)
target_link_libraries(csi_onnx_summary PUBLIC csi_core onnx_proto)
add_library(csi_deploy STATIC exported_policy.cpp onnx_writer.cpp torchscript_writer.cpp deploy_config.cpp export.cpp)
target_link_libraries(csi_deploy PUBLIC csi_core csi_policy csi_robot onnx_proto csi_onnx_summary PRIVATE csi_features csi_formats yaml-cpp)
# A deploy config read as a deployer runs it (csi-sim2sim and examples/onnx-drive).
add_library(csi_deployed_world STATIC deployed_world.cpp)
target_link_libraries(csi_deployed_world PUBLIC csi_core csi_env csi_robot PRIVATE csi_features yaml-cpp)
# csi-sim2sim: an exported policy driven through OpenCV's DNN module in a second simulator.
find_package(OpenCV REQUIRED COMPONENTS core dnn)
add_library(csi_sim2sim STATIC sim2sim.cpp)
target_include_directories(csi_sim2sim PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(csi_sim2sim PUBLIC csi_core csi_policy csi_formats PRIVATE csi_deployed_world csi_features csi_robot ${OpenCV_LIBS})
