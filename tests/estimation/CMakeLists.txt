# Estimation: frames, the paper's heading fusion and filter, and our error-state EKF.
fsae_test(estimation_tests
  SOURCES frames_test.cpp heading_fusion_test.cpp paper_filter_test.cpp eskf_test.cpp
    road_edges_test.cpp fence_posts_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_estimation fsae::fsae_rt
  LABELS unit)

fsae_test(estimation_inputs_tests
  SOURCES inputs_test.cpp
  DEPS fsae::fsae_estimation_inputs
  LABELS unit)
