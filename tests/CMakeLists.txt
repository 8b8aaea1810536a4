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

# hil_add_test(<area>_<name> LIBRARY SOURCES...): executable tst_<area>_<name>, CTest <area>_<name>.
function(hil_add_test name library)
  add_executable(tst_${name} ${ARGN})
  target_link_libraries(tst_${name} PRIVATE ${library} hil_test_support)
  add_test(NAME ${name} COMMAND tst_${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# Formatting: every tracked C++ file as clang-format makes it (scripts/check-format.sh).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)

# core's suites link core alone: the physics is tested without the config layer or I/O.
foreach(suite kinematics plant integrators controllers references faults estimation)
  hil_add_test(core_${suite} hil::core core/tst_core_${suite}.cpp)
endforeach()

# Through the real binary (QProcess), as a user runs it.
function(hil_add_cli_test name)
  hil_add_test(${name} hil::app ${ARGN})
  target_compile_definitions(tst_${name} PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>")
  add_dependencies(tst_${name} hilbench)
endfunction()

hil_add_test(app_config hil::app app/tst_app_config.cpp)
hil_add_cli_test(app_cli_batch app/tst_app_cli_batch.cpp)
hil_add_cli_test(app_cli_errors app/tst_app_cli_errors.cpp)
hil_add_cli_test(app_sweep app/tst_app_sweep.cpp)
hil_add_cli_test(app_tune app/tst_app_tune.cpp)
if(TARGET hil_ui)  # plot draws with QCustomPlot, part of the GUI build
  hil_add_cli_test(app_plot app/tst_app_plot.cpp)
  target_link_libraries(tst_app_plot PRIVATE hil::ui)  # QImage reads the figures back
endif()
hil_add_cli_test(app_cli_hostile_input app/tst_app_cli_hostile_input.cpp)
hil_add_cli_test(app_cli_unlucky app/tst_app_cli_unlucky.cpp)
hil_add_cli_test(app_cli_physics app/tst_app_cli_physics.cpp)
hil_add_cli_test(app_cli_robust app/tst_app_cli_robust.cpp)
hil_add_test(app_cli_args hil::app app/tst_app_cli_args.cpp)
hil_add_cli_test(app_cli_faults app/tst_app_cli_faults.cpp)
hil_add_cli_test(app_cli_estimation app/tst_app_cli_estimation.cpp)
hil_add_cli_test(app_cli_step app/tst_app_cli_step.cpp)

# The DAQ layer's own suites (daq_*).
add_subdirectory(daq)

# The real-time worker's suites (rt_*).
add_subdirectory(rt_worker)

# The workbench window's suites (ui_*), offscreen through the real widgets.
add_subdirectory(ui)

# The split HIL nodes' suites (node_*).
add_subdirectory(node)

# Sweeps on a local single-node Slurm (slurm_*, label slurm; skipped when not root).
add_subdirectory(slurm)
# The libFuzzer targets (fuzz_*), only in scripts/fuzz.sh's clang build.
if(HILBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
