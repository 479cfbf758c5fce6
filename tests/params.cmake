# Parameter-file and input-script loading tests (label "params"). Included from tests/CMakeLists.txt; paths are
# taken from this file's own location so that it also works when included from elsewhere.
include(GoogleTest)
get_filename_component(APEX_PARAMS_TEST_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
add_executable(test_params ${CMAKE_CURRENT_LIST_DIR}/test_params.cpp)
target_link_libraries(test_params PRIVATE apex_io GTest::gtest_main)
# The test loads every file under params/ of the source tree.
target_compile_definitions(test_params PRIVATE APEX_SOURCE_DIR="${APEX_PARAMS_TEST_ROOT}")
gtest_discover_tests(test_params DISCOVERY_TIMEOUT 30 PROPERTIES LABELS params)
