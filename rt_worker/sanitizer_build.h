#pragma once
// True in an AddressSanitizer or ThreadSanitizer build. Their interceptors make mlockall a
// no-op (their shadow memory cannot be locked) and their instrumentation needs deeper stacks,
// so the loop neither locks memory nor limits thread stacks there.

namespace hil::rt {

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif

}  // namespace hil::rt
