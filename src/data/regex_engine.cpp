// regex_engine.cpp — parsing Racket regexp syntax into a tree, compiling it to a program, and backtracking matching.
#include "data/regex_engine.hpp"

#include <algorithm>

#include "data/unicode.hpp"

namespace ergo::rx {

namespace {

// ---------------------------------------------------------------------------
// Character classes
// ---------------------------------------------------------------------------

struct ClassItem {
  enum Kind : uint8_t { Range, Categories } kind;
  bool negated;       // the item matches what its range/categories do not
  char32_t lo, hi;    // Range
  uint32_t categories;  // Categories: a bit per unicode::Category
};

struct CharClass {
  std::vector<ClassItem> items;
  bool negated = false;
  bool fold = false;

  bool contains_exact(char32_t c) const {
    for (const ClassItem& it : items) {
      bool in = it.kind == ClassItem::Range ? (c >= it.lo && c <= it.hi)
                                            : ((it.categories >> unicode::category(c)) & 1) != 0;
      if (in != it.negated) return true;
    }
    return false;
  }
  bool matches(char32_t c) const {
    bool in = contains_exact(c);
    if (!in && fold) {
      in = contains_exact(unicode::foldcase(c)) || contains_exact(unicode::upcase(c)) ||
           contains_exact(unicode::downcase(c));
    }
    return in != negated;
  }
};

bool is_word_char(char32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

void add_range(CharClass& k, char32_t lo, char32_t hi, bool negated = false) {
  k.items.push_back(ClassItem{ClassItem::Range, negated, lo, hi, 0});
}

// \d \w \s and their negations (ASCII, as Racket defines them).
bool add_backslash_class(CharClass& k, char32_t c) {
  bool neg = c == 'D' || c == 'W' || c == 'S';
  switch (c) {
    case 'd': case 'D': add_range(k, '0', '9', neg); return true;
    case 's': case 'S':
      if (!neg) {
        add_range(k, ' ', ' ');
        add_range(k, '\t', '\r');  // \t \n \v \f \r
      } else {
        // not a space: everything outside the two ranges
        add_range(k, 0, 8);
        add_range(k, 14, 31);
        add_range(k, 33, 0x10ffff);
      }
      return true;
    case 'w': case 'W':
      if (!neg) {
        add_range(k, 'a', 'z');
        add_range(k, 'A', 'Z');
        add_range(k, '0', '9');
        add_range(k, '_', '_');
      } else {
        add_range(k, 0, '0' - 1);
        add_range(k, '9' + 1, 'A' - 1);
        add_range(k, 'Z' + 1, '_' - 1);
        add_range(k, '_' + 1, 'a' - 1);
        add_range(k, 'z' + 1, 0x10ffff);
      }
      return true;
    default:
      return false;
  }
}

// POSIX classes of pregexp ranges: [:alpha:] and friends (ASCII).
bool add_posix_class(CharClass& k, std::u32string_view name) {
  auto is = [&](const char* n) { return name == std::u32string(n, n + std::char_traits<char>::length(n)); };
  if (is("alpha")) { add_range(k, 'a', 'z'); add_range(k, 'A', 'Z'); }
  else if (is("upper")) add_range(k, 'A', 'Z');
  else if (is("lower")) add_range(k, 'a', 'z');
  else if (is("digit")) add_range(k, '0', '9');
  else if (is("xdigit")) { add_range(k, '0', '9'); add_range(k, 'a', 'f'); add_range(k, 'A', 'F'); }
  else if (is("alnum")) { add_range(k, 'a', 'z'); add_range(k, 'A', 'Z'); add_range(k, '0', '9'); }
  else if (is("word")) { add_range(k, 'a', 'z'); add_range(k, 'A', 'Z'); add_range(k, '0', '9'); add_range(k, '_', '_'); }
  else if (is("blank")) { add_range(k, ' ', ' '); add_range(k, '\t', '\t'); }
  else if (is("space")) { add_range(k, ' ', ' '); add_range(k, '\t', '\r'); }
  else if (is("graph")) add_range(k, '!', '~');
  else if (is("print")) add_range(k, ' ', '~');
  else if (is("cntrl")) { add_range(k, 0, 31); add_range(k, 127, 127); }
  else if (is("ascii")) add_range(k, 0, 127);
  else return false;
  return true;
}

// The categories named in \p{...}: a general category (Ll), a major class
// (L), L& (cased letters) or "." (any).
bool category_mask(std::u32string_view name, uint32_t* mask) {
  std::string n(name.begin(), name.end());
  if (n == ".") { *mask = (1u << 30) - 1; return true; }
  if (n == "L&") { *mask = (1u << unicode::kLu) | (1u << unicode::kLl) | (1u << unicode::kLt); return true; }
  uint32_t m = 0;
  for (int k = 0; k < 30; ++k) {
    const char* cat = unicode::kCategoryNames[k];  // lower case: "lu"
    char major = char(cat[0] - 'a' + 'A');
    if (n.size() == 1 && n[0] == major) m |= 1u << k;
    if (n.size() == 2 && n[0] == major && n[1] == cat[1]) m |= 1u << k;
  }
  *mask = m;
  return m != 0;
}

// ---------------------------------------------------------------------------
// The tree
// ---------------------------------------------------------------------------

struct Node {
  enum Kind : uint8_t {
    Empty, Char, Any, Class, Bol, Eol, WordBoundary, NotWordBoundary, Group, Concat, Alt, Repeat, Backref,
    Look, Atomic, Cond
  } kind;
  char32_t ch = 0;
  bool fold = false;   // Char, Class, Backref: case-insensitive
  bool multi = false;  // Any, Bol, Eol: multi mode
  int index = -1;      // Class: class index; Group: capture number (-1: none); Backref, Cond: group
  int min = 0, max = 0;  // Repeat (max -1: unbounded)
  bool greedy = true;
  bool question = false;  // Repeat written with ? (not {0,1})
  bool negative = false, behind = false;  // Look
  std::vector<Node*> kids;  // Cond: [test look or null, yes, no]
};

// ---------------------------------------------------------------------------
// Parser
// ---------------------------------------------------------------------------

class Parser {
 public:
  Parser(std::u32string_view pattern, bool px, std::vector<std::unique_ptr<Node>>& nodes,
         std::vector<CharClass>& classes)
      : p_(pattern), px_(px), nodes_(nodes), classes_(classes) {}

  Node* parse() {
    Node* n = parse_alternation(false, false);
    if (pos_ < p_.size()) {
      if (p_[pos_] == ')') fail("unmatched `)` in pattern");
      fail("unmatched `)` in pattern");
    }
    if (max_backref_ > groups_) fail("backreference number is larger than the highest-numbered cluster");
    // Operands of * + {} must not match the empty string. A backreference
    // or a conditional on a group can be empty when that group can, so the
    // check waits until every group is known.
    // (Racket also rejects an operand holding a conditional on a group that
    // can be empty, whatever surrounds the conditional.)
    for (const Node* r : repeats_)
      if (nullable(r->kids[0]) || has_empty_condition(r->kids[0]))
        fail("`*`, `+`, or `{...}` operand could be empty");
    return n;
  }
  int groups() const { return groups_; }

 private:
  [[noreturn]] void fail(const std::string& m) { throw CompileError{m}; }
  bool at_end() const { return pos_ >= p_.size(); }
  char32_t peek(size_t k = 0) const { return pos_ + k < p_.size() ? p_[pos_ + k] : 0; }
  bool more(size_t k = 0) const { return pos_ + k < p_.size(); }

  Node* make(Node::Kind k) {
    nodes_.push_back(std::make_unique<Node>());
    Node* n = nodes_.back().get();
    n->kind = k;
    return n;
  }

  Node* parse_alternation(bool fold, bool multi) {
    Node* first = parse_sequence(fold, multi);
    if (at_end() || peek() != '|') return first;
    Node* alt = make(Node::Alt);
    alt->kids.push_back(first);
    while (!at_end() && peek() == '|') {
      ++pos_;
      alt->kids.push_back(parse_sequence(fold, multi));
    }
    return alt;
  }

  Node* parse_sequence(bool fold, bool multi) {
    Node* seq = make(Node::Concat);
    while (!at_end() && peek() != '|' && peek() != ')') {
      Node* atom = parse_atom(fold, multi);
      seq->kids.push_back(parse_quantifiers(atom));
    }
    if (seq->kids.size() == 1) return seq->kids[0];
    if (seq->kids.empty()) seq->kind = Node::Empty;
    return seq;
  }

  // Can n match the empty string? A group being examined counts as not
  // empty (so a backreference inside its own group does not loop).
  bool nullable(const Node* n) {
    switch (n->kind) {
      case Node::Char: case Node::Any: case Node::Class: return false;
      case Node::Concat:
        for (Node* k : n->kids)
          if (!nullable(k)) return false;
        return true;
      case Node::Alt:
        for (Node* k : n->kids)
          if (nullable(k)) return true;
        return false;
      case Node::Repeat: return n->min == 0 || nullable(n->kids[0]);
      case Node::Group: case Node::Atomic: return nullable(n->kids[0]);
      case Node::Cond:
        return nullable(n->kids[1]) || nullable(n->kids[2]) || (!n->kids[0] && group_nullable(n->index));
      case Node::Backref: return group_nullable(n->index);
      default: return true;  // empty, anchors, lookaround
    }
  }
  bool has_empty_condition(const Node* n) {
    if (n->kind == Node::Cond && !n->kids[0] && group_nullable(n->index)) return true;
    for (const Node* k : n->kids)
      if (k && has_empty_condition(k)) return true;
    return false;
  }
  bool group_nullable(int g) {
    if (g <= 0 || size_t(g) >= group_nodes_.size() || !group_nodes_[size_t(g)]) return false;
    if (examining_[size_t(g)]) return false;
    examining_[size_t(g)] = true;
    bool r = nullable(group_nodes_[size_t(g)]->kids[0]);
    examining_[size_t(g)] = false;
    return r;
  }

  Node* parse_quantifiers(Node* atom) {
    if (at_end()) return atom;
    char32_t c = peek();
    int min, max;
    if (c == '*') { min = 0; max = -1; }
    else if (c == '+') { min = 1; max = -1; }
    else if (c == '?') { min = 0; max = 1; }
    else if (c == '{' && px_) {
      ++pos_;
      parse_braces(&min, &max);
      --pos_;  // the common code below steps over the closing brace
    } else {
      return atom;
    }
    ++pos_;
    bool greedy = true;
    if (!at_end() && peek() == '?') {
      greedy = false;
      ++pos_;
    }
    if (!at_end()) {
      char32_t d = peek();
      if (d == '*' || d == '+' || d == '?') fail(std::string("nested `") + char(d) + "` in patten");
      if (d == '{' && px_) fail("nested `{` in pattern");
    }
    Node* r = make(Node::Repeat);
    if (max != 1 || min != 0) repeats_.push_back(r);
    r->min = min;
    r->max = max;
    r->greedy = greedy;
    r->question = c == '?';
    r->kids.push_back(atom);
    return r;
  }

  // After "{": n}, n,}, ,m}, n,m} — leaves pos_ just past the "}".
  void parse_braces(int* min, int* max) {
    auto number = [&](int* out) {
      bool any = false;
      long v = 0;
      while (!at_end() && peek() >= '0' && peek() <= '9') {
        v = v * 10 + long(peek() - '0');
        if (v > 100000000) v = 100000000;
        ++pos_;
        any = true;
      }
      *out = int(v);
      return any;
    };
    const char* bad = "expected digit, `,`, or `}' for repetition specification started with `{`";
    int lo = 0, hi = -1;
    bool has_lo = number(&lo);
    if (at_end()) fail(bad);
    if (peek() == '}') {
      if (!has_lo) fail(bad);
      hi = lo;
    } else if (peek() == ',') {
      ++pos_;
      int m;
      if (number(&m)) hi = m;
      if (at_end() || peek() != '}') fail(bad);
    } else {
      fail(bad);
    }
    ++pos_;
    *min = lo;
    *max = hi;
  }

  Node* literal(char32_t c, bool fold) {
    Node* n = make(Node::Char);
    n->fold = fold && (unicode::foldcase(c) != c || unicode::upcase(c) != c || unicode::downcase(c) != c);
    n->ch = n->fold ? unicode::foldcase(c) : c;
    return n;
  }

  Node* class_node(CharClass&& k) {
    Node* n = make(Node::Class);
    n->index = int(classes_.size());
    classes_.push_back(std::move(k));
    return n;
  }

  Node* parse_atom(bool fold, bool multi) {
    char32_t c = peek();
    switch (c) {
      case '*': case '+': case '?':
        fail(std::string("`") + char(c) + "` follows nothing in pattern");
      case '{':
        if (px_) fail("`{` follows nothing in pattern");
        break;
      case '}':
        if (px_) fail("unmatched `}` in pattern");
        break;
      case '(':
        ++pos_;
        return parse_group(fold, multi);
      case '[':
        ++pos_;
        return parse_range(fold);
      case '.': {
        ++pos_;
        Node* n = make(Node::Any);
        n->multi = multi;
        return n;
      }
      case '^': {
        ++pos_;
        Node* n = make(Node::Bol);
        n->multi = multi;
        return n;
      }
      case '$': {
        ++pos_;
        Node* n = make(Node::Eol);
        n->multi = multi;
        return n;
      }
      case '\\':
        ++pos_;
        return parse_escape(fold);
      default:
        break;
    }
    ++pos_;
    return literal(c, fold);
  }

  Node* parse_escape(bool fold) {
    if (at_end()) return literal('\\', fold);  // a trailing backslash stands for itself
    char32_t c = peek();
    ++pos_;
    if (!px_) return literal(c, fold);
    if (c >= '0' && c <= '9') {
      int n = int(c - '0');
      while (!at_end() && peek() >= '0' && peek() <= '9' && n < 100000) n = n * 10 + int(peek() - '0'), ++pos_;
      Node* b = make(Node::Backref);
      b->index = n;
      b->fold = fold;
      max_backref_ = std::max(max_backref_, n);
      return b;
    }
    CharClass k;
    k.fold = fold;
    if (add_backslash_class(k, c)) return class_node(std::move(k));
    if (c == 'b') return make(Node::WordBoundary);
    if (c == 'B') return make(Node::NotWordBoundary);
    if (c == 'p' || c == 'P') {
      if (at_end() || peek() != '{') fail(std::string("expected `{` after `\\") + char(c) + "`");
      ++pos_;
      size_t start = pos_;
      while (!at_end() && peek() != '}') ++pos_;
      if (at_end()) fail(std::string("missing `}` to close `\\") + char(c) + "{`");
      std::u32string_view name = p_.substr(start, pos_ - start);
      ++pos_;
      bool negated = c == 'P';
      if (!name.empty() && name[0] == '^') {
        negated = !negated;
        name.remove_prefix(1);
      }
      uint32_t mask;
      if (!category_mask(name, &mask))
        fail("unrecognized property name in `\\p{}`: `" + std::string(name.begin(), name.end()) + "`");
      k.items.push_back(ClassItem{ClassItem::Categories, false, 0, 0, mask});
      k.negated = negated;
      k.fold = false;
      return class_node(std::move(k));
    }
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) fail("illegal alphabetic escape");
    return literal(c, fold);
  }

  Node* parse_group(bool fold, bool multi) {
    if (at_end() || peek() != '?') {
      int number = ++groups_;
      Node* g = make(Node::Group);
      g->index = number;
      group_nodes_.resize(size_t(number) + 1, nullptr);
      examining_.resize(size_t(number) + 1, false);
      group_nodes_[size_t(number)] = g;
      g->kids.push_back(parse_alternation(fold, multi));
      close_paren();
      return g;
    }
    ++pos_;  // '?'
    char32_t c = peek();
    if (c == ':') {
      ++pos_;
      Node* inner = parse_alternation(fold, multi);
      close_paren();
      return wrap(inner);
    }
    if (c == '=' || c == '!') {
      ++pos_;
      return parse_look(false, c == '!', fold, multi);
    }
    if (c == '<' && (peek(1) == '=' || peek(1) == '!')) {
      bool neg = peek(1) == '!';
      pos_ += 2;
      return parse_look(true, neg, fold, multi);
    }
    if (c == '>') {
      ++pos_;
      Node* a = make(Node::Atomic);
      a->kids.push_back(parse_alternation(fold, multi));
      close_paren();
      return a;
    }
    if (c == '(') {
      ++pos_;
      return parse_conditional(fold, multi);
    }
    // modes: i -i s -s m -m, then ':'
    bool any_mode = false;
    for (;;) {
      if (at_end()) break;
      char32_t m = peek();
      bool off = false;
      size_t k = 0;
      if (m == '-') {
        off = true;
        k = 1;
      }
      char32_t f = peek(k);
      if (f == 'i') fold = !off;
      else if (f == 's') multi = off;   // s: not multi mode; -s: multi mode
      else if (f == 'm') multi = !off;  // m: multi mode
      else break;
      pos_ += k + 1;
      any_mode = true;
    }
    if (!any_mode) fail("expected `:`, `=`, `!`, `<=`, `<!`, `i`, `-i`, `m`, `-m`, `s`, or `-s` after `(?`");
    if (at_end() || peek() != ':')
      fail("expected `:` or another mode after `(?` and a mode sequence;\n a mode is `i`, `-i`, `m`, `-m`, `s`, or `-s`");
    ++pos_;
    Node* inner = parse_alternation(fold, multi);
    close_paren();
    return wrap(inner);
  }

  // A non-capturing group: the node itself (a Concat/Alt is already a unit).
  Node* wrap(Node* inner) {
    Node* g = make(Node::Group);
    g->index = -1;
    g->kids.push_back(inner);
    return g;
  }

  void close_paren() {
    if (at_end() || peek() != ')') fail("missing closing parenthesis in pattern");
    ++pos_;
  }

  Node* parse_look(bool behind, bool negative, bool fold, bool multi) {
    Node* l = make(Node::Look);
    l->behind = behind;
    l->negative = negative;
    l->kids.push_back(parse_alternation(fold, multi));
    close_paren();
    if (behind) {
      int lo, hi;
      if (!length_bounds(l->kids[0], &lo, &hi)) fail("lookbehind pattern does not match a bounded length");
      l->min = lo;
      l->max = hi;
    }
    return l;
  }

  // After "(?(": the test, then "yes|no)".
  Node* parse_conditional(bool fold, bool multi) {
    Node* cnd = make(Node::Cond);
    if (!at_end() && peek() >= '0' && peek() <= '9') {
      int n = 0;
      while (!at_end() && peek() >= '0' && peek() <= '9') n = n * 10 + int(peek() - '0'), ++pos_;
      if (at_end() || peek() != ')') fail("expected `)` after `(?(` followed by digits");
      ++pos_;
      cnd->index = n;
      max_backref_ = std::max(max_backref_, n);
      cnd->kids.push_back(nullptr);
    } else if (peek() == '?' && (peek(1) == '=' || peek(1) == '!' || (peek(1) == '<' && (peek(2) == '=' || peek(2) == '!')))) {
      ++pos_;
      bool behind = peek() == '<';
      if (behind) ++pos_;
      bool neg = peek() == '!';
      ++pos_;
      cnd->kids.push_back(parse_look(behind, neg, fold, multi));
    } else {
      fail("expected `(?=`, `(?!`, `(?<`, or digit after `(?(`");
    }
    cnd->kids.push_back(parse_sequence(fold, multi));
    if (!at_end() && peek() == '|') {
      ++pos_;
      cnd->kids.push_back(parse_sequence(fold, multi));
    } else {
      cnd->kids.push_back(make(Node::Empty));
    }
    if (at_end() || peek() != ')') fail("expected `)` to close `(?(...)...` after second branch");
    ++pos_;
    return cnd;
  }


 public:
  // The least and greatest length of what n matches; false if unbounded.
  static bool length_bounds_of(const Node* n, int* lo, int* hi) { return length_bounds(n, lo, hi); }

 private:
  static bool length_bounds(const Node* n, int* lo, int* hi) {
    switch (n->kind) {
      case Node::Char: case Node::Any: case Node::Class: *lo = *hi = 1; return true;
      case Node::Empty: case Node::Bol: case Node::Eol: case Node::WordBoundary: case Node::NotWordBoundary:
      case Node::Look:
        *lo = *hi = 0;
        return true;
      case Node::Group: case Node::Atomic: return length_bounds(n->kids[0], lo, hi);
      case Node::Concat: {
        long a = 0, b = 0;
        for (Node* k : n->kids) {
          int x, y;
          if (!length_bounds(k, &x, &y)) return false;
          a += x;
          b += y;
          if (b > 1000000) return false;
        }
        *lo = int(a);
        *hi = int(b);
        return true;
      }
      case Node::Alt: {
        int a = 1 << 30, b = 0;
        for (Node* k : n->kids) {
          int x, y;
          if (!length_bounds(k, &x, &y)) return false;
          a = std::min(a, x);
          b = std::max(b, y);
        }
        *lo = a;
        *hi = b;
        return true;
      }
      case Node::Repeat: {
        int x, y;
        if (n->max < 0 || !length_bounds(n->kids[0], &x, &y)) return false;
        if (long(y) * n->max > 1000000) return false;
        *lo = x * n->min;
        *hi = y * n->max;
        return true;
      }
      case Node::Cond: {
        int x1, y1, x2, y2;
        if (!length_bounds(n->kids[1], &x1, &y1) || !length_bounds(n->kids[2], &x2, &y2)) return false;
        *lo = std::min(x1, x2);
        *hi = std::max(y1, y2);
        return true;
      }
      case Node::Backref: return false;
    }
    return false;
  }

  // After "[".
  Node* parse_range(bool fold) {
    CharClass k;
    k.fold = fold;
    if (!at_end() && peek() == '^') {
      k.negated = true;
      ++pos_;
    }
    bool first = true;
    // The previous item was a single character (it may start a range).
    bool have_prev = false;
    char32_t prev = 0;
    bool prev_was_class = false;
    for (;;) {
      if (at_end()) fail("missing closing square bracket in pattern");
      char32_t c = peek();
      if (c == ']' && !first) {
        ++pos_;
        break;
      }
      first = false;
      if (c == '-' && have_prev && more(1) && peek(1) != ']') {
        // a range prev-hi
        ++pos_;
        char32_t hi = peek();
        if (px_ && hi == '\\') {
          char32_t e = peek(1);
          if ((e >= 'a' && e <= 'z') || (e >= 'A' && e <= 'Z')) fail("misplaced hyphen within square brackets in pattern");
          hi = e;
          pos_ += 2;
        } else if (px_ && hi == '[' && peek(1) == ':') {
          fail("invalid range within square brackets in pattern");
        } else {
          ++pos_;
        }
        if (hi < prev) fail("invalid range within square brackets in pattern");
        k.items.back() = ClassItem{ClassItem::Range, false, prev, hi, 0};
        have_prev = false;
        continue;
      }
      if (c == '-' && prev_was_class && more(1) && peek(1) != ']') fail("misplaced hyphen within square brackets in pattern");
      prev_was_class = false;
      if (px_ && c == '\\' && more(1)) {
        char32_t e = peek(1);
        pos_ += 2;
        if (add_backslash_class(k, e)) {
          have_prev = false;
          prev_was_class = true;
          continue;
        }
        if ((e >= 'a' && e <= 'z') || (e >= 'A' && e <= 'Z')) fail("illegal alphabetic escape");
        add_range(k, e, e);
        have_prev = true;
        prev = e;
        continue;
      }
      if (px_ && c == '[' && peek(1) == ':') {
        size_t close = pos_ + 2;
        while (close + 1 < p_.size() && !(p_[close] == ':' && p_[close + 1] == ']')) ++close;
        if (close + 1 >= p_.size()) fail("missing closing square bracket in pattern");
        std::u32string_view name = p_.substr(pos_ + 2, close - pos_ - 2);
        if (!add_posix_class(k, name)) fail("unmatched `]` in pattern");
        pos_ = close + 2;
        have_prev = false;
        prev_was_class = true;
        continue;
      }
      ++pos_;
      add_range(k, c, c);
      have_prev = true;
      prev = c;
    }
    return class_node(std::move(k));
  }

  std::u32string_view p_;
  bool px_;
  size_t pos_ = 0;
  int groups_ = 0;
  int max_backref_ = 0;
  std::vector<const Node*> repeats_;     // repeats whose operand must not be empty
  std::vector<const Node*> group_nodes_;  // by group number
  std::vector<bool> examining_;
  std::vector<std::unique_ptr<Node>>& nodes_;
  std::vector<CharClass>& classes_;
};

// ---------------------------------------------------------------------------
// Program
// ---------------------------------------------------------------------------

enum class Op : uint8_t {
  Char,         // a: code point
  CharFold,     // a: case-folded code point
  Any,          // any character
  AnyNotNewline,
  Class,        // a: class index
  Bol,
  BolMulti,
  Eol,
  EolMulti,
  WordBoundary,
  NotWordBoundary,
  Split,        // try a first, then b
  Jmp,          // a: target
  Save,         // a: span slot
  Backref,      // a: group
  BackrefFold,
  Look,         // a: sub-program index
  Atomic,       // a: sub-program index
  CondGroup,    // a: group; b: else target (then: next instruction)
  CondLook,     // a: sub-program index (a lookaround); b: else target
  CounterInit,  // a: counter register
  CounterLoop,  // a: counter; b: exit target; the body follows; min/max/greedy in the Counter table
  CounterInc,   // a: counter
  AssertTarget, // the position must be the run's target (lookbehind bodies)
  ClearGroup,   // a: group; unset it (restored on backtracking)
  ProgressMark, // a: register; remember the position
  ProgressCheck,// a: register; fail unless the position moved since the mark
  SetLastSpan,  // a: group, b: register (marked at the loop start, its Counter.min the width):
                // the group is the last iteration, if the loop moved
  Match,
};

struct Inst {
  Op op;
  uint32_t a = 0;
  uint32_t b = 0;
};

struct SubProgram {
  uint32_t pc = 0;
  bool negative = false;
  bool behind = false;
  int min = 0, max = 0;  // lookbehind lengths
};

struct Counter {
  int min, max;  // max -1: unbounded
  bool greedy;
};

constexpr size_t kMaxProgram = size_t(1) << 22;
constexpr size_t kDuplicateLimit = 256;  // instructions; larger counted repeats use a counter

}  // namespace

class Program {
 public:
  std::vector<Inst> code;
  std::vector<SubProgram> subs;
  std::vector<CharClass> classes;
  std::vector<Counter> counters;
  uint32_t main_match = 0;    // the Match instruction of the whole pattern
  int groups = 0;
  bool anchored = false;      // begins with a non-multi ^
  bool has_first = false;     // every match begins with first_char
  char32_t first_char = 0;
};

void ProgramDeleter::operator()(Program* p) const { delete p; }

size_t group_count(const Program& p) { return size_t(p.groups); }

namespace {

class CodeGen {
 public:
  explicit CodeGen(Program& p) : P(p) {}

