# Result images (bar chart, heat map) and the atomic PNG writer, over OpenCV.
add_library(csi_charts STATIC charts.cpp)
target_link_libraries(csi_charts PUBLIC csi_core opencv_core PRIVATE opencv_imgproc opencv_imgcodecs)
