// numbers.cpp — numeric tower (seed: fixnums and flonums; bignums and ratnums to come).
#include "runtime/numbers.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "runtime/equal.hpp"

namespace ergo::num {

bool is_number(Value v) { return v.is_fixnum() || is_type(v, Type::Flonum) || is_type(v, Type::Bignum) || is_type(v, Type::Ratnum); }
bool is_real(Value v) { return is_number(v); }
bool is_exact(Value v) { return !is_type(v, Type::Flonum); }
bool is_exact_integer(Value v) { return v.is_fixnum() || is_type(v, Type::Bignum); }
bool is_integer(Value v) {
  if (is_exact_integer(v)) return true;
  if (is_type(v, Type::Flonum)) {
    double d = flonum_value(v);
    return std::isfinite(d) && d == std::floor(d);
  }
  return false;
}
bool is_rational(Value v) {
  if (is_type(v, Type::Flonum)) return std::isfinite(flonum_value(v));
  return is_number(v);
}

Value make_integer(Interp& I, int64_t n) {
  (void)I;
  if (Value::fits_fixnum(n)) return Value::fixnum(n);
  throw_exn(I, ExnKind::Fail, "bignums are not available yet");
}
Value make_unsigned(Interp& I, uint64_t n) {
  if (n <= uint64_t(Value::kFixMax)) return Value::fixnum(int64_t(n));
  throw_exn(I, ExnKind::Fail, "bignums are not available yet");
}
Value make_flonum(Interp& I, double x) { return I.heap.flonum(x); }
Value integer_from_string(Interp& I, std::string_view digits, int radix) {
  int64_t v = 0;
  auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v, radix);
  if (r.ec != std::errc()) throw_exn(I, ExnKind::Fail, "bignums are not available yet");
  return make_integer(I, v);
}

double to_double(Value a) {
  if (a.is_fixnum()) return double(a.as_fixnum());
  if (is_type(a, Type::Flonum)) return flonum_value(a);
  return 0.0;
}
bool to_int64(Value a, int64_t* out) {
  if (a.is_fixnum()) {
    *out = a.as_fixnum();
    return true;
  }
  return false;
}

namespace {
[[noreturn]] void not_number(Interp& I, const char* who, Value v) { throw_wrong_type(I, who, "number?", v); }
void check(Interp& I, const char* who, Value v) {
  if (!is_number(v)) not_number(I, who, v);
}
}  // namespace

Value add(Interp& I, Value a, Value b) {
  check(I, "+", a);
  check(I, "+", b);
  if (a.is_fixnum() && b.is_fixnum()) return make_integer(I, a.as_fixnum() + b.as_fixnum());
  return make_flonum(I, to_double(a) + to_double(b));
}
Value sub(Interp& I, Value a, Value b) {
  check(I, "-", a);
  check(I, "-", b);
  if (a.is_fixnum() && b.is_fixnum()) return make_integer(I, a.as_fixnum() - b.as_fixnum());
  return make_flonum(I, to_double(a) - to_double(b));
}
Value mul(Interp& I, Value a, Value b) {
  check(I, "*", a);
  check(I, "*", b);
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t z;
    if (!__builtin_mul_overflow(a.as_fixnum(), b.as_fixnum(), &z)) return make_integer(I, z);
  }
  return make_flonum(I, to_double(a) * to_double(b));
}
Value div(Interp& I, Value a, Value b) {
  check(I, "/", a);
  check(I, "/", b);
  if (b.is_fixnum() && b.as_fixnum() == 0) throw_exn(I, ExnKind::DivideByZero, "/: division by zero");
  if (a.is_fixnum() && b.is_fixnum() && a.as_fixnum() % b.as_fixnum() == 0)
    return make_integer(I, a.as_fixnum() / b.as_fixnum());
  return make_flonum(I, to_double(a) / to_double(b));
}
Value negate(Interp& I, Value a) { return sub(I, Value::fixnum(0), a); }
Value quotient(Interp& I, Value a, Value b, const char* who) {
  if (!a.is_fixnum() || !b.is_fixnum()) throw_wrong_type(I, who, "integer?", a);
  if (b.as_fixnum() == 0) throw_exn(I, ExnKind::DivideByZero, std::string(who) + ": undefined for 0");
  return Value::fixnum(a.as_fixnum() / b.as_fixnum());
}
Value remainder(Interp& I, Value a, Value b, const char* who) {
  if (!a.is_fixnum() || !b.is_fixnum()) throw_wrong_type(I, who, "integer?", a);
  if (b.as_fixnum() == 0) throw_exn(I, ExnKind::DivideByZero, std::string(who) + ": undefined for 0");
  return Value::fixnum(a.as_fixnum() % b.as_fixnum());
}
Value modulo(Interp& I, Value a, Value b, const char* who) {
  if (!a.is_fixnum() || !b.is_fixnum()) throw_wrong_type(I, who, "integer?", a);
  if (b.as_fixnum() == 0) throw_exn(I, ExnKind::DivideByZero, std::string(who) + ": undefined for 0");
  int64_t m = a.as_fixnum() % b.as_fixnum();
  if (m != 0 && ((m < 0) != (b.as_fixnum() < 0))) m += b.as_fixnum();
  return Value::fixnum(m);
}
Value expt(Interp& I, Value base, Value e) { return make_flonum(I, std::pow(to_double(base), to_double(e))); }
Value sqrt(Interp& I, Value a) { return make_flonum(I, std::sqrt(to_double(a))); }
Value exact_to_inexact(Interp& I, Value a) { return make_flonum(I, to_double(a)); }
Value inexact_to_exact(Interp& I, Value a, const char*) { return make_integer(I, int64_t(to_double(a))); }

