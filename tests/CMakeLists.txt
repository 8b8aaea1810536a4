# One Qt Test suite per area, each run by CTest. Naming, everywhere: the source is
# tst_<area>_<name>.cpp, the executable tst_<area>_<name>, the CTest test <area>_<name>
# (area: core, app, daq, rt, ui, node; filter with ctest -R '<area>_').
set(CMAKE_AUTOMOC ON)

# Helpers shared by the suites (tests/support/): the real binary's runner (cli_runner.h), the
# counting allocator (alloc_counter.h; add ${HIL_TEST_SUPPORT}/alloc_counter.cpp to the
# executable's sources), free UDP ports, error_of/near.
set(HIL_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)
add_library(hil_test_support INTERFACE)
target_include_directories(hil_test_support INTERFACE ${HIL_TEST_SUPPORT})
target_link_libraries(hil_test_support INTERFACE Qt6::Test)

# CTest labels (CONTRIBUTING.md): each test has one kind, unit (in-process), cli (through the
# real binary) or gui (the window's widgets), and on top of it timing (judges wall-clock figures
# of the machine), root (needs root: network namespaces, Slurm; skipped otherwise) or slow (a
# minute or more). `ctest --preset fast` leaves out timing and slow; the default runs everything.
set(HIL_TIMING_TESTS rt_periodic_thread rt_live_latency rt_timer_test_cli rt_waveform_timer rt_batch_paced_60s
  node_split_run node_split_faults node_split_netns node_split_spoof node_split_rig node_comedi_split
  ui_runs)
set(HIL_ROOT_TESTS node_split_netns slurm_sweep)
set(HIL_SLOW_TESTS rt_batch_paced_60s)
# hil_set_labels(TEST KIND): the kind, then whichever of timing, root, slow the lists give it.
function(hil_set_labels test kind)
  set(labels ${kind})
  foreach(extra timing root slow)
    string(TOUPPER ${extra} list)
    if(test IN_LIST HIL_${list}_TESTS)
      list(APPEND labels ${extra})
    endif()
  endforeach()
  set_tests_properties(${test} PROPERTIES LABELS "${labels}")
  if("timing" IN_LIST labels)  # its figures are the machine's: nothing else runs beside it
    set_tests_properties(${test} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

# hil_add_test(<area>_<name> LIBRARY SOURCES...): executable tst_<area>_<name>, CTest <area>_<name>.
function(hil_add_test name library)
  add_executable(tst_${name} ${ARGN})
  target_link_libraries(tst_${name} PRIVATE ${library} hil_test_support)
  add_test(NAME ${name} COMMAND tst_${name})
  # Qt Test's watchdog aborts at 300 s: on CI under ASan it fired in a 153 s identify function
  # when the test's total was 304 s. A hang is still stopped, after 20 min.
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
                       "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1200000")
  hil_set_labels(${name} unit)
endfunction()

# Formatting: every tracked C++ file as clang-format makes it (scripts/check-format.sh).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
hil_set_labels(format_check unit)

# core's suites link core alone: the physics is tested without the config layer or I/O.
foreach(suite kinematics plant integrators controllers references faults estimation adaptive
    identification)
  hil_add_test(core_${suite} hil::core core/tst_core_${suite}.cpp)
endforeach()

