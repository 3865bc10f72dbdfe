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
