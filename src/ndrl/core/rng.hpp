// Seeded random streams. One config seed fans out into named, independent streams, so that
// adding a consumer never shifts the numbers another component sees.
//
// The generator is xoshiro256** seeded through splitmix64; the distributions are our own (not
// <random>'s, whose normal and uniform algorithms differ between standard libraries), so the
// same seed gives the same numbers on every platform.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace ndrl {

// 64-bit FNV-1a of a stream name; stable across platforms and releases.
std::uint64_t stream_hash(std::string_view name);

class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed = 0);

  // A new stream derived from (seed, name): independent of the parent's position.
  static Rng derive(std::uint64_t seed, std::string_view name);
  // The seed of the stream derived from (seed, name): its first draw, for seeding another
  // generator (LibTorch's, an env's) from a named stream.
  static std::uint64_t derive_seed(std::uint64_t seed, std::string_view name) { return derive(seed, name).next_u64(); }
  // A child stream derived from this stream's seed and a name (does not advance this stream).
  Rng split(std::string_view name) const;

  std::uint64_t seed() const { return seed_; }

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), without modulo bias. n must be > 0.
  std::uint64_t below(std::uint64_t n);
  // Standard normal (Marsaglia polar method; the spare is kept, so draws come in pairs).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  // Full state, for checkpoints: restoring it continues the stream exactly.
  struct Snapshot {
    State state;
    std::uint64_t seed;
    double spare;
    bool has_spare;
  };
  Snapshot snapshot() const { return {state_, seed_, spare_, has_spare_}; }
  void restore(const Snapshot& s);

 private:
  State state_{};
  std::uint64_t seed_ = 0;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ndrl
