#include "phy/data_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
void init_track(SlicerTrack& t, const BitVector& clean, std::int64_t start_cell, double theta0,
                const SlicerCoefficients& k) {
  const auto n = static_cast<std::int64_t>(clean.size());
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  t.start_cell = start_cell;
  t.theta0 = theta0;
  t.words_ = clean.words().data();
  t.n_ = n;
  t.alpha_ = k.alpha;
  t.alpha_half_ = k.alpha_half;
  t.rc_ = k.rc;
  t.block_qmin.assign(static_cast<std::size_t>(blocks), 255);
  t.block_theta_.resize(
      static_cast<std::size_t>(std::max<std::int64_t>(blocks - start_cell / kBlock, 0)));
  t.q_ready_.assign(static_cast<std::size_t>(blocks), 0);
}

void finish_track(SlicerTrack& t, double th) {
  t.end_theta_ = th;
  t.tail_qmin = t.block_qmin;
  for (std::size_t b = t.tail_qmin.size(); b-- > 1;)
    t.tail_qmin[b - 1] = std::min(t.tail_qmin[b - 1], t.tail_qmin[b]);
}

inline bool cell_one(const std::uint64_t* w, std::int64_t c) {
  return ((w[c >> 6] >> (c & 63)) & 1u) != 0;
}

// One cell of the rc slicer on one lane, as the model writes it (threshold step
// th += alpha (x - th), mid-cell threshold th + alpha_half (x - th), margin 1 - mid for a
// 1 and mid for a 0), with a 0 cell in the form th - alpha th: x - th = -th exactly and
// rounding is symmetric in sign, so both forms give the same double, and the threshold's
// chain from cell to cell is one operation shorter (fill_rc_sse2 does the same per
// register).
inline double rc_margin(double th, bool one, double alpha_half) {
  return one ? 1.0 - (th + alpha_half * (1.0 - th)) : th - alpha_half * th;
}
inline void rc_step(double& th, bool one, double alpha) {
  if (one) {
    th += alpha * (1.0 - th);
  } else {
    th -= alpha * th;
  }
}

// The W tracks' per-block outputs, after init_track.
template <int W>
struct Lanes {
  double* block_theta[W];
  std::uint8_t* block_qmin[W];
};
template <int W>
Lanes<W> init_lanes(const BitVector& clean, std::int64_t start_cell, const double* theta0,
                    const SlicerCoefficients& k, SlicerTrack* const* t) {
  Lanes<W> out;
  for (int i = 0; i < W; ++i) {
    init_track(*t[i], clean, start_cell, theta0[i], k);
    out.block_theta[i] = t[i]->block_theta_.data();
    out.block_qmin[i] = t[i]->block_qmin.data();
  }
  return out;
}

// W tracks over the same cells at once (rc slicer): per cell the threshold step and the
// margin, per block the least margin. Each lane does the model's arithmetic in the
// model's order; the lanes are independent. Local pointers and values: the stores may
// alias anything, so nothing is read back through the tracks inside the loop.
template <int W>
void fill_rc(const BitVector& clean, std::int64_t start_cell, const double* theta0,
             const SlicerCoefficients& k, SlicerTrack* const* t) {
  const auto n = static_cast<std::int64_t>(clean.size());
  const std::uint64_t* w = clean.words().data();
  const Lanes<W> out = init_lanes<W>(clean, start_cell, theta0, k, t);
  double* const* bt = out.block_theta;
  std::uint8_t* const* bq = out.block_qmin;
  double th[W];
  for (int i = 0; i < W; ++i) th[i] = theta0[i];
  const double alpha = k.alpha, alpha_half = k.alpha_half;
  const std::int64_t b0 = start_cell / kBlock;
  std::int64_t c = start_cell;
  while (c < n) {
    const std::int64_t b = c / kBlock;
    const std::int64_t end = std::min(n, (b + 1) * kBlock);
    double mmin[W];
    for (int i = 0; i < W; ++i) {
      bt[i][b - b0] = th[i];
      mmin[i] = 2.0;
    }
    for (; c < end; ++c) {
      const bool one = cell_one(w, c);
      for (int i = 0; i < W; ++i) {
        mmin[i] = std::min(mmin[i], rc_margin(th[i], one, alpha_half));
        rc_step(th[i], one, alpha);
      }
    }
    for (int i = 0; i < W; ++i) bq[i][b] = quantise(mmin[i] * 256.0);
  }
  for (int i = 0; i < W; ++i) finish_track(*t[i], th[i]);
}