  void program(Node* root) {
    emit(Op::Save, 0);
    gen(root);
    emit(Op::Save, 1);
    P.main_match = emit(Op::Match);
    // Bodies of lookaround and atomic groups, each ending in Match.
    for (size_t i = 0; i < pending_.size(); ++i) {
      Node* n = pending_[i].node;
      P.subs[pending_[i].sub].pc = uint32_t(P.code.size());
      gen(n->kind == Node::Look || n->kind == Node::Atomic ? n->kids[0] : n);
      if (P.subs[pending_[i].sub].behind) emit(Op::AssertTarget);
      emit(Op::Match);
    }
  }

 private:
  struct Pending {
    Node* node;
    size_t sub;
  };

  uint32_t here() const { return uint32_t(P.code.size()); }
  uint32_t emit(Op op, uint32_t a = 0, uint32_t b = 0) {
    if (P.code.size() >= kMaxProgram) throw CompileError{"pattern too large"};
    P.code.push_back(Inst{op, a, b});
    return uint32_t(P.code.size() - 1);
  }

  uint32_t sub_for(Node* n) {
    SubProgram s;
    s.negative = n->negative;
    s.behind = n->kind == Node::Look && n->behind;
    s.min = n->min;
    s.max = n->max;
    P.subs.push_back(s);
    pending_.push_back(Pending{n, P.subs.size() - 1});
    return uint32_t(P.subs.size() - 1);
  }

