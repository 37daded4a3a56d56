// The UART byte stream: the input's bits are line cells (1 = mark), decoded by
// UartReceiver with a clock offset taken from the first two bytes, split into segments
// at limits from the third byte (a decode split anywhere must give the same bytes), and
// the bytes fed to a Deframer. The split and the whole decode must agree.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "phy/bit_vector.hpp"
#include "phy/framing.hpp"
#include "phy/uart_receiver.hpp"

namespace {
using namespace gremlins::phy;
constexpr Ps kCell = 416'666'667;  // 2400 bit/s

std::vector<UartByte> decode(const LineSegment& seg, Ps tick, Ps step) {
  UartReceiver u(tick);
  u.reset(0, seg.level_at(0));
  std::vector<UartByte> out;
  auto sink = [&](const UartByte& b) {
    out.push_back(b);
    return false;
  };
  if (step <= 0) {
    u.run(seg, seg.end_ps(), sink);
  } else {
    for (Ps lim = step; lim < seg.end_ps() + step; lim += step)
      u.run(seg, std::min(lim, seg.end_ps()), sink);
  }
  return out;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const int offset_ppm = static_cast<std::int16_t>(data[0] | (data[1] << 8)) % 20000;
  const Ps tick = uart_tick_ps(2400, offset_ppm);
  const Ps step = (1 + data[2]) * kCell / 7;
  BitVector cells;
  for (std::size_t i = 3; i < size; ++i) cells.append(data[i], 8);
  cells.words().push_back(0);
  const auto seg = LineSegment::make(0, kCell, cells.words().data(),
                                     static_cast<std::int64_t>(cells.size()), true);
  const auto whole = decode(seg, tick, 0);
  const auto split = decode(seg, tick, step);
  if (whole.size() != split.size()) std::abort();
  FramingParams f;
  Deframer d(&f);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (whole[i].value != split[i].value || whole[i].framing_error != split[i].framing_error)
      std::abort();
    if (d.push(whole[i].value, whole[i].framing_error)) (void)d.packet();
  }
  return 0;
}
