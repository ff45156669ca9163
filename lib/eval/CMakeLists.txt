# csi-match and csi-apd: no Bullet, no libtorch (the features come from lib/rl/env's feature library).
add_library(csi_eval STATIC evaluate.cpp matching.cpp)
target_link_libraries(csi_eval PUBLIC csi_core csi_formats PRIVATE csi_rl_features csi_robot opencv_core opencv_imgproc opencv_imgcodecs)
