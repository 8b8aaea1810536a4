# hil_comedi_emulator: emulated Comedi boards as an LD_PRELOAD library, so Debian's unmodified
# comedilib runs against them in tests (README.md). Its own tests, both through the real
# comedilib: daq_comedi_emulator (tst_comedi_emulator.c) and daq_comedi_board_info (Debian's
# comedi_board_info against an emulated board). Needs comedi.h and comedilib's pkg-config file
# (libcomedi-dev); without them nothing here is built.
enable_language(C)
set(CMAKE_AUTOMOC OFF) # plain C: nothing for moc (tests/ turns it on)

find_package(Threads REQUIRED)
find_path(HIL_COMEDI_INCLUDE_DIR comedi.h)
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(HIL_EMU_COMEDILIB IMPORTED_TARGET comedilib)
endif()
if(NOT HIL_COMEDI_INCLUDE_DIR OR NOT HIL_EMU_COMEDILIB_FOUND)
  message(STATUS "comedi emulator: no comedi.h or comedilib (libcomedi-dev): not built")
  return()
endif()

# The library. Never built with the sanitizers of HILBENCH_SANITIZE / _TSAN / _FUZZ: it is
# preloaded into uninstrumented programs too (comedi_board_info), where an instrumented one
# stops at start ("ASan runtime does not come first"). Its own memory checks: README.md.
add_library(hil_comedi_emulator MODULE comedi_emulator.c)
set_target_properties(hil_comedi_emulator PROPERTIES
  C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS ON
  COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic" # replaces the directory's, sanitizers included
  LINK_OPTIONS "")
target_include_directories(hil_comedi_emulator PRIVATE ${HIL_COMEDI_INCLUDE_DIR})
target_link_libraries(hil_comedi_emulator PRIVATE ${CMAKE_DL_LIBS} m)

# The description the tests run against: two boards, wires, inputs, a denied device. The test
# program relies on exactly this (devices DIR/comedi0, comedi1, comedi2 beside the file).
set(HIL_EMU_DIR ${CMAKE_CURRENT_BINARY_DIR}/emu)
file(MAKE_DIRECTORY ${HIL_EMU_DIR})
file(CONFIGURE OUTPUT ${HIL_EMU_DIR}/board.desc @ONLY CONTENT [[
# Written by tests/support/comedi_emulator/CMakeLists.txt for tst_comedi_emulator.
state @HIL_EMU_DIR@/emu.state
device @HIL_EMU_DIR@/comedi0 driver=hil_emulator board=emu-pci-16
subdevice ai channels=16 bits=16 ranges=-10:10,-5:5,-1:1,0:10 arefs=ground,common,diff
subdevice ao channels=4 bits=16 ranges=-10:10,0:10
subdevice dio channels=8
device @HIL_EMU_DIR@/comedi1 driver=hil_emulator board=emu-pci-12
subdevice ai channels=8 bits=12 ranges=-10:10
subdevice ao channels=2 bits=12 ranges=-10:10
wire @HIL_EMU_DIR@/comedi0 ao 0 -> @HIL_EMU_DIR@/comedi1 ai 3   # the cable between the boards
wire @HIL_EMU_DIR@/comedi0 ao 1 -> @HIL_EMU_DIR@/comedi0 ai 1   # a loopback on one board
input @HIL_EMU_DIR@/comedi0 ai 5 volts=0.25 noise_V=0.001 seed=7
input @HIL_EMU_DIR@/comedi1 ai 5 volts=2.5
access @HIL_EMU_DIR@/comedi2 denied
]])

# An ASan host (HILBENCH_SANITIZE builds the test program so) refuses a preloaded library
# unless told not to check the order; harmless elsewhere.
set(HIL_EMU_ENV "LD_PRELOAD=$<TARGET_FILE:hil_comedi_emulator>"
  "ASAN_OPTIONS=verify_asan_link_order=0")

add_executable(tst_daq_comedi_emulator tst_comedi_emulator.c)
set_target_properties(tst_daq_comedi_emulator PROPERTIES
  C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS ON)
target_include_directories(tst_daq_comedi_emulator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT CMAKE_C_COMPILER_ID STREQUAL CMAKE_CXX_COMPILER_ID) # e.g. fuzz.sh's clang++ beside gcc:
  set_target_properties(tst_daq_comedi_emulator PROPERTIES # clang-only flags would not do
    COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic" LINK_OPTIONS "")
endif()
target_link_libraries(tst_daq_comedi_emulator PRIVATE PkgConfig::HIL_EMU_COMEDILIB m
  Threads::Threads)
add_dependencies(tst_daq_comedi_emulator hil_comedi_emulator)
add_test(NAME daq_comedi_emulator COMMAND tst_daq_comedi_emulator)
set_tests_properties(daq_comedi_emulator PROPERTIES
  ENVIRONMENT "${HIL_EMU_ENV};HIL_COMEDI_EMULATOR=${HIL_EMU_DIR}/board.desc"
  TIMEOUT 120 LABELS unit)

# Debian's own tool against an emulated board (its own description: no state file, so the
# state is private to the process and the test shares nothing with daq_comedi_emulator).
find_program(HIL_COMEDI_BOARD_INFO comedi_board_info)
if(HIL_COMEDI_BOARD_INFO)
  set(HIL_EMU_INFO_DIR ${CMAKE_CURRENT_BINARY_DIR}/emu_info)
  file(MAKE_DIRECTORY ${HIL_EMU_INFO_DIR})
  file(CONFIGURE OUTPUT ${HIL_EMU_INFO_DIR}/board.desc @ONLY CONTENT [[
device @HIL_EMU_INFO_DIR@/comedi0 driver=hil_emulator board=emu-pci-16
subdevice ai channels=16 bits=16 ranges=-10:10,-5:5,-1:1,0:10 arefs=ground,common,diff
subdevice ao channels=4 bits=16 ranges=-10:10,0:10
subdevice dio channels=8
]])
  add_test(NAME daq_comedi_board_info
    COMMAND ${HIL_COMEDI_BOARD_INFO} -v ${HIL_EMU_INFO_DIR}/comedi0)
  set_tests_properties(daq_comedi_board_info PROPERTIES
    ENVIRONMENT "${HIL_EMU_ENV};HIL_COMEDI_EMULATOR=${HIL_EMU_INFO_DIR}/board.desc"
    PASS_REGULAR_EXPRESSION "driver name: hil_emulator[\r\n]+  board name: emu-pci-16"
    TIMEOUT 60 LABELS unit)
else()
  message(STATUS "comedi emulator: no comedi_board_info (libcomedi-dev): daq_comedi_board_info left out")
endif()
