// test_numbers.cpp — unit tests of the numeric tower: representation, conversions, text round trips, random.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "data/bignum.hpp"
#include "data/numbers.hpp"

using namespace ergo;

namespace {

Value parse_or_fail(Interp& I, const std::string& text) {
  auto v = num::parse(I, text);
  REQUIRE(v.has_value());
  return *v;
}

std::string roundtrip(Interp& I, const std::string& text) { return num::to_string(I, parse_or_fail(I, text)); }

double bits_to_double(uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}

}  // namespace

TEST_CASE("exact integers are normalised between fixnums and bignums", "[numbers]") {
  Interp I;
  boot(I);
  Value max = Value::fixnum(Value::kFixMax);
  Value one = Value::fixnum(1);
  Value big = num::add(I, max, one);
  CHECK(is_type(big, Type::Bignum));
  Value back = num::sub(I, big, one);
  CHECK(back.is_fixnum());
  CHECK(back == max);
  CHECK(num::make_integer(I, Value::kFixMin).is_fixnum());
  CHECK(is_type(num::make_integer(I, Value::kFixMin - 1), Type::Bignum));
  CHECK(is_type(num::make_unsigned(I, UINT64_MAX), Type::Bignum));
  CHECK(num::to_string(I, num::make_unsigned(I, UINT64_MAX)) == "18446744073709551615");
  CHECK(num::to_string(I, num::make_integer(I, INT64_MIN)) == "-9223372036854775808");
  int64_t out = 0;
  CHECK(num::to_int64(num::make_integer(I, INT64_MIN), &out));
  CHECK(out == INT64_MIN);
  uint64_t uout = 0;
  CHECK(num::to_uint64(num::make_unsigned(I, UINT64_MAX), &uout));
  CHECK(uout == UINT64_MAX);
}

TEST_CASE("ratnums are in lowest terms with a positive denominator", "[numbers]") {
  Interp I;
  boot(I);
  Value q = num::div(I, Value::fixnum(4), Value::fixnum(-6));
  REQUIRE(is_type(q, Type::Ratnum));
  CHECK(num::ratnum_numerator(q) == Value::fixnum(-2));
  CHECK(num::ratnum_denominator(q) == Value::fixnum(3));
  CHECK(num::div(I, Value::fixnum(6), Value::fixnum(3)) == Value::fixnum(2));
  Value sum = num::add(I, q, num::div(I, Value::fixnum(2), Value::fixnum(3)));
  CHECK(sum == Value::fixnum(0));
}

TEST_CASE("integers and ratios convert to the nearest double", "[numbers]") {
  Interp I;
  boot(I);
  // 2^53 + 1 is halfway: ties to even.
  CHECK(num::to_double(parse_or_fail(I, "9007199254740993")) == 9007199254740992.0);
  CHECK(num::to_double(parse_or_fail(I, "9007199254740995")) == 9007199254740996.0);
  // Just above the halfway point rounds up even when the extra bit is far away.
  CHECK(num::to_double(parse_or_fail(I, "9007199254740993000000000000000001/1000000000000000000")) ==
        9007199254740994.0);
  CHECK(num::to_double(parse_or_fail(I, "1/3")) == 1.0 / 3.0);
  CHECK(std::isinf(num::to_double(num::expt(I, Value::fixnum(10), Value::fixnum(400)))));
  // The smallest subnormal, and half of it (a tie to even: zero).
  Value tiny = num::expt(I, Value::fixnum(2), Value::fixnum(-1074));
  CHECK(num::to_double(tiny) == 4.9406564584124654e-324);
  CHECK(num::to_double(num::div(I, tiny, Value::fixnum(2))) == 0.0);
  CHECK(num::to_double(num::div(I, num::mul(I, tiny, Value::fixnum(3)), Value::fixnum(2))) == 2 * 4.9406564584124654e-324);
}

TEST_CASE("every double prints so that it reads back", "[numbers][text]") {
  Interp I;
  boot(I);
  std::mt19937_64 gen(12345);
  for (int i = 0; i < 20000; ++i) {
    double d = bits_to_double(gen());
    if (!std::isfinite(d)) continue;
    std::string s = num::flonum_to_string(d);
    Value back = parse_or_fail(I, s);
    REQUIRE(is_flonum(back));
    INFO(s);
    CHECK(std::memcmp(&d, &static_cast<Flonum*>(back.as_object())->value, 8) == 0);
  }
}

