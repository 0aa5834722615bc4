// format.cpp — the format/printf directive interpreter and racket/format's ~a ~s ~v ~e ~r.
#include "runtime/format.hpp"

#include <gmp.h>

#include <cmath>
#include <cstring>

#include "print/printer.hpp"
#include "runtime/keyword_args.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"

namespace ergo {

std::string string_utf8(Value s) { return utf8_encode(std::u32string_view(string_data(s), string_length(s))); }

// ---------------------------------------------------------------------------
// format / printf
// ---------------------------------------------------------------------------

namespace {

bool is_format_space(char32_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// "; arguments were: 1 'x" (nothing when there are no arguments).
std::string arguments_were(Interp& I, const Value* args, int argc) {
  if (argc == 0) return {};
  std::string s = "; arguments were:";
  for (int k = 0; k < argc; ++k) s += " " + print_to_string(I, args[k], PrintStyle::Print);
  return s;
}

[[noreturn]] void ill_formed(Interp& I, const char* who, const std::string& explanation, const Value* args,
                             int argc) {
  throw_exn(I, ExnKind::Contract, std::string(who) + ": ill-formed pattern string\n  explanation: " + explanation +
                                      arguments_were(I, args, argc));
}

// Check the pattern and count the arguments it consumes.
int count_directives(Interp& I, const char* who, const char32_t* f, size_t n, const Value* args, int argc) {
  int needed = 0;
  for (size_t i = 0; i < n; ++i) {
    if (f[i] != '~') continue;
    if (i + 1 >= n) ill_formed(I, who, "cannot end in `~`", args, argc);
    char32_t d = f[++i];
    switch (d) {
      case 'a': case 'A': case 's': case 'S': case 'v': case 'V': case 'e': case 'E':
      case 'c': case 'C': case 'b': case 'B': case 'o': case 'O': case 'x': case 'X':
        ++needed;
        break;
      case 'n': case '%': case '~':
        break;
      default:
        if (is_format_space(d)) break;
        {
          std::string tag = "tag `~";
          utf8_append(tag, d);
          ill_formed(I, who, tag + "` not allowed", args, argc);
        }
    }
  }
  return needed;
}

[[noreturn]] void bad_format_argument(Interp& I, const char* who, const char* what, Value v, const Value* args,
                                      int argc) {
  throw_exn(I, ExnKind::Contract, std::string(who) + ": format string requires " + what +
                                      ", given something else\n  bad argument: " +
                                      print_to_string(I, v, PrintStyle::Print) + arguments_were(I, args, argc));
}

}  // namespace

std::string format_directives(Interp& I, const char* who, Value fmt, const Value* args, int argc) {
  if (!is_string(fmt)) throw_wrong_type(I, who, "string?", fmt);
  const char32_t* f = string_data(fmt);
  size_t n = string_length(fmt);
  int needed = count_directives(I, who, f, n, args, argc);
  if (needed != argc) {
    throw_exn(I, ExnKind::Contract, std::string(who) + ": format string requires " + std::to_string(needed) +
                                        " arguments, given " + std::to_string(argc) + arguments_were(I, args, argc));
  }
  std::string out;
  int next = 0;
  for (size_t i = 0; i < n; ++i) {
    char32_t c = f[i];
    if (c != '~') {
      utf8_append(out, c);
      continue;
    }
    char32_t d = f[++i];
    switch (d) {
      case 'a': case 'A': print_value(I, out, args[next++], PrintStyle::Display); break;
      case 's': case 'S': print_value(I, out, args[next++], PrintStyle::Write); break;
      case 'v': case 'V': case 'e': case 'E': print_value(I, out, args[next++], PrintStyle::Print); break;
      case 'c': case 'C': {
        Value ch = args[next++];
        if (!ch.is_char()) bad_format_argument(I, who, "a character", ch, args, argc);
        utf8_append(out, ch.as_char());
        break;
      }
      case 'b': case 'B': case 'o': case 'O': case 'x': case 'X': {
        Value x = args[next++];
        int radix = (d == 'b' || d == 'B') ? 2 : (d == 'o' || d == 'O') ? 8 : 16;
        if (!num::is_number(x) || !num::is_rational(x) || !num::is_exact(x))
          bad_format_argument(I, who, "a exact integer", x, args, argc);
        out += num::to_string(I, x, radix);
        break;
      }
      case 'n': case '%': out += '\n'; break;
      case '~': out += '~'; break;
      default: {
        // ~ followed by whitespace: skip it, through one newline and the
        // blanks that follow.
        size_t j = i;
        bool newline = false;
        while (j < n && is_format_space(f[j]) && !(newline && f[j] == '\n')) {
          if (f[j] == '\n') newline = true;
          ++j;
        }
        i = j - 1;
        break;
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------
// racket/format: ~a ~s ~v ~e
// ---------------------------------------------------------------------------

namespace {

std::u32string string_u32(Value s) { return std::u32string(string_data(s), string_length(s)); }

[[noreturn]] void bad_option(Interp& I, const char* who, const char* keyword, const char* expected, Value given) {
  throw_exn(I, ExnKind::Contract, std::string(who) + ": contract violation\n  expected: " + expected +
                                      "\n  given: " + print_to_string(I, given, PrintStyle::Print) + "\n  in: the " +
                                      keyword + " argument");
}

bool natural_option(Value v, int64_t* out) { return num::to_int64(v, out) && *out >= 0; }

// A string option that must be non-empty (pad strings).
std::u32string pad_option(Interp& I, const char* who, const char* keyword, Value v, std::u32string dflt) {
  if (v.is_unsupplied()) return dflt;
  if (!is_string(v) || string_length(v) == 0) bad_option(I, who, keyword, "non-empty-string?", v);
  return string_u32(v);
}

// n characters from repeating pad: its prefix (left padding) or its suffix
// (right padding), as racket/format lays them out.
std::u32string padding(const std::u32string& pad, size_t n, bool suffix) {
  if (n == 0) return {};
  std::u32string rep;
  while (rep.size() < n) rep += pad;
  return suffix ? rep.substr(rep.size() - n) : rep.substr(0, n);
}

// Width, alignment and truncation shared by ~a ~s ~v ~e and ~r's padding.
struct Layout {
  int64_t min_width = 0;
  double max_width = INFINITY;
  std::u32string limit_marker;
  bool limit_prefix = false;
  int align = -1;  // -1 left, 0 center, 1 right
  std::u32string left_pad = U" ", right_pad = U" ";
};

std::u32string apply_layout(Interp& I, const char* who, std::u32string s, const Layout& L) {
  if (double(s.size()) > L.max_width) {
    size_t limit = size_t(L.max_width);
    if (L.limit_marker.size() > limit) {
      std::string msg = std::string(who) + ": limit-marker string longer than limit (" + std::to_string(limit) +
                        "): ";
      std::string marker;
      print_value(I, marker, I.make_string(std::u32string_view(L.limit_marker)), PrintStyle::Write);
      throw_exn(I, ExnKind::Contract, msg + marker);
    }
    size_t keep = limit - L.limit_marker.size();
    if (L.limit_prefix) s = L.limit_marker + s.substr(s.size() - keep);
    else s = s.substr(0, keep) + L.limit_marker;
  }
  if (int64_t(s.size()) < L.min_width) {
    size_t extra = size_t(L.min_width) - s.size();
    size_t left = L.align < 0 ? 0 : L.align > 0 ? extra : extra / 2;
    size_t right = extra - left;
    s = padding(L.left_pad, left, false) + s + padding(L.right_pad, right, true);
  }
  return s;
}

Layout read_layout(Interp& I, const char* who, const KeywordArgs& K, const char* default_marker) {
  Layout L;
  int64_t n;
  Value width = K.get("width");
  if (!width.is_unsupplied() && !width.is_false()) {
    if (!natural_option(width, &n)) bad_option(I, who, "#:width", "(or/c natural? #f)", width);
    L.min_width = n;
    L.max_width = double(n);
  }
  Value maxw = K.get("max-width");
  if (!maxw.is_unsupplied()) {
    if (natural_option(maxw, &n)) L.max_width = double(n);
    else if (!(is_flonum(maxw) && std::isinf(flonum_value(maxw)) && flonum_value(maxw) > 0))
      bad_option(I, who, "#:max-width", "(or/c natural? +inf.0)", maxw);
  }
  Value minw = K.get("min-width");
  if (!minw.is_unsupplied()) {
    if (!natural_option(minw, &n)) bad_option(I, who, "#:min-width", "natural?", minw);
    L.min_width = n;
  }
  Value marker = K.get("limit-marker");
  if (marker.is_unsupplied()) {
    std::string m = default_marker;
    L.limit_marker.assign(m.begin(), m.end());
  } else {
    if (!is_string(marker)) bad_option(I, who, "#:limit-marker", "string?", marker);
    L.limit_marker = string_u32(marker);
  }
  Value prefix = K.get("limit-prefix?");
  if (!prefix.is_unsupplied()) {
    if (!prefix.is_bool()) bad_option(I, who, "#:limit-prefix?", "boolean?", prefix);
    L.limit_prefix = prefix.is_true();
  }
  Value align = K.get("align");
  if (!align.is_unsupplied()) {
    if (align == I.intern("left")) L.align = -1;
    else if (align == I.intern("center")) L.align = 0;
    else if (align == I.intern("right")) L.align = 1;
    else bad_option(I, who, "#:align", "(or/c 'left 'right 'center)", align);
  }
  std::u32string pad = pad_option(I, who, "#:pad-string", K.get("pad-string"), U" ");
  L.left_pad = pad_option(I, who, "#:left-pad-string", K.get("left-pad-string"), pad);
  L.right_pad = pad_option(I, who, "#:right-pad-string", K.get("right-pad-string"), pad);
  return L;
}

Value tilde_print(Interp& I, const char* who, PrintStyle style, const char* default_marker, bool dot, Value* a,
                  int n) {
  // ~a joins the values with nothing between them, the others with a space
  const char32_t* default_separator = style == PrintStyle::Display ? U"" : U" ";
  KeywordArgs K(I, who, a, n,
                {"separator", "width", "max-width", "min-width", "limit-marker", "limit-prefix?", "align",
                 "pad-string", "left-pad-string", "right-pad-string"});
  Layout L = read_layout(I, who, K, default_marker);
  if (dot && !K.has("max-width") && !K.has("width")) L.max_width = 256;  // (error-print-width)
  std::u32string sep = default_separator;
  Value s = K.get("separator");
  if (!s.is_unsupplied()) {
    if (!is_string(s)) bad_option(I, who, "#:separator", "string?", s);
    sep = string_u32(s);
  }
  std::string text;
  std::string sep8 = utf8_encode(sep);
  for (int i = 0; i < K.positional(); ++i) {
    if (i) text += sep8;
    print_value(I, text, a[i], style);
  }
  return I.make_string(std::u32string_view(apply_layout(I, who, utf8_decode(text), L)));
}

Value p_tilde_a(Interp& I, Value* a, int n) { return tilde_print(I, "~a", PrintStyle::Display, "", false, a, n); }
Value p_tilde_s(Interp& I, Value* a, int n) { return tilde_print(I, "~s", PrintStyle::Write, "...", false, a, n); }
Value p_tilde_v(Interp& I, Value* a, int n) { return tilde_print(I, "~v", PrintStyle::Print, "...", false, a, n); }
Value p_tilde_e(Interp& I, Value* a, int n) { return tilde_print(I, "~e", PrintStyle::Print, "...", false, a, n); }
Value p_tilde_dot_a(Interp& I, Value* a, int n) { return tilde_print(I, "~.a", PrintStyle::Display, "", true, a, n); }
Value p_tilde_dot_s(Interp& I, Value* a, int n) { return tilde_print(I, "~.s", PrintStyle::Write, "...", true, a, n); }
Value p_tilde_dot_v(Interp& I, Value* a, int n) { return tilde_print(I, "~.v", PrintStyle::Print, "...", true, a, n); }

// ---------------------------------------------------------------------------
// racket/format: ~r
// ---------------------------------------------------------------------------

// ~r computes with exact rationals (GMP), whatever the numeric tower
// provides: an inexact number is converted exactly (a double is a dyadic
// rational), and rounding is half up on the exact value, as Racket's ~r does.
class Rational {
 public:
  Rational() { mpq_init(q_); }
  ~Rational() { mpq_clear(q_); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  mpq_ptr get() { return q_; }
  mpq_srcptr get() const { return q_; }

 private:
  mpq_t q_;
};

// Set out to the exact value of an exact integer (any size).
void set_integer(Interp& I, Value v, mpz_ptr out) {
  if (v.is_fixnum()) {
    mpz_set_si(out, long(v.as_fixnum()));
    return;
  }
  std::string hex = num::to_string(I, v, 16);
  mpz_set_str(out, hex.c_str(), 16);
}

// The exact value of a rational number (inexact ones converted exactly).
void set_rational(Interp& I, Value v, mpq_ptr out) {
  if (is_flonum(v)) {
    mpq_set_d(out, flonum_value(v));
  } else if (is_type(v, Type::Ratnum)) {
    set_integer(I, as_generic(v)->vals[0], mpq_numref(out));
    set_integer(I, as_generic(v)->vals[1], mpq_denref(out));
    mpq_canonicalize(out);
  } else {
    set_integer(I, v, mpq_numref(out));
    mpz_set_ui(mpq_denref(out), 1);
  }
}

std::string mpz_digits(mpz_srcptr n, int base, bool upper) {
  std::string s(mpz_sizeinbase(n, base) + 2, '\0');
  mpz_get_str(s.data(), upper ? -base : base, n);
  s.resize(std::strlen(s.c_str()));
  return s;
}

// Digits of ax (exact, non-negative) rounded half up to `precision` places
// in `base`: the integer part and the fraction (trailing zeros removed
// unless exact_precision).
// Digits of ax (non-negative) rounded half up to `precision` places in
// `base`: the integer part and the fraction (trailing zeros removed unless
// exact_precision). As Racket's ~r does, the integer part is taken first
// and only the fraction is scaled and rounded; for an inexact number that
// happens in floating point (ax_double), which decides the ties.
void positional_digits(mpq_srcptr ax, int base, bool upper, int64_t precision, bool exact_precision,
                       std::string* int_part, std::string* frac_part, bool inexact = false, double ax_double = 0) {
  mpz_t whole, scaled_fraction, limit;
  mpz_init(whole);
  mpz_init(scaled_fraction);
  mpz_init(limit);
  mpz_ui_pow_ui(limit, unsigned(base), (unsigned long)precision);
  Rational scaled;
  if (inexact) {
    double w = std::floor(ax_double);
    double f = ax_double - w;
    mpz_set_d(whole, w);
    mpq_set_d(scaled.get(), f * std::pow(double(base), double(precision)));
  } else {
    mpz_fdiv_q(whole, mpq_numref(ax), mpq_denref(ax));
    // (ax - whole) * base^precision
    Rational w;
    mpq_set_z(w.get(), whole);
    mpq_sub(scaled.get(), ax, w.get());
    Rational power;
    mpq_set_z(power.get(), limit);
    mpq_mul(scaled.get(), scaled.get(), power.get());
  }
  // floor(scaled + 1/2) = floor((2 num + den) / (2 den))
  mpz_t d;
  mpz_init(d);
  mpz_mul_ui(scaled_fraction, mpq_numref(scaled.get()), 2);
  mpz_add(scaled_fraction, scaled_fraction, mpq_denref(scaled.get()));
  mpz_mul_ui(d, mpq_denref(scaled.get()), 2);
  mpz_fdiv_q(scaled_fraction, scaled_fraction, d);
  mpz_clear(d);
  if (mpz_cmp(scaled_fraction, limit) >= 0) {  // the fraction rounded up to 1
    mpz_sub(scaled_fraction, scaled_fraction, limit);
    mpz_add_ui(whole, whole, 1);
  }
  *int_part = mpz_digits(whole, base, upper);
  std::string fraction = precision > 0 ? mpz_digits(scaled_fraction, base, upper) : "";
  if (int64_t(fraction.size()) < precision) fraction = std::string(size_t(precision) - fraction.size(), '0') + fraction;
  *frac_part = fraction;
  mpz_clear(whole);
  mpz_clear(scaled_fraction);
  mpz_clear(limit);
  if (!exact_precision) {
    while (!frac_part->empty() && frac_part->back() == '0') frac_part->pop_back();
  }
}

double flonum_or_zero(Value x) { return is_flonum(x) ? flonum_value(x) : 0.0; }

// ax = m * base^e with 1 <= m < base (ax > 0): sets m and returns e.
int64_t normalize_exponent(mpq_srcptr ax, int base, mpq_ptr m) {
  double approx = mpq_get_d(ax);
  int64_t e = int64_t(std::floor(std::log(approx) / std::log(double(base))));
  if (!std::isfinite(std::log(approx))) e = 0;
  Rational scale;
  for (;;) {
    // m = ax / base^e
    mpz_t p;
    mpz_init(p);
    mpz_ui_pow_ui(p, unsigned(base), (unsigned long)(e < 0 ? -e : e));
    mpq_set_z(scale.get(), p);
    mpz_clear(p);
    if (e >= 0) mpq_div(m, ax, scale.get());
    else mpq_mul(m, ax, scale.get());
    if (mpq_cmp_si(m, 1, 1) < 0) { --e; continue; }
    if (mpq_cmp_si(m, base, 1) >= 0) { ++e; continue; }
    return e;
  }
}

std::string group_digits(const std::string& digits, const std::vector<int64_t>& groups, const std::string& sep) {
  if (groups.empty()) return digits;
  std::string out;
  size_t end = digits.size();
  size_t gi = 0;
  std::vector<std::string> parts;
  while (end > 0) {
    size_t g = size_t(groups[std::min(gi, groups.size() - 1)]);
    ++gi;
    size_t start = end > g ? end - g : 0;
    parts.push_back(digits.substr(start, end - start));
    end = start;
  }
  for (size_t i = parts.size(); i-- > 0;) {
    out += parts[i];
    if (i) out += sep;
  }
  return out;
}

Value p_tilde_r(Interp& I, Value* a, int n) {
  const char* who = "~r";
  KeywordArgs K(I, who, a, n,
                {"sign", "base", "precision", "notation", "format-exponent", "min-width", "pad-string", "groups",
                 "group-sep", "decimal-sep"});
  if (K.positional() != 1) {
    throw_exn(I, ExnKind::Arity, "~r: arity mismatch;\n the expected number of arguments does not match the given "
                                 "number\n  expected: 1 plus optional arguments with keywords #:base, "
                                 "#:decimal-sep, #:format-exponent, #:group-sep, #:groups, #:min-width, "
                                 "#:notation, #:pad-string, #:precision, and #:sign\n  given: " +
                                     std::to_string(K.positional()));
  }
  Value x = a[0];
  if (!num::is_number(x) || !num::is_rational(x)) throw_wrong_type(I, who, "rational?", x);
  bool inexact = !num::is_exact(x);
  Rational ax;
  set_rational(I, x, ax.get());
  // negative (also -0.0)
  bool negative = inexact ? std::signbit(flonum_value(x)) : mpq_sgn(ax.get()) < 0;
  bool zero = mpq_sgn(ax.get()) == 0;
  mpq_abs(ax.get(), ax.get());

  int base = 10;
  bool upper = false;
  Value b = K.get("base");
  if (!b.is_unsupplied()) {
    Value bn = b;
    if (is_pair(b) && car(b) == I.intern("up") && is_pair(cdr(b))) {
      upper = true;
      bn = car(cdr(b));
    }
    int64_t v;
    if (!num::to_int64(bn, &v) || v < 2 || v > 36)
      bad_option(I, who, "#:base", "(or/c (integer-in 2 36) (list/c 'up (integer-in 2 36)))", b);
    base = int(v);
  }
  int64_t precision = 6;
  bool exact_precision = false;
  Value p = K.get("precision");
  if (!p.is_unsupplied()) {
    Value pn = p;
    if (is_pair(p) && car(p) == I.intern("=") && is_pair(cdr(p))) {
      exact_precision = true;
      pn = car(cdr(p));
    }
    if (!natural_option(pn, &precision)) bad_option(I, who, "#:precision", "(or/c natural? (list/c '= natural?))", p);
  }
  bool exponential = false;
  Value nt = K.get("notation");
  if (!nt.is_unsupplied()) {
    if (is_type(nt, Type::Closure) || is_primitive(nt) || is_type(nt, Type::CaseLambda)) nt = I.call1(nt, x);
    if (nt == I.intern("exponential")) exponential = true;
    else if (nt != I.intern("positional"))
      bad_option(I, who, "#:notation", "(or/c 'positional 'exponential (-> rational? (or/c 'positional 'exponential)))",
                 nt);
  }
  std::string decimal_sep = ".", group_sep = "";
  Value ds = K.get("decimal-sep");
  if (!ds.is_unsupplied()) {
    if (!is_string(ds)) bad_option(I, who, "#:decimal-sep", "string?", ds);
    decimal_sep = string_utf8(ds);
  }
  Value gs = K.get("group-sep");
  if (!gs.is_unsupplied()) {
    if (!is_string(gs)) bad_option(I, who, "#:group-sep", "string?", gs);
    group_sep = string_utf8(gs);
  }
  std::vector<int64_t> groups;
  Value gl = K.get("groups");
  if (!gl.is_unsupplied()) {
    for (Value l = gl; is_pair(l); l = cdr(l)) {
      int64_t g;
      if (!num::to_int64(car(l), &g) || g <= 0)
        bad_option(I, who, "#:groups", "(non-empty-listof exact-positive-integer?)", gl);
      groups.push_back(g);
    }
    if (groups.empty()) bad_option(I, who, "#:groups", "(non-empty-listof exact-positive-integer?)", gl);
  }

  std::string body;
  if (!exponential) {
    std::string ip, fp;
    positional_digits(ax.get(), base, upper, precision, exact_precision, &ip, &fp, inexact, std::fabs(flonum_or_zero(x)));
    body = group_digits(ip, groups, group_sep);
    if (!fp.empty() || (exact_precision && precision == 0)) body += decimal_sep + fp;
  } else {
    // mantissa in [1, base) times base^e
    Rational m;
    int64_t e = zero ? 0 : normalize_exponent(ax.get(), base, m.get());
    std::string ip, fp;
    positional_digits(m.get(), base, upper, precision, exact_precision, &ip, &fp);
    if (ip.size() > 1) {  // rounding carried to base^1
      ++e;
      Rational b;
      mpq_set_si(b.get(), base, 1);
      mpq_div(m.get(), m.get(), b.get());
      positional_digits(m.get(), base, upper, precision, exact_precision, &ip, &fp);
    }
    body = ip;
    if (!fp.empty() || (exact_precision && precision == 0)) body += decimal_sep + fp;
    std::string exp_digits = std::to_string(e < 0 ? -e : e);
    if (exp_digits.size() < 2) exp_digits = "0" + exp_digits;
    std::string exp_text = (e < 0 ? "-" : "+") + exp_digits;
    Value fe = K.get("format-exponent");
    if (fe.is_unsupplied() || fe.is_false()) {
      body += base == 10 ? "e" + exp_text : "*" + std::to_string(base) + "^" + exp_text;
    } else if (is_string(fe)) {
      body += string_utf8(fe) + exp_text;
    } else {
      Value r = I.call1(fe, num::make_integer(I, e));
      if (!is_string(r)) throw_wrong_type(I, who, "string?", r);
      body += string_utf8(r);
    }
  }

  // sign
  std::string pre, post;
  Value sg = K.get("sign");
  bool show_negative = negative;
  if (!inexact && zero) show_negative = false;
  if (sg.is_unsupplied() || sg.is_false()) {
    if (show_negative) pre = "-";
  } else if (sg == I.intern("+")) {
    pre = show_negative ? "-" : zero ? "" : "+";
  } else if (sg == I.intern("++")) {
    pre = show_negative ? "-" : "+";
  } else if (sg == I.intern("parens")) {
    if (show_negative) { pre = "("; post = ")"; }
  } else if (is_pair(sg) && is_pair(cdr(sg)) && is_pair(cdr(cdr(sg)))) {
    Value ind = show_negative ? car(cdr(cdr(sg))) : zero ? car(cdr(sg)) : car(sg);
    if (is_string(ind)) pre = string_utf8(ind);
    else if (is_pair(ind) && is_string(car(ind)) && is_pair(cdr(ind)) && is_string(car(cdr(ind)))) {
      pre = string_utf8(car(ind));
      post = string_utf8(car(cdr(ind)));
    }
  } else {
    bad_option(I, who, "#:sign", "(or/c #f '+ '++ 'parens (list/c indicator indicator indicator))", sg);
  }

  // min-width pads the digits (after the sign), on the left
  int64_t min_width = 1;
  Value mw = K.get("min-width");
  if (!mw.is_unsupplied()) {
    if (!num::to_int64(mw, &min_width) || min_width <= 0) bad_option(I, who, "#:min-width", "exact-positive-integer?", mw);
  }
  std::u32string pad = pad_option(I, who, "#:pad-string", K.get("pad-string"), U" ");
  std::u32string digits = utf8_decode(body);
  if (int64_t(digits.size()) < min_width) digits = padding(pad, size_t(min_width) - digits.size(), false) + digits;
  return I.make_string(std::u32string_view(utf8_decode(pre) + digits + utf8_decode(post)));
}

const PrimDef kFormatPrims[] = {
    {"~a", p_tilde_a, 0, -1, kPrimKeywords},      {"~s", p_tilde_s, 0, -1, kPrimKeywords},
    {"~v", p_tilde_v, 0, -1, kPrimKeywords},      {"~e", p_tilde_e, 0, -1, kPrimKeywords},
    {"~.a", p_tilde_dot_a, 0, -1, kPrimKeywords}, {"~.s", p_tilde_dot_s, 0, -1, kPrimKeywords},
    {"~.v", p_tilde_dot_v, 0, -1, kPrimKeywords}, {"~r", p_tilde_r, 1, -1, kPrimKeywords},
};

}  // namespace

void register_format_primitives(Interp& I) { I.define_primitives(kFormatPrims); }

}  // namespace ergo