  // Instructions gen(n) would produce (to choose between copying a counted
  // repeat's body and using a counter).
  static size_t size_of(const Node* n) {
    switch (n->kind) {
      case Node::Group: return size_of(n->kids[0]) + 2;
      case Node::Concat: {
        size_t s = 0;
        for (Node* k : n->kids) s += size_of(k);
        return s;
      }
      case Node::Alt: {
        size_t s = 0;
        for (Node* k : n->kids) s += size_of(k) + 2;
        return s;
      }
      case Node::Repeat: return size_of(n->kids[0]) * size_t(std::max(1, std::min(n->max < 0 ? n->min + 1 : n->max, 64))) + 4;
      case Node::Cond: return size_of(n->kids[1]) + size_of(n->kids[2]) + 2;
      default: return 1;
    }
  }

  void gen(Node* n) {
    switch (n->kind) {
      case Node::Empty: return;
      case Node::Char: emit(n->fold ? Op::CharFold : Op::Char, n->ch); return;
      case Node::Any: emit(n->multi ? Op::AnyNotNewline : Op::Any); return;
      case Node::Class: emit(Op::Class, uint32_t(n->index)); return;
      case Node::Bol: emit(n->multi ? Op::BolMulti : Op::Bol); return;
      case Node::Eol: emit(n->multi ? Op::EolMulti : Op::Eol); return;
      case Node::WordBoundary: emit(Op::WordBoundary); return;
      case Node::NotWordBoundary: emit(Op::NotWordBoundary); return;
      case Node::Backref: emit(n->fold ? Op::BackrefFold : Op::Backref, uint32_t(n->index)); return;
      case Node::Group:
        if (n->index < 0) {
          gen(n->kids[0]);
        } else {
          emit(Op::Save, uint32_t(2 * n->index));
          gen(n->kids[0]);
          emit(Op::Save, uint32_t(2 * n->index + 1));
        }
        return;
      case Node::Concat:
        for (Node* k : n->kids) gen(k);
        return;
      case Node::Alt: {
        std::vector<uint32_t> jumps;
        for (size_t i = 0; i < n->kids.size(); ++i) {
          if (i + 1 < n->kids.size()) {
            uint32_t split = emit(Op::Split);
            P.code[split].a = here();
            gen(n->kids[i]);
            jumps.push_back(emit(Op::Jmp));
            P.code[split].b = here();
          } else {
            gen(n->kids[i]);
          }
        }
        for (uint32_t j : jumps) P.code[j].a = here();
        return;
      }
      case Node::Repeat: gen_repeat(n); return;
      case Node::Look: emit(Op::Look, sub_for(n)); return;
      case Node::Atomic: emit(Op::Atomic, sub_for(n)); return;
      case Node::Cond: {
        uint32_t test;
        if (n->kids[0]) test = emit(Op::CondLook, sub_for(n->kids[0]));
        else test = emit(Op::CondGroup, uint32_t(n->index));
        gen(n->kids[1]);
        uint32_t jump = emit(Op::Jmp);
        P.code[test].b = here();
        gen(n->kids[2]);
        P.code[jump].a = here();
        return;
      }
    }
  }

