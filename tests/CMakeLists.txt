include(GoogleTest)
# One test binary per layer: tests/<layer>/*.cpp -> test_<layer>.
file(GLOB _layers LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir ${_layers})
  if(IS_DIRECTORY ${_dir})
    get_filename_component(_layer ${_dir} NAME)
    file(GLOB _srcs CONFIGURE_DEPENDS ${_dir}/*.cpp)
    list(FILTER _srcs EXCLUDE REGEX "fuzz_.*\\.cpp$")
    if(_srcs)
      add_executable(test_${_layer} ${_srcs})
      target_compile_options(test_${_layer} PRIVATE ${TCSIM_WARNINGS})
      target_link_libraries(test_${_layer} PRIVATE tcsim_core GTest::gtest_main)
      target_compile_definitions(test_${_layer} PRIVATE
        TCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TCSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
      gtest_discover_tests(test_${_layer} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                           PROPERTIES ENVIRONMENT "TCSIM_BIN=$<TARGET_FILE:tcsim>" DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()
