target_sources(jointsim_sim PRIVATE run_metrics.cpp ego_evaluation.cpp distribution.cpp expect.cpp bev_iou.cpp detection_eval.cpp detection_csv.cpp mot_eval.cpp)
