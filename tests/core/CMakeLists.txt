vw_add_test(core_test SOURCES random_stream_test.cpp angles_test.cpp interpolation_test.cpp geodesy_test.cpp
  strict_number_test.cpp sumo_home_test.cpp assignment_test.cpp
  LIBS vw::core)
