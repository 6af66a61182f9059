target_sources(jointsim_sim PRIVATE traffic.cpp traffic_junctions.cpp idm.cpp junction_reservation.cpp lane_change.cpp)
