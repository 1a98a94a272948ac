# Estimation: frames, the paper's heading fusion and filter, and our error-state EKF.
fsae_test(estimation_tests
  SOURCES frames_test.cpp heading_fusion_test.cpp paper_filter_test.cpp eskf_test.cpp
    road_edges_test.cpp change_point_test.cpp fence_posts_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_estimation fsae::fsae_rt
  LABELS unit)

# scripts/paper-figures on the benchmark's short run: each figure a valid, nonempty PNG. The
# benchmark is built only in optimised builds (tests/CMakeLists.txt adds bench/ first).
if(TARGET fsae-bench-estimation)
  add_test(NAME PaperFigures.DrawsThreeValidPngs
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures_test.py
      ${PROJECT_SOURCE_DIR}/scripts/paper-figures $<TARGET_FILE:fsae-bench-estimation>
      ${CMAKE_CURRENT_BINARY_DIR}/paper_figures
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(PaperFigures.DrawsThreeValidPngs PROPERTIES LABELS integration TIMEOUT 180)
endif()
