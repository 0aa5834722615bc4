// regexp_prims.cpp — the regexp procedures: regexp-match, regexp-replace, regexp-split...
#include "data/regexp.hpp"

#include <cstring>

#include "print/printer.hpp"
#include "runtime/format.hpp"
#include "runtime/keyword_args.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"
#include "data/regex_engine.hpp"

namespace ergo {

void register_regexp_primitives(Interp& I);

namespace {

const rx::Program& program_of(Value rx) { return regexp_program(rx); }
std::u32string_view view(Value s) { return std::u32string_view(string_data(s), string_length(s)); }

// ---------------------------------------------------------------------------
// Arguments
// ---------------------------------------------------------------------------

Value bytes_value(Interp& I, std::string_view b) {
  Value v = I.make_bytes(b.size());
  if (!b.empty()) std::memcpy(as_generic(v)->raw(), b.data(), b.size());
  return v;
}

std::string bytes_text(Value b) { return std::string(reinterpret_cast<const char*>(as_generic(b)->raw()), as_generic(b)->nraw); }

// The pattern argument: a regexp, or a string (or byte string) compiled as
// a regexp.
Value pattern_arg(Interp& I, const char* who, Value v) {
  if (is_regexp(v)) return v;
  if (is_string(v)) return compile_regexp(I, v, false, who);
  if (is_type(v, Type::Bytes)) return compile_regexp(I, I.make_string(bytes_text(v)), false, who);
  throw_wrong_type(I, who, "(or/c regexp? byte-regexp? string? bytes?)", v);
}

// The text matched against. Byte strings are decoded from UTF-8 and the
// results given back as byte strings with byte positions. An input port is
// read to its end.
struct Subject {
  std::u32string text;
  bool bytes = false;
  std::vector<size_t> byte_offset;  // bytes: offset of each character (and of the end)

  size_t position(size_t i) const { return bytes ? byte_offset[i] : i; }
  size_t index_of_position(size_t p) const {
    if (!bytes) return p;
    size_t i = 0;
    while (i + 1 < byte_offset.size() && byte_offset[i] < p) ++i;
    return i;
  }
  Value piece(Interp& I, size_t from, size_t to) const {
    std::u32string_view part = std::u32string_view(text).substr(from, to - from);
    if (bytes) return bytes_value(I, utf8_encode(part));
    return I.make_string(part);
  }
};

Subject subject_arg(Interp& I, const char* who, Value v, const char* expected) {
  Subject s;
  if (is_string(v)) {
    s.text = std::u32string(view(v));
    return s;
  }
  std::string raw;
  if (is_type(v, Type::Bytes)) {
    raw = bytes_text(v);
    s.bytes = true;
  } else if (is_input_port(v)) {
    Port* p = port_of(v);
    for (int32_t c; (c = p->read_char()) >= 0;) s.text.push_back(char32_t(c));
    return s;
  } else {
    throw_wrong_type(I, who, expected, v);
  }
  s.text = utf8_decode(raw);
  size_t off = 0;
  for (char32_t c : s.text) {
    s.byte_offset.push_back(off);
    off += c < 0x80 ? 1 : c < 0x800 ? 2 : c < 0x10000 ? 3 : 4;
  }
  s.byte_offset.push_back(off);
  return s;
}

// Optional start and end (#f: the end) at a[at], a[at+1], as positions in
// the input (bytes for byte strings); converted to character indices.
void bounds_arg(Interp& I, const char* who, Value* a, int n, int at, const Subject& s, size_t* start, size_t* end) {
  size_t len = s.bytes ? s.byte_offset.back() : s.text.size();
  size_t st = 0, en = len;
  if (n > at && !a[at].is_unsupplied()) {
    int64_t k;
    if (!num::to_int64(a[at], &k) || k < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[at]);
    if (size_t(k) > len)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": starting index is out of range\n  starting index: " +
                                          std::to_string(k));
    st = size_t(k);
  }
  if (n > at + 1 && !a[at + 1].is_unsupplied() && !a[at + 1].is_false()) {
    int64_t k;
    if (!num::to_int64(a[at + 1], &k) || k < 0)
      throw_wrong_type(I, who, "(or/c exact-nonnegative-integer? #f)", a[at + 1]);
    if (size_t(k) > len)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": ending index is out of range\n  ending index: " +
                                          std::to_string(k));
    if (size_t(k) < st)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": ending index is smaller than starting index\n  ending index: " +
                                          std::to_string(k) + "\n  starting index: " + std::to_string(st));
    en = size_t(k);
  }
  *start = s.index_of_position(st);
  *end = s.index_of_position(en);
}

const char* kInputContract = "(or/c bytes? string? input-port? path?)";

// ---------------------------------------------------------------------------
// Matching
// ---------------------------------------------------------------------------

