# csi-report: a task's metrics of every method as Markdown + JSON; csi-curves: a run's learning
# curves as PNG (no Bullet, no libtorch).
add_library(csi_report STATIC claims.cpp report.cpp curves.cpp)
target_link_libraries(csi_report PUBLIC csi_core PRIVATE csi_charts csi_formats opencv_core opencv_imgproc)
