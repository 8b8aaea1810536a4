# core/: the physics, controllers, references and metrics. No Qt, no threads, no I/O.
add_library(hil_core STATIC
  format.cpp
  parameters.cpp
  kinematics.cpp
  plant_model.cpp
  integrator.cpp
  rk4_integrator.cpp
  reference.cpp
  controllers/pid.cpp
  controllers/adaptive_backstepping.cpp
  controllers/backstepping.cpp
  controllers/open_loop.cpp
  controllers/replay.cpp
  controllers/controller_table.cpp
  live_reference.cpp
  sensor.cpp
  lowpass_filter.cpp
  measurement_filters.cpp
  ekf_observer.cpp
  command_filter.cpp
  command_filtered_backstepping.cpp
  metrics.cpp
  step_response.cpp
  plant_stage.cpp
  control_stage.cpp
  simulation.cpp
  time_step_check.cpp
  run_config.cpp
  faults.cpp
  safety_monitor.cpp
  identification.cpp
)
add_library(hil::core ALIAS hil_core)
target_include_directories(hil_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hil_core PUBLIC GSL::gsl Eigen3::Eigen)
