#pragma once
// Space-filling designs of a sweep: points of the unit cube [0, 1)^d (their mapping to
// parameter values, the "ranges", is the sweep's: sim/design.hpp).
//
// Methods (all reproducible from the sweep's seed; the random ones draw from the
// des::RandomStreams stream "sweep/design" of (seed, run 0)):
//   sobol   Sobol' points from Boost.Random's sobol engine (Joe and Kuo 2008 direction
//           numbers, Gray-code order; Boost skips the all-zero first point). Optional
//           randomisation `scramble`:
//             "none"           the plain sequence (default; the seed does not matter)
//             "digital_shift"  every coordinate's 64-bit integer XOR-ed with a random word
//                              per dimension (keeps the net's stratification)
//             "random_shift"   Cranley-Patterson rotation: u + s (mod 1), s per dimension
//           Balance properties hold for sample counts that are powers of two.
//   lhs     Latin hypercube: per dimension a random permutation of the N strata and a
//           uniform position inside each stratum.
//   random  independent uniform points.
//   morris  Morris one-at-a-time trajectories on a p-level grid: drawn by
//           morris_trajectories (analysis/morris.hpp), not by unit_points.
//
// Saltelli scheme (sensitivity analysis, Saltelli et al. 2010): a 2d-dimensional design of
// N points is split into matrices A (its first d columns) and B (its last d); the runs are
// A, B and, for each key i, A_B^i (A with column i taken from B): N x (d + 2) rows,
// laid out sample-major: row k * (d + 2) + 0 is A_k, + 1 is B_k, + 2 + i is (A_B^i)_k.
//
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gremlins::analysis {

enum class DesignMethod { kSobol, kLhs, kRandom, kMorris };
enum class Scramble { kNone, kDigitalShift, kRandomShift };

const char* to_string(DesignMethod m);
const char* to_string(Scramble s);
// Largest number of unit-cube coordinates a design may hold (samples x columns): 2^25,
// 256 MB of doubles.
inline constexpr std::uint64_t kMaxDesignCoordinates = std::uint64_t{1} << 25;
// Boost's default Sobol table covers this many dimensions.
inline constexpr std::size_t kMaxSobolDimensions = 3667;

// n points of [0, 1)^dims, row-major (point k's coordinate j at k * dims + j).
// Preconditions: dims <= kMaxSobolDimensions for sobol, n * dims <= kMaxDesignCoordinates;
// method is not morris (std::invalid_argument).
std::vector<double> unit_points(DesignMethod method, Scramble scramble, std::size_t n,
                                std::size_t dims, std::uint64_t seed);

// The unit-cube row r (d coordinates) of a Saltelli scheme built on `points` (n x 2d).
void saltelli_row(const std::vector<double>& points, std::size_t d, std::size_t r, double* out);

}  // namespace gremlins::analysis
