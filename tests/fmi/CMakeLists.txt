# FMI 2.0 (fmi_*): the exported joint FMU as another tool takes it, and foreign FMUs as the
# plant. The test FMUs (a mass-spring joint in C and broken variants) are built by fixtures/.
add_subdirectory(fixtures)
set(HIL_TEST_FMU_DIR ${HIL_TEST_FMU_DIR} PARENT_SCOPE)  # the window's suites load them too

hil_add_cli_test(fmi_export tst_fmi_export.cpp)
target_link_libraries(tst_fmi_export PRIVATE hil::fmi ${CMAKE_DL_LIBS})
if(HILBENCH_SANITIZE OR HILBENCH_TSAN OR HILBENCH_FUZZ)  # the FMU links the shared C++ runtime
  target_compile_definitions(tst_fmi_export PRIVATE HIL_FMU_SHARED_CXX_RUNTIME=1)
endif()

hil_add_cli_test(fmi_import tst_fmi_import.cpp)
target_compile_definitions(tst_fmi_import PRIVATE HIL_TEST_FMU_DIR="${HIL_TEST_FMU_DIR}")
add_dependencies(tst_fmi_import hil_test_fmus)
