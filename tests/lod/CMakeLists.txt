target_sources(boundlod_tests PRIVATE chain_test.cpp blpm_test.cpp gltf_test.cpp cli_test.cpp cli_output_test.cpp
                                      scene_units_test.cpp scene_chain_test.cpp scene_vanish_test.cpp)
# Reading the GLB back (tinygltf's implementation is in Debian's shared library).
target_link_libraries(boundlod_tests PRIVATE TinyGLTF::TinyGLTF)
target_include_directories(boundlod_tests SYSTEM PRIVATE /usr/include/stb)
# The glTF validator: node runs validate_gltf.mjs with the npm packages of web/ (scripts/setup).
target_compile_definitions(boundlod_tests PRIVATE
  BOUNDLOD_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  BOUNDLOD_VALIDATE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs")

# docs/lod.md's tables are remade by scripts/lod_figures from the CLI: a stale table fails here,
# with the diff and the command that remakes them (the torus only: ~3 s; docs/lod.md "Measured").
if(NOT BOUNDLOD_SANITIZE)
  find_program(BOUNDLOD_PYTHON3 python3 REQUIRED)
  add_test(NAME Docs.LodFigures
           COMMAND ${BOUNDLOD_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/lod_figures --check --only torus
                   --cli $<TARGET_FILE:boundlod_cli>)
  set_tests_properties(Docs.LodFigures PROPERTIES TIMEOUT 120)
  # The check can fail: a line slipped into the torus table is reported, with the command.
  add_test(NAME Docs.LodFiguresCheckFailsOnAStaleTable
           COMMAND sh -c "sed 's/^<!-- lod_figures torus -->$/&\\nstale line/' \"$0\" > \"$1\" && ! \"$2\" \"$3\" --check --only torus --doc \"$1\" --cli \"$4\" > \"$1.out\" && grep -q '^-stale line' \"$1.out\" && grep -q 'is stale: remake every table with  scripts/lod_figures --cli' \"$1.out\""
                   ${PROJECT_SOURCE_DIR}/docs/lod.md ${CMAKE_CURRENT_BINARY_DIR}/stale_lod.md ${BOUNDLOD_PYTHON3}
                   ${PROJECT_SOURCE_DIR}/scripts/lod_figures $<TARGET_FILE:boundlod_cli>)
  set_tests_properties(Docs.LodFiguresCheckFailsOnAStaleTable PROPERTIES TIMEOUT 120)
endif()
# std::regex's own code trips GCC 12's -Wmaybe-uninitialized at -O1 with the sanitizers (inside
# libstdc++'s regex_automaton.h, a known false positive): not this file's, so not an error here.
set_source_files_properties(cli_output_test.cpp TARGET_DIRECTORY boundlod_tests PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
