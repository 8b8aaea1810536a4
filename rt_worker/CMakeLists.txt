# hil::rt_worker — the periodic real-time thread, its timing statistics, the lock-free sample
# ring, the parameter mailbox and the recorder thread. C++ std, pthreads and Boost.Lockfree only:
# no Qt here (DESIGN.md, "Rooms"). RunEngine drives core's Simulation on the RT thread.
add_library(hil_rt_worker STATIC
  latency_histogram.cpp
  recorder.cpp
  rt_config.cpp
  rt_privileges.cpp
  rt_status.cpp
  rt_thread.cpp
  run_engine.cpp
  sequence_checker.cpp
  timing_stats.cpp
  waveform_timer_test.cpp
)
add_library(hil::rt_worker ALIAS hil_rt_worker)
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH hil_repo_root)  # for "core/sample.h"
target_include_directories(hil_rt_worker PUBLIC ${hil_repo_root})
target_link_libraries(hil_rt_worker PUBLIC hil::core Boost::headers Threads::Threads)
target_compile_features(hil_rt_worker PUBLIC cxx_std_20)
