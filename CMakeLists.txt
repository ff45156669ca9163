cmake_minimum_required(VERSION 3.18)
project(csi VERSION 0.1.0 LANGUAGES CXX)

# Release by default: users run training and retargeting from this build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(CSI_NATIVE "Compile with -march=native (binaries only run on this CPU kind)" OFF)
option(CSI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CSI_BUILD_BENCH "Build the bench/ programs" ON)
option(CSI_MPI "Data-parallel csi-train over MPI when OpenMPI is installed" ON)
option(CSI_FUZZ "Build tests/fuzz as libFuzzer targets with ASan and UBSan (clang; make fuzz)" OFF)
option(CSI_SANITIZE "Build everything with ASan and UBSan (make test-sanitize)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(CSI_NATIVE)
  add_compile_options(-march=native)
endif()
# Sanitized builds instrument every library, so a finding in a reader is caught where it is.
if(CSI_FUZZ OR CSI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CSI_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The git commit goes into every artifact's producer record.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE CSI_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CSI_GIT_COMMIT)
  set(CSI_GIT_COMMIT "unknown")
endif()

find_package(PkgConfig REQUIRED)
if(CSI_MPI)
  find_package(MPI COMPONENTS CXX)  # optional: csi-train is one rank without it
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(assimp REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# Imported targets are directory-scoped: find them here so every directory (tests too) sees them.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Torch REQUIRED)

add_subdirectory(lib)
add_subdirectory(tools)
add_subdirectory(examples)

if(CSI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(CSI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