int compare(Interp& I, Value a, Value b, const char* who) {
  check(I, who, a);
  check(I, who, b);
  if (a.is_fixnum() && b.is_fixnum()) return a.as_fixnum() < b.as_fixnum() ? -1 : a.as_fixnum() > b.as_fixnum();
  double x = to_double(a), y = to_double(b);
  if (std::isnan(x) || std::isnan(y)) return kUnordered;
  return x < y ? -1 : x > y;
}
bool num_equal(Interp& I, Value a, Value b, const char* who) { return compare(I, a, b, who) == 0; }
bool is_zero(Interp& I, Value a, const char* who) {
  check(I, who, a);
  return to_double(a) == 0.0;
}
int sign(Interp& I, Value a, const char* who) { return compare(I, a, Value::fixnum(0), who); }

bool eqv(Value a, Value b) {
  if (is_type(a, Type::Flonum) && is_type(b, Type::Flonum)) {
    double x = flonum_value(a), y = flonum_value(b);
    if (std::isnan(x) && std::isnan(y)) return true;
    return x == y && std::signbit(x) == std::signbit(y);
  }
  return a == b;
}
uint64_t hash(Value a) {
  if (is_type(a, Type::Flonum)) {
    double d = flonum_value(a);
    uint64_t h;
    std::memcpy(&h, &d, 8);
    return h;
  }
  return a.bits();
}

std::string flonum_to_string(double x) {
  if (std::isnan(x)) return "+nan.0";
  if (std::isinf(x)) return x > 0 ? "+inf.0" : "-inf.0";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  // shortest digits; reformat exponent the way Racket does
  size_t e = s.find('e');
  std::string mant = e == std::string::npos ? s : s.substr(0, e);
  int exp10 = e == std::string::npos ? 0 : std::atoi(s.c_str() + e + 1);
  bool neg = !mant.empty() && mant[0] == '-';
  if (neg) mant = mant.substr(1);
  std::string digits;
  int point = 0;  // position of decimal point relative to digits start
  size_t dot = mant.find('.');
  if (dot == std::string::npos) {
    digits = mant;
    point = int(mant.size());
  } else {
    digits = mant.substr(0, dot) + mant.substr(dot + 1);
    point = int(dot);
  }
  // strip leading zeros
  size_t lz = 0;
  while (lz + 1 < digits.size() && digits[lz] == '0') {
    ++lz;
    --point;
  }
  digits = digits.substr(lz);
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  point += exp10;
  int exponent = point - 1;  // scientific exponent
  std::string out = neg ? "-" : "";
  if (digits == "0") return out + "0.0";
  if (exponent >= 21 || exponent < -7) {
    out += digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    out += "e";
    out += exponent >= 0 ? "+" : "-";
    out += std::to_string(std::abs(exponent));
    return out;
  }
  if (point <= 0) {
    out += "0.";
    out += std::string(size_t(-point), '0');
    out += digits;
  } else if (size_t(point) >= digits.size()) {
    out += digits;
    out += std::string(size_t(point) - digits.size(), '0');
    out += ".0";
  } else {
    out += digits.substr(0, size_t(point));
    out += ".";
    out += digits.substr(size_t(point));
  }
  return out;
}

