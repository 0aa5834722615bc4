// number_text.cpp — numbers to and from text in Racket's syntax (parsing, shortest flonum printing).
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

// ---------------------------------------------------------------------------
// Printing
// ---------------------------------------------------------------------------

namespace {

// When the double lies exactly halfway between the two shortest digit
// strings that read back as it, std::to_chars picks the even last digit but
// Racket picks the one of larger magnitude. A tie needs the exact decimal
// expansion of |x| to be the printed digits plus one more digit 5. With
// |x| = m * 2^e (m odd) and j = exponent - n (the place of that extra
// digit), r = |x| / 10^j must be an integer ending in 5, which is only
// possible when e == j (e < 0: r = m * 5^-e) or, for integers, e == j >= 0
// (r = m / 5^j).
void round_tie_up(double x, std::string& digits, int& exponent) {
  int e2;
  double frac = std::frexp(std::fabs(x), &e2);
  uint64_t m = uint64_t(std::ldexp(frac, 53));
  int e = e2 - 53;
  if (m == 0) return;
  int tz = __builtin_ctzll(m);
  m >>= tz;
  e += tz;
  int n = int(digits.size());
  int j = exponent - n;
  if (e != j) return;
  unsigned __int128 r;
  if (e < 0) {
    r = m;
    for (int i = 0; i < -e; ++i) {
      r *= 5;
      if (r >= (unsigned __int128)(10000000000000000000ull)) return;  // more than 19 digits: no tie
    }
  } else {
    uint64_t p = 1;
    for (int i = 0; i < e; ++i) {
      if (p > m) return;
      p *= 5;
    }
    if (m % p != 0) return;
    r = m / p;
  }
  if (r % 10 != 5) return;
  unsigned __int128 lower = r / 10;
  std::string lower_digits;
  for (unsigned __int128 t = lower; t > 0; t /= 10) lower_digits.insert(lower_digits.begin(), char('0' + int(t % 10)));
  if (lower_digits != digits) return;  // to_chars already chose the upper candidate
  std::string upper;
  for (unsigned __int128 t = lower + 1; t > 0; t /= 10) upper.insert(upper.begin(), char('0' + int(t % 10)));
  if (upper.size() > digits.size()) ++exponent;  // carried into a new leading digit
  while (upper.size() > 1 && upper.back() == '0') upper.pop_back();
  digits = upper;
}

}  // namespace

// Racket prints the shortest digit string that reads back as the same
// double, d1 d2 ... dn scaled so that the first digit has exponent E:
//  * positionally when -4 <= E < 14, or when E >= 14 and E - n < 3
//    (123456789123000.0 but 1e+14);
//  * otherwise as d1.d2...dn e<sign>E, the sign written only when E > 0
//    (1e+21, 1.5e-7).
// An integral value printed positionally ends in ".0".
std::string flonum_to_string(double x) {
  if (std::isnan(x)) return "+nan.0";
  if (std::isinf(x)) return x > 0 ? "+inf.0" : "-inf.0";
  if (x == 0) return std::signbit(x) ? "-0.0" : "0.0";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  std::string_view sci(buf, size_t(res.ptr - buf));  // [-]d[.ddd]e(+|-)XX
  std::string out;
  if (sci[0] == '-') {
    out += '-';
    sci.remove_prefix(1);
  }
  size_t e_pos = sci.find('e');
  std::string digits;
  for (char c : sci.substr(0, e_pos))
    if (c != '.') digits += c;
  int exponent = 0;
  std::from_chars(sci.data() + e_pos + (sci[e_pos + 1] == '+' ? 2 : 1), sci.data() + sci.size(), exponent);
  round_tie_up(x, digits, exponent);
  int n = int(digits.size());
  bool positional = exponent >= -4 && (exponent < 14 || exponent - n < 3);
  if (!positional) {
    out += digits[0];
    if (n > 1) {
      out += '.';
      out.append(digits, 1, std::string::npos);
    }
    out += 'e';
    if (exponent > 0) out += '+';
    out += std::to_string(exponent);
    return out;
  }
  if (exponent < 0) {
    out += "0.";
    out.append(size_t(-exponent - 1), '0');
    out += digits;
  } else if (exponent + 1 >= n) {
    out += digits;
    out.append(size_t(exponent + 1 - n), '0');
    out += ".0";
  } else {
    out.append(digits, 0, size_t(exponent + 1));
    out += '.';
    out.append(digits, size_t(exponent + 1), std::string::npos);
  }
  return out;
}

