// Internal to the core (superquadric.cpp, pair_batch.cpp): the tables and the core of
// intRoot (superquadric.h), w^(1/k) for integer k without libm. superquadric.cpp builds the
// tables and explains the method; the batched solves (pair_batch.cpp) call the same core per
// lane, so that their support points have the same bits as Superquadric::support's.
#pragma once

#include <cstdint>
#include <cstring>

namespace domino_sim {
namespace core {
namespace detail {

constexpr int kMaxRoot = 64;
constexpr int kCells = 64;      // cells of the mantissa m in [1, 2): its top 6 bits
constexpr int kCellShift = 46;  // 52 - 6
constexpr int kDivBias = 1100;  // E + k kDivBias >= 0 for every exponent E >= -1086
constexpr std::uint64_t kMantMask = 0x000FFFFFFFFFFFFFull;

inline std::uint64_t toBits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline double fromBits(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// cell centres c_j = 1 + (j + 1/2)/64 (exact) and their reciprocals (rounded once)
struct Cells {
  double c[kCells], inv[kCells];
  constexpr Cells() : c(), inv() {
    for (int j = 0; j < kCells; ++j) {
      c[j] = 1.0 + (j + 0.5) / kCells;
      inv[j] = 1.0 / c[j];
    }
  }
};
inline constexpr Cells kCell;

/// One table value v ~ a^(1/k) with 26 significant bits and rho = a / v^k - 1.
struct RootEntry {
  double v, rho;
};

struct IntRootK {
  int k;
  std::uint64_t magic;     ///< ceil(2^32 / k): floor(n / k) = (n magic) >> 32 for 0 <= n < 2^26
  double b[7];             ///< C(1/k, n), n = 1..7: (1 + G)^(1/k) = 1 + sum b_n G^n + ...
  RootEntry cell[kCells];  ///< c_j^(1/k)
  RootEntry p2[kMaxRoot];  ///< 2^(r/k), r = 0..k-1
};

/// w is a positive normal number (w - 2^-1022 below 2^1024 - 2^-1022 as bits): rootCore applies
inline bool rootNormal(std::uint64_t b) {
  return b - 0x0010000000000000ull < 0x7FE0000000000000ull;
}

// w^(1/k) for w = (1 + mant 2^-52) 2^E, E >= -1086, k >= 2 (the result is then normal).
// The integer parts are in 64 bits (exact either way), so that a loop over SIMD lanes
// vectorizes; a k = 1 table (magic 2^32) gives a wrong value but reads within the tables.
__attribute__((always_inline)) inline double rootCore(std::uint64_t mant, std::int64_t E,
                                                      const IntRootK& R) {
  const std::int64_t k = R.k;
  const auto n = static_cast<std::uint64_t>(E + kDivBias * k);  // < 2^17
  const std::uint64_t qb = (n * R.magic) >> 32;                   // floor(n / k); n magic < 2^49
  const std::int64_t r = static_cast<std::int64_t>(n - qb * k) & (kMaxRoot - 1);  // E = k q + r
  const std::int64_t q = static_cast<std::int64_t>(qb) - kDivBias;
  const double m = fromBits(mant | 0x3FF0000000000000ull);  // [1, 2)
  const std::int64_t j = static_cast<std::int64_t>(mant >> kCellShift);
  const double g = (m - kCell.c[j]) * kCell.inv[j];  // m = c_j (1 + g); m - c_j is exact
  const RootEntry& P = R.p2[r];
  const RootEntry& C = R.cell[j];
  const double a = P.rho + C.rho + P.rho * C.rho;  // (1 + rho_r)(1 + rho_j) - 1
  const double G = (g + a) + g * a;                // (1 + g)(1 + a) - 1
  const double G2 = G * G, G4 = G2 * G2;
  const double S = G * (((R.b[0] + G * R.b[1]) + G2 * (R.b[2] + G * R.b[3])) +
                        G4 * ((R.b[4] + G * R.b[5]) + G2 * R.b[6]));
  const double T = P.v * C.v;  // exact: 26 + 26 significant bits
  return (T + T * S) * fromBits(static_cast<std::uint64_t>(q + 1023) << 52);
}

}  // namespace detail
}  // namespace core
}  // namespace domino_sim
