# csi-match and csi-apd: no Bullet, no libtorch (the features come from lib/features).
add_library(csi_eval STATIC evaluate.cpp locomotion_check.cpp matching.cpp skill_motion.cpp)
# Eigen hands its matrix products to the system BLAS (OpenBLAS, installed by install-deps.sh).
find_library(BLAS_LIBRARY blas REQUIRED)
target_compile_definitions(csi_eval PRIVATE EIGEN_USE_BLAS)
target_link_libraries(csi_eval PUBLIC csi_core csi_formats Eigen3::Eigen PRIVATE ${BLAS_LIBRARY} csi_features csi_robot csi_charts)
