target_sources(jointsim_sim PRIVATE
  beam_pattern.cpp
  embree_handles.cpp
  lidar_scene.cpp
  lidar.cpp
  cloud_io.cpp
  materials.cpp
  return_model.cpp
)
target_link_libraries(jointsim_sim PRIVATE embree TBB::tbb)
# -fno-trapping-math: the weather model's plain loop over a packet's noise scales
# (1 / sqrt(T) at most 10, ReturnModel::EvaluateWeather) vectorises only when the compiler may
# compute every lane's square root and division whatever its flags say; with the default
# -ftrapping-math those could raise a floating-point exception a program might trap on, so GCC
# keeps them under branches. Nothing here enables such traps, and the values are IEEE's either
# way. -Wno-psabi: the file's inline code passes eight-lane vectors by value (float_math.h),
# which GCC notes the AVX calling convention passes differently; every such call is inlined
# within the file, so none crosses the two (GCC reports some without a location, where a pragma
# cannot reach). TARGET_DIRECTORY: the target is defined in sim/, and a source property set here
# alone would not reach it.
set_source_files_properties(return_model.cpp TARGET_DIRECTORY jointsim_sim PROPERTIES COMPILE_OPTIONS
                            "-fno-trapping-math;-Wno-psabi")