namespace {

void append_integer(std::string& out, Value v, int radix) {
  if (v.is_fixnum()) {
    char buf[80];
    auto r = std::to_chars(buf, buf + sizeof buf, v.as_fixnum(), radix);
    out.append(buf, r.ptr);
    return;
  }
  ZView z(v);
  size_t start = out.size();
  out.resize(start + mpz_sizeinbase(z, radix) + 2);
  mpz_get_str(&out[start], radix, z);
  out.resize(start + std::strlen(&out[start]));
}

}  // namespace

std::string to_string(Interp& I, Value a, int radix) {
  (void)I;
  std::string out;
  switch (kind_of(a)) {
    case Kind::Fixnum:
    case Kind::Bignum: append_integer(out, a, radix); break;
    case Kind::Ratnum:
      append_integer(out, ratnum_numerator(a), radix);
      out += '/';
      append_integer(out, ratnum_denominator(a), radix);
      break;
    case Kind::Flonum: return flonum_to_string(flonum_value(a));
    case Kind::Complex: {
      // 1+2i, 1.0-0.0i, 0+1i, +nan.0+inf.0i: the imaginary part always signed
      out = to_string(I, complex_real(a), radix);
      std::string im = to_string(I, complex_imag(a), radix);
      if (im[0] != '-' && im[0] != '+') out += '+';
      out += im;
      out += 'i';
      break;
    }
    default: return "#<not-a-number>";
  }
  return out;
}

std::string to_decimal_string(Interp& I, Value a, int64_t digits) {
  bool negative = is_flonum(a) ? std::signbit(flonum_value(a)) : exact_sign(a) < 0;
  Mpq q;
  if (is_flonum(a)) mpq_set_d(q, flonum_value(a)); else mpq_set_value(q, a);
  mpq_abs(q, q);
  Mpz scale;
  mpz_ui_pow_ui(scale, 10, uint64_t(digits));
  mpz_mul(mpq_numref(q.get()), mpq_numref(q.get()), scale);
  mpq_canonicalize(q);
  Value scaled = round(I, make_rational_from_mpq(I, q));  // ties to even, as Racket's round
  Mpz whole, frac;
  mpz_tdiv_qr(whole, frac, ZView(scaled), scale);
  std::string out = negative ? "-" : "";
  append_integer(out, make_integer_from_mpz(I, whole), 10);
  out += '.';
  if (digits > 0) {
    std::string f;
    append_integer(f, make_integer_from_mpz(I, frac), 10);
    out.append(size_t(digits) - f.size(), '0');
    out += f;
  }
  return out;
}

// ---------------------------------------------------------------------------
// Parsing
// ---------------------------------------------------------------------------

namespace {

int digit_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
  return 99;
}
bool is_digit(char c, int radix) { return digit_value(c) < radix; }
bool is_exponent_marker(char c, int radix) {
  switch (c) {
    case 'e': case 'E': case 'd': case 'D': case 'f': case 'F':
    case 's': case 'S': case 'l': case 'L': return !is_digit(c, radix);
    default: return false;
  }
}
bool ieq(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  return true;
}

// Exponents beyond this are refused for exact results (the number would be
// absurdly large) and saturate for inexact ones.
constexpr int64_t kMaxExactExponent = int64_t(1) << 20;

// The pieces of an unsigned real: digits (with '#' as 0) scaled by
// radix^(exponent - fraction_digits), optionally over a denominator.
struct RealSyntax {
  std::string mantissa;     // digit characters, '#' replaced by '0'
  int64_t fraction_digits = 0;
  std::string denominator;  // nonempty for a ratio
  int64_t exponent = 0;
  bool inexact_syntax = false;  // a '.', a '#' or an exponent
};

// Scan a run of digits, '#' placeholders allowed once at least one digit was
// seen (and then only '#'). `seen_hash` carries over from an integer part to
// its fraction.
size_t scan_digits(std::string_view s, size_t i, int radix, std::string& out, bool& seen_hash, bool allow_leading_hash) {
  while (i < s.size()) {
    char c = s[i];
    if (c == '#') {
      if (out.empty() && !allow_leading_hash) break;
      seen_hash = true;
      out += '0';
    } else if (is_digit(c, radix) && !seen_hash) {
      out += c;
    } else {
      break;
    }
    ++i;
  }
  return i;
}

