# libFuzzer targets (scripts/fuzz.sh builds them with clang into build-fuzz; not part of CI).
# Each links the project's libraries, themselves built with -fsanitize=fuzzer-no-link,address.
foreach(target config set trajectory datagram spec results)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE hil::app)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
endforeach()
# The datagram target computes true tags itself (libsodium, as daq/ does).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(fuzz_datagram PRIVATE PkgConfig::FUZZ_SODIUM)
