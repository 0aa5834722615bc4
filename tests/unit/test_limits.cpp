// test_limits.cpp — the step budget (fuel), the macro-expansion bound and the C++ stack guard, through the Engine.
#include <catch2/catch.hpp>

#include <pthread.h>

#include <cstdint>
#include <functional>
#include <string>

#include "ergo/engine.hpp"

using ergo::Engine;

namespace {

std::string value_of(Engine& e, const std::string& text) {
  std::string out;
  if (!e.eval_to_string(text, &out)) return "error: " + e.last_error();
  return out;
}

// Runs f on a new thread with a C++ stack of `bytes` (as a host might give
// the thread it embeds ERGO in).
void on_stack(size_t bytes, const std::function<void()>& f) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, bytes);
  pthread_t t;
  auto* fp = new std::function<void()>(f);
  auto trampoline = [](void* p) -> void* {
    auto* g = static_cast<std::function<void()>*>(p);
    (*g)();
    delete g;
    return nullptr;
  };
  REQUIRE(pthread_create(&t, &attr, trampoline, fp) == 0);
  pthread_join(t, nullptr);
  pthread_attr_destroy(&attr);
}

}  // namespace

TEST_CASE("a step budget stops a loop, and handlers cannot catch it", "[limits]") {
  Engine e;
  CHECK(e.fuel_left() == UINT64_MAX);
  e.set_fuel(100000);
  CHECK(value_of(e, "(let loop () (loop))") == "error: out of fuel: the evaluation used up its budget of steps");
  CHECK(value_of(e, "(with-handlers ([(lambda (x) #t) (lambda (x) 'caught)]) (let loop () (loop)))") ==
        "error: out of fuel: the evaluation used up its budget of steps");
  CHECK(e.fuel_left() == 0);
  e.set_fuel(100000);
  CHECK(value_of(e, "(define (f n) (if (= n 0) 'done (f (- n 1)))) (f 1000)") == "done");
  uint64_t left = e.fuel_left();
  CHECK(left < 100000);
  CHECK(left > 90000);
  e.clear_fuel();
  CHECK(e.fuel_left() == UINT64_MAX);
  CHECK(value_of(e, "(f 1000000)") == "done");
}

TEST_CASE("a step budget stops a non-tail recursion and a mutual recursion", "[limits]") {
  Engine e;
  e.set_fuel(50000);
  CHECK(value_of(e, "(define (g n) (+ 1 (g n))) (g 0)").rfind("error: out of fuel", 0) == 0);
  e.set_fuel(50000);
  CHECK(value_of(e, "(define (a) (b)) (define (b) (a)) (a)").rfind("error: out of fuel", 0) == 0);
  e.set_fuel(50000);
  CHECK(value_of(e, "(for-each (lambda (x) x) (make-list 100000 1))").rfind("error: out of fuel", 0) == 0);
}

TEST_CASE("a step budget stops an ERGO run whose steps never enter the VM", "[limits]") {
  // the loop conditions and effects are leaves (Vm::leaf_value): the
  // machine's own safe points count the steps
  Engine e;
  CHECK(value_of(e, "(define-fluents spin-n 0) (define-action spin! spin-n (+ spin-n 1)) 1") == "1");
  e.set_fuel(50000);
  CHECK(value_of(e, "(ergo-do (:while (>= spin-n 0) (:act spin!)))").rfind("error: out of fuel", 0) == 0);
  e.set_fuel(50000);
  CHECK(value_of(e, "(ergo-do (:while #t :nil))").rfind("error: out of fuel", 0) == 0);
  e.set_fuel(50000);
  CHECK(value_of(e, "(ergo-do (:begin (:star :nil) (:test #f)))").rfind("error: out of fuel", 0) == 0);
  e.clear_fuel();
}

TEST_CASE("a step budget stops a macro that expands for ever", "[limits]") {
  Engine e;
  e.set_fuel(1000);
  CHECK(value_of(e, "(define-syntax-rule (spin) (spin)) (spin)").rfind("error: out of fuel", 0) == 0);
  e.clear_fuel();
  CHECK(value_of(e, "(spin)").find("spin: macro expansion too deep") != std::string::npos);
}

TEST_CASE("the macro expansion bound is configurable", "[limits]") {
  Engine e;
  e.set_macro_expansion_limit(50);
  CHECK(value_of(e, R"((define-syntax count-down
                          (syntax-rules () ((_) 0) ((_ x . r) (+ 1 (count-down . r)))))
                        (count-down 1 2 3 4 5 6 7 8 9 10))") == "10");
  std::string many = "(count-down";
  for (int i = 0; i < 60; ++i) many += " x";
  CHECK(value_of(e, many + ")") ==
        "error: count-down: macro expansion too deep: more than 50 nested expansions (does the macro expand into a use of itself without end?)");
}

TEST_CASE("recursion through primitives stops before the C++ stack ends, on a small stack", "[limits]") {
  std::string result;
  on_stack(size_t(8) << 20, [&] {
    Engine e;
    result = value_of(e, "(define (f n) (if (= n 0) 0 (+ 1 (hash-ref (hash) 'x (lambda () (f (- n 1))))))) (f 1000000)");
  });
  CHECK(result == "error: out of memory: Scheme recursion through primitives too deep (the C++ stack is nearly used up)");
}
TEST_CASE("deeply nested code is a syntax error on a small stack", "[limits]") {
  std::string result;
  on_stack(size_t(8) << 20, [&] {
    Engine e;
    e.set_read_depth_limit(10000000);
    std::string text;
    for (int i = 0; i < 200000; ++i) text += "(+ 1 ";
    text += "0";
    text += std::string(200000, ')');
    result = value_of(e, text);
  });
  CHECK(result.find("compile: expression nested too deeply") != std::string::npos);
}

TEST_CASE("the Engine bounds the nesting of the text it reads, with a clear error", "[limits]") {
  Engine e;
  std::string deep = "'" + std::string(20000, '(') + std::string(20000, ')');
  CHECK(value_of(e, deep) ==
        "error: read: nesting too deep: more than 10000 levels of lists, vectors, quotes and boxes");
  std::string fine = "(length '" + std::string(5000, '(') + std::string(5000, ')') + ")";
  CHECK(value_of(e, fine) == "1");
  e.set_read_depth_limit(100000);
  CHECK(value_of(e, "(length " + deep + ")") == "1");
}

TEST_CASE("reading 10^6 levels on a small stack", "[limits]") {
  std::string result;
  on_stack(size_t(8) << 20, [&] {
    Engine e;
    e.set_read_depth_limit(2000000);
    result = value_of(e, "(length '" + std::string(1000000, '(') + std::string(1000000, ')') + ")");
  });
  CHECK(result == "1");
}
