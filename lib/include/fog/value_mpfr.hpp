// fog/value_mpfr.hpp -- the one MPFR enclosure of an exact Value (decimal or pi multiple).
// Used by Value::compare (exact range checks of the parameters) and by the interval types'
// from_value (fog/rigorous/interval.cpp). Separate from value.hpp so that only these two
// translation units see <mpfr.h>.
#pragma once

#include <mpfr.h>

#include "fog/value.hpp"

namespace fog {

/// [lo, hi] with lo <= v <= hi at the precision of lo and hi (directed rounding: num rounded down
/// and up, times pi rounded down and up if v has pi, divided by den rounded the other way, sign
/// applied exactly). Returns false (lo, hi unspecified) if the text cannot be parsed.
bool enclose_value_mpfr(const Value& v, mpfr_ptr lo, mpfr_ptr hi);

}  // namespace fog
