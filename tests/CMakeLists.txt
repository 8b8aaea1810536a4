# One Qt Test suite per area, each run by CTest.
set(CMAKE_AUTOMOC ON)

function(hil_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hil::app Qt6::Test)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

hil_add_test(core_kinematics core/test_kinematics.cpp)
hil_add_test(core_plant core/test_plant.cpp)
hil_add_test(core_integrators core/test_integrators.cpp)
hil_add_test(core_controllers core/test_controllers.cpp)
hil_add_test(core_references core/test_references.cpp)
