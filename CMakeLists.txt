cmake_minimum_required(VERSION 3.25)
project(hilbench VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HILBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HILBENCH_TSAN "Build with ThreadSanitizer" OFF)
option(HILBENCH_BUILD_GUI "Build the Qt Widgets workbench" ON)
option(HILBENCH_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HILBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HILBENCH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()
if(HILBENCH_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(GSL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core Test)

enable_testing()

# The version and the git revision of the build (`hilbench --version`, the About box): a
# header rewritten at every build only when the revision changed (cmake/git_revision.cmake).
set(git_revision_header ${PROJECT_BINARY_DIR}/generated/git_revision.h)
add_custom_target(hil_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_revision_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${git_revision_header}
  COMMENT "git revision for hilbench --version")
add_library(hil_version INTERFACE)
add_dependencies(hil_version hil_git_revision)
target_include_directories(hil_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(hil_version INTERFACE HILBENCH_VERSION="${PROJECT_VERSION}")

# The rooms, lowest first: ui -> rt_worker -> daq -> core (CONTRIBUTING.md). Every target adds
# the project's root as its one include root, so headers are named by room: "core/sample.h".
add_subdirectory(core)
add_subdirectory(daq)
add_subdirectory(fmi)
add_subdirectory(rt_worker)
add_subdirectory(ui)  # returns at once with HILBENCH_BUILD_GUI=OFF
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(resources)  # the desktop file, the icon and the man page (cmake --install)
include(cmake/packaging.cmake)  # CPack: the .deb
