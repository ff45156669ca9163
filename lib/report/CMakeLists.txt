# csi-report: a task's metrics of every method as Markdown + JSON (no Bullet, no libtorch).
add_library(csi_report STATIC report.cpp)
target_link_libraries(csi_report PUBLIC csi_core PRIVATE csi_formats)
