find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(boundlod_tests)
target_include_directories(boundlod_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(boundlod_tests PRIVATE boundlod boundlod_options fmt::fmt TBB::tbb GTest::gtest GTest::gtest_main)
# Real models are found through BOUNDLOD_MODELS at run time; this is the default when it is unset.
target_compile_definitions(boundlod_tests PRIVATE
  BOUNDLOD_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/../shared/models"
  BOUNDLOD_CLI_PATH="$<TARGET_FILE:boundlod_cli>")
add_dependencies(boundlod_tests boundlod_cli)

# Each folder lists its own test sources.
add_subdirectory(support)
add_subdirectory(geom)
add_subdirectory(mesh)
add_subdirectory(io)
add_subdirectory(mapping)
add_subdirectory(simplify)
add_subdirectory(measure)
add_subdirectory(certify)
add_subdirectory(lod)
add_subdirectory(harden)
add_subdirectory(chunk)
add_subdirectory(web)

gtest_discover_tests(boundlod_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# find_package(boundlod) from a project outside this one, checked against the CLI (release builds:
# a sanitized library would need the consumer built with the sanitizers too).
if(NOT BOUNDLOD_SANITIZE)
add_test(NAME Package.FindPackageReproducesTheCliBound
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCLI=$<TARGET_FILE:boundlod_cli> -DCI=$ENV{CI}
                 "-DMODELS=$<IF:$<BOOL:$ENV{BOUNDLOD_MODELS}>,$ENV{BOUNDLOD_MODELS},${PROJECT_SOURCE_DIR}/../shared/models>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
set_tests_properties(Package.FindPackageReproducesTheCliBound PROPERTIES TIMEOUT 600)
endif()
