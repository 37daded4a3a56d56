#include "analysis/design.hpp"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <stdexcept>

#include "des/random_streams.hpp"

namespace gremlins::analysis {

namespace {

constexpr double kTwoPowMinus53 = 0x1p-53;

double unit_from_bits(std::uint64_t v) {
  return static_cast<double>(v >> 11) * kTwoPowMinus53;
}

// A uniform index in [0, n) from one 64-bit draw (multiply-high, Lemire 2019, no rejection:
// the bias of at most n / 2^64 is immaterial here).
std::uint64_t bounded(std::uint64_t draw, std::uint64_t n) {
  return static_cast<std::uint64_t>((static_cast<unsigned __int128>(draw) * n) >> 64);
}

}  // namespace

const char* to_string(DesignMethod m) {
  switch (m) {
    case DesignMethod::kSobol:
      return "sobol";
    case DesignMethod::kLhs:
      return "lhs";
    case DesignMethod::kRandom:
      return "random";
    case DesignMethod::kMorris:
      return "morris";
  }
  return "?";
}

const char* to_string(Scramble s) {
  switch (s) {
    case Scramble::kNone:
      return "none";
    case Scramble::kDigitalShift:
      return "digital_shift";
    case Scramble::kRandomShift:
      return "random_shift";
  }
  return "?";
}

std::vector<double> unit_points(DesignMethod method, Scramble scramble, std::size_t n,
                                std::size_t dims, std::uint64_t seed) {
  std::vector<double> out(n * dims);
  if (n == 0 || dims == 0) return out;
  auto rng = des::RandomStreams(seed, 0).stream("sweep/design");
  switch (method) {
    case DesignMethod::kSobol: {
      boost::random::sobol engine(dims);
      std::vector<std::uint64_t> shift(dims, 0);
      if (scramble != Scramble::kNone) {
        for (auto& s : shift) s = rng();
      }
      for (std::size_t k = 0; k < n; ++k) {
        for (std::size_t j = 0; j < dims; ++j) {
          std::uint64_t v = engine();
          double u = 0;
          if (scramble == Scramble::kDigitalShift) {
            u = unit_from_bits(v ^ shift[j]);
          } else {
            u = unit_from_bits(v);
            if (scramble == Scramble::kRandomShift) {
              u += unit_from_bits(shift[j]);
              if (u >= 1) u -= 1;
            }
          }
          out[k * dims + j] = u;
        }
      }
      break;
    }
    case DesignMethod::kLhs: {
      std::vector<std::uint64_t> perm(n);
      for (std::size_t j = 0; j < dims; ++j) {
        for (std::size_t k = 0; k < n; ++k) perm[k] = k;
        for (std::size_t k = n; k-- > 1;) std::swap(perm[k], perm[bounded(rng(), k + 1)]);
        for (std::size_t k = 0; k < n; ++k) {
          const double u =
              (static_cast<double>(perm[k]) + unit_from_bits(rng())) / static_cast<double>(n);
          out[k * dims + j] = std::min(u, std::nextafter(1.0, 0.0));
        }
      }
      break;
    }
    case DesignMethod::kRandom:
      for (auto& u : out) u = unit_from_bits(rng());
      break;
    case DesignMethod::kMorris:
      throw std::invalid_argument("unit_points: Morris trajectories come from morris_trajectories");
  }
  return out;
}

void saltelli_row(const std::vector<double>& points, std::size_t d, std::size_t r, double* out) {
  const std::size_t k = r / (d + 2), block = r % (d + 2);
  const double* a = points.data() + k * 2 * d;
  const double* b = a + d;
  for (std::size_t j = 0; j < d; ++j) out[j] = block == 1 ? b[j] : a[j];
  if (block >= 2) out[block - 2] = b[block - 2];
}

}  // namespace gremlins::analysis
