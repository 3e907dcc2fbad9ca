#include "common/decimal_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tiltwing {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool isNonFiniteWord(const std::string& s) {
  size_t b = s.empty() || (s[0] != '+' && s[0] != '-') ? 0 : 1;
  if (b < s.size() && s[b] == '.') ++b;  // YAML's .nan and .inf
  std::string w;
  for (size_t i = b; i < s.size(); ++i) w += lower(s[i]);
  return w == "nan" || w == "inf" || w == "infinity";
}

// [+-]? (digits (. digits*)? | . digits) ([eE] [+-]? digits)?
bool isDecimalSyntax(const std::string& s) {
  size_t i = 0;
  const size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t int_digits = 0, frac_digits = 0;
  while (i < n && isDigit(s[i])) ++i, ++int_digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && isDigit(s[i])) ++i, ++frac_digits;
  }
  if (int_digits + frac_digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < n && isDigit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

}  // namespace

DecimalStatus parseDecimal(const std::string& text, double* value) {
  if (isNonFiniteWord(text)) return DecimalStatus::NonFinite;
  if (!isDecimalSyntax(text)) return DecimalStatus::Syntax;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  // ERANGE: overflow (inf) or an underflow to a denormal or zero; either way not the number written
  if (errno == ERANGE || !std::isfinite(v)) return DecimalStatus::OutOfRange;
  *value = v;
  return DecimalStatus::Ok;
}

}  // namespace tiltwing
