// fog/value.hpp -- a model constant as the number the user meant, not a rounded double.
//
// A Value keeps the exact text of a number ("9.8", "-0.1", "-pi/2", "-5pi/8", "1e-3") so that
// rigorous code can enclose the intended real number (decimal parsed with directed rounding,
// pi enclosed by MPFR), while exploration code uses the nearest double `approx()`.
//
// Grammar:  [sign] [decimal] ['*'] ['pi'] ['/' decimal]      e.g. 0.1, -pi/2, 3*pi/4, 2pi, -1.37
// The represented number is sign * num * (pi if has_pi) / den.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace fog {

/// Thrown for an invalid parameter: names the parameter and the allowed range.
class ParamError : public std::invalid_argument {
 public:
  ParamError(const std::string& name, const std::string& allowed, const std::string& got)
      : std::invalid_argument("invalid " + name + " = " + got + ": allowed " + allowed),
        name_(name) {}
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

class Value {
 public:
  Value() : Value("0") {}
  Value(const char* text) : Value(std::string(text)) {}  // NOLINT: implicit by design
  Value(const std::string& text) { parse(text); }          // NOLINT
  /// From a double: the value is the double itself, exactly (printed with 17 digits
  /// and kept as the exact binary value through hex-float text).
  static Value from_double(double x);

  double approx() const { return approx_; }
  const std::string& text() const { return text_; }
  bool negative() const { return negative_; }
  const std::string& num() const { return num_; }  ///< unsigned decimal numerator ("1" if absent)
  const std::string& den() const { return den_; }  ///< unsigned decimal denominator ("1" if absent)
  bool has_pi() const { return has_pi_; }
  /// True when the number is a decimal that is exactly a double (so a point interval is exact).
  bool exactly_double() const;
  /// Sign of (represented real number - b), decided on the exact number (not on approx()):
  /// -1, 0 or +1. Range checks use it, so "-1e-400" is negative and "1000.00000000000000000001"
  /// exceeds 1000 even though both round to a double on the boundary.
  int compare(double b) const;

 private:
  void parse(const std::string& text);
  std::string text_, num_ = "1", den_ = "1";
  bool negative_ = false, has_pi_ = false;
  double approx_ = 0.0;
};

}  // namespace fog
