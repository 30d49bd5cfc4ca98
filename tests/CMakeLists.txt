# One GoogleTest executable per module (tests/<module>/*_test.cpp), discovered by ctest;
# each links the libraries its files include.
include(GoogleTest)

function(poinsot_add_test_suite module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_features(${module}_tests PRIVATE cxx_std_20)
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${module}_tests poinsot)
  target_compile_definitions(${module}_tests PRIVATE
    POINSOT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    POINSOT_BINARY="$<TARGET_FILE:poinsot>")
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# geometry tests also load the built-in hands (io) to check their forward kinematics.
poinsot_add_test_suite(geometry poinsot::geometry poinsot::io)
poinsot_add_test_suite(closure poinsot::closure poinsot::geometry CGAL::CGAL)
poinsot_add_test_suite(synthesis poinsot::synthesis poinsot::io poinsot::closure poinsot::geometry nlohmann_json::nlohmann_json)
poinsot_add_test_suite(io poinsot::io poinsot::closure poinsot::geometry nlohmann_json::nlohmann_json)
poinsot_add_test_suite(apps nlohmann_json::nlohmann_json)

# The fuzz targets (fuzz/, issue 11) replay the committed corpus fuzz/corpus/<target>/ (the
# seeds and every input that once crashed or leaked) in this build, without libFuzzer or the
# sanitizers: tests/fuzz/fuzz_replay_main.cpp calls each target on every file.
foreach(target grasp_json outline_dxf outline_svg mesh_assimp mesh_binary_stl)
  add_executable(fuzz_replay_${target} ${PROJECT_SOURCE_DIR}/fuzz/${target}_fuzz.cpp fuzz/fuzz_replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE poinsot::io poinsot::geometry)
  target_include_directories(fuzz_replay_${target} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(fuzz_replay_${target} PRIVATE cxx_std_20)
  add_test(NAME fuzz_corpus_${target} COMMAND fuzz_replay_${target} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(fuzz_corpus_${target} PROPERTIES TIMEOUT 300)
endforeach()

# The HTML viewer in a real browser (issue 15): headless Chromium opens each kind of --html
# page (tests/viewer/check_viewer_pages.py, Python standard library only); skipped (exit 77)
# only when Chromium is not installed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME viewer_pages_in_chromium
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/viewer/check_viewer_pages.py
                   --poinsot $<TARGET_FILE:poinsot> --data ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(viewer_pages_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# The installed package, built against by a separate project (tests/package/).
add_subdirectory(package)
