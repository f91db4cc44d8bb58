// A 64-bit key mixer for the hash tables of the broad phase and the contact cache. Their
// keys pack two 32-bit indices, and std::hash of an integer is the identity, whose low bits
// (all a power-of-two table looks at) would be the second index alone: every cell of a row
// along x, or every pair with the same second body, would land in one bucket.
#pragma once

#include <cstddef>
#include <cstdint>

namespace domino_sim {
namespace core {

/// The splitmix64 finalizer: every input bit affects every output bit.
struct MixHash {
  std::size_t operator()(std::uint64_t k) const noexcept {
    k ^= k >> 30;
    k *= 0xbf58476d1ce4e5b9ull;
    k ^= k >> 27;
    k *= 0x94d049bb133111ebull;
    k ^= k >> 31;
    return static_cast<std::size_t>(k);
  }
};

}  // namespace core
}  // namespace domino_sim
