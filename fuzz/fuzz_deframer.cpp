// The PHY deframer on an arbitrary byte stream: the first two bytes choose the framing
// options (escaping, CRC, body limit), every further pair is (byte, framing error).
// Delivered packets must respect DeframedPacket's bounds.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "phy/framing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gremlins;
  if (size < 2) return 0;
  phy::FramingParams f;
  f.escaping = (data[0] & 1u) != 0;
  f.crc = (data[0] & 2u) != 0;
  f.max_body_bytes = 1 + data[1];  // 1..256, the packet buffer's capacity
  phy::Deframer d(&f);
  phy::DeframedPacket p;
  for (std::size_t i = 2; i + 1 < size; i += 2) {
    if (d.push(data[i], (data[i + 1] & 1u) != 0)) {
      d.packet_into(p);
      if (p.length < 0 || p.length > phy::DeframedPacket::kCapacity) std::abort();
    }
  }
  return 0;
}
