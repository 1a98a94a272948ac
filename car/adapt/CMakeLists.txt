# car/adapt: every adapter between the parts' types, each pure and tested alone (tests/car).
fsae_library(fsae_car_adapt
  SOURCES actuator.cpp control_input.cpp gps_input.cpp safety_gate.cpp sensor_inputs.cpp
          sightings.cpp
  DEPS fsae::fsae_msg fsae::fsae_drivers fsae::fsae_estimation fsae::fsae_control
       fsae::fsae_safety)