  static bool contains(const Node* n, Node::Kind k) {
    if (n->kind == k) return true;
    for (const Node* c : n->kids)
      if (c && contains(c, k)) return true;
    return false;
  }
  static bool has_capture(const Node* n) {
    if (n->kind == Node::Group && n->index >= 0) return true;
    for (const Node* c : n->kids)
      if (c && has_capture(c)) return true;
    return false;
  }
  // Racket repeats a greedy * or {} whose operand is one capturing group of
  // fixed width as a counted loop: the group is not set while the loop
  // runs, and afterwards holds the last repetition (or nothing after zero
  // repetitions). The group node, or null; *width its width.
  static Node* counted_group(Node* n, int* width) {
    if (!n->greedy || n->question) return nullptr;
    Node* op = n->kids[0];
    while (op->kind == Node::Group && op->index < 0) op = op->kids[0];
    if (op->kind != Node::Group) return nullptr;
    int lo, hi;
    if (has_capture(op->kids[0]) || !Parser::length_bounds_of(op->kids[0], &lo, &hi) || lo != hi) return nullptr;
    *width = lo;
    return op;
  }
  uint32_t new_register() {
    P.counters.push_back(Counter{0, 0, true});
    return uint32_t(P.counters.size() - 1);
  }

  // The body of a loop; when it holds a backreference (which can match the
  // empty string) an iteration must consume something.
  void gen_loop_body(Node* body) {
    if (!contains(body, Node::Backref)) {
      gen(body);
      return;
    }
    uint32_t reg = new_register();
    emit(Op::ProgressMark, reg);
    gen(body);
    emit(Op::ProgressCheck, reg);
  }

