# Reader threads and the low-level writer are header-only templates; device start-up steps:
target_sources(fsae_drivers PRIVATE mtk_configure.cpp)
