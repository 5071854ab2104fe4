# Parameter sweeps: sweep files, the runs' folders and results, local and Slurm execution
# (docs/sweeps.md).
# Public interface: sweep_spec.h, sweep_results.h, sweep_local.h, sweep_slurm.h (and
# sweep_job.h, sweep_progress.h, which they include).
add_library(vw_sweep sweep_spec.cpp sweep_results.cpp sweep_progress.cpp sweep_local.cpp sweep_slurm.cpp)
add_library(vw::sweep ALIAS vw_sweep)
target_include_directories(vw_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_sweep PUBLIC vw::options nlohmann_json::nlohmann_json PRIVATE vw::core vw::scenario)
