// test_printer.cpp — unit tests of the printer and pretty-printer (expected texts are Racket 8.7's).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "print/line_printer.hpp"
#include "print/pretty.hpp"
#include "print/printer.hpp"
#include "data/hash.hpp"
#include "data/numbers.hpp"
#include "data/structs.hpp"

using namespace ergo;

namespace {

std::string pp(Interp& I, Value v, PrintStyle style = PrintStyle::Print, size_t width = 79) {
  std::string s;
  pretty_print(I, s, v, style, width, 0);
  return s;
}

std::string pr(Interp& I, Value v, PrintStyle style) { return print_to_string(I, v, style); }

// (struct pt (x y) #:transparent), (struct op (x y)), (struct pf (x) #:prefab)
struct Structs {
  explicit Structs(Interp& I) : I(I), keep(I.heap) {
    pt = make_struct_type(I, I.intern("pt"), kFalse, 2, true, false, kNull);
    op = make_struct_type(I, I.intern("op"), kFalse, 2, false, false, kNull);
    pf = make_struct_type(I, I.intern("pf"), kFalse, 1, false, false, kNull);
    struct_type_info(pf)->prefab = true;
    keep.push_back(pt);
    keep.push_back(op);
    keep.push_back(pf);
  }
  Value make(Value type, std::initializer_list<Value> fields) {
    return make_struct(I, type, fields.begin(), fields.size());
  }
  Interp& I;
  RootedValues keep;
  Value pt, op, pf;
};

Value read1(Interp& I, const std::string& text) { return eval_string(I, "'" + text, "test"); }

}  // namespace

TEST_CASE("PrintOut counts columns like a line-counting port", "[printer]") {
  std::string s;
  PrintOut out(s, 0);
  out.put("ab\tc");
  CHECK(out.column() == 9);
  out.put("\nλλ");
  CHECK(out.column() == 2);
  std::string t;
  PrintOut relocated(t, 5);  // tab stops count from where the port started
  relocated.put("\t");
  CHECK(relocated.column() == 13);
  relocated.put("\nab\t");
  CHECK(relocated.column() == 8);
}

TEST_CASE("a one-line attempt stops once past its limit", "[printer]") {
  std::string s = "xyz";
  PrintOut out(s, 3);
  out.set_limit(6);
  out.put("abc");
  CHECK(!out.exceeded());
  out.put("d");
  CHECK(out.exceeded());
}

TEST_CASE("number syntax decides which symbols need bars", "[printer]") {
  for (const char* n : {"1", "-1", "+1", "1.5", ".5", "1.", "1e3", "1E3", "1d3", "1t3", "1/2", "1#", "1#.#", "1/2e3",
                        "+inf.0", "-nan.0", "+inf.t", "+i", "-i", "1+2i", "1-i", "+inf.0i", "1@2", "1/0", "1e1000"})
    CHECK(num::is_number_syntax(n));
  for (const char* n : {"", "+", "-", ".", "...", "1e", "1e+", "1.2.3", "1/2/3", "inf.0", "+.e1", "-.", "1i", "12a",
                        "1+2", "1t3+2i", "+inf.ti", "1@", ".#", "0x10", "1_000"})
    CHECK(!num::is_number_syntax(n));
}

TEST_CASE("symbols and keywords are written so they read back", "[printer]") {
  auto sym = [](const char* n) {
    std::string s;
    write_symbol(s, n);
    return s;
  };
  auto kw = [](const char* n) {
    std::string s;
    write_keyword(s, n);
    return s;
  };
  CHECK(sym("abc") == "abc");
  CHECK(sym("a b") == "|a b|");
  CHECK(sym("") == "||");
  CHECK(sym("1") == "|1|");
  CHECK(sym("#foo") == "|#foo|");
  CHECK(sym("#%app") == "#%app");
  CHECK(sym("a|b") == "a\\|b");
  CHECK(sym("#a|b") == "\\#a\\|b");
  CHECK(sym("a\\b") == "|a\\b|");
  CHECK(sym("\xEF\xBB\xBF") == "|\xEF\xBB\xBF|");  // U+FEFF
  CHECK(sym("a\xCC\x80") == "a\xCC\x80");          // a + combining grave
  CHECK(kw("k") == "#:k");
  CHECK(kw("1") == "#:1");
  CHECK(kw(".") == "#:|.|");
  CHECK(kw("#a") == "#:|#a|");
  CHECK(kw("a|b") == "#:a\\|b");
  CHECK(kw("") == "#:");
}

