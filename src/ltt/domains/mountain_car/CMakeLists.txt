ltt_domain(NAME mountain_car ENTRY MountainCarDomain
  SOURCES mountain_car.cc tile_coding.cc mountain_car_environment.cc mountain_car_student.cc mountain_car_domain.cc
  DEPS ltt_core ltt_learn)
