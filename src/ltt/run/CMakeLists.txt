find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
ltt_library(ltt_run
  SOURCES trial.cc cohort_trial.cc trial_spec.cc teacher_training_spec.cc intention.cc arm_matrix.cc experiment_config.cc plan.cc job_cost.cc job_runner.cc runner.cc
  DEPS ltt_registry ltt_store tomlplusplus::tomlplusplus Threads::Threads)