// Every match in [start, end), in order, as Racket's iterating procedures
// (regexp-match*, regexp-split, regexp-replace*) find them: after an empty
// match at p comes a non-empty match starting at p if there is one, else
// the search goes on from p + 1.
template <typename F>
void each_match(Value rx, const Subject& s, size_t start, size_t end, F&& f) {
  const rx::Program& prog = program_of(rx);
  std::vector<ptrdiff_t> spans;
  size_t pos = start;
  bool after_empty = false;
  while (pos <= end) {
    if (after_empty) {
      after_empty = false;
      if (!rx::match_nonempty_at(prog, s.text.data(), start, pos, end, spans)) {
        ++pos;
        continue;
      }
    } else if (!rx::search(prog, s.text.data(), start, pos, end, spans)) {
      break;
    }
    f(spans);
    size_t ms = size_t(spans[0]), me = size_t(spans[1]);
    after_empty = me == ms;
    pos = me;
  }
}

Value group_strings(Interp& I, const Subject& s, const std::vector<ptrdiff_t>& spans) {
  RootedValues items(I.heap);
  for (size_t g = 0; g + 1 < spans.size(); g += 2) {
    if (spans[g] < 0 || spans[g + 1] < 0) items.push_back(kFalse);
    else items.push_back(s.piece(I, size_t(spans[g]), size_t(spans[g + 1])));
  }
  return I.list_from(items.vec().data(), items.size());
}

Value group_positions(Interp& I, const Subject& s, const std::vector<ptrdiff_t>& spans) {
  RootedValues items(I.heap);
  for (size_t g = 0; g + 1 < spans.size(); g += 2) {
    if (spans[g] < 0 || spans[g + 1] < 0) {
      items.push_back(kFalse);
    } else {
      items.push_back(I.heap.cons(Value::fixnum(int64_t(s.position(size_t(spans[g])))),
                                  Value::fixnum(int64_t(s.position(size_t(spans[g + 1]))))));
    }
  }
  return I.list_from(items.vec().data(), items.size());
}

enum class Result { Strings, Positions, Boolean };

// (regexp-match pattern input [start end output-port input-prefix]) and friends
Value match_once(Interp& I, const char* who, Result kind, Value* a, int n) {
  Value rx = pattern_arg(I, who, a[0]);
  Subject s = subject_arg(I, who, a[1], kInputContract);
  size_t start, end;
  bounds_arg(I, who, a, n, 2, s, &start, &end);
  std::vector<ptrdiff_t> spans;
  if (!rx::search(program_of(rx), s.text.data(), start, start, end, spans)) return kFalse;
  switch (kind) {
    case Result::Boolean: return kTrue;
    case Result::Positions: return group_positions(I, s, spans);
    case Result::Strings: return group_strings(I, s, spans);
  }
  return kFalse;
}

Value p_regexp_match(Interp& I, Value* a, int n) { return match_once(I, "regexp-match", Result::Strings, a, n); }
Value p_regexp_match_p(Interp& I, Value* a, int n) { return match_once(I, "regexp-match?", Result::Boolean, a, n); }
Value p_regexp_match_positions(Interp& I, Value* a, int n) {
  return match_once(I, "regexp-match-positions", Result::Positions, a, n);
}

Value p_regexp_match_exact_p(Interp& I, Value* a, int) {
  Value rx = pattern_arg(I, "regexp-match-exact?", a[0]);
  Subject s = subject_arg(I, "regexp-match-exact?", a[1], kInputContract);
  std::vector<ptrdiff_t> spans;
  if (!rx::search(program_of(rx), s.text.data(), 0, 0, s.text.size(), spans)) return kFalse;
  return Value::boolean(spans[0] == 0 && size_t(spans[1]) == s.text.size());
}

// (regexp-match* pattern input [start end input-prefix] #:match-select #:gap-select?)
Value match_all(Interp& I, const char* who, bool positions, Value* a, int n) {
  KeywordArgs K(I, who, a, n, {"match-select", "gap-select?"});
  int np = K.positional();
  if (np < 2 || np > 5) throw_arity(I, a[-1], a, np);
  Value rx = pattern_arg(I, who, a[0]);
  Subject s = subject_arg(I, who, a[1], kInputContract);
  size_t start, end;
  bounds_arg(I, who, a, np, 2, s, &start, &end);
  Value select = K.get("match-select");
  bool gaps = K.flag("gap-select?", false);
  RootedValues out(I.heap);
  size_t last = start;
  auto piece = [&](size_t from, size_t to) -> Value {
    if (positions)
      return I.heap.cons(Value::fixnum(int64_t(s.position(from))), Value::fixnum(int64_t(s.position(to))));
    return s.piece(I, from, to);
  };
  each_match(rx, s, start, end, [&](const std::vector<ptrdiff_t>& spans) {
    size_t ms = size_t(spans[0]), me = size_t(spans[1]);
    if (gaps) out.push_back(piece(last, ms));
    if (select.is_unsupplied()) {
      out.push_back(piece(ms, me));
    } else {
      Value groups = positions ? group_positions(I, s, spans) : group_strings(I, s, spans);
      out.push_back(I.call1(select, groups));
    }
    last = me;
  });
  if (gaps) out.push_back(piece(last, end));
  return I.list_from(out.vec().data(), out.size());
}