  void gen_repeat(Node* n) {
    int width;
    if (Node* group = counted_group(n, &width)) {
      int g = group->index;
      uint32_t reg = new_register();
      P.counters[reg].min = width;
      emit(Op::ClearGroup, uint32_t(g));
      emit(Op::ProgressMark, reg);
      group->index = -1;  // not captured inside the loop
      gen_repeat_plain(n);
      group->index = g;
      emit(Op::SetLastSpan, uint32_t(g), reg);
      return;
    }
    gen_repeat_plain(n);
  }

  void gen_repeat_plain(Node* n) {
    Node* body = n->kids[0];
    int min = n->min, max = n->max;
    if (max >= 0 && max < min) {
      // matches nothing
      emit(Op::Class, uint32_t(empty_class()));
      return;
    }
    size_t body_size = size_of(body);
    size_t copies = size_t(max < 0 ? min : max);
    if (copies * body_size > kDuplicateLimit && copies > 1) {
      gen_counted(n);
      return;
    }
    if (max < 0) {
      // min-1 copies, then a loop "body; split back" (min >= 1), or the
      // star loop "split body/exit; body; jmp" (min == 0)
      if (min >= 1) {
        for (int i = 0; i < min - 1; ++i) gen(body);
        uint32_t top = here();
        gen_loop_body(body);
        uint32_t split = emit(Op::Split);
        if (n->greedy) {
          P.code[split].a = top;
          P.code[split].b = here();
        } else {
          P.code[split].a = here();
          P.code[split].b = top;
        }
      } else {
        uint32_t split = emit(Op::Split);
        uint32_t start = here();
        gen_loop_body(body);
        emit(Op::Jmp, split);
        if (n->greedy) {
          P.code[split].a = start;
          P.code[split].b = here();
        } else {
          P.code[split].a = here();
          P.code[split].b = start;
        }
      }
      return;
    }
    for (int i = 0; i < min; ++i) gen(body);
    std::vector<uint32_t> splits;
    for (int i = min; i < max; ++i) {
      uint32_t split = emit(Op::Split);
      splits.push_back(split);
      P.code[split].a = here();  // provisional: body next
      gen(body);
    }
    uint32_t end = here();
    for (uint32_t s : splits) {
      uint32_t body_start = s + 1;
      if (n->greedy) {
        P.code[s].a = body_start;
        P.code[s].b = end;
      } else {
        P.code[s].a = end;
        P.code[s].b = body_start;
      }
    }
  }

