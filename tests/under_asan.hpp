// SPAX_UNDER_ASAN is defined when AddressSanitizer instruments the build (gcc's macro, or clang's
// feature test): resident-memory limits do not apply there, as ASan's shadow memory and
// quarantine are not the program's.
#pragma once
#if defined(__SANITIZE_ADDRESS__)
#define SPAX_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPAX_UNDER_ASAN 1
#endif
#endif

#include <cstdio>

// For a memory check's main(): under ASan, says so and returns 77, which CTest (SKIP_RETURN_CODE)
// reports as skipped.
#ifdef SPAX_UNDER_ASAN
#define SPAX_SKIP_MEMORY_CHECK_UNDER_ASAN() \
  do { \
    std::printf("skipped: resident memory is not measurable under AddressSanitizer\n"); \
    return 77; \
  } while (0)
#else
#define SPAX_SKIP_MEMORY_CHECK_UNDER_ASAN() \
  do { \
  } while (0)
#endif
