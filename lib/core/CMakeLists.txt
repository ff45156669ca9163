configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)
add_library(csi_core STATIC
  allocator.cpp atomic_file.cpp cpu_load.cpp csv_table.cpp hash.cpp interrupt.cpp json.cpp log.cpp memory.cpp nesting.cpp options.cpp progress.cpp random_state.cpp run_tool.cpp thread_pool.cpp yaml_util.cpp)
target_include_directories(csi_core PUBLIC ${PROJECT_SOURCE_DIR}/lib ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(csi_core
  PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE OpenSSL::Crypto)
find_package(Threads REQUIRED)
target_link_libraries(csi_core PUBLIC Threads::Threads)
