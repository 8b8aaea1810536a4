#pragma once

#include <cstdint>

// Counts calls of the global operator new (replaced in alloc_counter.cpp) while armed, to prove
// that a hot path does not allocate. Link alloc_counter.cpp into the test executable.
namespace hil::daq::test {

class AllocationCounter {
  public:
    AllocationCounter();   // arms the counter, from zero
    ~AllocationCounter();  // disarms it
    AllocationCounter(const AllocationCounter&) = delete;
    AllocationCounter& operator=(const AllocationCounter&) = delete;
    std::uint64_t count() const;
};

}  // namespace hil::daq::test