  void gen_counted(Node* n) {
    uint32_t reg = uint32_t(P.counters.size());
    P.counters.push_back(Counter{n->min, n->max, n->greedy});
    emit(Op::CounterInit, reg);
    uint32_t loop = emit(Op::CounterLoop, reg);
    gen_loop_body(n->kids[0]);
    emit(Op::CounterInc, reg);
    emit(Op::Jmp, loop);
    P.code[loop].b = here();
  }

  int empty_class() {
    CharClass k;  // no items: matches nothing
    P.classes.push_back(k);
    return int(P.classes.size() - 1);
  }

  Program& P;
  std::vector<Pending> pending_;
};

// The first character every match must start with, if there is one.
bool first_char_of(const Node* n, char32_t* out) {
  switch (n->kind) {
    case Node::Char:
      if (n->fold) return false;
      *out = n->ch;
      return true;
    case Node::Group: case Node::Atomic: return first_char_of(n->kids[0], out);
    case Node::Concat: return !n->kids.empty() && first_char_of(n->kids[0], out);
    case Node::Repeat: return n->min >= 1 && first_char_of(n->kids[0], out);
    default: return false;
  }
}

bool anchored_at_start(const Node* n) {
  switch (n->kind) {
    case Node::Bol: return !n->multi;
    case Node::Group: return anchored_at_start(n->kids[0]);
    case Node::Concat: return !n->kids.empty() && anchored_at_start(n->kids[0]);
    default: return false;
  }
}

// ---------------------------------------------------------------------------
// Matcher
// ---------------------------------------------------------------------------

class Matcher {
 public:
  Matcher(const Program& p, const char32_t* s, size_t begin, size_t end)
      : P(p), s_(s), begin_(begin), end_(end), spans(2 * size_t(p.groups + 1), -1), regs_(p.counters.size(), 0) {}