TEST_CASE("flonums print in Racket's spelling", "[numbers][text]") {
  CHECK(num::flonum_to_string(7.0) == "7.0");
  CHECK(num::flonum_to_string(0.1) == "0.1");
  CHECK(num::flonum_to_string(15000000000.0) == "15000000000.0");
  CHECK(num::flonum_to_string(1e21) == "1e+21");
  CHECK(num::flonum_to_string(1e-7) == "1e-7");
  CHECK(num::flonum_to_string(1.5e-7) == "1.5e-7");
  CHECK(num::flonum_to_string(123456789012345678901234.0) == "1.2345678901234569e+23");
  CHECK(num::flonum_to_string(-0.0) == "-0.0");
  CHECK(num::flonum_to_string(INFINITY) == "+inf.0");
  CHECK(num::flonum_to_string(-INFINITY) == "-inf.0");
  CHECK(num::flonum_to_string(NAN) == "+nan.0");
  CHECK(num::flonum_to_string(0.0001) == "0.0001");
  CHECK(num::flonum_to_string(1e13) == "10000000000000.0");
  CHECK(num::flonum_to_string(1e14) == "1e+14");
  CHECK(num::flonum_to_string(123456789123000.0) == "123456789123000.0");
  CHECK(num::flonum_to_string(5e-324) == "5e-324");
  CHECK(num::flonum_to_string(1.7976931348623157e308) == "1.7976931348623157e+308");
  CHECK(num::flonum_to_string(-108769949140788.125) == "-108769949140788.13");
}

TEST_CASE("parse accepts Racket's number syntax", "[numbers][text]") {
  Interp I;
  boot(I);
  CHECK(roundtrip(I, "-4/6") == "-2/3");
  CHECK(roundtrip(I, "#x1F") == "31");
  CHECK(roundtrip(I, "#e1.5") == "3/2");
  CHECK(roundtrip(I, "#i1/3") == "0.3333333333333333");
  CHECK(roundtrip(I, "#x#e1.8") == "3/2");
  CHECK(roundtrip(I, "1e21") == "1e+21");
  CHECK(roundtrip(I, ".5") == "0.5");
  CHECK(roundtrip(I, "1.") == "1.0");
  CHECK(roundtrip(I, "-0.0") == "-0.0");
  CHECK(roundtrip(I, "1#.#") == "10.0");
  CHECK(roundtrip(I, "1/2e2") == "50.0");
  CHECK(roundtrip(I, "+inf.f") == "+inf.0");
  CHECK(roundtrip(I, "-nan.0") == "+nan.0");
  CHECK(roundtrip(I, "1e400") == "+inf.0");
  CHECK(roundtrip(I, "-1e-400") == "-0.0");
  CHECK(roundtrip(I, "123456789012345678901234567890") == "123456789012345678901234567890");
  CHECK(roundtrip(I, "2.4703282292062328e-324") == "5e-324");
  CHECK(roundtrip(I, "2.4703282292062327e-324") == "0.0");
  CHECK(roundtrip(I, "1+2i") == "1+2i");
  CHECK(roundtrip(I, "-i") == "0-1i");
  CHECK(roundtrip(I, "1.5-2e3i") == "1.5-2000.0i");
  CHECK(roundtrip(I, "3+0i") == "3");
  CHECK(roundtrip(I, "#i1+2i") == "1.0+2.0i");
  CHECK(roundtrip(I, "+inf.0i") == "0.0+inf.0i");
  for (const char* not_a_number : {"", "+", "-", "...", "1+", "+a", "1/0", "1e", "e1", "#e+inf.0", "1/2/3", "#x#x1",
                                   "#e#i1", "1..2", "12#.5", ".#", "1+2", "i", "1i", "+-i", "1@", "abc", "1_000"})
    CHECK_FALSE(num::parse(I, not_a_number).has_value());
}