std::optional<Value> parse(Interp& I, std::string_view text, int radix) {
  if (text.empty()) return std::nullopt;
  if (text == "+inf.0") return make_flonum(I, INFINITY);
  if (text == "-inf.0") return make_flonum(I, -INFINITY);
  if (text == "+nan.0" || text == "-nan.0") return make_flonum(I, NAN);
  std::string_view t = text;
  if (t[0] == '+') t = t.substr(1);
  if (t.empty()) return std::nullopt;
  bool all_digits = true;
  for (size_t i = (t[0] == '-'); i < t.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) all_digits = false;
  if (all_digits && t.size() > size_t(t[0] == '-')) {
    int64_t v;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v, radix);
    if (r.ec == std::errc() && r.ptr == t.data() + t.size()) return make_integer(I, v);
    return std::nullopt;
  }
  // decimal
  bool ok = false;
  for (char c : t) {
    if (std::isdigit(static_cast<unsigned char>(c))) ok = true;
    else if (!(c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+')) return std::nullopt;
  }
  if (!ok) return std::nullopt;
  double d;
  auto r = std::from_chars(t.data(), t.data() + t.size(), d);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return std::nullopt;
  return make_flonum(I, d);
}

std::string to_string(Interp& I, Value a, int radix) {
  (void)I;
  if (a.is_fixnum()) {
    char buf[80];
    auto r = std::to_chars(buf, buf + sizeof buf, a.as_fixnum(), radix);
    return std::string(buf, r.ptr);
  }
  if (is_type(a, Type::Flonum)) return flonum_to_string(flonum_value(a));
  return "#<number>";
}

namespace {
Value p_add(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(0);
  for (int i = 0; i < n; ++i) r = add(I, r, a[i]);
  return r;
}
Value p_mul(Interp& I, Value* a, int n) {
  Value r = Value::fixnum(1);
  for (int i = 0; i < n; ++i) r = mul(I, r, a[i]);
  return r;
}
Value p_sub(Interp& I, Value* a, int n) {
  if (n == 1) return negate(I, a[0]);
  Value r = a[0];
  for (int i = 1; i < n; ++i) r = sub(I, r, a[i]);
  return r;
}
Value p_div(Interp& I, Value* a, int n) {
  if (n == 1) return div(I, Value::fixnum(1), a[0]);
  Value r = a[0];
  for (int i = 1; i < n; ++i) r = div(I, r, a[i]);
  return r;
}
#define CMP(fname, sname, test)                                  \
  Value fname(Interp& I, Value* a, int n) {                      \
    for (int i = 0; i + 1 < n; ++i) {                            \
      int c = compare(I, a[i], a[i + 1], sname);                 \
      if (c == kUnordered || !(test)) return kFalse;             \
    }                                                            \
    if (n == 1) check(I, sname, a[0]);                           \
    return kTrue;                                                \
  }
CMP(p_lt, "<", c < 0)
CMP(p_gt, ">", c > 0)
CMP(p_le, "<=", c <= 0)
CMP(p_ge, ">=", c >= 0)
CMP(p_eq, "=", c == 0)
Value p_zero(Interp& I, Value* a, int) { return Value::boolean(is_zero(I, a[0])); }
Value p_add1(Interp& I, Value* a, int) { return add(I, a[0], Value::fixnum(1)); }
Value p_sub1(Interp& I, Value* a, int) { return sub(I, a[0], Value::fixnum(1)); }
Value p_number_p(Interp&, Value* a, int) { return Value::boolean(is_number(a[0])); }
Value p_quotient(Interp& I, Value* a, int) { return quotient(I, a[0], a[1]); }
Value p_remainder(Interp& I, Value* a, int) { return remainder(I, a[0], a[1]); }
Value p_modulo(Interp& I, Value* a, int) { return modulo(I, a[0], a[1]); }

const PrimDef kNumberPrims[] = {
    {"+", p_add, 0, -1},       {"*", p_mul, 0, -1},      {"-", p_sub, 1, -1},       {"/", p_div, 1, -1},
    {"<", p_lt, 1, -1},        {">", p_gt, 1, -1},       {"<=", p_le, 1, -1},       {">=", p_ge, 1, -1},
    {"=", p_eq, 1, -1},        {"zero?", p_zero, 1, 1},  {"add1", p_add1, 1, 1},    {"sub1", p_sub1, 1, 1},
    {"number?", p_number_p, 1, 1}, {"quotient", p_quotient, 2, 2}, {"remainder", p_remainder, 2, 2},
    {"modulo", p_modulo, 2, 2},
};
}  // namespace

void register_primitives(Interp& I) { I.define_primitives(kNumberPrims); }

}  // namespace ergo::num
