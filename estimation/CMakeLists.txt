# estimation/: heading fusion, GPS/INS filters, road edges (issue 6). Pure: no I/O, time passed in.
# GeographicLib ships only a Find module in Debian's cmake path, so link the library directly.
find_library(FSAE_GEOGRAPHICLIB GeographicLib REQUIRED)
fsae_library(fsae_estimation
  SOURCES
    frames/geo_frame.cpp
    frames/legacy_projection.cpp
    heading/weight_table.cpp
    heading/heading_params.cpp
    heading/paper_heading_fusion.cpp
    paper_filter/paper_filter.cpp
    eskf/eskf_params.cpp
    eskf/eskf.cpp
    road_edges/road_edge_params.cpp
    road_edges/road_edges.cpp
    objects/dynamic_fence_posts.cpp
  DEPS fsae::fsae_config Eigen3::Eigen ${FSAE_GEOGRAPHICLIB})
