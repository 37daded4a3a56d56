#include "phy/data_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "phy/noise.hpp"

namespace gremlins::phy {

SlicerCoefficients SlicerCoefficients::make(double cell_s, double tau_s, bool rc) {
  SlicerCoefficients k;
  k.rc = rc;
  if (rc && tau_s > 0) {
    k.alpha = -std::expm1(-cell_s / tau_s);
    k.alpha_half = -std::expm1(-cell_s / (2 * tau_s));
  }
  return k;
}

namespace {
// clamp(lround(x), 0, 255) without the library call: for 0 <= x < 256, lround rounds half
// away from zero, i.e. up, and x - trunc(x) is exact; below 0 (and NaN) the clamp gives 0.
inline std::uint8_t quantise(double x) {
  if (!(x >= 0)) return 0;
  if (x >= 255.5) return 255;
  const auto i = static_cast<int>(x);
  return static_cast<std::uint8_t>(i + (x - static_cast<double>(i) >= 0.5 ? 1 : 0));
}
}  // namespace

namespace {
void init_track(SlicerTrack& t, std::int64_t n, std::int64_t start_cell, double theta0) {
  t.start_cell = start_cell;
  t.theta0 = theta0;
  t.theta.resize(static_cast<std::size_t>(std::max<std::int64_t>(n - start_cell, 0) + 1));
  t.q.assign(static_cast<std::size_t>(n), 255);
  t.block_qmin.assign(static_cast<std::size_t>((n + kBlock - 1) / kBlock), 255);
}

void finish_track(SlicerTrack& t, double th) {
  t.theta.back() = static_cast<float>(th);
  t.tail_qmin = t.block_qmin;
  for (std::size_t b = t.tail_qmin.size(); b-- > 1;)
    t.tail_qmin[b - 1] = std::min(t.tail_qmin[b - 1], t.tail_qmin[b]);
}

// W tracks over the same cells at once (rc slicer). Each lane does the model's arithmetic
// in the model's order; the lanes are independent, so their threshold chains (the loop's
// critical path) overlap. Local pointers and values: the byte stores may alias anything,
// so nothing is read back through the tracks inside the loop.
template <int W>
void fill_rc(const BitVector& clean, std::int64_t start_cell, const double* theta0,
             const SlicerCoefficients& k, SlicerTrack* const* t) {
  const auto n = static_cast<std::int64_t>(clean.size());
  const std::uint64_t* w = clean.words().data();
  float* th_out[W];
  std::uint8_t* q[W];
  std::uint8_t* bq[W];
  double th[W];
  for (int i = 0; i < W; ++i) {
    init_track(*t[i], n, start_cell, theta0[i]);
    th_out[i] = t[i]->theta.data();
    q[i] = t[i]->q.data();
    bq[i] = t[i]->block_qmin.data();
    th[i] = theta0[i];
  }
  const double alpha = k.alpha, alpha_half = k.alpha_half;
  std::int64_t c = start_cell;
  while (c < n) {
    const std::int64_t b = c / kBlock;
    const std::int64_t end = std::min(n, (b + 1) * kBlock);
    std::uint8_t qmin[W];
    for (int i = 0; i < W; ++i) qmin[i] = 255;
    for (; c < end; ++c) {
      const double x = ((w[c >> 6] >> (c & 63)) & 1u) ? 1.0 : 0.0;
      for (int i = 0; i < W; ++i) {
        th_out[i][c - start_cell] = static_cast<float>(th[i]);
        const double mid = th[i] + alpha_half * (x - th[i]);
        const double m = x > 0 ? 1.0 - mid : mid;
        th[i] += alpha * (x - th[i]);
        const std::uint8_t qc = quantise(m * 256.0);
        q[i][c] = qc;
        qmin[i] = std::min(qmin[i], qc);
      }
    }
    for (int i = 0; i < W; ++i) bq[i][b] = qmin[i];
  }
  for (int i = 0; i < W; ++i) finish_track(*t[i], th[i]);
}
}  // namespace

SlicerTrack make_slicer_track(const BitVector& clean, std::int64_t start_cell, double theta0,
                              const SlicerCoefficients& k) {
  SlicerTrack t;
  fill_slicer_track(t, clean, start_cell, theta0, k);
  return t;
}

void fill_slicer_track(SlicerTrack& t, const BitVector& clean, std::int64_t start_cell,
                       double theta0, const SlicerCoefficients& k) {
  if (k.rc) {
    SlicerTrack* p = &t;
    fill_rc<1>(clean, start_cell, &theta0, k, &p);
    return;
  }
  // Ideal slicer: margin 1/2 everywhere, the threshold never moves.
  const auto n = static_cast<std::int64_t>(clean.size());
  init_track(t, n, start_cell, theta0);
  const std::uint8_t qc = quantise(0.5 * 256.0);
  for (std::int64_t c = start_cell; c < n; ++c) {
    t.theta[static_cast<std::size_t>(c - start_cell)] = static_cast<float>(theta0);
    t.q[static_cast<std::size_t>(c)] = qc;
    t.block_qmin[static_cast<std::size_t>(c / kBlock)] = qc;
  }
  finish_track(t, theta0);
}

void make_slicer_tracks(const BitVector& clean, std::int64_t start_cell,
                        std::span<const double> theta0, const SlicerCoefficients& k,
                        std::span<SlicerTrack* const> out) {
  std::size_t i = 0;
  if (k.rc) {
    for (; i + 4 <= theta0.size(); i += 4)
      fill_rc<4>(clean, start_cell, theta0.data() + i, k, out.data() + i);
    if (i + 2 <= theta0.size()) {
      fill_rc<2>(clean, start_cell, theta0.data() + i, k, out.data() + i);
      i += 2;
    }
  }
  for (; i < theta0.size(); ++i) fill_slicer_track(*out[i], clean, start_cell, theta0[i], k);
}

double sigma_for_snr_db(double snr_eff_db) {
  if (std::isinf(snr_eff_db) && snr_eff_db > 0) return 0;
  return std::pow(10.0, -snr_eff_db / 20.0);
}

ErrorTable::ErrorTable(double sigma) : sigma_(sigma) {
  for (int q = 0; q < 256; ++q) {
    const double m = (q > 0 ? q : 0.5) / 256.0;  // bin 0 stands for its midpoint
    const double p = sigma > 0 ? q_function(m / sigma) : 0.0;
    block_[static_cast<std::size_t>(q)].p = p;
    thr32_[static_cast<std::size_t>(q)] =
        static_cast<std::uint64_t>(std::llround(std::ldexp(p, 32)));
    log1m_p_[static_cast<std::size_t>(q)] = std::log1p(-p);
    hazard_[static_cast<std::size_t>(q)] = -std::log1p(-p);
    const double none = std::pow(1.0 - p, static_cast<double>(kBlock));
    block_[static_cast<std::size_t>(q)].none =
        none >= 1.0 ? ~std::uint64_t{0} : static_cast<std::uint64_t>(std::ldexp(none, 64));
  }
  while (zero_from_ > 0 && !(block_[static_cast<std::size_t>(zero_from_ - 1)].p > 0)) --zero_from_;
}

void ErrorTable::apply(std::uint64_t* words, std::int64_t w0, const SlicerTrack& track,
                       std::int64_t from, std::int64_t to, std::uint64_t key) const {
  from = std::max(from, track.start_cell);
  if (from >= to) return;
  constexpr std::int64_t B = kBlock;
  // No block from here on can err (tail_qmin bounds them all): nothing is drawn.
  if (track.tail_qmin[static_cast<std::size_t>(from / B)] >= zero_from_) return;
  for (std::int64_t b = from / B; b <= (to - 1) / B; ++b) {
    const std::uint8_t qmin = track.block_qmin[static_cast<std::size_t>(b)];
    if (qmin >= zero_from_) continue;
    const BlockRow& row = block_[qmin];
    const double pmax = row.p;
    if (pmax <= 0) continue;
    std::uint64_t counter = static_cast<std::uint64_t>(b) << 6;
    const std::int64_t lo = std::max(from, b * B);
    const std::int64_t hi = std::min(to, (b + 1) * B);
    if (pmax > kDirectAbove) {
      // Many candidates expected: one 32-bit uniform per cell (two per hash).
      for (std::int64_t c = b * B; c < (b + 1) * B; c += 2) {
        const std::uint64_t r = detail::draw(key, counter++);
        for (int h = 0; h < 2; ++h) {
          const std::int64_t cc = c + h;
          if (cc < lo || cc >= hi) continue;
          const std::uint64_t u = (r >> (32 * h)) & 0xFFFFFFFFu;
          if (u < thr32_[track.q[static_cast<std::size_t>(cc)]])
            words[(cc >> 6) - w0] ^= std::uint64_t{1} << (cc & 63);
        }
      }
      continue;
    }
    std::uint64_t r = detail::draw(key, counter++);
    if (r < row.none) continue;  // no candidate in this block
    const double lg = log1m_p_[qmin];
    std::int64_t c = b * B;
    for (;;) {
      const double gap = lg < 0 ? std::floor(std::log(detail::unit_open0(r)) / lg) : 0.0;
      if (gap >= static_cast<double>(B)) break;
      c += static_cast<std::int64_t>(gap);
      if (c >= (b + 1) * B) break;
      if (c >= lo && c < hi) {
        const double p = block_[track.q[static_cast<std::size_t>(c)]].p;
        const double u = detail::unit_open0(detail::draw(key, counter++));
        if (u * pmax <= p) words[(c >> 6) - w0] ^= std::uint64_t{1} << (c & 63);
      } else {
        ++counter;
      }
      ++c;
      r = detail::draw(key, counter++);
    }
  }
}

void ErrorTable::apply_packet(std::uint64_t* words, std::int64_t w0, const SlicerTrack& track,
                              std::int64_t from, std::int64_t to, std::uint64_t key) const {
  from = std::max(from, track.start_cell);
  if (from >= to) return;
  constexpr std::int64_t B = kBlock;
  // Counters: per-cell uniforms of dense blocks at (block << 6) + i as in apply(); the
  // exponential and thinning draws from 2^62 on.
  std::uint64_t counter = std::uint64_t{1} << 62;
  auto exponential = [&] { return -std::log(detail::unit_open0(detail::draw(key, counter++))); };
  double e = -1;  // drawn at the first block that can hold an error
  for (std::int64_t b = from / B; b <= (to - 1) / B; ++b) {
    const std::int64_t lo = std::max(from, b * B);
    const std::uint8_t qtail = track.tail_qmin[static_cast<std::size_t>(b)];
    if (qtail >= zero_from_) return;  // no cell from here on can err
    const double ptail = block_[qtail].p;
    if (ptail <= 0) return;
    if (ptail <= kDirectAbove && ptail * static_cast<double>(to - lo) <= 1.0) {
      // The rest at the tail's bound: candidates at hazard -ln(1 - ptail) per cell.
      const double h = hazard_[qtail];
      if (e < 0) e = exponential();
      for (std::int64_t c = lo;;) {
        const double k = std::floor(e / h);
        if (k >= static_cast<double>(to - c)) return;
        c += static_cast<std::int64_t>(k);
        const double p = block_[track.q[static_cast<std::size_t>(c)]].p;
        const double u = detail::unit_open0(detail::draw(key, counter++));
        if (u * ptail <= p) words[(c >> 6) - w0] ^= std::uint64_t{1} << (c & 63);
        ++c;
        e = exponential();
      }
    }
    const std::uint8_t qmin = track.block_qmin[static_cast<std::size_t>(b)];
    if (qmin >= zero_from_) continue;
    const double pmax = block_[qmin].p;
    if (pmax <= 0) continue;
    const std::int64_t hi = std::min(to, (b + 1) * B);
    if (pmax > kDirectAbove) {
      std::uint64_t dc = static_cast<std::uint64_t>(b) << 6;
      for (std::int64_t c = lo; c < hi; c += 2) {
        const std::uint64_t r = detail::draw(key, dc++);
        for (std::int64_t h = 0; h < 2 && c + h < hi; ++h) {
          const std::int64_t cc = c + h;
          const std::uint64_t u = (r >> (32 * h)) & 0xFFFFFFFFu;
          if (u < thr32_[track.q[static_cast<std::size_t>(cc)]])
            words[(cc >> 6) - w0] ^= std::uint64_t{1} << (cc & 63);
        }
      }
      continue;
    }
    const double h = hazard_[qmin];
    if (e < 0) e = exponential();
    std::int64_t c = lo;
    while (c < hi) {
      const double span = h * static_cast<double>(hi - c);
      if (e >= span) {
        e -= span;
        break;
      }
      const auto k = std::min(static_cast<std::int64_t>(e / h), hi - 1 - c);
      c += k;  // the candidate cell: the variate ran out inside it
      const double p = block_[track.q[static_cast<std::size_t>(c)]].p;
      const double u = detail::unit_open0(detail::draw(key, counter++));
      if (u * pmax <= p) words[(c >> 6) - w0] ^= std::uint64_t{1} << (c & 63);
      ++c;
      e = exponential();
    }
  }
}

}  // namespace gremlins::phy
