#include "phy/framing.hpp"

#include <algorithm>

namespace gremlins::phy {

namespace {
constexpr std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> t{};
  for (int b = 0; b < 256; ++b) {
    auto crc = static_cast<std::uint16_t>(b << 8);
    for (int k = 0; k < 8; ++k)
      crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
    t[static_cast<std::size_t>(b)] = crc;
  }
  return t;
}
constexpr std::array<std::uint16_t, 256> kCrcTable = make_crc_table();
}  // namespace

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ b) & 0xFF]);
  return crc;
}

namespace {
void put_body_byte(const FramingParams& f, std::vector<std::uint8_t>& out, std::uint8_t b) {
  if (f.escaping && (b == f.som || b == f.eom || b == f.esc)) {
    out.push_back(f.esc);
    out.push_back(static_cast<std::uint8_t>(b ^ 0x20));
  } else {
    out.push_back(b);
  }
}
}  // namespace

std::vector<std::uint8_t> encode_packet(const FramingParams& f, std::uint8_t sender,
                                        std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(f.preamble_len) + f.sync.size() + data.size() * 2 + 8);
  out.insert(out.end(), static_cast<std::size_t>(f.preamble_len), f.preamble_byte);
  out.insert(out.end(), f.sync.begin(), f.sync.end());
  out.push_back(f.som);
  put_body_byte(f, out, sender);
  for (const std::uint8_t b : data) put_body_byte(f, out, b);
  if (f.crc) {
    std::uint16_t c = crc16_ccitt(std::span<const std::uint8_t>(&sender, 1));
    c = crc16_ccitt(data, c);
    put_body_byte(f, out, static_cast<std::uint8_t>(c >> 8));
    put_body_byte(f, out, static_cast<std::uint8_t>(c & 0xFF));
  }
  out.push_back(f.eom);
  return out;
}

BitVector uart_line_bits(std::span<const std::uint8_t> bytes) {
  BitVector v;
  uart_line_bits_into(bytes, v);
  return v;
}

void uart_line_bits_into(std::span<const std::uint8_t> bytes, BitVector& out) {
  const std::size_t n = bytes.size() * 10;
  out.reserve(n + 64);  // the channel appends a padding word
  out.assign_zero(n);
  // Each byte's frame into the words directly (BitVector::append would grow the vector
  // frame by frame).
  std::uint64_t* w = out.words().data();
  std::size_t pos = 0;
  for (const std::uint8_t b : bytes) {
    const std::uint64_t v = (std::uint64_t{b} << 1) | (1u << 9);
    const unsigned s = pos & 63;
    w[pos >> 6] |= v << s;
    if (s > 54) w[(pos >> 6) + 1] |= v >> (64 - s);
    pos += 10;
  }
}

bool Deframer::push_byte(std::uint8_t byte, bool framing_error) {
  if (!framing_error && byte == f_->som) {
    state_ = State::body;
    escape_ = false;
    corrupt_ = false;
    len_ = 0;
    return false;
  }
  if (state_ == State::idle) return false;
  if (framing_error) corrupt_ = true;
  if (!framing_error && byte == f_->eom && !escape_) return finish();
  if (f_->escaping) {
    if (escape_) {
      escape_ = false;
      const auto u = static_cast<std::uint8_t>(byte ^ 0x20);
      if (u != f_->som && u != f_->eom && u != f_->esc) corrupt_ = true;
      byte = u;
    } else if (byte == f_->esc) {
      escape_ = true;
      return false;
    }
  }
  if (len_ >= f_->max_body_bytes + 1 + (f_->crc ? 2 : 0) ||
      len_ >= static_cast<int>(body_.size())) {
    state_ = State::idle;
    return false;
  }
  body_[static_cast<std::size_t>(len_++)] = byte;
  return false;
}

bool Deframer::finish() {
  state_ = State::idle;
  const int tail = f_->crc ? 2 : 0;
  if (len_ < 1 + tail) return false;
  bool bad = corrupt_ || escape_;
  if (f_->crc) {
    const std::uint16_t c = crc16_ccitt(
        std::span<const std::uint8_t>(body_.data(), static_cast<std::size_t>(len_ - 2)));
    const std::uint16_t got =
        static_cast<std::uint16_t>((body_[static_cast<std::size_t>(len_ - 2)] << 8) |
                                   body_[static_cast<std::size_t>(len_ - 1)]);
    bad = bad || c != got;
  }
  done_corrupt_ = bad;
  return true;
}

void Deframer::packet_into(DeframedPacket& out) const {
  const int tail = f_->crc ? 2 : 0;
  out.sender = body_[0];
  out.length = std::min(len_ - 1 - tail, DeframedPacket::kCapacity);
  std::copy_n(body_.begin() + 1, out.length, out.data.begin());
  out.corrupt = done_corrupt_;
}

DeframedPacket Deframer::packet() const {
  DeframedPacket p;
  packet_into(p);
  return p;
}

}  // namespace gremlins::phy
