// test_jit.cpp — unit tests of the native tier: bytecode shapes, return encodings, compiled code at work.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/code.hpp"
#include "core/interp.hpp"
#include "core/interrupts.hpp"
#include "jit/bytecode_shape.hpp"
#include "jit/native_tier.hpp"
#include "print/printer.hpp"
#include "vm/native_abi.hpp"
#include "vm/vm.hpp"

using namespace ergo;

namespace {

// The Interp's native tier, installed whatever ERGO_JIT says, compiling
// every procedure at its first call.
NativeTier& tier_of(Interp& I) {
  if (!I.native_tier) {
    auto t = std::make_unique<NativeTier>(I);
    I.native_tier = t.get();
    I.own_extension(std::move(t));
  }
  I.native_tier->threshold = 1;
  return *static_cast<NativeTier*>(I.native_tier);
}

std::string eval_print(Interp& I, const std::string& text) {
  Value v = eval_string(I, text, "test.scm");
  return print_to_string(I, v, PrintStyle::Print);
}

const CodeInfo* code_of(Interp& I, const char* global) { return code_info(closure_code(I.global_value(global))); }

}  // namespace

TEST_CASE("bytecode shapes: depths agree on every path, blocks start at jumps and after calls", "[jit]") {
  Interp I;
  boot(I);
  eval_string(I, "(define (f n) (if (< n 2) n (+ (f (- n 1)) 1)))", "test.scm");
  const CodeInfo* ci = code_of(I, "f");
  BytecodeShape s = analyze_bytecode(ci->insns, ci->ninsns);
  REQUIRE(s.ok());
  CHECK(!s.has_halt);
  CHECK(s.depth[0] == 0);
  CHECK(s.max_depth >= 2);
  CHECK(uint32_t(s.max_depth) < ci->max_stack);
  int leaders = 0, landings = 0;
  for (uint32_t pc = 0; pc < ci->ninsns; ++pc) {
    if (s.is(pc, BytecodeShape::kLeader)) ++leaders;
    if (s.is(pc, BytecodeShape::kAfterCall)) {
      ++landings;
      CHECK(s.is(pc, BytecodeShape::kLeader));
    }
  }
  CHECK(landings == 1);   // the one non-tail call
  CHECK(leaders >= 3);    // the start, the else branch, after the call
}

TEST_CASE("bytecode shapes: a path with another depth is refused", "[jit]") {
  // FIXNUM 1; JUMPF +1; FIXNUM 2; RETURN — the RETURN is reached with depth 0 and 1
  uint32_t code[] = {encode(OP_FIXNUM, 1), encode(OP_JUMPF, 1), encode(OP_FIXNUM, 2), encode(OP_RETURN)};
  BytecodeShape s = analyze_bytecode(code, 4);
  CHECK(!s.ok());
  uint32_t halt[] = {encode(OP_FIXNUM, 1), encode(OP_P_HALT)};
  CHECK(analyze_bytecode(halt, 2).has_halt);
}

TEST_CASE("return pcs carry a bytecode offset and a native landing", "[jit]") {
  Value r = make_return_pc(1234, 0x5678);
  CHECK(return_bytecode_offset(r) == 1234);
  CHECK(return_native_offset(r) == 0x5678);
  Value interpreted = Value::fixnum(77);
  CHECK(return_bytecode_offset(interpreted) == 77);
  CHECK(return_native_offset(interpreted) == 0);
  CHECK(return_bytecode_offset(Value::fixnum(-1)) == -1);
  CHECK(return_native_offset(Value::fixnum(-1)) == 0);
}

