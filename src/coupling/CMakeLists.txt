# The only target that sees SUMO's headers.
add_library(vw_coupling libsumo_backend.cpp libtraci_backend.cpp traci_proxy.cpp)
add_library(vw::coupling ALIAS vw_coupling)
target_include_directories(vw_coupling PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vw_coupling PUBLIC vw::options PRIVATE vw::core SUMO::libsumocpp SUMO::libtracicpp)