TEST_CASE("characters and strings use Racket's escapes", "[printer]") {
  auto ch = [](char32_t c) {
    std::string s;
    write_char_literal(s, c);
    return s;
  };
  CHECK(ch('a') == "#\\a");
  CHECK(ch(0) == "#\\nul");
  CHECK(ch(0x7f) == "#\\rubout");
  CHECK(ch(0xA0) == "#\\u00A0");
  CHECK(ch(0x300) == "#\\\xCC\x80");
  CHECK(ch(0xE0001) == "#\\U000E0001");
  CHECK(ch(0x1F600) == "#\\\xF0\x9F\x98\x80");
  std::u32string str = U"a\u00A0\u3000\u00AD\U000E0001";
  std::string s;
  write_string_literal(s, str.data(), str.size());
  CHECK(s == "\"a\xC2\xA0\xE3\x80\x80\\u00AD\\U000E0001\"");
}

TEST_CASE("bytes are written with octal escapes", "[printer]") {
  Interp I;
  boot(I);
  Value b = I.make_bytes(6);
  unsigned char data[] = {1, '2', 0, 200, '8', 'A'};
  std::memcpy(as_generic(b)->raw(), data, 6);
  CHECK(pr(I, b, PrintStyle::Write) == "#\"\\0012\\0\\3108A\"");
}

TEST_CASE("transparent, opaque and prefab structs", "[printer]") {
  Interp I;
  boot(I);
  Structs S(I);
  Value p12 = S.make(S.pt, {Value::fixnum(1), Value::fixnum(2)});
  CHECK(pr(I, p12, PrintStyle::Print) == "(pt 1 2)");
  CHECK(pr(I, p12, PrintStyle::Write) == "#(struct:pt 1 2)");
  Value pab = S.make(S.pt, {I.make_string("a"), Value::character('b')});
  CHECK(pr(I, pab, PrintStyle::Print) == "(pt \"a\" #\\b)");
  CHECK(pr(I, pab, PrintStyle::Display) == "#(struct:pt a b)");
  Value o = S.make(S.op, {Value::fixnum(1), Value::fixnum(2)});
  CHECK(pr(I, o, PrintStyle::Print) == "#<op>");
  CHECK(pr(I, I.list({o, I.intern("a")}), PrintStyle::Print) == "'(#<op> a)");
  CHECK(pr(I, I.list({o, p12}), PrintStyle::Print) == "(list #<op> (pt 1 2))");
  Value f1 = S.make(S.pf, {Value::fixnum(1)});
  CHECK(pr(I, f1, PrintStyle::Print) == "'#s(pf 1)");
  CHECK(pr(I, f1, PrintStyle::Write) == "#s(pf 1)");
  CHECK(pr(I, S.make(S.pf, {p12}), PrintStyle::Print) == "(pf (pt 1 2))");
  CHECK(pr(I, I.list({S.make(S.pf, {I.intern("a")})}), PrintStyle::Print) == "'(#s(pf a))");
  CHECK(pr(I, S.pt, PrintStyle::Print) == "#<struct-type:pt>");
}

TEST_CASE("print style uses constructor notation around transparent structs", "[printer]") {
  Interp I;
  boot(I);
  Structs S(I);
  Value p12 = S.make(S.pt, {Value::fixnum(1), Value::fixnum(2)});
  Value one = Value::fixnum(1), two = Value::fixnum(2);
  Value quote = I.intern("quote"), unquote = I.intern("unquote");
  CHECK(pr(I, I.heap.cons(one, p12), PrintStyle::Print) == "(cons 1 (pt 1 2))");
  CHECK(pr(I, I.heap.cons(one, I.heap.cons(two, p12)), PrintStyle::Print) == "(list* 1 2 (pt 1 2))");
  CHECK(pr(I, I.list({I.intern("a"), S.make(S.pt, {I.intern("b"), kNull})}), PrintStyle::Print) ==
        "(list 'a (pt 'b '()))");
  Value vec = I.make_vector(6, kNull);
  Value parts[] = {p12, kNull, I.make_string("s"), Value::character('c'), I.intern("sym"), I.symbols.keyword("k")};
  for (int i = 0; i < 6; ++i) vector_data(vec)[i] = parts[i];
  CHECK(pr(I, vec, PrintStyle::Print) == "(vector (pt 1 2) '() \"s\" #\\c 'sym '#:k)");
  CHECK(pr(I, I.make_box(I.list({p12})), PrintStyle::Print) == "(box (list (pt 1 2)))");
  Value h = make_hash_table(I, HashKind::Eq, true);
  hash_put(I, h, I.intern("b"), p12);
  hash_put(I, h, I.intern("a"), Value::fixnum(3));
  CHECK(pr(I, h, PrintStyle::Print) == "(hasheq 'a 3 'b (pt 1 2))");
  CHECK(pr(I, h, PrintStyle::Write) == "#hasheq((a . 3) (b . #(struct:pt 1 2)))");
  CHECK(pp(I, h) == "(hasheq 'a 3 'b (pt 1 2))");
  // read-macro heads: the built-in print abbreviates, pretty-print builds a list
  Value qp = I.list({quote, p12});
  CHECK(pr(I, qp, PrintStyle::Print) == "'(pt 1 2)");
  CHECK(pp(I, qp) == "(list 'quote (pt 1 2))");
  Value up = I.list({unquote, p12});
  CHECK(pr(I, up, PrintStyle::Print) == ",(pt 1 2)");
  CHECK(pp(I, up) == "(list . ,(pt 1 2))");
  Value star = I.heap.cons(one, I.heap.cons(unquote, p12));
  CHECK(pr(I, star, PrintStyle::Print) == "(list* 1 'unquote (pt 1 2))");
  CHECK(pp(I, star) == "(list* 1 . ,(pt 1 2))");
  CHECK(pp(I, I.heap.cons(unquote, p12)) == "(cons . ,(pt 1 2))");
}

