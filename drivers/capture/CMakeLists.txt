target_sources(fsae_drivers PRIVATE capture_format.cpp)
