add_library(csi_formats STATIC array.cpp artifact.cpp checkpoint_header.cpp contents.cpp schema.cpp skill_labels.cpp zip.cpp)
target_link_libraries(csi_formats PUBLIC csi_core PRIVATE ZLIB::ZLIB)
