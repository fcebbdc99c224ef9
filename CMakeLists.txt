cmake_minimum_required(VERSION 3.25)
project(boundlod VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BOUNDLOD_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(BOUNDLOD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BOUNDLOD_BUILD_BENCH "Build the benchmarks" ON)
option(BOUNDLOD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BOUNDLOD_BUILD_PYTHON "Build the Python module (python/) when pybind11 and numpy are found" ON)

find_package(fmt REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(meshoptimizer REQUIRED)
include(GNUInstallDirs)

# Compile options shared by every target of the project. -ffp-contract=off keeps results identical
# across compilers and flags (no fused multiply-add), which the determinism tests and the proven
# floating-point error bounds of the predicates (src/geom/predicates.h) rely on.
add_library(boundlod_options INTERFACE)
target_compile_options(boundlod_options INTERFACE -Wall -Wextra -Wshadow -ffp-contract=off)
if(BOUNDLOD_WERROR)
  target_compile_options(boundlod_options INTERFACE -Werror)
endif()
if(BOUNDLOD_SANITIZE)
  target_compile_options(boundlod_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(boundlod_options INTERFACE -fsanitize=address,undefined)
endif()

# The library. Its warning and sanitizer flags are the project's own (PRIVATE, build tree only):
# a program that links the installed boundlod::boundlod gets only the include path and the
# libraries it needs. In-tree targets link boundlod_options themselves.
add_library(boundlod STATIC)
add_library(boundlod::boundlod ALIAS boundlod)
target_include_directories(boundlod PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                    PRIVATE src)
target_link_libraries(boundlod PRIVATE $<BUILD_INTERFACE:boundlod_options>
                      fmt::fmt TBB::tbb tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF
                      nlohmann_json::nlohmann_json meshoptimizer::meshoptimizer)
# The Python module links the static library into a shared object. -fno-semantic-interposition
# keeps PIC code as fast as the default PIE (nothing interposes the library's functions).
if(BOUNDLOD_BUILD_PYTHON)
  set_target_properties(boundlod PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(boundlod PRIVATE -fno-semantic-interposition)
endif()
# tinygltf's implementation needs stb_image from Debian's libstb-dev.
target_include_directories(boundlod SYSTEM PRIVATE /usr/include/stb)

# Each module lists its own sources explicitly (no globbing) in its CMakeLists.txt.
add_subdirectory(src/geom)
add_subdirectory(src/mesh)
add_subdirectory(src/io)
add_subdirectory(src/mapping)
add_subdirectory(src/simplify)
add_subdirectory(src/measure)
add_subdirectory(src/certify)
add_subdirectory(src/lod)
add_subdirectory(src/chunk)

add_executable(boundlod_cli)
set_target_properties(boundlod_cli PROPERTIES OUTPUT_NAME boundlod)
target_include_directories(boundlod_cli PRIVATE src)
target_link_libraries(boundlod_cli PRIVATE boundlod boundlod_options fmt::fmt CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json)
add_subdirectory(src/cli)

# `find_package(boundlod)` for other CMake projects: the library, its public headers, the CLI.
include(CMakePackageConfigHelpers)
install(TARGETS boundlod EXPORT boundlodTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS boundlod_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/boundlod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT boundlodTargets NAMESPACE boundlod:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/boundlod)
configure_package_config_file(cmake/boundlodConfig.cmake.in ${PROJECT_BINARY_DIR}/boundlodConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/boundlod)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/boundlodConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/boundlodConfig.cmake ${PROJECT_BINARY_DIR}/boundlodConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/boundlod)

if(BOUNDLOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools)
if(BOUNDLOD_BUILD_PYTHON)
  add_subdirectory(python)  # skips itself, saying so, without pybind11 or numpy
endif()
if(BOUNDLOD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
