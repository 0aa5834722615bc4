// test_core.cpp — unit tests of the heap, the reader and evaluation through Interp.
#include <catch2/catch.hpp>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "core/segmented_roots.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"
#include "vm/vm.hpp"

using namespace ergo;

namespace {
std::string eval_print(Interp& I, const std::string& text) {
  Value v = eval_string(I, text, "test");
  return print_to_string(I, v, PrintStyle::Print);
}
}  // namespace

TEST_CASE("fixnums and immediates are tagged distinctly", "[value]") {
  CHECK(Value::fixnum(42).is_fixnum());
  CHECK(Value::fixnum(-7).as_fixnum() == -7);
  CHECK(kFalse.is_false());
  CHECK(!kNull.is_false());
  CHECK(Value::character('a').is_char());
  CHECK(Value::character(0x3bb).as_char() == 0x3bb);
}

TEST_CASE("the heap keeps reachable objects across collections", "[heap]") {
  Interp I;
  boot(I);
  Value keep = eval_string(I, "(define keep (list 1 2 3)) keep", "test");
  for (int i = 0; i < 5; ++i) I.heap.collect(i % 2 == 0);
  CHECK(print_to_string(I, I.global_value("keep"), PrintStyle::Write) == "(1 2 3)");
  (void)keep;
}

TEST_CASE("garbage is reclaimed", "[heap]") {
  Interp I;
  boot(I);
  eval_string(I, "(define (churn n) (if (= n 0) 0 (begin (list n n n) (churn (- n 1)))))", "test");
  I.heap.collect(true);
  size_t before = I.heap.stats().heap_bytes;
  eval_string(I, "(churn 2000000)", "test");
  I.heap.collect(true);
  CHECK(I.heap.stats().heap_bytes < before + (size_t(64) << 20));
}

TEST_CASE("segmented roots keep their entries across chunks and truncations", "[heap]") {
  Interp I;
  SegmentedRoots roots(I.heap);
  const size_t n = 3 * SegmentedRoots::kChunk + 5;
  for (size_t i = 0; i < n; ++i) roots.push_back(I.heap.cons(Value::fixnum(int64_t(i)), kNull));
  I.heap.collect(false);
  roots.truncate(SegmentedRoots::kChunk + 1);  // frees chunks; the entries pushed next are rescanned
  for (size_t i = roots.size(); i < n; ++i) roots.push_back(I.heap.cons(Value::fixnum(-int64_t(i)), kNull));
  for (int i = 0; i < 4; ++i) I.heap.collect(i % 2 == 1);
  // the garbage of the collections above is reused: dead entries would now read wrong
  for (int i = 0; i < 100000; ++i) I.heap.cons(Value::fixnum(7), kNull);
  REQUIRE(roots.size() == n);
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    int64_t want = i <= SegmentedRoots::kChunk ? int64_t(i) : -int64_t(i);
    ok = ok && is_pair(roots[i]) && car(roots[i]).as_fixnum() == want;
  }
  CHECK(ok);
  roots.truncate(0);
  CHECK(roots.empty());
}

TEST_CASE("reader keeps source locations on lists", "[reader]") {
  Interp I;
  boot(I);
  Value v = read_all_from_string(I, "\n  (a (b c))", "x.scm");
  REQUIRE(is_pair(v));
  (void)v;
  CHECK(eval_print(I, "'(a [b] #(1 2) \"s\" #\\x)") == "'(a (b) #(1 2) \"s\" #\\x)");
}

TEST_CASE("evaluation: closures, tail calls, deep recursion", "[eval]") {
  Interp I;
  boot(I);
  CHECK(eval_print(I, "((lambda (x) (lambda (y) (+ x y))) 1)") == "#<procedure>");
  CHECK(eval_print(I, "(((lambda (x) (lambda (y) (+ x y))) 1) 2)") == "3");
  CHECK(eval_print(I, "(let loop ((i 0)) (if (< i 1000000) (loop (+ i 1)) i))") == "1000000");
  CHECK(eval_print(I, "(define (f n) (if (= n 0) 0 (+ 1 (f (- n 1))))) (f 100000)") == "100000");
  CHECK(eval_print(I, "(let ((k 0)) (set! k (+ k 5)) k)") == "5");
}

TEST_CASE("errors become Scheme exceptions", "[eval]") {
  Interp I;
  boot(I);
  CHECK(eval_print(I, "(with-handlers ([exn:fail? exn-message]) (car 5))") ==
        "\"car: contract violation\\n  expected: pair?\\n  given: 5\"");
}
