// How much lighter the heaviest tests are under AddressSanitizer (the asan preset, which CI runs
// on every submission after the release build of the same commit).
//
// ASan + UBSan make the referee's sampling 5-10x slower, and the model tests spend most of their
// time there (500,000 samples per level). The sanitizer stage is there to find memory errors and
// undefined behaviour, which do not depend on how many points are sampled, so under ASan those
// tests sample kSanitizerSampleDivisor times fewer points. Every check still runs — the same
// simplification, the same levels, measured ≤ bound, the topology — only the referee's estimate
// is coarser (it can only under-estimate the true distance, so a coarser one is a weaker check,
// never a false failure). The release stage runs them at full density.
//
// BOUNDLOD_TEST_SAMPLE_DIVISOR=N overrides the divisor (1: full density under ASan too).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <string>

namespace boundlod::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

inline constexpr std::size_t kSanitizerSampleDivisor = 10;

// The referee's sample count for a test that asks for `samples` in the release build.
inline std::size_t referee_samples(std::size_t samples) {
  std::size_t divisor = kUnderAddressSanitizer ? kSanitizerSampleDivisor : 1;
  if (const char* env = std::getenv("BOUNDLOD_TEST_SAMPLE_DIVISOR")) divisor = std::stoul(env);
  return divisor > 1 ? samples / divisor : samples;
}

}  // namespace boundlod::test