# Through the real binary (QProcess), as a user runs it.
function(hil_add_cli_test name)
  hil_add_test(${name} hil::app ${ARGN})
  target_compile_definitions(tst_${name} PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>")
  add_dependencies(tst_${name} hilbench)
  hil_set_labels(${name} cli)
endfunction()

hil_add_test(app_config hil::app app/tst_app_config.cpp)
hil_add_cli_test(app_cli_batch app/tst_app_cli_batch.cpp)
hil_add_cli_test(app_cli_errors app/tst_app_cli_errors.cpp)
hil_add_cli_test(app_sweep app/tst_app_sweep.cpp)
hil_add_cli_test(app_tune app/tst_app_tune.cpp)
if(HILBENCH_BUILD_GUI)  # plot draws with QCustomPlot, part of the GUI build
  hil_add_cli_test(app_plot app/tst_app_plot.cpp)
  target_link_libraries(tst_app_plot PRIVATE hil::ui)  # QImage reads the figures back
endif()
hil_add_cli_test(app_cli_hostile_input app/tst_app_cli_hostile_input.cpp)
hil_add_cli_test(app_cli_gate app/tst_app_cli_gate.cpp)
if(HILBENCH_BUILD_GUI)  # without the GUI, plot refuses every call before it reads a file
  target_compile_definitions(tst_app_cli_gate PRIVATE HILBENCH_HAS_PLOT=1)
endif()
# The comedi backend against the emulated board (LD_PRELOAD; tests/support/comedi_emulator),
# through the real binary. Its Figure 6 case runs two paced nodes against each other: a timing
# test of its own (node_comedi_split); app_cli_comedi runs every other case.
add_subdirectory(support/comedi_emulator)
add_executable(tst_app_cli_comedi app/tst_app_cli_comedi.cpp)
target_link_libraries(tst_app_cli_comedi PRIVATE hil::app hil_test_support)
target_include_directories(tst_app_cli_comedi PRIVATE ${HIL_TEST_SUPPORT}/comedi_emulator)
target_compile_definitions(tst_app_cli_comedi PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>"
  HIL_COMEDI_EMULATOR_LIB="$<TARGET_FILE:hil_comedi_emulator>")
add_dependencies(tst_app_cli_comedi hilbench hil_comedi_emulator)
if(HILBENCH_BUILD_GUI)  # the window's case (--screenshot)
  target_compile_definitions(tst_app_cli_comedi PRIVATE HILBENCH_HAS_GUI=1)
endif()
set(comedi_cases probe_shows_the_board probe_says_why_a_device_cannot_be_opened
  check_reads_back_the_wiring batch_runs_table6_through_the_board
  a_failed_insnlist_ends_the_run_safely a_safety_stop_leaves_the_outputs_safe
  centre_valve_puts_0_A_on_the_wire the_window_runs_on_the_board
  sigterm_leaves_the_outputs_safe
  bad_wiring_is_refused_with_exit_2)
add_test(NAME app_cli_comedi COMMAND tst_app_cli_comedi ${comedi_cases})
add_test(NAME node_comedi_split COMMAND tst_app_cli_comedi figure6_on_two_boards)
foreach(test app_cli_comedi node_comedi_split)
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  hil_set_labels(${test} cli)
endforeach()
hil_add_cli_test(app_cli_unlucky app/tst_app_cli_unlucky.cpp)
hil_add_cli_test(app_cli_physics app/tst_app_cli_physics.cpp)
hil_add_cli_test(app_cli_robust app/tst_app_cli_robust.cpp)
hil_add_cli_test(app_cli_identify app/tst_app_cli_identify.cpp)
if(HILBENCH_BUILD_GUI)  # identify --plot draws with QCustomPlot
  target_compile_definitions(tst_app_cli_identify PRIVATE HILBENCH_HAS_GUI=1)
endif()
hil_add_cli_test(app_cli_adaptive app/tst_app_cli_adaptive.cpp)
hil_add_test(app_cli_args hil::app app/tst_app_cli_args.cpp)
hil_add_cli_test(app_cli_faults app/tst_app_cli_faults.cpp)
hil_add_cli_test(app_cli_estimation app/tst_app_cli_estimation.cpp)
hil_add_cli_test(app_cli_step app/tst_app_cli_step.cpp)
hil_add_cli_test(app_commands app/tst_app_commands.cpp)
target_link_libraries(tst_app_commands PRIVATE hil_commands)
target_compile_definitions(tst_app_commands PRIVATE HILBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The DAQ layer's own suites (daq_*).
add_subdirectory(daq)

# FMI 2.0 export and import (fmi_*), with the test FMUs built in C.
add_subdirectory(fmi)

# The real-time worker's suites (rt_*).
add_subdirectory(rt_worker)

# The workbench window's suites (ui_*), offscreen through the real widgets.
add_subdirectory(ui)

# The split HIL nodes' suites (node_*).
add_subdirectory(node)

# Sweeps on a local single-node Slurm (slurm_*, labels cli and root; skipped when not root).
add_subdirectory(slurm)
# The libFuzzer targets (fuzz_*), only in scripts/fuzz.sh's clang build.
if(HILBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()

