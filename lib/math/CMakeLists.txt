add_library(csi_math INTERFACE)
target_include_directories(csi_math INTERFACE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(csi_math INTERFACE Eigen3::Eigen)
