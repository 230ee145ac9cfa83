#pragma once
// Strong types for the quantities that mix in the cell model. Arithmetic is only
// defined within one unit; .value() is the explicit way out.
#include <cmath>
#include <compare>

namespace duet {

template <class Tag>
class Quantity {
 public:
  constexpr Quantity() = default;
  constexpr explicit Quantity(double v) : v_(v) {}
  [[nodiscard]] constexpr double value() const { return v_; }

  constexpr Quantity operator+(Quantity o) const { return Quantity(v_ + o.v_); }
  constexpr Quantity operator-(Quantity o) const { return Quantity(v_ - o.v_); }
  constexpr Quantity operator-() const { return Quantity(-v_); }
  constexpr Quantity operator*(double k) const { return Quantity(v_ * k); }
  constexpr Quantity operator/(double k) const { return Quantity(v_ / k); }
  constexpr double operator/(Quantity o) const { return v_ / o.v_; }
  constexpr Quantity& operator+=(Quantity o) {
    v_ += o.v_;
    return *this;
  }
  constexpr Quantity& operator-=(Quantity o) {
    v_ -= o.v_;
    return *this;
  }
  constexpr auto operator<=>(const Quantity&) const = default;

 private:
  double v_ = 0.0;
};

template <class Tag>
constexpr Quantity<Tag> operator*(double k, Quantity<Tag> q) {
  return q * k;
}

using Seconds = Quantity<struct SecondsTag>;
using Millimetres = Quantity<struct MillimetresTag>;
using Radians = Quantity<struct RadiansTag>;

inline constexpr double kPi = 3.14159265358979323846;
constexpr Radians degrees(double deg) {
  return Radians(deg * kPi / 180.0);
}
constexpr double to_degrees(Radians r) {
  return r.value() * 180.0 / kPi;
}

}  // namespace duet
