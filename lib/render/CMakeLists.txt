add_library(csi_render STATIC camera.cpp inputs.cpp rasterizer.cpp render.cpp robot_mesh.cpp scene.cpp)
target_include_directories(csi_render PUBLIC ${OpenCV_INCLUDE_DIRS})
# No libtorch here: csi-render must stay light (STYLE layering).
target_link_libraries(csi_render PUBLIC csi_core csi_robot ${OpenCV_LIBS} PRIVATE csi_charts csi_formats csi_mocap csi_motion)