#if defined(__SSE2__)
// fill_rc for 2P lanes, two per SSE2 register: the same IEEE double operations in the
// same order per lane (SSE2 is also what scalar x86-64 code uses), so the same values.
// With one register (one or two lanes, the usual case) the loop is bound by the latency
// of the threshold's chain from cell to cell (leaving the margins out altogether saves
// only a tenth), so the chain is kept short: a 0 cell's step is a multiply and a
// subtraction (below), which took two lanes from 2.8 to 2.5 ns a cell.
template <int P>
void fill_rc_sse2(const BitVector& clean, std::int64_t start_cell, const double* theta0,
                  const SlicerCoefficients& k, SlicerTrack* const* t) {
  constexpr int W = 2 * P;
  const auto n = static_cast<std::int64_t>(clean.size());
  const std::uint64_t* w = clean.words().data();
  const Lanes<W> out = init_lanes<W>(clean, start_cell, theta0, k, t);
  double* const* bt = out.block_theta;
  std::uint8_t* const* bq = out.block_qmin;
  __m128d th[P];
  for (int p = 0; p < P; ++p) th[p] = _mm_set_pd(theta0[2 * p + 1], theta0[2 * p]);
  const __m128d alpha = _mm_set1_pd(k.alpha), alpha_half = _mm_set1_pd(k.alpha_half);
  const __m128d one = _mm_set1_pd(1.0);
  const std::int64_t b0 = start_cell / kBlock;
  std::int64_t c = start_cell;
  while (c < n) {
    const std::int64_t b = c / kBlock;
    const std::int64_t end = std::min(n, (b + 1) * kBlock);
    __m128d mmin[P];
    for (int p = 0; p < P; ++p) {
      _mm_store_sd(&bt[2 * p][b - b0], th[p]);
      _mm_storeh_pd(&bt[2 * p + 1][b - b0], th[p]);
      mmin[p] = _mm_set1_pd(2.0);
    }
    // rc_margin and rc_step per register (a 0 cell as th - alpha th).
    for (; c < end; ++c) {
      if (cell_one(w, c)) {
        for (int p = 0; p < P; ++p) {
          const __m128d d = _mm_sub_pd(one, th[p]);
          const __m128d mid = _mm_add_pd(th[p], _mm_mul_pd(alpha_half, d));
          mmin[p] = _mm_min_pd(mmin[p], _mm_sub_pd(one, mid));
          th[p] = _mm_add_pd(th[p], _mm_mul_pd(alpha, d));
        }
      } else {
        for (int p = 0; p < P; ++p) {
          mmin[p] = _mm_min_pd(mmin[p], _mm_sub_pd(th[p], _mm_mul_pd(alpha_half, th[p])));
          th[p] = _mm_sub_pd(th[p], _mm_mul_pd(alpha, th[p]));
        }
      }
    }
    for (int p = 0; p < P; ++p) {
      bq[2 * p][b] = quantise(_mm_cvtsd_f64(mmin[p]) * 256.0);
      bq[2 * p + 1][b] = quantise(_mm_cvtsd_f64(_mm_unpackhi_pd(mmin[p], mmin[p])) * 256.0);
    }
  }
  for (int p = 0; p < P; ++p) {
    finish_track(*t[2 * p], _mm_cvtsd_f64(th[p]));
    finish_track(*t[2 * p + 1], _mm_cvtsd_f64(_mm_unpackhi_pd(th[p], th[p])));
  }
}
#endif
}  // namespace

double SlicerTrack::theta_at(std::int64_t c) const {
  if (!rc_ || c <= start_cell) return static_cast<float>(theta0);
  if (c >= n_) return static_cast<float>(end_theta_);
  const std::int64_t b = c / kBlock;
  double th = block_theta_[static_cast<std::size_t>(b - start_cell / kBlock)];
  for (std::int64_t i = std::max(b * kBlock, start_cell); i < c; ++i)
    rc_step(th, cell_one(words_, i), alpha_);
  return static_cast<float>(th);
}

