// mac::decode on arbitrary wire bytes, under each layout the first byte selects (id
// width, sync assignments, levels, progress). A packet that decodes must encode back to
// the same bytes: the code is a bijection on valid packets.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "mac/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gremlins;
  if (size < 1) return 0;
  mac::Layout l;
  l.id_bytes = (data[0] & 1u) ? 2 : 1;
  l.assignments = (data[0] & 2u) != 0;
  l.levels = (data[0] & 4u) != 0;
  l.progress = (data[0] & 8u) != 0;
  const std::span<const std::uint8_t> wire(data + 1, size - 1);
  const auto m = mac::decode(wire, l);
  if (!m) return 0;
  std::vector<std::uint8_t> again;
  mac::encode(*m, l, again);
  if (again.size() != wire.size() || !std::equal(again.begin(), again.end(), wire.begin()))
    std::abort();
  return 0;
}
