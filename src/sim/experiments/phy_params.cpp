#include "sim/experiments/phy_params.hpp"

#include <cstdio>
#include <cstdlib>

namespace gremlins::sim {

std::uint8_t parse_byte(const Json& v, const ConfigSource& src, const std::string& path) {
  const char* expected = "a byte: an integer 0..255 or a string \"0x00\"..\"0xff\"";
  if (v.is_number_integer()) {
    const auto x = v.get<std::int64_t>();
    if (x < 0 || x > 255) src.fail(path, expected, &v);
    return static_cast<std::uint8_t>(x);
  }
  if (v.is_string()) {
    const auto s = v.get<std::string>();
    char* end = nullptr;
    const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    const long x = std::strtol(s.c_str() + (hex ? 2 : 0), &end, hex ? 16 : 10);
    if (s.empty() || *end != '\0' || x < 0 || x > 255) src.fail(path, expected, &v);
    return static_cast<std::uint8_t>(x);
  }
  src.fail(path, expected, &v);
}

std::vector<std::uint8_t> parse_bytes(const Json& v, const ConfigSource& src,
                                      const std::string& path) {
  if (!v.is_array()) src.fail(path, "a list of bytes (integers or \"0x..\" strings)", &v);
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(parse_byte(v[i], src, path + "[" + std::to_string(i) + "]"));
  return out;
}

std::string hex_byte(std::uint8_t b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", b);
  return buf;
}

Json bytes_json(const std::vector<std::uint8_t>& b) {
  Json a = Json::array();
  for (const auto x : b) a.push_back(hex_byte(x));
  return a;
}

std::vector<double> parse_numbers(const Json& v, const ConfigSource& src, const std::string& path,
                                  const Bounds& b) {
  const std::string expected = "a non-empty list of numbers " + b.describe();
  if (v.is_number()) {
    if (!b.contains(v.get<double>())) src.fail(path, expected, &v);
    return {v.get<double>()};
  }
  if (!v.is_array() || v.empty()) src.fail(path, expected, &v);
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !b.contains(v[i].get<double>()))
      src.fail(path + "[" + std::to_string(i) + "]", expected, &v[i]);
    out.push_back(v[i].get<double>());
  }
  return out;
}