Value p_regexp_match_star(Interp& I, Value* a, int n) { return match_all(I, "regexp-match*", false, a, n); }
Value p_regexp_match_positions_star(Interp& I, Value* a, int n) {
  return match_all(I, "regexp-match-positions*", true, a, n);
}

// (regexp-split pattern input [start end input-prefix])
Value p_regexp_split(Interp& I, Value* a, int n) {
  const char* who = "regexp-split";
  Value rx = pattern_arg(I, who, a[0]);
  Subject s = subject_arg(I, who, a[1], "(or/c string? bytes? path? input-port?)");
  size_t start, end;
  bounds_arg(I, who, a, n, 2, s, &start, &end);
  RootedValues out(I.heap);
  size_t last = start;
  each_match(rx, s, start, end, [&](const std::vector<ptrdiff_t>& spans) {
    out.push_back(s.piece(I, last, size_t(spans[0])));
    last = size_t(spans[1]);
  });
  out.push_back(s.piece(I, last, end));
  return I.list_from(out.vec().data(), out.size());
}

// The replacement for one match: the insert string, where & and \0 stand
// for the match, \N for group N (nothing if it did not match), \& \\ for
// & and \, \$ for nothing, and a backslash before anything else (or at the
// end) for the match; or the result of calling the insert procedure on the
// match and its groups.
void append_replacement(Interp& I, const char* who, std::u32string& out, Value insert, const Subject& s,
                        const std::vector<ptrdiff_t>& spans) {
  auto group = [&](size_t g, std::u32string& to) {
    if (2 * g + 1 >= spans.size() || spans[2 * g] < 0 || spans[2 * g + 1] < 0) return;
    to.append(s.text, size_t(spans[2 * g]), size_t(spans[2 * g + 1] - spans[2 * g]));
  };
  if (!is_string(insert) && !is_type(insert, Type::Bytes)) {
    RootedValues args(I.heap);
    Value groups = group_strings(I, s, spans);
    for (Value l = groups; is_pair(l); l = cdr(l)) args.push_back(car(l));
    Value r = I.apply(insert, args.vec().data(), int(args.size()));
    if (is_string(r)) out.append(view(r));
    else if (is_type(r, Type::Bytes) && s.bytes) out += utf8_decode(bytes_text(r));
    else throw_wrong_type(I, who, s.bytes ? "bytes?" : "string?", r);
    return;
  }
  std::u32string ins = is_string(insert) ? std::u32string(view(insert)) : utf8_decode(bytes_text(insert));
  for (size_t i = 0; i < ins.size(); ++i) {
    char32_t c = ins[i];
    if (c == '&') {
      group(0, out);
    } else if (c == '\\') {
      if (i + 1 >= ins.size()) {
        group(0, out);
        continue;
      }
      char32_t d = ins[++i];
      if (d >= '0' && d <= '9') {
        size_t g = 0;
        while (i < ins.size() && ins[i] >= '0' && ins[i] <= '9') {
          if (g < 100000) g = g * 10 + size_t(ins[i] - '0');
          ++i;
        }
        --i;
        group(g, out);
      } else if (d == '$') {
        // separates a group number from following digits
      } else if (d == '&' || d == '\\') {
        out.push_back(d);
      } else {
        // a backslash before anything else stands for the match
        group(0, out);
        --i;
      }
    } else {
      out.push_back(c);
    }
  }
}

