// test_expand.cpp — unit tests of macro expansion: FormBuilder hygiene, syntax-rules, the for forms, sequences.
#include <catch2/catch.hpp>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "vm/vm.hpp"
#include "front/compiler.hpp"
#include "front/macro_util.hpp"
#include "runtime/sequences.hpp"
#include "front/syntax_rules.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"

using namespace ergo;

namespace {
Value read1(Interp& I, const std::string& text) { return car(read_all_from_string(I, text, "test")); }
std::string show(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Write); }
std::string eval_print(Interp& I, const std::string& text) {
  return print_to_string(I, eval_string(I, text, "test"), PrintStyle::Print);
}
// The message of the Scheme error raised by f.
template <class F>
std::string error_of(Interp& I, F f) {
  try {
    f();
  } catch (SchemeError& e) {
    return describe_uncaught(I, e.payload);
  }
  return "no error";
}
}  // namespace

TEST_CASE("FormBuilder keywords mean the top level, fresh names are new", "[expand]") {
  Interp I;
  boot(I);
  FormBuilder B(I);
  // (let ((if list)) (<if> #t 1 2)): the builder's `if` is not the local one
  Value form = B.list({B.keyword("let"), B.list({B.list({I.intern("if"), I.intern("list")})}),
                       B.list({B.keyword("if"), kTrue, Value::fixnum(1), Value::fixnum(2)})});
  CHECK(show(I, eval(I, form)) == "1");
  Value a = B.fresh("x"), b = B.fresh("x");
  CHECK(a != b);
  CHECK(a != I.intern(std::string(symbol_name(a))));
  CHECK(is_identifier(B.keyword("car")));
  CHECK(identifier_symbol(B.keyword("car")) == I.intern("car"));
}

TEST_CASE("syntax-rules expands with renamed template identifiers", "[expand]") {
  Interp I;
  boot(I);
  Value spec = make_syntax_rules(I, read1(I, "(syntax-rules () ((_ a b ...) (list b ... a)))"), kTrue);
  Value out = expand_syntax_rules(I, spec, read1(I, "(m 1 2 3)"));
  CHECK(show(I, strip_aliases(I, out)) == "(list 2 3 1)");
  CHECK(is_type(car(out), Type::Alias));  // `list` was renamed
  CHECK(car(cdr(out)) == Value::fixnum(2));
  // no rule matches: the use is reported
  std::string e = error_of(I, [&] { expand_syntax_rules(I, spec, read1(I, "(m)")); });
  CHECK(e.find("m: bad syntax") != std::string::npos);
}

TEST_CASE("syntax-rules rejects malformed rules when defined", "[expand]") {
  Interp I;
  boot(I);
  auto define = [&](const char* text) { return error_of(I, [&] { make_syntax_rules(I, read1(I, text), kTrue); }); };
  CHECK(define("(syntax-rules () ((_ x x) x))").find("variable used twice in pattern") != std::string::npos);
  CHECK(define("(syntax-rules () ((_ x ... y ...) x))").find("follows other ellipsis") != std::string::npos);
  CHECK(define("(syntax-rules () ((_ x ...) x))").find("missing ellipsis") != std::string::npos);
  CHECK(define("(syntax-rules () ((_ x) (x ...)))").find("too many ellipses") != std::string::npos);
  CHECK(define("(syntax-rules () ((_ x ...) (x ...)))") == "no error");
}

TEST_CASE("nested ellipses and the escape", "[expand]") {
  Interp I;
  boot(I);
  CHECK(eval_print(I, "(define-syntax n (syntax-rules () ((_ (a b ...) ...) '((b ... a) ...)))) (n (1 2 3) (4))") ==
        "'((2 3 1) (4))");
  CHECK(eval_print(I, "(define-syntax e (syntax-rules () ((_ x) '(... (x ...))))) (e 7)") == "'(7 ...)");
}

TEST_CASE("for loops expand into loops without captured names", "[expand][for]") {
  Interp I;
  boot(I);
  Value out = eval_string(I, "(%expand-once '(for/list ((x (in-list l))) x))", "test");
  // the loop's variables are fresh: the only `x` is the user's
  std::string text = show(I, out);
  CHECK(text.find("for-loop") != std::string::npos);
  CHECK(eval_print(I, "(let ((acc 1) (lst 2)) (for/list ((x '(a b))) (list x acc lst)))") == "'((a 1 2) (b 1 2))");
  CHECK(eval_print(I, "(for/fold ((s 0)) ((i (in-range 1 5)) #:unless (= i 2)) (+ s i))") == "8");
}

TEST_CASE("for loops survive collections during expansion and iteration", "[expand][for][gc]") {
  Interp I;
  boot(I);
  I.heap.set_stress(1);
  CHECK(eval_print(I, "(for*/list ((i 3) (j (in-list '(a b))) #:when (= 0 (remainder i 2))) (cons i j))") ==
        "'((0 . a) (0 . b) (2 . a) (2 . b))");
  I.heap.set_stress(0);
}

TEST_CASE("sequences: elements of ranges, counts, vectors", "[sequences]") {
  Interp I;
  boot(I);
  RootedValues out(I.heap);
  sequence_elements(I, Value::fixnum(3), out, "x");
  CHECK(out.size() == 3);
  out.clear();
  Value r = eval_string(I, "(in-range 0 1 0.25)", "test");
  CHECK(is_sequence_object(r));
  sequence_elements(I, r, out, "x");
  REQUIRE(out.size() == 4);
  CHECK(show(I, out[3]) == "0.75");
  out.clear();
  sequence_elements(I, eval_string(I, "(vector 'a 'b)", "test"), out, "x");
  CHECK(out.size() == 2);
  CHECK(!is_sequence_object(eval_string(I, "'(1 2)", "test")));
  std::string e = error_of(I, [&] {
    out.clear();
    sequence_elements(I, I.intern("sym"), out, "x");
  });
  CHECK(e.find("for: expected a sequence for x, got something else: 'sym") != std::string::npos);
}
