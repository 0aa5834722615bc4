// number_bitwise.cpp — bitwise operations and shifts on exact integers.
#include "data/bignum.hpp"
#include "data/number_util.hpp"

namespace ergo::num {

// ---------------------------------------------------------------------------
// Bitwise operations
// ---------------------------------------------------------------------------

namespace {

enum class BitOp { And, Ior, Xor };

Value bitwise(Interp& I, BitOp op, Value a, Value b) {
  const char* who = op == BitOp::And ? "bitwise-and" : op == BitOp::Ior ? "bitwise-ior" : "bitwise-xor";
  check_exact_integer(I, who, a);
  check_exact_integer(I, who, b);
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t x = a.as_fixnum(), y = b.as_fixnum();
    return Value::fixnum(op == BitOp::And ? (x & y) : op == BitOp::Ior ? (x | y) : (x ^ y));
  }
  Mpz r;
  switch (op) {
    case BitOp::And: mpz_and(r, ZView(a), ZView(b)); break;
    case BitOp::Ior: mpz_ior(r, ZView(a), ZView(b)); break;
    case BitOp::Xor: mpz_xor(r, ZView(a), ZView(b)); break;
  }
  return make_integer_from_mpz(I, r);
}

}  // namespace

Value bitwise_and(Interp& I, Value a, Value b) { return bitwise(I, BitOp::And, a, b); }
Value bitwise_ior(Interp& I, Value a, Value b) { return bitwise(I, BitOp::Ior, a, b); }
Value bitwise_xor(Interp& I, Value a, Value b) { return bitwise(I, BitOp::Xor, a, b); }

Value bitwise_not(Interp& I, Value a) {
  check_exact_integer(I, "bitwise-not", a);
  if (a.is_fixnum()) return Value::fixnum(~a.as_fixnum());
  Mpz r;
  mpz_com(r, ZView(a));
  return make_integer_from_mpz(I, r);
}

// Shifts whose result would exceed this many bits are refused (out of memory).
constexpr int64_t kMaxResultBits = int64_t(1) << 36;

Value arithmetic_shift(Interp& I, Value a, Value shift) {
  check_exact_integer(I, "arithmetic-shift", a);
  check_exact_integer(I, "arithmetic-shift", shift);
  if (is_exact_zero(a)) return a;
  int64_t n;
  if (!to_int64(shift, &n)) {  // a huge shift
    if (exact_sign(shift) < 0) return Value::fixnum(exact_sign(a) < 0 ? -1 : 0);
    throw_too_large(I, "arithmetic-shift");
  }
  if (a.is_fixnum()) {
    int64_t x = a.as_fixnum();
    if (n <= 0) return Value::fixnum(n <= -63 ? (x < 0 ? -1 : 0) : (x >> -n));
    if (n < 62) {
      int64_t shifted = int64_t(uint64_t(x) << n);
      if ((shifted >> n) == x && Value::fits_fixnum(shifted)) return Value::fixnum(shifted);
    }
  }
  Mpz r;
  if (n >= 0) {
    if (integer_length(a) + n > kMaxResultBits) throw_too_large(I, "arithmetic-shift");
    mpz_mul_2exp(r, ZView(a), mp_bitcnt_t(n));
  } else {
    mpz_fdiv_q_2exp(r, ZView(a), mp_bitcnt_t(-n));  // floor: -5 >> 1 is -3
  }
  return make_integer_from_mpz(I, r);
}

int64_t integer_length(Value a) {
  if (a.is_fixnum()) {
    int64_t x = a.as_fixnum();
    uint64_t u = x < 0 ? ~uint64_t(x) : uint64_t(x);
    return u == 0 ? 0 : 64 - __builtin_clzll(u);
  }
  ZView z(a);
  if (mpz_sgn(z.get()) >= 0) return int64_t(mpz_sizeinbase(z, 2));
  Mpz c;  // for a negative n, the length of -n - 1
  mpz_com(c, z);
  return mpz_sgn(c.get()) == 0 ? 0 : int64_t(mpz_sizeinbase(c, 2));
}

}  // namespace ergo::num
