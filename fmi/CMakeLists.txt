# fmi/: FMI 2.0. The exported joint (a shared library of core's plant, no Qt, no GSL) and the
# importer (a foreign FMU as a plant).

# The joint FMU's binary: core's plant sources compiled again as position-independent code,
# with only the fmi2* functions visible and the C++ runtime linked in, so the FMU needs nothing
# but libc and libm on the importing machine (tst_fmi_export checks with readelf).
add_library(hil_joint_fmu MODULE
  joint_fmu.cpp
  ${PROJECT_SOURCE_DIR}/core/plant_model.cpp
  ${PROJECT_SOURCE_DIR}/core/parameters.cpp
  ${PROJECT_SOURCE_DIR}/core/kinematics.cpp
  ${PROJECT_SOURCE_DIR}/core/format.cpp
  ${PROJECT_SOURCE_DIR}/core/rk4_integrator.cpp
)
target_include_directories(hil_joint_fmu PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hil_joint_fmu PRIVATE Eigen3::Eigen)
set_target_properties(hil_joint_fmu PROPERTIES
  PREFIX "" OUTPUT_NAME hilbench_joint
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fmi
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
target_link_options(hil_joint_fmu PRIVATE -Wl,--exclude-libs,ALL
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/joint_fmu.map -s)
set_property(TARGET hil_joint_fmu APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/joint_fmu.map)
if(NOT HILBENCH_SANITIZE AND NOT HILBENCH_TSAN AND NOT HILBENCH_FUZZ)
  # The shipped binary carries its C++ runtime. Sanitizer builds link the shared one instead:
  # their runtime comes from the executable that loads the FMU, and a static libstdc++'s
  # exception pool (72 KiB, allocated at load) is lost at every dlclose, which LeakSanitizer
  # rightly reports (docs/fmi.md says so for the shipped binary).
  target_link_options(hil_joint_fmu PRIVATE -static-libstdc++ -static-libgcc -Wl,--no-undefined)
endif()
set(HIL_JOINT_FMU_BINARY ${PROJECT_BINARY_DIR}/fmi/hilbench_joint.so PARENT_SCOPE)

# The importer: a foreign FMU as the plant (fmu_plant.h), with libzip, libxml2 and dlopen.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
add_library(hil_fmi STATIC
  zip_archive.cpp
  model_description.cpp
  fmu_package.cpp
  fmu_plant.cpp
)
add_library(hil::fmi ALIAS hil_fmi)
target_link_libraries(hil_fmi PUBLIC hil::core PRIVATE PkgConfig::LIBZIP PkgConfig::LIBXML2
  ${CMAKE_DL_LIBS})
