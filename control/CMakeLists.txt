# jointsim_control: depends on core only (DESIGN.md "Modules and what each may include").
add_library(jointsim_control pid.cpp vehicle_controller.cpp)
target_include_directories(jointsim_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jointsim_control PUBLIC jointsim_core Eigen3::Eigen)
jointsim_set_warnings(jointsim_control)