std::uint8_t SlicerTrack::q(std::int64_t c) const {
  if (c < start_cell) return 255;
  return block_margins(c / kBlock)[c];
}

void SlicerTrack::fill_block(std::int64_t b) const {
  if (q_.size() < static_cast<std::size_t>(n_)) q_.resize(static_cast<std::size_t>(n_));
  q_ready_[static_cast<std::size_t>(b)] = 1;
  const std::int64_t from = std::max(b * kBlock, start_cell);
  const std::int64_t to = std::min(n_, (b + 1) * kBlock);
  for (std::int64_t c = b * kBlock; c < from; ++c) q_[static_cast<std::size_t>(c)] = 255;
  if (!rc_) {  // ideal slicer: margin 1/2 everywhere
    for (std::int64_t c = from; c < to; ++c) q_[static_cast<std::size_t>(c)] = quantise(128.0);
    return;
  }
  double th = block_theta_[static_cast<std::size_t>(b - start_cell / kBlock)];
  for (std::int64_t c = from; c < to; ++c) {
    const bool one = cell_one(words_, c);
    q_[static_cast<std::size_t>(c)] = quantise(rc_margin(th, one, alpha_half_) * 256.0);
    rc_step(th, one, alpha_);
  }
}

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
  init_track(t, clean, start_cell, theta0, k);
  const auto n = static_cast<std::int64_t>(clean.size());
  for (std::int64_t b = start_cell / kBlock; b * kBlock < n; ++b)
    if (std::max(b * kBlock, start_cell) < n)
      t.block_qmin[static_cast<std::size_t>(b)] = quantise(128.0);
  finish_track(t, theta0);
}

void make_slicer_tracks(const BitVector& clean, std::int64_t start_cell,
                        std::span<const double> theta0, const SlicerCoefficients& k,
                        std::span<SlicerTrack* const> out) {
  std::size_t i = 0;
  if (k.rc) {
#if defined(__SSE2__)
    for (; i + 4 <= theta0.size(); i += 4)
      fill_rc_sse2<2>(clean, start_cell, theta0.data() + i, k, out.data() + i);
    if (i + 2 <= theta0.size()) {
      fill_rc_sse2<1>(clean, start_cell, theta0.data() + i, k, out.data() + i);
      i += 2;
    }
#else
    for (; i + 4 <= theta0.size(); i += 4)
      fill_rc<4>(clean, start_cell, theta0.data() + i, k, out.data() + i);
    if (i + 2 <= theta0.size()) {
      fill_rc<2>(clean, start_cell, theta0.data() + i, k, out.data() + i);
      i += 2;
    }
#endif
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
      const std::uint8_t* q = track.block_margins(b);
      for (std::int64_t c = b * B; c < (b + 1) * B; c += 2) {
        const std::uint64_t r = detail::draw(key, counter++);
        for (int h = 0; h < 2; ++h) {
          const std::int64_t cc = c + h;
          if (cc < lo || cc >= hi) continue;
          const std::uint64_t u = (r >> (32 * h)) & 0xFFFFFFFFu;
          if (u < thr32_[q[cc]]) words[(cc >> 6) - w0] ^= std::uint64_t{1} << (cc & 63);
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
        const double p = block_[track.q(c)].p;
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
        const double p = block_[track.q(c)].p;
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
      const std::uint8_t* q = track.block_margins(b);
      for (std::int64_t c = lo; c < hi; c += 2) {
        const std::uint64_t r = detail::draw(key, dc++);
        for (std::int64_t h = 0; h < 2 && c + h < hi; ++h) {
          const std::int64_t cc = c + h;
          const std::uint64_t u = (r >> (32 * h)) & 0xFFFFFFFFu;
          if (u < thr32_[q[cc]]) words[(cc >> 6) - w0] ^= std::uint64_t{1} << (cc & 63);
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
      const double p = block_[track.q(c)].p;
      const double u = detail::unit_open0(detail::draw(key, counter++));
      if (u * pmax <= p) words[(c >> 6) - w0] ^= std::uint64_t{1} << (c & 63);
      ++c;
      e = exponential();
    }
  }
}

}  // namespace gremlins::phy
