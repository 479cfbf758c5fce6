include(GoogleTest)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_params.cpp)
  include(${CMAKE_CURRENT_SOURCE_DIR}/params.cmake)
endif()