bool parse_exponent(std::string_view s, size_t& i, int radix, int64_t& exponent) {
  size_t j = i + 1;  // past the marker
  bool negative = false;
  if (j < s.size() && (s[j] == '+' || s[j] == '-')) negative = s[j++] == '-';
  size_t start = j;
  int64_t e = 0;
  while (j < s.size() && is_digit(s[j], radix)) {
    if (e < (int64_t(1) << 40)) e = e * radix + digit_value(s[j]);
    ++j;
  }
  if (j == start) return false;
  exponent = negative ? -e : e;
  i = j;
  return true;
}

bool parse_ureal(std::string_view s, int radix, RealSyntax& r) {
  size_t i = 0;
  bool seen_hash = false;
  i = scan_digits(s, i, radix, r.mantissa, seen_hash, false);
  size_t int_digits = r.mantissa.size();
  if (i < s.size() && s[i] == '/') {
    if (int_digits == 0) return false;
    bool den_hash = false;
    i = scan_digits(s, i + 1, radix, r.denominator, den_hash, false);
    if (r.denominator.empty()) return false;
    r.inexact_syntax = seen_hash || den_hash;
  } else {
    if (i < s.size() && s[i] == '.') {
      r.inexact_syntax = true;
      std::string frac;
      bool frac_hash = seen_hash;
      i = scan_digits(s, i + 1, radix, frac, frac_hash, int_digits > 0);
      r.fraction_digits = int64_t(frac.size());
      r.mantissa += frac;
      seen_hash = frac_hash;
    }
    if (r.mantissa.empty()) return false;
    if (seen_hash) r.inexact_syntax = true;
  }
  if (i < s.size() && is_exponent_marker(s[i], radix)) {
    if (!parse_exponent(s, i, radix, r.exponent)) return false;
    r.inexact_syntax = true;
  }
  return i == s.size();
}

// Powers of ten that doubles hold exactly.
constexpr double kExactPowersOf10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The correctly rounded double of mantissa * radix^scale (mantissa >= 0).
double scaled_to_double(mpz_srcptr mantissa, int radix, int64_t scale) {
  if (mpz_sgn(mantissa) == 0) return 0.0;
  double log2_radix = std::log2(double(radix));
  double magnitude_bits = double(mpz_sizeinbase(mantissa, 2)) + double(scale) * log2_radix;
  if (magnitude_bits > 1100) return std::numeric_limits<double>::infinity();
  if (magnitude_bits < -1200) return 0.0;
  if (radix == 10 && mpz_sizeinbase(mantissa, 2) <= 53 && scale >= -22 && scale <= 22) {
    double m = mpz_get_d(mantissa);  // exact; one correctly rounded operation follows
    return scale >= 0 ? m * kExactPowersOf10[scale] : m / kExactPowersOf10[-scale];
  }
  Mpz power;
  mpz_ui_pow_ui(power, unsigned(radix), uint64_t(scale < 0 ? -scale : scale));
  if (scale >= 0) {
    Mpz whole;
    mpz_mul(whole, mantissa, power);
    return mpz_to_double(whole);
  }
  return ratio_to_double(mantissa, power);
}

