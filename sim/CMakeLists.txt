# The simulator: everything that knows the world. One library target (and jointsim_sim_common,
# its leaf utilities, beneath it); sub-folders add their sources with target_sources so each
# part keeps its own list.
add_subdirectory(common)

add_library(jointsim_sim)
target_include_directories(jointsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jointsim_sim
  PUBLIC jointsim_sim_common jointsim_core Eigen3::Eigen nlohmann_json::nlohmann_json
         $<TARGET_NAME_IF_EXISTS:jointsim_perception> $<TARGET_NAME_IF_EXISTS:jointsim_planning>
         $<TARGET_NAME_IF_EXISTS:jointsim_control>
  PRIVATE box2d::box2d yaml-cpp)
jointsim_set_warnings(jointsim_sim)

add_subdirectory(scenario)
add_subdirectory(town)
add_subdirectory(vehicle)
add_subdirectory(traffic)
add_subdirectory(output)
add_subdirectory(metrics)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lidar/CMakeLists.txt)
  add_subdirectory(lidar)
endif()
add_subdirectory(route)
add_subdirectory(ego)
add_subdirectory(sensing)
add_subdirectory(render)
target_sources(jointsim_sim PRIVATE world.cpp spawn.cpp run.cpp run_outputs.cpp)
target_compile_definitions(jointsim_sim PRIVATE
  JOINTSIM_BUILD_INFO="jointsim ${PROJECT_VERSION} ${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")

add_executable(jointsim main.cpp)
target_link_libraries(jointsim PRIVATE jointsim_sim CLI11::CLI11)
jointsim_set_warnings(jointsim)
