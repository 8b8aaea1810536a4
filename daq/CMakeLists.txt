# hil_daq: DAQ channels, card profiles, the sensor/command wiring, the simulated DAQ backend and
# the UDP link of the split HIL setup, and real boards through Comedi. C++ standard library,
# POSIX sockets, libsodium (the link's HMAC) and comedilib only (no Qt).
add_library(hil_daq STATIC
  card_front_end.cpp
  card_profile.cpp
  channel.cpp
  channel_map.cpp
  comedi_board.cpp
  comedi_io.cpp
  comedi_signal_path.cpp
  comedi_wiring.cpp
  gaussian_noise.cpp
  latency_histogram.cpp
  link_key.cpp
  sensor_frame.cpp
  signal_path_factory.cpp
  sim_signal_path.cpp
  udp_datagram.cpp
  udp_link.cpp
  validation.cpp
)
add_library(hil::daq ALIAS hil_daq)
target_compile_features(hil_daq PUBLIC cxx_std_20)
# Headers are included as "daq/..." and "core/..." from the repository root.
target_include_directories(hil_daq PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hil_daq PUBLIC hil::core)
# The split HIL link's authentication (crypto_auth) and session ids (randombytes).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(hil_daq PRIVATE PkgConfig::SODIUM)
# Real boards: comedilib (Debian's libcomedi-dev), the shared library, so the tests' emulated
# board (tests/support/comedi_emulator) can stand in for the kernel driver under LD_PRELOAD.
pkg_check_modules(COMEDI REQUIRED IMPORTED_TARGET comedilib)
target_link_libraries(hil_daq PUBLIC PkgConfig::COMEDI)