std::optional<Value> parse_real(Interp& I, std::string_view s, int radix, char exactness) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    std::string_view rest = s.substr(1);
    bool inf = ieq(rest, "inf.0") || ieq(rest, "inf.f");
    bool nan = ieq(rest, "nan.0") || ieq(rest, "nan.f");
    if (inf || nan) {
      if (exactness == 'e') return std::nullopt;
      double d = nan ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
      return make_flonum(I, negative && inf ? -d : d);
    }
    s = rest;
  }
  RealSyntax r;
  if (s.empty() || !parse_ureal(s, radix, r)) return std::nullopt;
  bool inexact = exactness == 'i' || (exactness != 'e' && r.inexact_syntax);
  int64_t scale = r.exponent - r.fraction_digits;
  Mpz mantissa;
  mpz_set_str(mantissa, r.mantissa.c_str(), radix);
  if (!r.denominator.empty()) {
    Mpz den;
    mpz_set_str(den, r.denominator.c_str(), radix);
    if (mpz_sgn(den.get()) == 0) return std::nullopt;
    if (inexact) {
      // (n/d) * radix^exponent, rounded once.
      Mpq q;
      mpz_set(mpq_numref(q.get()), mantissa);
      mpz_set(mpq_denref(q.get()), den);
      Mpz power;
      if (r.exponent > 1100 || r.exponent < -1100) {
        double d = mpz_sgn(mantissa.get()) == 0 ? 0.0
                   : r.exponent > 0                 ? std::numeric_limits<double>::infinity()
                                                    : 0.0;
        return make_flonum(I, negative ? -d : d);
      }
      mpz_ui_pow_ui(power, unsigned(radix), uint64_t(r.exponent < 0 ? -r.exponent : r.exponent));
      if (r.exponent >= 0) mpz_mul(mpq_numref(q.get()), mpq_numref(q.get()), power);
      else mpz_mul(mpq_denref(q.get()), mpq_denref(q.get()), power);
      double d = ratio_to_double(mpq_numref(q.get()), mpq_denref(q.get()));
      return make_flonum(I, negative ? -d : d);
    }
    if (r.exponent > kMaxExactExponent || r.exponent < -kMaxExactExponent) return std::nullopt;
    if (r.exponent != 0) {
      Mpz power;
      mpz_ui_pow_ui(power, unsigned(radix), uint64_t(r.exponent < 0 ? -r.exponent : r.exponent));
      if (r.exponent > 0) mpz_mul(mantissa, mantissa, power);
      else mpz_mul(den, den, power);
    }
    if (negative) mpz_neg(mantissa, mantissa);
    return make_rational_from_mpz(I, mantissa, den);
  }
  if (inexact) {
    double d = scaled_to_double(mantissa, radix, scale);
    return make_flonum(I, negative ? -d : d);
  }
  if (scale > kMaxExactExponent || scale < -kMaxExactExponent) {
    if (mpz_sgn(mantissa.get()) == 0) return Value::fixnum(0);
    return std::nullopt;
  }
  if (negative) mpz_neg(mantissa, mantissa);
  Mpz power;
  mpz_ui_pow_ui(power, unsigned(radix), uint64_t(scale < 0 ? -scale : scale));
  if (scale >= 0) {
    mpz_mul(mantissa, mantissa, power);
    return make_integer_from_mpz(I, mantissa);
  }
  return make_rational_from_mpz(I, mantissa, power);
}

// Plain decimal integers (the common case) without GMP.
std::optional<Value> parse_small_decimal(std::string_view s) {
  size_t i = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i == s.size() || s.size() - i > 18) return std::nullopt;
  int64_t v = 0;
  for (size_t j = i; j < s.size(); ++j) {
    if (s[j] < '0' || s[j] > '9') return std::nullopt;
    v = v * 10 + (s[j] - '0');
  }
  return Value::fixnum(s[0] == '-' ? -v : v);
}

// Does text (after the prefixes) have the syntax of a real: a signed ureal
// or a signed inf/nan? Division by zero still counts as number syntax.
bool is_real_syntax(std::string_view s, int radix, bool sign_required) {
  bool has_sign = !s.empty() && (s[0] == '+' || s[0] == '-');
  if (sign_required && !has_sign) return false;
  if (has_sign) {
    std::string_view rest = s.substr(1);
    if (ieq(rest, "inf.0") || ieq(rest, "inf.f") || ieq(rest, "nan.0") || ieq(rest, "nan.f")) return true;
    s = rest;
  }
  RealSyntax r;
  return !s.empty() && parse_ureal(s, radix, r);
}

// Where the imaginary part of a rectangular body (the text before the final
// `i`) starts: the last sign that is not an exponent's. npos if none.
size_t imaginary_start(std::string_view body, int radix) {
  for (size_t k = body.size(); k-- > 0;) {
    if (body[k] != '+' && body[k] != '-') continue;
    if (k >= 2 && is_exponent_marker(body[k - 1], radix) && is_digit(body[k - 2], radix)) continue;
    return k;
  }
  return std::string_view::npos;
}

