# hil::rt_worker — the periodic real-time thread, its timing statistics, the lock-free sample
# ring, the parameter mailbox and the recorder thread. C++ std, pthreads and Boost.Lockfree only:
# no Qt here (CONTRIBUTING.md: who may include whom). RunEngine drives core's Simulation on
# the RT thread.
add_library(hil_rt_worker STATIC
  recorder.cpp
  rt_config.cpp
  rt_privileges.cpp
  rt_status.cpp
  rt_thread.cpp
  run_engine.cpp
  memory_lock.cpp
  sequence_checker.cpp
  thread_stacks.cpp
  timing_stats.cpp
  usable_cpus.cpp
  waveform_timer_test.cpp
)
add_library(hil::rt_worker ALIAS hil_rt_worker)
target_include_directories(hil_rt_worker PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hil_rt_worker PUBLIC hil::core hil::daq Boost::headers Threads::Threads)
target_compile_features(hil_rt_worker PUBLIC cxx_std_20)

# hil::nodes — the split HIL of the paper's Figure 6: the plant node and the controller node, each
# one half of the loop (core's PlantStage / ControlStage) on its own PeriodicThread, exchanging DAQ
# channel volts over UDP (daq/). No Qt.
add_library(hil_nodes STATIC
  board_nodes.cpp
  command_watchdog.cpp
  controller_node.cpp
  phased_start.cpp
  plant_node.cpp
  tick_phase.cpp
)
add_library(hil::nodes ALIAS hil_nodes)
target_link_libraries(hil_nodes PUBLIC hil::rt_worker hil::core hil::daq)
target_compile_features(hil_nodes PUBLIC cxx_std_20)
