vw_add_test(pilot_test SOURCES route_path_test.cpp route_pilot_test.cpp route_turn_check_test.cpp LIBS vw::pilot vw::vessel vw::core)
vw_add_test(helm_parameter_check_test SOURCES helm_parameter_check_test.cpp LIBS vw::pilot vw::vessel)
