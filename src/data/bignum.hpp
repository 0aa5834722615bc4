// bignum.hpp — the bridge between exact-number Values and GMP: views, temporaries, results.
#pragma once

#include <gmp.h>

#include <cstdint>
#include <cstring>

#include "core/interp.hpp"

namespace ergo::num {

// Layout of a Bignum object (Type::Bignum, generic layout, nvals = 0):
//
//   raw[0..3]   int32 signed limb count (GMP's _mp_size convention: the sign
//               of the number, the magnitude is the count of limbs)
//   raw[4..7]   padding, so that the limbs are 8-byte aligned
//   raw[8..]    the limbs, least significant first, the top one nonzero
//
// Invariant: a Bignum's value never fits a fixnum (results are normalised by
// make_integer_from_mpz), so an exact integer has exactly one representation.
// The collector never looks at raw bytes, and heap objects never move, so a
// read-only GMP view of the limbs (ZView) stays valid while the Value is
// reachable. GMP-allocated memory is never stored inside a heap object.
constexpr size_t kBignumLimbOffset = 8;

inline int32_t bignum_size(Value v) {
  int32_t s;
  std::memcpy(&s, as_generic(v)->raw(), 4);
  return s;
}
inline const mp_limb_t* bignum_limbs(Value v) {
  return reinterpret_cast<const mp_limb_t*>(as_generic(v)->raw() + kBignumLimbOffset);
}
inline bool is_bignum(Value v) { return is_type(v, Type::Bignum); }
inline bool is_ratnum(Value v) { return is_type(v, Type::Ratnum); }
inline Value ratnum_numerator(Value v) { return as_generic(v)->vals[0]; }
inline Value ratnum_denominator(Value v) { return as_generic(v)->vals[1]; }

// A read-only mpz for an exact integer Value (fixnum or Bignum), without
// allocating: a fixnum's magnitude lives in `small`, a Bignum's limbs are
// used in place. Not copyable (the mpz points into the object itself).
class ZView {
 public:
  explicit ZView(Value v) {
    if (v.is_fixnum()) {
      int64_t n = v.as_fixnum();
      small_ = n < 0 ? mp_limb_t(0) - mp_limb_t(n) : mp_limb_t(n);
      mpz_roinit_n(z_, &small_, n < 0 ? -1 : n > 0 ? 1 : 0);
    } else {
      mpz_roinit_n(z_, bignum_limbs(v), bignum_size(v));
    }
  }
  ZView(const ZView&) = delete;
  ZView& operator=(const ZView&) = delete;
  mpz_srcptr get() const { return z_; }
  operator mpz_srcptr() const { return z_; }

 private:
  mp_limb_t small_ = 0;
  mpz_t z_;
};

// A GMP integer temporary with GMP's own allocation (RAII).
class Mpz {
 public:
  Mpz() { mpz_init(z_); }
  explicit Mpz(mpz_srcptr v) { mpz_init_set(z_, v); }
  explicit Mpz(Value exact_integer) { mpz_init_set(z_, ZView(exact_integer)); }
  ~Mpz() { mpz_clear(z_); }
  Mpz(const Mpz&) = delete;
  Mpz& operator=(const Mpz&) = delete;
  mpz_ptr get() { return z_; }
  mpz_srcptr get() const { return z_; }
  operator mpz_ptr() { return z_; }
  operator mpz_srcptr() const { return z_; }

 private:
  mpz_t z_;
};

// A GMP rational temporary (RAII).
class Mpq {
 public:
  Mpq() { mpq_init(q_); }
  ~Mpq() { mpq_clear(q_); }
  Mpq(const Mpq&) = delete;
  Mpq& operator=(const Mpq&) = delete;
  mpq_ptr get() { return q_; }
  operator mpq_ptr() { return q_; }
  operator mpq_srcptr() const { return q_; }

 private:
  mpq_t q_;
};

// The exact integer with this value: a fixnum when it fits, else a new Bignum.
Value make_integer_from_mpz(Interp& I, mpz_srcptr z);
// num/den as an exact number in lowest terms (den must be nonzero); an
// integer when the denominator divides out.
Value make_rational_from_mpz(Interp& I, mpz_srcptr num, mpz_srcptr den);
// The exact number of an mpq already in canonical form (mpq_canonicalize).
Value make_rational_from_mpq(Interp& I, mpq_srcptr q);
// A Ratnum from parts already in lowest terms with a denominator > 1.
Value make_ratnum_raw(Interp& I, Value num, Value den);
// Set q to the exact value of an exact rational Value.
void mpq_set_value(mpq_ptr q, Value exact);
// Set z to an exact integer Value.
inline void mpz_set_value(mpz_ptr z, Value v) { mpz_set(z, ZView(v)); }

// Correctly rounded (to nearest, ties to even) conversion of an exact
// number to a double; overflow gives an infinity, underflow a (signed) zero.
double integer_to_double(Value exact_integer);
double mpz_to_double(mpz_srcptr z);
double ratio_to_double(mpz_srcptr num, mpz_srcptr den);  // den > 0

// The number of significant bits of |z| (0 for 0).
inline size_t mpz_bit_length(mpz_srcptr z) { return mpz_sgn(z) == 0 ? 0 : mpz_sizeinbase(z, 2); }

}  // namespace ergo::num
