#include "phy/clean_decode.hpp"

namespace gremlins::phy {

CleanChain build_clean_chain(const BitVector& cells, std::int64_t locked, const FramingParams& f) {
  CleanChain ch(&f);
  ch.locked = locked;
  const auto n = static_cast<std::int64_t>(cells.size());
  const std::uint64_t* w = cells.words().data();
  ch.errors_before.push_back(0);
  // The frames Transceiver::decode_bytes reads (same walk).
  for (std::int64_t c = locked;;) {
    const auto k = static_cast<std::int64_t>(detail::next_falling_edge(
        w, static_cast<std::size_t>(n), static_cast<std::size_t>(c + 10), true));
    if (k + 10 > n) break;
    const auto i = static_cast<std::uint64_t>(k + 1);
    std::uint64_t v = w[i >> 6] >> (i & 63);
    if ((i & 63) > 55) v |= w[(i >> 6) + 1] << (64 - (i & 63));
    const bool stop = ((v >> 8) & 1u) != 0;
    ch.frames.push_back({k, static_cast<std::uint8_t>(v), !stop});
    ch.errors_before.push_back(ch.errors_before.back() + (stop ? 0 : 1));
    c = k;
  }
  for (std::size_t j = 0; j < ch.frames.size(); ++j)
    if (!ch.frames[j].framing_error && ch.frames[j].value == f.som) {
      ch.reset = static_cast<int>(j);
      break;
    }
  if (ch.reset < 0) return ch;
  Deframer d(&f);
  d.push(f.som, false);
  for (auto j = static_cast<std::size_t>(ch.reset) + 1; j < ch.frames.size(); ++j) {
    if (!d.push(ch.frames[j].value, ch.frames[j].framing_error)) continue;
    CleanChain::Completion c{static_cast<int>(j), DeframedPacket{}, d};
    d.packet_into(c.packet);
    ch.completions.push_back(std::move(c));
  }
  ch.end = d;
  return ch;
}

}  // namespace gremlins::phy
