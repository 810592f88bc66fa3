#pragma once
/// \file
/// \brief Whether this test binary is the sanitizer build (scripts/test-sanitizers: clang with
/// AddressSanitizer and UndefinedBehaviorSanitizer, tests/CMakeLists defines
/// MULTIGOAL_TEST_SANITIZED there).
///
/// Instrumented code runs 10 to 50 times slower than the Release build (the optimiser's tests
/// the most: 15 to 48 times, its Eigen kernels no longer inlined). A test that repeats one piece of
/// work many times may take a smaller count in that build, stated and measured beside the count;
/// what it asserts stays.

namespace multigoal::tests {

#if defined(MULTIGOAL_TEST_SANITIZED)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace multigoal::tests
