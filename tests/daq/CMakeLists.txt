# Qt Test suites for daq/ (hil::daq): tst_daq_NAME.cpp as CTest daq_NAME.
# Enabled from tests/CMakeLists.txt with: add_subdirectory(daq)
function(hil_daq_test name)
  hil_add_test(daq_${name} hil::daq tst_daq_${name}.cpp ${ARGN})
  set_tests_properties(daq_${name} PROPERTIES TIMEOUT 60)
endfunction()

hil_daq_test(channel)
hil_daq_test(channel_map)
hil_daq_test(sim_signal_path ${HIL_TEST_SUPPORT}/alloc_counter.cpp)
hil_daq_test(udp_datagram)
hil_daq_test(udp_link ${HIL_TEST_SUPPORT}/alloc_counter.cpp)

# The comedi backend in-process, against the emulated board (tests/support/comedi_emulator).
hil_daq_test(comedi_io ${HIL_TEST_SUPPORT}/alloc_counter.cpp)
set(HIL_EMU_IO_DIR ${CMAKE_CURRENT_BINARY_DIR}/emu_io)
file(MAKE_DIRECTORY ${HIL_EMU_IO_DIR})
file(CONFIGURE OUTPUT ${HIL_EMU_IO_DIR}/board.desc @ONLY CONTENT [[
device @HIL_EMU_IO_DIR@/comedi0 driver=hil_emulator board=emu-loopback-16
subdevice ai channels=4 bits=16 ranges=-10:10
subdevice ao channels=2 bits=16 ranges=-10:10
wire @HIL_EMU_IO_DIR@/comedi0 ao 0 -> @HIL_EMU_IO_DIR@/comedi0 ai 0
wire @HIL_EMU_IO_DIR@/comedi0 ao 1 -> @HIL_EMU_IO_DIR@/comedi0 ai 1
]])
target_compile_definitions(tst_daq_comedi_io PRIVATE HIL_EMU_DEVICE="${HIL_EMU_IO_DIR}/comedi0")
add_dependencies(tst_daq_comedi_io hil_comedi_emulator)
set_tests_properties(daq_comedi_io PROPERTIES ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen;LD_PRELOAD=$<TARGET_FILE:hil_comedi_emulator>;HIL_COMEDI_EMULATOR=${HIL_EMU_IO_DIR}/board.desc;ASAN_OPTIONS=verify_asan_link_order=0")
