# Short programs that show the API; each is built and run as a test.
add_executable(example_turning_circle api/turning_circle.cpp)
target_link_libraries(example_turning_circle PRIVATE auvnav::sim)
auvnav_set_warnings(example_turning_circle)
if(AUVNAV_BUILD_TESTS)
  add_test(NAME example_turning_circle COMMAND example_turning_circle)
  set_tests_properties(example_turning_circle PROPERTIES LABELS example)
endif()
