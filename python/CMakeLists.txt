# python/: the `boundlod` package, a pybind11 extension (_boundlod) and its Python sources, laid
# out in the build tree as an importable package: build/<preset>/python/boundlod/. Built for
# Debian's interpreter, which Blender 3.4 embeds too; `cmake --install BUILD --component python`
# copies the package into that interpreter's site-packages (docs/python.md says why CMake and not
# pip).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # pyenv or a venv first on PATH would otherwise be chosen, without Debian's numpy.
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built for")
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG)  # after Python3: pybind11 then uses that interpreter
endif()
if(BOUNDLOD_SANITIZE)
  # An instrumented extension needs the sanitizer runtime preloaded into an uninstrumented
  # interpreter; the release build tests the module.
  message(STATUS "boundlod: Python module not built under sanitizers")
  return()
endif()
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  set(missing "boundlod: Python module not built: it needs python3-dev, python3-numpy and pybind11-dev (scripts/setup)")
  message(STATUS "${missing}")
  if(BOUNDLOD_BUILD_TESTS)  # a missing package is a failure, never a skip (as for tests/web)
    add_test(NAME Python.ModuleIsBuilt COMMAND sh -c "echo '${missing}'; exit 1")
  endif()
  return()
endif()
message(STATUS "boundlod: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/boundlod)
pybind11_add_module(boundlod_python MODULE NO_EXTRAS  # no LTO: the library it links is not LTO-built
  src/module.cpp
  src/arrays.cpp
  src/interrupt.cpp
  src/functions.cpp
  src/library_glue.cpp
  src/chunked.cpp
)
set_target_properties(boundlod_python PROPERTIES OUTPUT_NAME _boundlod LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(boundlod_python PRIVATE ${PROJECT_SOURCE_DIR}/src src)
target_link_libraries(boundlod_python PRIVATE boundlod TBB::tbb)

# The Python sources next to the extension, so the build tree is the package (PYTHONPATH=build/
# <preset>/python). Copied at build time: an edit shows up after the next build.
set(python_sources boundlod/__init__.py boundlod/distributed.py boundlod/_boundlod.pyi boundlod/py.typed)
set(copied)
foreach(f ${python_sources})
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND copied ${CMAKE_CURRENT_BINARY_DIR}/${f})
endforeach()
add_custom_target(boundlod_python_sources ALL DEPENDS ${copied})
add_dependencies(boundlod_python boundlod_python_sources)

# Python3_SITEARCH: Debian's /usr/local/lib/python3.X/dist-packages, searched by /usr/bin/python3
# and by Blender, never touched by apt.
install(TARGETS boundlod_python LIBRARY DESTINATION ${Python3_SITEARCH}/boundlod COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${python_sources} DESTINATION ${Python3_SITEARCH}/boundlod COMPONENT python EXCLUDE_FROM_ALL)

# The Python tests (tests/python, pytest from python3-pytest) and the Blender add-on's headless
# test, run by ctest with the rest of the suite. One ctest test per file, so that -j runs them side
# by side; a missing package or Blender is a failure, never a skip.
if(BOUNDLOD_BUILD_TESTS)
  set(python_test_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
                      BOUNDLOD_CLI=$<TARGET_FILE:boundlod_cli>)
  foreach(t test_arrays test_guarantee test_cli_equality test_interop test_interrupt test_stubs test_distributed)
    add_test(NAME Python.${t}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python/${t}.py)
    set_tests_properties(Python.${t} PROPERTIES TIMEOUT 900 ENVIRONMENT "${python_test_env}")
  endforeach()
  find_program(BLENDER_EXECUTABLE blender)
  if(BLENDER_EXECUTABLE)
    add_test(NAME Blender.AddonDecimatesAndBuildsChains
             COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
                     --python ${PROJECT_SOURCE_DIR}/blender/test_addon.py)
    set_tests_properties(Blender.AddonDecimatesAndBuildsChains PROPERTIES TIMEOUT 900 ENVIRONMENT "${python_test_env}")
  else()
    add_test(NAME Blender.AddonDecimatesAndBuildsChains
             COMMAND sh -c "echo 'blender not found: scripts/setup installs it'; exit 1")
  endif()
endif()
