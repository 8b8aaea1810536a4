# Qt Test suites for the split HIL of the paper's Figure 6 (hilbench plant-node and
# controller-node), each one executable and one CTest test "node_*". Included from
# tests/CMakeLists.txt with add_subdirectory(node).
function(hil_node_test name)
  add_executable(tst_node_${name} ${ARGN})
  set_target_properties(tst_node_${name} PROPERTIES AUTOMOC ON)
  # cli_runner.h (the real binary, as a user runs it) and the daq suites' allocation counter.
  target_include_directories(tst_node_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/../app ${CMAKE_CURRENT_SOURCE_DIR}/../daq)
  target_link_libraries(tst_node_${name} PRIVATE hil::app Qt6::Test)
  add_test(NAME node_${name} COMMAND tst_node_${name})
  set_tests_properties(node_${name} PROPERTIES TIMEOUT 90 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# In-process: watchdog, phase arithmetic, sensor frames against the sim backend, one period of
# each node over loopback without allocating.
hil_node_test(units tst_node_units.cpp ../daq/alloc_counter.cpp)

# Through the real binary: two processes over UDP loopback.
foreach(suite split_run split_faults)
  hil_node_test(${suite} tst_node_${suite}.cpp)
  target_compile_definitions(tst_node_${suite} PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>")
  add_dependencies(tst_node_${suite} hilbench)
endforeach()
