target_sources(jointsim_sim PRIVATE vehicle_model.cpp vehicle_mesh.cpp physics.cpp bicycle.cpp)
# Vehicle meshes are read from the source tree's assets/ unless $JOINTSIM_ASSETS says otherwise.
# (A compile definition on the target: source-file properties set here would not reach a target
# created in the parent directory.)
target_compile_definitions(jointsim_sim PRIVATE JOINTSIM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(jointsim_sim PRIVATE tinyobjloader::tinyobjloader)
