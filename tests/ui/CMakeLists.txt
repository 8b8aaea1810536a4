# Qt Test suites of the workbench window (ui_*), through the real widgets, offscreen.
# Included from tests/CMakeLists.txt with add_subdirectory(ui).
if(NOT TARGET hil_ui)
  return()
endif()

function(hil_ui_test name)
  hil_add_test(ui_${name} hil::ui tst_ui_${name}.cpp)
  target_include_directories(tst_ui_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(tst_ui_${name} PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>")
  add_dependencies(tst_ui_${name} hilbench)
  set_tests_properties(ui_${name} PROPERTIES TIMEOUT 180)
endfunction()

hil_ui_test(parameters)
hil_ui_test(run_controls)
hil_ui_test(live_gain)
hil_ui_test(files)
hil_ui_test(errors)
hil_ui_test(plots)
hil_ui_test(screenshot)
hil_ui_test(controller_table)
hil_ui_test(runs)
hil_ui_test(typed)