TEST_CASE("pretty-print breaks structs and constructor lists like Racket", "[pretty]") {
  Interp I;
  boot(I);
  Structs S(I);
  Value nums = eval_string(I, "(let loop ((i 29) (acc '())) (if (= i 0) (cons 1 acc) (loop (- i 1) (cons i acc))))",
                             "test");
  // the list above is (1 1 2 ... 29); build (1 2 ... 29) instead
  nums = cdr(nums);
  Value v = I.list({S.make(S.pt, {I.intern("a"), nums})});
  std::string expected = "(list\n (pt\n  'a\n  '(1";
  for (int i = 2; i <= 29; ++i) expected += "\n    " + std::to_string(i);
  expected += ")))";
  CHECK(pp(I, v) == expected);
  Value def = read1(I, "(define (f x) (let loop ((i 0)) (if (< i 10) (loop (+ i 1)) "
                       "(list a b c d e f g h i j k l m n o p q r))))");
  CHECK(pp(I, S.make(S.pt, {def, Value::fixnum(2)})) ==
        "(pt\n '(define (f x)\n    (let loop ((i 0))\n      (if (< i 10) (loop (+ i 1)) (list a b c d e f g h i j k l m n o "
        "p q r))))\n 2)");
}

TEST_CASE("pretty-print layouts of the style table", "[pretty]") {
  Interp I;
  boot(I);
  CHECK(pp(I, read1(I, "(when (aaaaaaaaaaaaaaaaaaaa bbbbbbbbbbbbbbbbbb) (cccccccccccccccccc dddddddddd) (e))"), PrintStyle::Write,
           40) == "(when (aaaaaaaaaaaaaaaaaaaa\n       bbbbbbbbbbbbbbbbbb)\n  (cccccccccccccccccc dddddddddd)\n  (e))");
  CHECK(pp(I, read1(I, "(case x ((a b c) (display 111111111111)) (else (display 2222222222222)))"), PrintStyle::Write,
           40) == "(case x\n  ((a b c) (display 111111111111))\n  (else (display 2222222222222)))");
  CHECK(pp(I, read1(I, "(module m racket (define x 1111111111111111) (define y 2222222222222222))"),
           PrintStyle::Write, 40) ==
        "(module m racket\n  (define x 1111111111111111)\n  (define y 2222222222222222))");
  CHECK(pp(I, read1(I, "(lambda)"), PrintStyle::Write, 4) == "(lambda)");
  CHECK(pp(I, read1(I, "(lambda x)"), PrintStyle::Write, 8) == "(lambda x)");
  CHECK(pp(I, read1(I, "(a b . ccccccccccccccccccccccc)"), PrintStyle::Write, 10) ==
        "(a\n b\n .\n ccccccccccccccccccccccc)");
  CHECK(pp(I, read1(I, "#hasheq((key . (a b c d e f)))"), PrintStyle::Write, 16) ==
        "#hasheq((key\n         .\n         (a\n          b\n          c\n          d\n          e\n          f)))");
}

