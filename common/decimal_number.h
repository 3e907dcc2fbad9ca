// Strict decimal numbers for every reader of user text (scenario values, plan.csv cells, options):
// strtod alone also takes hexadecimal (0x1A), "nan", "inf", leading blanks and locale forms.
#pragma once

#include <string>

namespace tiltwing {

/// Outcome of parseDecimal().
enum class DecimalStatus {
  Ok,          // a finite double
  Syntax,      // not [+-]digits[.digits][e[+-]digits] (or [+-].digits...)
  NonFinite,   // a spelling of NaN or infinity (nan, inf, infinity, YAML's .nan / .inf), any case and sign
  OutOfRange,  // decimal syntax, but beyond the range of a double (1e999, 1e-999)
};

/// Parses `text` as a plain decimal number, the whole string, no blanks; `*value` is set when Ok.
DecimalStatus parseDecimal(const std::string& text, double* value);

}  // namespace tiltwing