  // Run from pc at pos until Match (true, *out = the position) or until
  // every alternative is exhausted (false). Frames pushed by a successful
  // run stay on the stack for the caller to keep or cut.
  bool run(uint32_t pc, size_t pos, size_t target, size_t* out) {
    const size_t base = stack_.size();
    for (;;) {
      const Inst& in = P.code[pc];
      bool ok = true;
      switch (in.op) {
        case Op::Char:
          ok = pos < end_ && s_[pos] == in.a;
          if (ok) { ++pos; ++pc; }
          break;
        case Op::CharFold:
          ok = pos < end_ && unicode::foldcase(s_[pos]) == in.a;
          if (ok) { ++pos; ++pc; }
          break;
        case Op::Any:
          ok = pos < end_;
          if (ok) { ++pos; ++pc; }
          break;
        case Op::AnyNotNewline:
          ok = pos < end_ && s_[pos] != '\n';
          if (ok) { ++pos; ++pc; }
          break;
        case Op::Class:
          ok = pos < end_ && P.classes[in.a].matches(s_[pos]);
          if (ok) { ++pos; ++pc; }
          break;
        case Op::Bol:
          ok = pos == begin_;
          ++pc;
          break;
        case Op::BolMulti:
          ok = pos == begin_ || s_[pos - 1] == '\n';
          ++pc;
          break;
        case Op::Eol:
          ok = pos == end_;
          ++pc;
          break;
        case Op::EolMulti:
          ok = pos == end_ || s_[pos] == '\n';
          ++pc;
          break;
        case Op::WordBoundary:
        case Op::NotWordBoundary: {
          bool before = pos > begin_ && is_word_char(s_[pos - 1]);
          bool after = pos < end_ && is_word_char(s_[pos]);
          ok = (before != after) == (in.op == Op::WordBoundary);
          ++pc;
          break;
        }
        case Op::Split:
          stack_.push_back(Frame{Frame::Branch, in.b, ptrdiff_t(pos)});
          pc = in.a;
          break;
        case Op::Jmp:
          pc = in.a;
          break;
        case Op::Save:
          stack_.push_back(Frame{Frame::RestoreSpan, in.a, spans[in.a]});
          spans[in.a] = ptrdiff_t(pos);
          ++pc;
          break;
        case Op::Backref:
        case Op::BackrefFold: {
          ptrdiff_t gs = spans[2 * in.a], ge = spans[2 * in.a + 1];
          ok = gs >= 0 && ge >= gs;
          if (ok) {
            size_t len = size_t(ge - gs);
            ok = pos + len <= end_;
            for (size_t k = 0; ok && k < len; ++k) {
              char32_t x = s_[size_t(gs) + k], y = s_[pos + k];
              ok = in.op == Op::Backref ? x == y : unicode::foldcase(x) == unicode::foldcase(y);
            }
            if (ok) pos += len;
          }
          ++pc;
          break;
        }
        case Op::Look:
          ok = lookaround(P.subs[in.a], pos);
          ++pc;
          break;
        case Op::CondLook:
          pc = lookaround(P.subs[in.a], pos) ? pc + 1 : in.b;
          break;
        case Op::CondGroup:
          pc = spans[2 * in.a] >= 0 && spans[2 * in.a + 1] >= 0 ? pc + 1 : in.b;
          break;
        case Op::Atomic: {
          size_t h = stack_.size(), e;
          ok = run(P.subs[in.a].pc, pos, SIZE_MAX, &e);
          if (ok) {
            cut(h);
            pos = e;
          }
          ++pc;
          break;
        }
        case Op::CounterInit:
          stack_.push_back(Frame{Frame::RestoreReg, in.a, regs_[in.a]});
          regs_[in.a] = 0;
          ++pc;
          break;
        case Op::CounterLoop: {
          const Counter& c = P.counters[in.a];
          ptrdiff_t count = regs_[in.a];
          if (count < c.min) {
            ++pc;
          } else if (c.max >= 0 && count >= c.max) {
            pc = in.b;
          } else if (c.greedy) {
            stack_.push_back(Frame{Frame::Branch, in.b, ptrdiff_t(pos)});
            ++pc;
          } else {
            stack_.push_back(Frame{Frame::Branch, pc + 1, ptrdiff_t(pos)});
            pc = in.b;
          }
          break;
        }
        case Op::CounterInc:
          stack_.push_back(Frame{Frame::RestoreReg, in.a, regs_[in.a]});
          ++regs_[in.a];
          ++pc;
          break;
        case Op::AssertTarget:
          ok = pos == target;
          ++pc;
          break;
        case Op::ClearGroup:
          for (uint32_t slot = 2 * in.a; slot <= 2 * in.a + 1; ++slot) {
            stack_.push_back(Frame{Frame::RestoreSpan, slot, spans[slot]});
            spans[slot] = -1;
          }
          ++pc;
          break;
        case Op::ProgressMark:
          stack_.push_back(Frame{Frame::RestoreReg, in.a, regs_[in.a]});
          regs_[in.a] = ptrdiff_t(pos);
          ++pc;
          break;
        case Op::ProgressCheck:
          ok = ptrdiff_t(pos) != regs_[in.a];
          ++pc;
          break;
        case Op::SetLastSpan:
          if (ptrdiff_t(pos) != regs_[in.b]) {
            ptrdiff_t width = P.counters[in.b].min;
            for (uint32_t slot = 2 * in.a; slot <= 2 * in.a + 1; ++slot)
              stack_.push_back(Frame{Frame::RestoreSpan, slot, spans[slot]});
            spans[2 * in.a] = ptrdiff_t(pos) - width;
            spans[2 * in.a + 1] = ptrdiff_t(pos);
          }
          ++pc;
          break;
        case Op::Match:
          if (pc == P.main_match && pos == reject_empty_at_) {
            ok = false;
            break;
          }
          *out = pos;
          return true;
      }
      if (ok) continue;
      // backtrack
      for (;;) {
        if (stack_.size() == base) return false;
        Frame f = stack_.back();
        stack_.pop_back();
        if (f.kind == Frame::RestoreSpan) {
          spans[f.index] = f.value;
        } else if (f.kind == Frame::RestoreReg) {
          regs_[f.index] = f.value;
        } else {
          pc = f.index;
          pos = size_t(f.value);
          break;
        }
      }
    }
  }

