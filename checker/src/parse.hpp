// checker/src/parse.hpp -- exact conversion of certificate text into Arb values.
//
//   * hex floats ("%a" of a double, or "%Ra" of a longer MPFR number): parsed digit by digit into
//     an exact arf (mantissa * 2^exponent), no rounding at all;
//   * parameter text in the grammar [sign] [decimal] ['*'] ['pi'] ['/' decimal] (e.g. "0.1",
//     "-pi/2", "-5pi/8", "1e-3", "9.8"): the decimal parts become exact rationals (fmpz) and the
//     result a ball containing sign * num * (pi) / den (Arb's rigorous division and pi).
// Malformed text throws BadInput naming the field.
#pragma once

#include <arf.h>

#include <stdexcept>
#include <string>

#include "ball.hpp"

namespace fogcheck {

/// Malformed input (exit code 2).
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Exact hex float text -> arf. Throws BadInput("<field>: ...").
void parse_hex(arf_t out, const std::string& text, const std::string& field);
/// The exact ball of a hex-float text (parse_hex; BadInput naming `field` otherwise).
Ball hex_to_ball(const std::string& text, const std::string& field);
/// Exact parameter text -> ball containing the number. Throws BadInput.
Ball parse_value(const std::string& text, const std::string& field);
/// Approximate double of a parameter text (for untrusted guesses only).
double approx_value(const std::string& text, const std::string& field);

}  // namespace fogcheck