TEST_CASE("exact numbers print in any radix and read back", "[numbers][text]") {
  Interp I;
  boot(I);
  Value big = num::expt(I, Value::fixnum(3), Value::fixnum(200));
  for (int radix : {2, 8, 10, 16}) {
    std::string s = num::to_string(I, big, radix);
    auto back = num::parse(I, s, radix);
    REQUIRE(back.has_value());
    CHECK(num::eqv(*back, big));
    Value neg_ratio = num::div(I, num::negate(I, big), Value::fixnum(7));
    auto back_ratio = num::parse(I, num::to_string(I, neg_ratio, radix), radix);
    REQUIRE(back_ratio.has_value());
    CHECK(num::eqv(*back_ratio, neg_ratio));
  }
}

TEST_CASE("eqv numbers hash alike", "[numbers]") {
  Interp I;
  boot(I);
  Value a = num::expt(I, Value::fixnum(7), Value::fixnum(50));
  Value b = num::mul(I, num::expt(I, Value::fixnum(7), Value::fixnum(25)), num::expt(I, Value::fixnum(7), Value::fixnum(25)));
  CHECK(a != b);  // two objects
  CHECK(num::eqv(a, b));
  CHECK(num::hash(a) == num::hash(b));
  Value q1 = num::div(I, a, Value::fixnum(3)), q2 = num::div(I, b, Value::fixnum(3));
  CHECK(num::eqv(q1, q2));
  CHECK(num::hash(q1) == num::hash(q2));
  Value nan1 = num::make_flonum(I, std::nan("1")), nan2 = num::make_flonum(I, -std::nan("2"));
  CHECK(num::eqv(nan1, nan2));
  CHECK(num::hash(nan1) == num::hash(nan2));
  CHECK_FALSE(num::eqv(num::make_flonum(I, 0.0), num::make_flonum(I, -0.0)));
  CHECK_FALSE(num::eqv(num::make_flonum(I, 1.0), Value::fixnum(1)));
}

TEST_CASE("comparisons between exact and inexact numbers are exact", "[numbers]") {
  Interp I;
  boot(I);
  Value big = num::add(I, num::expt(I, Value::fixnum(2), Value::fixnum(70)), Value::fixnum(1));
  Value fl = num::make_flonum(I, std::ldexp(1.0, 70));
  CHECK(num::compare(I, big, fl, "<") == 1);
  CHECK(num::compare(I, fl, big, "<") == -1);
  CHECK(num::compare(I, parse_or_fail(I, "1/3"), parse_or_fail(I, "0.3333333333333333"), "<") == 1);
  CHECK(num::compare(I, Value::fixnum(1), num::make_flonum(I, NAN), "<") == num::kUnordered);
  CHECK(num::compare(I, Value::fixnum(Value::kFixMax), num::make_flonum(I, std::ldexp(1.0, 61)), "<") == -1);
}

TEST_CASE("the random generator is reproducible from a seed", "[numbers][random]") {
  Interp I;
  boot(I);
  num::random_seed(I, 42);
  CHECK(num::random_below(I, 10) == 0);
  CHECK(num::random_below(I, 100) == 8);
  CHECK(num::random_real(I) == 0.9816760481774385);
  num::random_seed(I, 123);
  std::vector<uint64_t> first;
  for (int i = 0; i < 100; ++i) first.push_back(num::random_below(I, 1000));
  num::random_seed(I, 123);
  for (int i = 0; i < 100; ++i) CHECK(num::random_below(I, 1000) == first[size_t(i)]);
  for (int i = 0; i < 10000; ++i) {
    double r = num::random_real(I);
    REQUIRE(r > 0.0);
    REQUIRE(r < 1.0);
  }
  CHECK(num::random_below(I, 1) == 0);
  uint64_t big = uint64_t(1) << 40;
  bool high_half = false;
  for (int i = 0; i < 200; ++i) {
    uint64_t r = num::random_below(I, big);
    REQUIRE(r < big);
    if (r >= big / 2) high_half = true;
  }
  CHECK(high_half);
}

TEST_CASE("number syntax for symbol printing", "[numbers][text]") {
  for (const char* yes : {"1", "-1/2", "1/0", "+inf.0", "1e5", "#x10", "+i", "-i", "1+2i", "1.5-2.5e3i", "1@2",
                          "+inf.0i", "#e1.5", ".5", "1#"})
    CHECK(num::is_number_syntax(yes));
  for (const char* no : {"1+", "+", "-", "...", "+a", "a", "1e", "i", "1/2/3", "#x", "1..2", "#%x", "+-1"})
    CHECK_FALSE(num::is_number_syntax(no));
}