namespace {

Schema<phy::RadioParams> radio_schema() {
  using R = phy::RadioParams;
  const R d;
  Schema<R> s;
  s.number("bit_rate_bps", &R::bit_rate_bps, d.bit_rate_bps, Bounds::between(100, 115200), "bit/s",
           "on-air bit rate (thesis gives none for the AM-RTD-315; 2400 is the usual UART rate of "
           "such links)");
  s.number("tx_power_dbm", &R::tx_power_dbm, d.tx_power_dbm, Bounds::between(-60, 30), "dBm",
           "transmitter output power (assumption)");
  s.number("path_loss_exponent", &R::path_loss_exponent, d.path_loss_exponent,
           Bounds::between(1, 6), "1", "log-distance exponent n (indoor, obstructed: 3)");
  s.number("reference_distance_m", &R::reference_distance_m, d.reference_distance_m,
           Bounds::above(0), "m", "reference distance d0 of the path-loss model");
  s.number("reference_loss_db", &R::reference_loss_db, d.reference_loss_db, Bounds::between(0, 100),
           "dB", "path loss at d0 (free space at 315 MHz, 1 m: 22.4 dB)");
  s.number("noise_floor_dbm", &R::noise_floor_dbm, d.noise_floor_dbm, Bounds::between(-400, 0),
           "dBm", "detector noise power (kTB over ~1 MHz + 9 dB noise figure)");
  s.number("sensitivity_dbm", &R::sensitivity_dbm, d.sensitivity_dbm, Bounds::between(-400, 0),
           "dBm", "below this received power a receiver hears nothing (range cut-off)");
  s.number("detector_loss_db", &R::detector_loss_db, d.detector_loss_db, Bounds::between(0, 40),
           "dB", "superregenerative detector loss: effective SNR = SNR - this (assumption)");
  s.number("capture_threshold_db", &R::capture_threshold_db, d.capture_threshold_db,
           Bounds::between(0, 100), "dB",
           "0: overlapping carriers OR together; > 0: a signal this much stronger than all others "
           "captures");
  s.number("rx_turn_on_s", &R::rx_turn_on_s, d.rx_turn_on_s, Bounds::between(0, 10), "s",
           "receiver start-up time after power-on (assumption)");
  s.number("turnaround_s", &R::turnaround_s, d.turnaround_s, Bounds::between(0, 10), "s",
           "TX<->RX turnaround time (assumption)");
  return s;
}

Schema<phy::SlicerParams> slicer_schema(const phy::SlicerParams& d) {
  using S = phy::SlicerParams;
  Schema<S> s;
  s.number("time_constant_s", &S::time_constant_s, d.time_constant_s, Bounds::above(0), "s",
           "RC time constant of the data slicer's threshold (assumption: 4 ms = 9.6 bits)");
  s.number("noise_cell_s", &S::noise_cell_s, d.noise_cell_s, Bounds::between(0, 1), "s",
           "length of a random cell of receiver output with no carrier; 0 = one bit time, "
           "otherwise at least 1e-06");
  s.boolean("rc", &S::rc, d.rc,
            "true: RC-averaged threshold; false: ideal slicer (threshold at half level)");
  s.number("snr_step_db", &S::snr_step_db, d.snr_step_db, Bounds::between(0, 1), "dB",
           "bit-error probabilities at the effective SNR rounded to this grid (0: exact "
           "received power; tables shared by all receivers either way)");
  s.boolean("packet_error_draws", &S::packet_error_draws, d.packet_error_draws,
            "true: draw bit errors per packet (exponential gaps across blocks; the same "
            "distribution, 5-8 % faster at 1000 robots); false: per 16-cell block");
  s.check([](const S& c, const ConfigSource& src, const std::string& base) {
    if (c.noise_cell_s > 0 && c.noise_cell_s < phy::kMinNoiseCellS) {
      const Json v = c.noise_cell_s;
      src.fail(join_path(base, "noise_cell_s"),
               "0 (one bit time) or at least 1e-06 s (shorter cells are below what the PHY "
               "can decode in bounded time)",
               &v);
    }
  });
  return s;
}

Schema<phy::UartParams> uart_schema() {
  using U = phy::UartParams;
  Schema<U> s;
  s.number("clock_offset_ppm", &U::clock_offset_ppm, 0.0, Bounds::between(-100000, 100000), "ppm",
           "receiver UART clock error; positive = fast");
  s.boolean("byte_decode", &U::byte_decode, true,
            "decode error-free stretches of one carrier byte by byte once aligned (identical "
            "results); false: sample every bit (reference path)");
  s.boolean("acquire_shortcut", &U::acquire_shortcut, true,
            "with byte_decode, read a transmission's error-free bytes and packets once for "
            "every receiver, each receiver's instants in closed form on its sample grid "
            "(identical results); false: every receiver feeds every byte (reference path)");
  s.integer("acquire_min_receivers", &U::acquire_min_receivers, 4, 1, 1000000, "1",
            "with acquire_shortcut, only for a transmission at least this many receivers are "
            "in range of (fewer decode faster on their own; identical results); 1 = always");
  return s;
}

Schema<phy::FramingParams> framing_schema(const phy::FramingParams& d) {
  using F = phy::FramingParams;
  Schema<F> s;
  const auto byte = [](const Json& v, const ConfigSource& src, const std::string& p) {
    return parse_byte(v, src, p);
  };
  const auto byte_out = [](std::uint8_t b) { return Json(hex_byte(b)); };
  s.custom("preamble_byte", &F::preamble_byte, d.preamble_byte, "byte", "", "0..255", byte,
           byte_out, "training byte (thesis: 0x55)");
  s.integer("preamble_len", &F::preamble_len, d.preamble_len, 0, 64, "1",
            "number of training bytes (thesis: 5)");
  s.custom(
      "sync", &F::sync, d.sync, "list of bytes", "", "0..16 bytes",
      [](const Json& v, const ConfigSource& src, const std::string& p) {
        auto b = parse_bytes(v, src, p);
        if (b.size() > 16) src.fail(p, "at most 16 sync bytes", &v);
        return b;
      },
      [](const std::vector<std::uint8_t>& b) { return bytes_json(b); },
      "synchronisation bytes, MSB-first values sent LSB first (thesis appendix B: 0x44 0x11 0x45 "
      "0x15)");
  s.custom("som", &F::som, d.som, "byte", "", "0..255", byte, byte_out,
           "start-of-message character (thesis gives no value; ASCII STX)");
  s.custom("eom", &F::eom, d.eom, "byte", "", "0..255", byte, byte_out,
           "end-of-message character (thesis gives no value; ASCII ETX)");
  s.custom("esc", &F::esc, d.esc, "byte", "", "0..255", byte, byte_out,
           "escape character when escaping is on (ASCII DLE)");
  s.boolean("escaping", &F::escaping, d.escaping,
            "escape SOM/EOM/ESC in id, data and CRC (not in the thesis)");
  s.boolean("crc", &F::crc, d.crc, "append a CRC-16/CCITT-FALSE before EOM (not in the thesis)");
  s.integer("max_body_bytes", &F::max_body_bytes, d.max_body_bytes, 1, 250, "1",
            "a receiver abandons a packet body longer than this");
  s.check([](const F& f, const ConfigSource& src, const std::string& base) {
    // The deframer tells markers apart by value: equal markers would make a packet end
    // where it starts (or an escape start one). Without escaping, sender bytes (bit 7
    // set, phy::Transceiver::address) must not be markers either.
    const auto fail = [&](const char* key, std::uint8_t v, const std::string& what) {
      const Json j = hex_byte(v);
      src.fail(join_path(base, key), what, &j);
    };
    if (f.eom == f.som) fail("eom", f.eom, "a byte different from som");
    if (f.escaping && (f.esc == f.som || f.esc == f.eom))
      fail("esc", f.esc, "a byte different from som and eom (escaping is on)");
    if (!f.escaping) {
      if (f.som >= 0x80) fail("som", f.som, "a byte below 0x80 (sender bytes have bit 7 set)");
      if (f.eom >= 0x80) fail("eom", f.eom, "a byte below 0x80 (sender bytes have bit 7 set)");
    }
  });
  return s;
}

}  // namespace

Schema<phy::PhyParams> phy_schema(const phy::PhyParams& defaults) {
  Schema<phy::PhyParams> s;
  s.shared();
  s.group("radio", &phy::PhyParams::radio, radio_schema(), "radio link and transceiver timing");
  s.group("slicer", &phy::PhyParams::slicer, slicer_schema(defaults.slicer), "ASK data slicer");
  s.group("uart", &phy::PhyParams::uart, uart_schema(), "receiving UART");
  s.group("framing", &phy::PhyParams::framing, framing_schema(defaults.framing),
          "Gremlin packet framing");
  return s;
}

}  // namespace gremlins::sim
