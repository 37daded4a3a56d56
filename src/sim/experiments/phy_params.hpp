#pragma once
// The experiment-file schema of phy::PhyParams (group "phy" in every PHY experiment) and
// the byte / list types PHY experiments share. Defaults are those of phy/params.hpp,
// where each one's reason and source are given.

#include <cstdint>
#include <string>
#include <vector>

#include "phy/params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

// `defaults` lets an experiment kind change a default (the MAC kinds turn the CRC on).
Schema<phy::PhyParams> phy_schema(const phy::PhyParams& defaults = {});

// A byte: a JSON integer 0..255 or a string "0x00".."0xff" (also decimal "68").
std::uint8_t parse_byte(const Json& v, const ConfigSource& src, const std::string& path);
std::vector<std::uint8_t> parse_bytes(const Json& v, const ConfigSource& src,
                                      const std::string& path);
std::string hex_byte(std::uint8_t b);
Json bytes_json(const std::vector<std::uint8_t>& b);

// A list of numbers within bounds (at least one).
std::vector<double> parse_numbers(const Json& v, const ConfigSource& src, const std::string& path,
                                  const Bounds& b);

}  // namespace gremlins::sim
