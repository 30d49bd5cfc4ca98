# The `poinsot` Python package (issue 14): the C++ extension `poinsot._poinsot` (pybind11,
# Debian pybind11-dev) over the static libraries, and the pure-Python part (python/poinsot/:
# the package, `python3 -m poinsot.label` on Dask). Both are assembled in
# ${CMAKE_BINARY_DIR}/python/poinsot, so `PYTHONPATH=build/release/python` imports the build;
# `cmake --install` puts the package in ${POINSOT_PYTHON_INSTALL_DIR}.
#
# The interpreter is Debian's /usr/bin/python3 when it exists: python3-numpy, python3-pytest,
# python3-distributed and python3-matplotlib are installed for it, not for another python3
# that may come first on PATH (pyenv). -DPython_EXECUTABLE=... picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(poinsot_python_dir ${CMAKE_BINARY_DIR}/python/poinsot)
file(GLOB extension_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(poinsot_python MODULE ${extension_sources})
set_target_properties(poinsot_python PROPERTIES OUTPUT_NAME _poinsot LIBRARY_OUTPUT_DIRECTORY ${poinsot_python_dir})
target_link_libraries(poinsot_python PRIVATE poinsot::synthesis poinsot::io poinsot::closure poinsot::geometry Threads::Threads)
target_compile_features(poinsot_python PRIVATE cxx_std_20)

# The pure-Python files, copied next to the extension at build time.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/poinsot/*.py)
set(copied_sources "")
foreach(source IN LISTS python_sources)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${poinsot_python_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${poinsot_python_dir}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND copied_sources ${poinsot_python_dir}/${name})
endforeach()
add_custom_target(poinsot_python_sources ALL DEPENDS ${copied_sources})
add_dependencies(poinsot_python poinsot_python_sources)

# Debian's layout: PREFIX/lib/python3.X/dist-packages is on the interpreter's path for the
# default prefix /usr/local.
set(POINSOT_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING
  "where `cmake --install` puts the poinsot Python package (relative: under the prefix)")
install(TARGETS poinsot_python LIBRARY DESTINATION ${POINSOT_PYTHON_INSTALL_DIR}/poinsot)
install(FILES ${python_sources} DESTINATION ${POINSOT_PYTHON_INSTALL_DIR}/poinsot)

if(POINSOT_BUILD_TESTS)
  # pytest (Debian python3-pytest) on python/tests, with the built package first on the path
  # and the `poinsot` executable the tests compare against.
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;POINSOT_BINARY=$<TARGET_FILE:poinsot>;POINSOT_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  # the package installed by `cmake --install` (tests/package's prefix) imports and works from
  # there alone
  add_test(NAME python_installed_import
    COMMAND ${Python_EXECUTABLE} -c "import poinsot, numpy; assert poinsot.__file__.startswith('${POINSOT_INSTALLED_PREFIX}'); r = poinsot.check2d(numpy.array([[[-1.0, 0.0], [1.0, 0.0]]]), numpy.array([[[1.0, 0.0], [-1.0, 0.0]]]), 0.5); assert r['closure'][0] == poinsot.FORCE_CLOSURE, r")
  # (run outside build/release/python, whose poinsot/ would come first on the path)
  set_tests_properties(python_installed_import PROPERTIES FIXTURES_REQUIRED poinsot_installed_prefix
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests/package
    ENVIRONMENT "PYTHONPATH=${POINSOT_INSTALLED_PREFIX}/${POINSOT_PYTHON_INSTALL_DIR}")
endif()