  void reset() {
    stack_.clear();
    std::fill(spans.begin(), spans.end(), -1);
  }
  // A whole match ending at this position is rejected (so a match that
  // starts there must be non-empty).
  void reject_empty_at(size_t pos) { reject_empty_at_ = pos; }

 private:
  struct Frame {
    enum Kind : uint32_t { Branch, RestoreSpan, RestoreReg } kind;
    uint32_t index;  // Branch: pc; Restore*: slot
    ptrdiff_t value;  // Branch: position; Restore*: old value
  };

  // Keep the restore frames above h (so that later backtracking still undoes
  // what the body set), drop its choice points.
  void cut(size_t h) {
    size_t w = h;
    for (size_t r = h; r < stack_.size(); ++r)
      if (stack_[r].kind != Frame::Branch) stack_[w++] = stack_[r];
    stack_.resize(w);
  }
  // Undo everything above h.
  void unwind(size_t h) {
    while (stack_.size() > h) {
      Frame f = stack_.back();
      stack_.pop_back();
      if (f.kind == Frame::RestoreSpan) spans[f.index] = f.value;
      else if (f.kind == Frame::RestoreReg) regs_[f.index] = f.value;
    }
  }

  bool lookaround(const SubProgram& sub, size_t pos) {
    size_t h = stack_.size(), e;
    bool found = false;
    if (!sub.behind) {
      found = run(sub.pc, pos, SIZE_MAX, &e);
    } else {
      for (int len = sub.min; len <= sub.max && !found; ++len) {
        if (size_t(len) > pos - begin_) break;
        found = run(sub.pc, pos - size_t(len), pos, &e);
      }
    }
    if (sub.negative) {
      if (found) unwind(h);
      return !found;
    }
    if (found) cut(h);
    return found;
  }

  const Program& P;
  const char32_t* s_;
  size_t begin_, end_;
  size_t reject_empty_at_ = SIZE_MAX;

 public:
  std::vector<ptrdiff_t> spans;

 private:
  std::vector<ptrdiff_t> regs_;
  std::vector<Frame> stack_;
};

}  // namespace

ProgramPtr compile(std::u32string_view pattern, bool pregexp) {
  ProgramPtr p(new Program);
  std::vector<std::unique_ptr<Node>> nodes;
  Parser parser(pattern, pregexp, nodes, p->classes);
  Node* root = parser.parse();
  p->groups = parser.groups();
  CodeGen gen(*p);
  gen.program(root);
  p->anchored = anchored_at_start(root);
  p->has_first = first_char_of(root, &p->first_char);
  return p;
}

bool search(const Program& p, const char32_t* subject, size_t begin, size_t start, size_t end,
            std::vector<ptrdiff_t>& spans) {
  Matcher m(p, subject, begin, end);
  for (size_t at = start; at <= end; ++at) {
    if (p.anchored && at != begin) return false;
    if (p.has_first) {
      while (at < end && subject[at] != p.first_char) ++at;
      if (at >= end) return false;
    }
    m.reset();
    size_t e;
    if (m.run(0, at, SIZE_MAX, &e)) {
      spans = m.spans;
      return true;
    }
  }
  return false;
}

bool match_nonempty_at(const Program& p, const char32_t* subject, size_t begin, size_t at, size_t end,
                       std::vector<ptrdiff_t>& spans) {
  if (at >= end) return false;
  if (p.anchored && at != begin) return false;
  Matcher m(p, subject, begin, end);
  m.reject_empty_at(at);
  size_t e;
  if (!m.run(0, at, SIZE_MAX, &e)) return false;
  spans = m.spans;
  return true;
}

}  // namespace ergo::rx
