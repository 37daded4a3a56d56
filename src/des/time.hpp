#pragma once
// Simulated time: a signed 64-bit count of nanoseconds in a strong type.
//
// The same type serves as an instant (time since the start of the run) and as a
// duration; ns resolution keeps UART bit times (416 666.67 ns at 2400 bit/s is rounded
// once, where it is derived) and TDMA slot edges exact integers. Range: +-292 years.
// Conversion to double happens only at the edges (config parsing, the ODE solver,
// reports) through from_seconds()/to_seconds().

#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace gremlins::des {

// std::llround (halves away from zero) for finite x with |x| < 2^63, but inline: llround
// is a library call, and the PHOLD benchmark rounds a draw to nanoseconds every event.
// Exact: for |x| < 2^52, x minus its integer part is computed without rounding error,
// and from 2^52 on every double is an integer.
constexpr std::int64_t round_half_away(double x) {
  const auto r = static_cast<std::int64_t>(x);  // towards zero
  const double frac = x - static_cast<double>(r);
  return r + (frac >= 0.5) - (frac <= -0.5);
}

class Time {
 public:
  constexpr Time() = default;

  static constexpr Time ns(std::int64_t n) { return Time{n}; }
  static constexpr Time us(std::int64_t n) { return Time{n * 1'000}; }
  static constexpr Time ms(std::int64_t n) { return Time{n * 1'000'000}; }
  static constexpr Time s(std::int64_t n) { return Time{n * 1'000'000'000}; }
  static constexpr Time zero() { return Time{0}; }
  static constexpr Time max() { return Time{std::numeric_limits<std::int64_t>::max()}; }

  // Rounds to the nearest nanosecond. Throws std::out_of_range for NaN or values that do
  // not fit in int64 nanoseconds.
  static Time from_seconds(double seconds) {
    const double n = std::round(seconds * 1e9);
    if (!(n >= -9.2e18 && n <= 9.2e18)) throw std::out_of_range("time out of range");
    return Time{static_cast<std::int64_t>(n)};
  }

  constexpr std::int64_t count_ns() const { return ns_; }
  constexpr double to_seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const Time&) const = default;

  constexpr Time& operator+=(Time o) {
    ns_ += o.ns_;
    return *this;
  }
  constexpr Time& operator-=(Time o) {
    ns_ -= o.ns_;
    return *this;
  }
  friend constexpr Time operator+(Time a, Time b) { return Time{a.ns_ + b.ns_}; }
  friend constexpr Time operator-(Time a, Time b) { return Time{a.ns_ - b.ns_}; }
  friend constexpr Time operator*(Time a, std::int64_t k) { return Time{a.ns_ * k}; }
  friend constexpr Time operator*(std::int64_t k, Time a) { return Time{a.ns_ * k}; }
  // Integer division of durations: how many whole b fit in a.
  friend constexpr std::int64_t operator/(Time a, Time b) { return a.ns_ / b.ns_; }
  friend constexpr Time operator/(Time a, std::int64_t k) { return Time{a.ns_ / k}; }
  friend constexpr Time operator%(Time a, Time b) { return Time{a.ns_ % b.ns_}; }

 private:
  constexpr explicit Time(std::int64_t n) : ns_(n) {}
  std::int64_t ns_ = 0;
};

// Smallest multiple of `quantum` that is >= d (d >= 0, quantum > 0).
constexpr Time round_up(Time d, Time quantum) {
  const std::int64_t q = quantum.count_ns();
  return Time::ns((d.count_ns() + q - 1) / q * q);
}

namespace literals {
constexpr Time operator""_ns(unsigned long long n) {
  return Time::ns(static_cast<std::int64_t>(n));
}
constexpr Time operator""_us(unsigned long long n) {
  return Time::us(static_cast<std::int64_t>(n));
}
constexpr Time operator""_ms(unsigned long long n) {
  return Time::ms(static_cast<std::int64_t>(n));
}
constexpr Time operator""_s(unsigned long long n) {
  return Time::s(static_cast<std::int64_t>(n));
}
}  // namespace literals

}  // namespace gremlins::des
