# The Python module (README "Python"): build/python/drumroll/ holds the package, its .py files
# (python/drumroll/) copied beside the compiled drumroll._core, so PYTHONPATH=build/python
# imports it. Built for Debian's /usr/bin/python3, the interpreter that sees python3-numpy,
# python3-h5py and the rest (another python3 first on PATH would not); DRUMROLL_PYTHON picks
# another. Skipped, with a message, where pybind11-dev or the interpreter's headers are missing.
set(DRUMROLL_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python interpreter the module is built for")
set(Python_EXECUTABLE ${DRUMROLL_PYTHON})
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "drumroll: no Python module (needs ${DRUMROLL_PYTHON} with its headers, and pybind11-dev)")
  return()
endif()

set(DRUMROLL_PY_DIR ${CMAKE_BINARY_DIR}/python/drumroll)
file(GLOB DRUMROLL_PY_BINDINGS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp)
# NO_EXTRAS: no link-time optimisation (it would only reach the bindings, not the library, and
# warns on every build) and no stripping.
pybind11_add_module(drumroll_py NO_EXTRAS ${DRUMROLL_PY_BINDINGS})
target_link_libraries(drumroll_py PRIVATE drumroll_core)
set_target_properties(drumroll_py PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${DRUMROLL_PY_DIR})

file(GLOB DRUMROLL_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/drumroll/*.py)
set(DRUMROLL_PY_COPIES)
foreach(src ${DRUMROLL_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${DRUMROLL_PY_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${src} ${DRUMROLL_PY_DIR}/${name}
    DEPENDS ${src} VERBATIM)
  list(APPEND DRUMROLL_PY_COPIES ${DRUMROLL_PY_DIR}/${name})
endforeach()
add_custom_target(drumroll_py_files ALL DEPENDS ${DRUMROLL_PY_COPIES})
add_dependencies(drumroll_py drumroll_py_files)

# The pytest suite (tests/python/), in the default label; it runs the command line beside the
# module (the bit-for-bit comparison), so it depends on both.
add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
set_tests_properties(python PROPERTIES LABELS default WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DRUMROLL_BINARY=$<TARGET_FILE:drumroll>;DRUMROLL_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
