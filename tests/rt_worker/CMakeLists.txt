# Qt Test suites for rt_worker/, each one thing, registered with CTest as rt_<name>.
# Included from tests/CMakeLists.txt with add_subdirectory(rt_worker).

# rt_probe: a plain (Qt-free) program that starts a PeriodicThread for a while and prints what it
# got; the fallback test runs it without privileges, scripts/cyclictest_compare.sh runs it beside
# cyclictest.
add_executable(rt_probe rt_probe.cpp)
target_link_libraries(rt_probe PRIVATE hil::rt_worker)

# hil_rt_test(NAME [EXTRA_SOURCES...]): tst_rt_NAME.cpp as CTest rt_NAME.
function(hil_rt_test name)
  hil_add_test(rt_${name} hil::rt_worker tst_rt_${name}.cpp ${ARGN})
  set_tests_properties(rt_${name} PROPERTIES TIMEOUT 120 ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
endfunction()

hil_rt_test(sample_ring)
hil_rt_test(mailbox)
hil_rt_test(timing_stats)
hil_rt_test(periodic_thread)
hil_rt_test(no_allocation ${HIL_TEST_SUPPORT}/alloc_counter.cpp)  # the counting allocator
hil_rt_test(recorder)
hil_rt_test(fallback)
hil_rt_test(waveform_timer)
hil_rt_test(live_latency)
hil_rt_test(engine_live)
hil_rt_test(thread_stacks)
hil_rt_test(memory_lock)

target_compile_definitions(tst_rt_fallback PRIVATE RT_PROBE_PATH="$<TARGET_FILE:rt_probe>")
add_dependencies(tst_rt_fallback rt_probe)

# The whole engine (configs, DAQ wiring: hil::app) with the counting allocator.
hil_rt_test(engine_no_allocation ${HIL_TEST_SUPPORT}/alloc_counter.cpp)
target_link_libraries(tst_rt_engine_no_allocation PRIVATE hil::app)
hil_rt_test(faults_no_allocation ${HIL_TEST_SUPPORT}/alloc_counter.cpp)  # the real rig (docs/model.md §6) on
target_link_libraries(tst_rt_faults_no_allocation PRIVATE hil::app)

# Through the real hilbench binary, as a user runs it (support/cli_runner.h).
function(hil_rt_cli_test name)
  hil_rt_test(${name})
  target_compile_definitions(tst_rt_${name} PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>")
  add_dependencies(tst_rt_${name} hilbench)
  hil_set_labels(rt_${name} cli)
endfunction()

hil_rt_cli_test(timer_test_cli)
hil_rt_cli_test(batch_fallback)
hil_rt_cli_test(batch_paced_60s)  # 60 s of wall time
set_tests_properties(rt_batch_paced_60s PROPERTIES TIMEOUT 180)
