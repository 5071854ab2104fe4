vw_add_test(sweep_test SOURCES sweep_spec_test.cpp sweep_results_test.cpp LIBS vw::sweep vw::core)

# End to end with real SUMO: local sweeps (resume, failures, --jobs 1 vs 2), a real single-node
# Slurm started by the test, bit-for-bit reproducibility.
foreach(check local_sweep slurm_sweep reproducible)
  add_test(NAME vwsim_${check}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.py
            $<TARGET_FILE:vwsim> ${CMAKE_CURRENT_BINARY_DIR}/${check} ${PROJECT_SOURCE_DIR})
  set_tests_properties(vwsim_${check} PROPERTIES ENVIRONMENT "SUMO_HOME=${VW_SUMO_HOME}" SKIP_RETURN_CODE 77)
endforeach()
# The Slurm test starts daemons; never two of it at once.
set_tests_properties(vwsim_slurm_sweep PROPERTIES RUN_SERIAL TRUE LABELS slurm)
# These run the example scenarios, whose NMEA TCP server binds a fixed loopback port.
set_tests_properties(vwsim_reproducible vwsim_local_sweep PROPERTIES RESOURCE_LOCK example_scenario_ports)
