// The translation unit that owns the precompiled GoogleTest header (cmake/FsaeTargets.cmake,
// fsae_test): every test binary reuses it instead of parsing gtest and gmock again.