Value replace(Interp& I, const char* who, bool all, Value* a, int n) {
  Value rx = pattern_arg(I, who, a[0]);
  Subject s = subject_arg(I, who, a[1], "(or/c string? bytes?)");
  Value insert = a[2];
  bool insert_ok = is_string(insert) || is_type(insert, Type::Bytes) || is_closure(insert) || is_primitive(insert) ||
                   is_type(insert, Type::CaseLambda) || is_type(insert, Type::Continuation);
  if (!insert_ok) throw_wrong_type(I, who, "(or/c string? bytes? procedure?)", insert);
  if (!s.bytes && is_type(insert, Type::Bytes))
    throw_exn(I, ExnKind::Contract, std::string(who) + ": cannot replace a string with a byte string\n  byte string: " +
                                        print_to_string(I, insert, PrintStyle::Print));
  size_t start = 0, end = s.text.size();
  if (all) bounds_arg(I, who, a, n, 3, s, &start, &end);
  std::u32string out(s.text, 0, start);
  size_t last = start;
  if (all) {
    each_match(rx, s, start, end, [&](const std::vector<ptrdiff_t>& spans) {
      out.append(s.text, last, size_t(spans[0]) - last);
      append_replacement(I, who, out, insert, s, spans);
      last = size_t(spans[1]);
    });
  } else {
    std::vector<ptrdiff_t> spans;
    if (rx::search(program_of(rx), s.text.data(), 0, 0, end, spans)) {
      out.append(s.text, 0, size_t(spans[0]));
      append_replacement(I, who, out, insert, s, spans);
      last = size_t(spans[1]);
    } else {
      last = 0;
      out.clear();
    }
  }
  out.append(s.text, last, std::u32string::npos);
  if (s.bytes) return bytes_value(I, utf8_encode(out));
  return I.make_string(std::u32string_view(out));
}

Value p_regexp_replace(Interp& I, Value* a, int n) { return replace(I, "regexp-replace", false, a, n); }
Value p_regexp_replace_star(Interp& I, Value* a, int n) { return replace(I, "regexp-replace*", true, a, n); }

// ---------------------------------------------------------------------------
// Construction, predicates, quoting
// ---------------------------------------------------------------------------

Value p_regexp(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "regexp", "string?", a[0]);
  return compile_regexp(I, a[0], false, "regexp");
}
Value p_pregexp(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "pregexp", "string?", a[0]);
  return compile_regexp(I, a[0], true, "pregexp");
}
Value p_regexp_p(Interp&, Value* a, int) { return Value::boolean(is_regexp(a[0])); }
Value p_pregexp_p(Interp&, Value* a, int) { return Value::boolean(is_pregexp(a[0])); }
Value p_byte_regexp_p(Interp&, Value*, int) { return kFalse; }

Value p_regexp_quote(Interp& I, Value* a, int) {
  bool bytes = is_type(a[0], Type::Bytes);
  if (!is_string(a[0]) && !bytes) throw_wrong_type(I, "regexp-quote", "(or/c string? bytes?)", a[0]);
  std::u32string in = bytes ? utf8_decode(bytes_text(a[0])) : std::u32string(view(a[0]));
  std::u32string out;
  for (char32_t c : in) {
    if (std::u32string_view(U"\\.[]{}()*+?^$|").find(c) != std::u32string_view::npos) out.push_back('\\');
    out.push_back(c);
  }
  if (bytes) return bytes_value(I, utf8_encode(out));
  return I.make_string(std::u32string_view(out));
}

Value p_regexp_replace_quote(Interp& I, Value* a, int) {
  bool bytes = is_type(a[0], Type::Bytes);
  if (!is_string(a[0]) && !bytes) throw_wrong_type(I, "regexp-replace-quote", "(or/c string? bytes?)", a[0]);
  std::u32string in = bytes ? utf8_decode(bytes_text(a[0])) : std::u32string(view(a[0]));
  std::u32string out;
  for (char32_t c : in) {
    if (c == '\\' || c == '&') out.push_back('\\');
    out.push_back(c);
  }
  if (bytes) return bytes_value(I, utf8_encode(out));
  return I.make_string(std::u32string_view(out));
}

const PrimDef kRegexpPrims[] = {
    {"regexp", p_regexp, 1, 2},
    {"pregexp", p_pregexp, 1, 2},
    {"regexp?", p_regexp_p, 1, 1},
    {"pregexp?", p_pregexp_p, 1, 1},
    {"byte-regexp?", p_byte_regexp_p, 1, 1},
    {"byte-pregexp?", p_byte_regexp_p, 1, 1},
    {"regexp-match", p_regexp_match, 2, 6},
    {"regexp-match?", p_regexp_match_p, 2, 6},
    {"regexp-match-positions", p_regexp_match_positions, 2, 6},
    {"regexp-match-exact?", p_regexp_match_exact_p, 2, 2},
    {"regexp-match*", p_regexp_match_star, 2, 9, kPrimKeywords},
    {"regexp-match-positions*", p_regexp_match_positions_star, 2, 9, kPrimKeywords},
    {"regexp-split", p_regexp_split, 2, 5},
    {"regexp-replace", p_regexp_replace, 3, 4},
    {"regexp-replace*", p_regexp_replace_star, 3, 6},
    {"regexp-quote", p_regexp_quote, 1, 2},
    {"regexp-replace-quote", p_regexp_replace_quote, 1, 1},
};

}  // namespace

void register_regexp_primitives(Interp& I) { I.define_primitives(kRegexpPrims); }

}  // namespace ergo