// Rectangular a+bi, +bi, a+i, -i and polar m@a. #e and #i apply to both
// parts; a polar number under #e is computed inexactly, then made exact.
std::optional<Value> parse_complex(Interp& I, std::string_view s, int radix, char exactness) {
  size_t at = s.find('@');
  if (at != std::string_view::npos) {
    char part_exactness = exactness == 'e' ? 0 : exactness;
    auto m = parse_real(I, s.substr(0, at), radix, part_exactness);
    if (!m) return std::nullopt;
    auto a = parse_real(I, s.substr(at + 1), radix, part_exactness);
    if (!a) return std::nullopt;
    Value z = make_polar(I, *m, *a);
    if (exactness != 'e') return z;
    CDouble parts = to_cdouble(z);
    if (!std::isfinite(parts.re) || !std::isfinite(parts.im)) return std::nullopt;
    return inexact_to_exact(I, z);
  }
  if (s.size() < 2 || (s.back() != 'i' && s.back() != 'I')) return std::nullopt;
  std::string_view body = s.substr(0, s.size() - 1);
  size_t k = imaginary_start(body, radix);
  if (k == std::string_view::npos) return std::nullopt;
  std::string_view re_text = body.substr(0, k), im_text = body.substr(k);
  std::optional<Value> im;
  if (im_text.size() == 1) {
    im = Value::fixnum(im_text[0] == '-' ? -1 : 1);
    if (exactness == 'i') im = make_flonum(I, double(im->as_fixnum()));
  } else {
    im = parse_real(I, im_text, radix, exactness);
  }
  if (!im) return std::nullopt;
  Value re = Value::fixnum(0);
  if (!re_text.empty()) {
    auto r = parse_real(I, re_text, radix, exactness);
    if (!r) return std::nullopt;
    re = *r;
  } else if (exactness == 'i') {
    re = make_flonum(I, 0.0);
  }
  return make_rectangular(I, re, *im);
}

}  // namespace

bool is_number_syntax(std::string_view text, int radix) {
  size_t i = 0;
  bool exactness = false, radix_given = false;
  while (i < text.size() && text[i] == '#') {
    if (i + 1 >= text.size()) return false;
    char p = char(std::tolower(static_cast<unsigned char>(text[i + 1])));
    if (p == 'e' || p == 'i') {
      if (exactness) return false;
      exactness = true;
    } else if (p == 'x' || p == 'o' || p == 'b' || p == 'd') {
      if (radix_given) return false;
      radix_given = true;
      radix = p == 'x' ? 16 : p == 'o' ? 8 : p == 'b' ? 2 : 10;
    } else {
      return false;
    }
    i += 2;
  }
  std::string_view s = text.substr(i);
  if (s.empty()) return false;
  if (is_real_syntax(s, radix, false)) return true;
  size_t at = s.find('@');  // polar: real@real
  if (at != std::string_view::npos)
    return is_real_syntax(s.substr(0, at), radix, false) && is_real_syntax(s.substr(at + 1), radix, false);
  char last = char(std::tolower(static_cast<unsigned char>(s.back())));
  if (last != 'i') return false;
  std::string_view body = s.substr(0, s.size() - 1);  // rectangular: [real](+|-)[ureal]i
  size_t k = imaginary_start(body, radix);
  if (k == std::string_view::npos) return false;
  std::string_view re = body.substr(0, k), im = body.substr(k);
  bool im_ok = im.size() == 1 || is_real_syntax(im, radix, true);
  return im_ok && (re.empty() || is_real_syntax(re, radix, false));
}

std::optional<Value> parse(Interp& I, std::string_view text, int radix) {
  if (text.empty()) return std::nullopt;
  char c0 = text[0];
  if (c0 != '#' && c0 != '+' && c0 != '-' && c0 != '.' && !is_digit(c0, radix)) return std::nullopt;
  if (radix == 10 && c0 != '#') {
    if (auto v = parse_small_decimal(text)) return v;
  }
  size_t i = 0;
  char exactness = 0;
  bool radix_given = false;
  while (i < text.size() && text[i] == '#') {
    if (i + 1 >= text.size()) return std::nullopt;
    char p = char(std::tolower(static_cast<unsigned char>(text[i + 1])));
    if (p == 'e' || p == 'i') {
      if (exactness) return std::nullopt;
      exactness = p;
    } else if (p == 'x' || p == 'o' || p == 'b' || p == 'd') {
      if (radix_given) return std::nullopt;
      radix_given = true;
      radix = p == 'x' ? 16 : p == 'o' ? 8 : p == 'b' ? 2 : 10;
    } else {
      return std::nullopt;
    }
    i += 2;
  }
  std::string_view body = text.substr(i);
  if (auto v = parse_real(I, body, radix, exactness)) return v;
  return parse_complex(I, body, radix, exactness);
}

}  // namespace ergo::num
