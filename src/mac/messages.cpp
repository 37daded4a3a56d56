#include "mac/messages.hpp"

#include <cassert>

namespace gremlins::mac {

namespace {

struct Writer {
  std::vector<std::uint8_t>& b;
  int w;
  void u8(std::uint32_t v) { b.push_back(static_cast<std::uint8_t>(v)); }
  void id(std::uint32_t v) {
    if (w == 2) u8(v >> 8);
    u8(v & 0xFF);
  }
};

struct Reader {
  std::span<const std::uint8_t> b;
  int w;
  std::size_t i = 0;
  std::uint32_t u8() { return b[i++]; }
  std::uint32_t id() {
    std::uint32_t v = 0;
    for (int k = 0; k < w; ++k) v = (v << 8) | u8();
    return v;
  }
};

}  // namespace

std::size_t logical_size(MsgType t, const Layout& l) {
  const auto w = static_cast<std::size_t>(l.id_bytes);
  switch (t) {
    case MsgType::sync:
      return 1 + w + 1 + w + (l.assignments ? 4 * w : 0);
    case MsgType::poll:
      return 1 + 2 * w;
    case MsgType::poll_reply:
      return 1 + w + 1;
    case MsgType::join_query:
      return 1 + 2 * w + 2 + (l.join_bursts ? 1 : 0);
    case MsgType::join_reply:
    case MsgType::leave:
      return 1 + w;
    case MsgType::data:
      return 1 + w + 2 + (l.levels ? 2 : 0) + (l.progress ? 1 + w : 0) +
             static_cast<std::size_t>(l.requests) * (w + 2);
  }
  return 0;
}

void code_7in8(std::span<const std::uint8_t> logical, std::vector<std::uint8_t>& out) {
  std::uint32_t acc = 0;
  int bits = 0;
  for (const auto byte : logical) {
    acc = (acc << 8) | byte;
    bits += 8;
    while (bits >= 7) {
      bits -= 7;
      out.push_back(static_cast<std::uint8_t>(0x80 | ((acc >> bits) & 0x7F)));
    }
  }
  if (bits > 0) out.push_back(static_cast<std::uint8_t>(0x80 | ((acc << (7 - bits)) & 0x7F)));
}

bool decode_7in8(std::span<const std::uint8_t> wire, std::vector<std::uint8_t>& out) {
  std::uint32_t acc = 0;
  int bits = 0;
  for (const auto byte : wire) {
    if ((byte & 0x80) == 0) return false;
    acc = (acc << 7) | (byte & 0x7F);
    bits += 7;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>(acc >> bits));
    }
  }
  return (acc & ((1u << bits) - 1)) == 0;
}

void encode(const Message& m, const Layout& l, std::vector<std::uint8_t>& out) {
  std::vector<std::uint8_t> logical;
  logical.reserve(32);
  Writer wr{logical, l.id_bytes};
  wr.u8(static_cast<std::uint32_t>(m.type));
  switch (m.type) {
    case MsgType::sync:
      wr.id(m.id);
      wr.u8(m.seq);
      wr.id(m.count);
      if (l.assignments) {
        wr.id(m.accept_id);
        wr.id(m.accept_slot);
        wr.id(m.removed_id);
        wr.id(m.slots);
      }
      break;
    case MsgType::poll:
      wr.id(m.id);
      wr.id(m.count);
      break;
    case MsgType::poll_reply:
      wr.id(m.id);
      wr.u8(m.has_data ? 1 : 0);
      break;
    case MsgType::join_query:
      wr.id(m.id);
      wr.id(m.count);
      wr.u8(m.slots);
      wr.u8(m.permit);
      if (l.join_bursts) wr.u8(m.bursts);
      break;
    case MsgType::join_reply:
    case MsgType::leave:
      wr.id(m.id);
      break;
    case MsgType::data:
      wr.id(m.id);
      wr.u8(m.board.active_set);
      wr.u8(m.board.inhibited_classes);
      if (l.levels) {
        wr.u8(m.board.impatience);
        wr.u8(m.board.acquiescence);
      }
      if (l.progress) {
        wr.u8(m.board.completed);
        wr.id(m.board.instance);
      }
      for (int k = 0; k < l.requests; ++k) {
        const bool used = k < m.request_count;
        wr.id(used ? m.requests[static_cast<std::size_t>(k)].to : l.none());
        wr.u8(used ? m.requests[static_cast<std::size_t>(k)].what : 0);
        wr.u8(used ? m.requests[static_cast<std::size_t>(k)].arg : 0);
      }
      break;
  }
  assert(logical.size() == logical_size(m.type, l));
  out.clear();
  code_7in8(logical, out);
}

std::optional<Message> decode(std::span<const std::uint8_t> wire, const Layout& l) {
  thread_local std::vector<std::uint8_t> logical;
  logical.clear();
  if (wire.empty() || !decode_7in8(wire, logical) || logical.empty()) return std::nullopt;
  const auto type = static_cast<MsgType>(logical[0]);
  if (logical[0] < 1 || logical[0] > 7) return std::nullopt;
  if (wire.size() != wire_size(type, l)) return std::nullopt;
  Reader rd{logical, l.id_bytes, 1};
  Message m;
  m.type = type;
  m.id = static_cast<RobotId>(rd.id());
  switch (type) {
    case MsgType::sync:
      m.seq = static_cast<std::uint8_t>(rd.u8());
      m.count = rd.id();
      if (l.assignments) {
        m.accept_id = static_cast<RobotId>(rd.id());
        m.accept_slot = rd.id();
        m.removed_id = static_cast<RobotId>(rd.id());
        m.slots = rd.id();
      }
      break;
    case MsgType::poll:
      m.count = rd.id();
      break;
    case MsgType::join_query:
      m.count = rd.id();
      m.slots = rd.u8();
      m.permit = static_cast<std::uint8_t>(rd.u8());
      if (l.join_bursts) m.bursts = static_cast<std::uint8_t>(rd.u8());
      if (m.slots == 0) return std::nullopt;
      break;
    case MsgType::poll_reply: {
      const auto f = rd.u8();
      if (f > 1) return std::nullopt;
      m.has_data = f == 1;
      break;
    }
    case MsgType::join_reply:
    case MsgType::leave:
      break;
    case MsgType::data:
      m.board.active_set = static_cast<std::uint8_t>(rd.u8());
      m.board.inhibited_classes = static_cast<std::uint8_t>(rd.u8());
      if (l.levels) {
        m.board.impatience = static_cast<std::uint8_t>(rd.u8());
        m.board.acquiescence = static_cast<std::uint8_t>(rd.u8());
      }
      if (l.progress) {
        m.board.completed = static_cast<std::uint8_t>(rd.u8());
        m.board.instance = static_cast<std::uint16_t>(rd.id());
      }
      for (int k = 0; k < l.requests; ++k) {
        MacRequest q;
        q.to = static_cast<RobotId>(rd.id());
        q.what = static_cast<std::uint8_t>(rd.u8());
        q.arg = static_cast<std::uint8_t>(rd.u8());
        if (q.to == l.none()) continue;  // unused field
        if (m.request_count < kMaxRequestFields)
          m.requests[static_cast<std::size_t>(m.request_count++)] = q;
      }
      break;
  }
  if (m.id == l.none()) return std::nullopt;
  return m;
}

}  // namespace gremlins::mac