TEST_CASE("compiled procedures: arithmetic, calls, deep and tail recursion", "[jit]") {
  Interp I;
  boot(I);
  NativeTier& tier = tier_of(I);
  CHECK(eval_print(I, "(define (fib n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2))))) (fib 20)") == "6765");
  CHECK(code_of(I, "fib")->native_state == kNativeCompiled);
  CHECK(tier.compiled() > 0);
  // 10^6 frames deep, on the Scheme stack
  CHECK(eval_print(I, "(define (count n) (if (= n 0) 0 (+ 1 (count (- n 1))))) (count 1000000)") == "1000000");
  // tail calls between two procedures keep the stack flat
  CHECK(eval_print(I, "(define (ev? n) (if (= n 0) #t (od? (- n 1)))) (define (od? n) (if (= n 0) #f (ev? (- n 1))))"
                      "(ev? 3000001)") == "#f");
  CHECK(vm_of(I).depth_slots() < 64);
  // overflow into bignums and flonums leaves the fast paths
  CHECK(eval_print(I, "(define (sq x) (* x x)) (sq 4294967296)") == "18446744073709551616");
  CHECK(eval_print(I, "(define (add a b) (+ a b)) (list (add 1 2) (add 1.5 2) (add 1/2 1/3))") == "'(3 3.5 5/6)");
  CHECK(eval_print(I, "(define (lt a b) (if (< a b) 'yes 'no)) (list (lt 1 2) (lt 2.5 1) (lt 1 3/2))") ==
        "'(yes no yes)");
}

TEST_CASE("compiled procedures: closures, boxes, vectors and allocation across collections", "[jit]") {
  Interp I;
  boot(I);
  tier_of(I);
  CHECK(eval_print(I, "(define (counter) (let ((n 0)) (lambda () (set! n (+ n 1)) n)))"
                      "(define c (counter)) (c) (c) (c)") == "3");
  CHECK(eval_print(I, "(define (build n acc) (if (= n 0) acc (build (- n 1) (cons n acc))))"
                      "(length (build 2000000 '()))") == "2000000");
  CHECK(eval_print(I, "(define (fill v i) (if (< i (vector-length v)) (begin (vector-set! v i (list i)) (fill v (+ i 1))) v))"
                      "(define v (fill (make-vector 100000 #f) 0)) (length (build 1000000 '())) (vector-ref v 99999)") ==
        "'(99999)");
  CHECK(eval_print(I, "(define (opt a [b 2]) (list a b)) (define (rst a . r) (list a r))"
                      "(list (opt 1) (opt 1 3) (rst 1) (rst 1 2 3))") == "'((1 2) (1 3) (1 ()) (1 (2 3)))");
}

TEST_CASE("compiled procedures: errors, redefined builtins and continuations", "[jit]") {
  Interp I;
  boot(I);
  tier_of(I);
  eval_string(I, "(define (first x) (car x))", "test.scm");
  CHECK(eval_print(I, "(first '(1 2))") == "1");
  CHECK(eval_print(I, "(with-handlers ((exn:fail? exn-message)) (first 5))") ==
        "\"car: contract violation\\n  expected: pair?\\n  given: 5\"");
  // a raise inside a primitive called from native code, caught by Scheme code
  CHECK(eval_print(I, "(define (bad) (vector-ref (vector 1) 3)) (with-handlers ((exn:fail? (lambda (e) 'caught))) (bad))") ==
        "'caught");
  // escaping from native frames, and re-entering them
  CHECK(eval_print(I, "(define (find p l) (call/cc (lambda (k) (for-each (lambda (x) (when (p x) (k x))) l) #f)))"
                      "(find even? '(1 3 4 5))") == "4");
  CHECK(eval_print(I, "(define n 0) (define (reenter) (let ((k #f)) (let ((v (+ 1 (call/cc (lambda (c) (set! k c) 1)))))"
                      "(set! n (+ n 1)) (if (< n 3) (k n) (list v n))))) (reenter)") == "'(3 3)");
  // the inline car follows a redefinition of the global
  CHECK(eval_print(I, "(set! car (lambda (x) 'mine)) (first '(1 2))") == "'mine");
}

TEST_CASE("a break stops a compiled loop", "[jit]") {
  Interp I;
  boot(I);
  tier_of(I);
  std::thread breaker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    request_break(I);
  });
  std::string r = eval_print(I, "(with-handlers ((exn:break? (lambda (e) 'broke))) (let loop ((i 0)) (loop (+ i 1))))");
  breaker.join();
  CHECK(r == "'broke");
}
