# GPIO tests. Suite names start with "Gpio" so `ctest -R Gpio` selects them. All short: the
# fork test's child gives up after 2 s.
fsae_test(gpio_tests
  SOURCES gpio_params_test.cpp gpio_sim_test.cpp gpio_gpiod_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_drivers
  LABELS unit)

fsae_test(gpio_process_tests
  SOURCES gpio_process_test.cpp
  DEPS fsae::fsae_drivers
  LABELS integration
  TIMEOUT 60)
