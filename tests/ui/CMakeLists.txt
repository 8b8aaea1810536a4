# Qt Test suites of the workbench window (ui_*), through the real widgets, offscreen.
# Included from tests/CMakeLists.txt with add_subdirectory(ui).
if(NOT TARGET hil_ui)
  return()
endif()

function(hil_ui_test name)
  add_executable(tst_ui_${name} tst_ui_${name}.cpp)
  set_target_properties(tst_ui_${name} PROPERTIES AUTOMOC ON)
  target_include_directories(tst_ui_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/app)
  target_link_libraries(tst_ui_${name} PRIVATE hil::ui Qt6::Test)
  target_compile_definitions(tst_ui_${name} PRIVATE HILBENCH_BINARY="$<TARGET_FILE:hilbench>")
  add_dependencies(tst_ui_${name} hilbench)
  add_test(NAME ui_${name} COMMAND tst_ui_${name})
  set_tests_properties(ui_${name} PROPERTIES TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

hil_ui_test(parameters)
hil_ui_test(run_controls)
hil_ui_test(live_gain)
hil_ui_test(files)
hil_ui_test(errors)
hil_ui_test(plots)
hil_ui_test(screenshot)