TEST_CASE("cycles through pairs, vectors and boxes print with labels", "[printer]") {
  Interp I;
  boot(I);
  Value l = I.list({Value::fixnum(1), Value::fixnum(2)});
  I.heap.set_cdr(cdr(l), l);
  CHECK(pr(I, l, PrintStyle::Write) == "#0=(1 2 . #0#)");
  CHECK(pr(I, l, PrintStyle::Print) == "#0='(1 2 . #0#)");
  CHECK(pp(I, l) == "#0='(1 2 . #0#)");
  Value m = I.list({Value::fixnum(1), Value::fixnum(2)});
  I.heap.set_car(m, m);
  CHECK(pr(I, m, PrintStyle::Display) == "#0=(#0# 2)");
  Value v = I.make_vector(2, kFalse);
  Value b = I.make_box(v);
  vector_data(v)[0] = b;
  vector_data(v)[1] = I.list({b});
  CHECK(pr(I, v, PrintStyle::Write) == "#0=#(#1=#&#0# (#1#))");
  CHECK(pp(I, I.list({v, v})) == "'(#0=#(#1=#&#0# (#1#)) #0#)");
  CHECK(pr(I, I.list({v, v}), PrintStyle::Write) == "(#0=#(#1=#&#0# (#1#)) #0#)");
}

TEST_CASE("deeply nested data needs no C++ stack", "[printer]") {
  Interp I;
  boot(I);
  Value deep = kNull;
  const int n = 300000;
  for (int i = 0; i < n; ++i) deep = I.list({deep});
  std::string w = pr(I, deep, PrintStyle::Write);
  CHECK(w.size() == size_t(2 * n + 2));
  CHECK(pp(I, deep).size() == size_t(2 * n + 3));
  Value vec = kNull;
  for (int i = 0; i < n; ++i) {
    Value x = I.make_vector(1, vec);
    vec = x;
  }
  CHECK(pr(I, vec, PrintStyle::Print).size() == size_t(3 * n + 3));
  Value longlist = kNull;
  for (int i = 0; i < 1000000; ++i) longlist = I.heap.cons(Value::fixnum(i % 10), longlist);
  CHECK(pr(I, longlist, PrintStyle::Write).size() == size_t(2 * 1000000 + 1));
}

TEST_CASE("printing is safe under collection stress", "[printer][gc]") {
  Interp I;
  boot(I);
  Value data = eval_string(I, 
      "(let loop ((i 0) (acc '())) (if (= i 300) acc (loop (+ i 1) (cons (list 'step i (vector i \"s\")) acc))))",
      "test");
  RootedValue keep(I.heap, data);
  std::string before = pp(I, data) + pr(I, data, PrintStyle::Print);
  I.heap.set_stress(1);
  std::string during = pp(I, keep.get()) + pr(I, keep.get(), PrintStyle::Print);
  // literals with vectors inside lists, compiled while collecting constantly
  Value lit = eval_string(I, "'#(((#((a)))) #((b c) (d)))", "test");
  std::string lit_text = pr(I, lit, PrintStyle::Write);
  I.heap.set_stress(0);
  CHECK(before == during);
  CHECK(lit_text == "#(((#((a)))) #((b c) (d)))");
}

TEST_CASE("anonymous lambdas from files are named by their location", "[printer][names]") {
  Interp I;
  boot(I);
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("ergo-printer-test-" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub");
  fs::path file = dir / "sub" / "lambdas.scm";
  {
    std::ofstream f(file);
    f << "(define g (list (lambda (x) x)))\n(define (named y) y)\n";
  }
  load_file(I, file.string());
  std::string full = file.string();
  std::string shown = full.size() > 19 ? "..." + full.substr(full.size() - 19) : full;
  CHECK(pr(I, I.global_value("g"), PrintStyle::Print) == "'(#<procedure:" + shown + ":1:16>)");
  CHECK(pr(I, I.global_value("named"), PrintStyle::Print) == "#<procedure:named>");

  // A relative path is completed with the current directory first.
  fs::path cwd = fs::current_path();
  fs::current_path(dir);
  uint32_t id = I.file_id("sub/../sub/lambdas.scm");
  std::string rel = source_location_name(I, SrcLoc{id, 3, 4});
  fs::current_path(cwd);
  std::string completed = (dir / "sub" / ".." / "sub" / "lambdas.scm").string();
  CHECK(rel == "..." + completed.substr(completed.size() - 19) + ":3:4");
  // Strings evaluated by name and the embedded libraries are not files.
  CHECK(source_location_name(I, SrcLoc{I.file_id("test"), 1, 0}).empty());
  CHECK(source_location_name(I, SrcLoc{I.file_id("ergo/prelude.scm"), 1, 0}).empty());
  fs::remove_all(dir);
}

TEST_CASE("exceptions print with an opaque continuation-mark set", "[printer]") {
  Interp I;
  boot(I);
  Value e = eval_string(I, "(with-handlers ((exn? (lambda (e) e))) (vector-ref (vector) 0))", "test");
  std::string s = pr(I, e, PrintStyle::Print);
  CHECK(s.rfind("(exn:fail:contract \"vector-ref: ", 0) == 0);
  CHECK(s.size() > 25);
  CHECK(s.substr(s.size() - 25) == "#<continuation-mark-set>)");
}
