# estimation/: heading fusion, GPS/INS filters, road edges (issue 6). Pure: no I/O, time passed in.
fsae_library(fsae_estimation DEPS Eigen3::Eigen)
