#pragma once
// Whether this build is instrumented by a sanitizer (the asan and tsan presets, tools/sanitize.sh).
// A CPU-time budget holds for the release build only: under ASan our code runs several times
// slower, under TSan more. Tests of such a budget still run their code there (what the sanitizer
// checks) and print the time, then skip the bound, saying why.

namespace followsim::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)  // gcc
inline constexpr bool kInstrumentedBuild = true;
#elif defined(__has_feature)  // clang
inline constexpr bool kInstrumentedBuild = __has_feature(address_sanitizer) || __has_feature(thread_sanitizer);
#else
inline constexpr bool kInstrumentedBuild = false;
#endif

inline constexpr const char* kNoBudgetWhenInstrumented =
    "a CPU-time budget of the release build; this build is instrumented by a sanitizer";

}  // namespace followsim::test
