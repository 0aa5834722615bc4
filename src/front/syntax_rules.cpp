// syntax_rules.cpp — syntax-rules: checking the rules, matching patterns with ellipses, instantiating templates.
#include "front/syntax_rules.hpp"

#include <map>
#include <vector>

#include "front/compiler.hpp"
#include "print/printer.hpp"
#include "data/equal.hpp"

namespace ergo {

namespace {

// The spec vector of a syntax-rules transformer.
//   kLiterals  the list of literal identifiers
//   kRules     the list of (pattern template)
//   kEllipsis  the ellipsis identifier (... unless a custom one is given)
//   kEnv       where free template identifiers are resolved: #t for the top
//              level, else the definition's scope (see syntax_rules.hpp)
enum SpecSlot : uint32_t { kLiterals = 0, kRules, kEllipsis, kEnv, kSpecSize };

// How a pattern or template identifier is classified.
struct Markers {
  Value literals, ellipsis, underscore;

  bool is_literal(Value v) const {
    if (!is_identifier(v)) return false;
    for (Value l = literals; is_pair(l); l = cdr(l))
      if (identifier_symbol(car(l)) == identifier_symbol(v)) return true;
    return false;
  }
  // An ellipsis listed among the literals is a literal (R7RS).
  bool is_ellipsis(Value v) const {
    return is_identifier(v) && identifier_symbol(v) == identifier_symbol(ellipsis) && !is_literal(v);
  }
  bool is_pattern_var(Value v) const {
    return is_identifier(v) && identifier_symbol(v) != underscore && !is_ellipsis(v) && !is_literal(v);
  }
};

Markers markers_of(Interp& I, Value spec) {
  return Markers{vector_data(spec)[kLiterals], vector_data(spec)[kEllipsis], I.sym.underscore};
}

Value vector_as_list(Interp& I, Value v) { return I.list_from(vector_data(v), vector_length(v)); }

struct PatternVar {
  Value id;
  int depth;  // ellipses above it in the pattern
};

void pattern_vars(Interp& I, const Markers& m, Value pat, int depth, std::vector<PatternVar>& out) {
  if (is_identifier(pat)) {
    if (m.is_pattern_var(pat)) out.push_back({pat, depth});
    return;
  }
  if (is_vector(pat)) pat = vector_as_list(I, pat);
  if (!is_pair(pat)) return;  // a datum
  Value l = pat;
  for (; is_pair(l); l = cdr(l)) {
    bool repeated = is_pair(cdr(l)) && m.is_ellipsis(car(cdr(l)));
    pattern_vars(I, m, car(l), depth + (repeated ? 1 : 0), out);
    if (repeated) l = cdr(l);
  }
  if (!l.is_null()) pattern_vars(I, m, l, depth, out);
}

// Calls visit(id, nesting) for each identifier in template t, where nesting
// counts the ellipses that follow it inside t. (... tmpl) escapes: inside
// it ellipses are ordinary identifiers.
template <class F>
void for_each_template_id(Interp& I, const Markers& m, Value t, int nesting, bool escaped, F& visit) {
  if (is_identifier(t)) {
    visit(t, nesting);
    return;
  }
  if (is_vector(t)) t = vector_as_list(I, t);
  if (!is_pair(t)) return;
  if (!escaped && m.is_ellipsis(car(t)) && is_pair(cdr(t))) {
    for_each_template_id(I, m, car(cdr(t)), nesting, true, visit);
    return;
  }
  Value l = t;
  while (is_pair(l)) {
    Value sub = car(l), after = cdr(l);
    int k = 0;
    while (!escaped && is_pair(after) && m.is_ellipsis(car(after))) {
      ++k;
      after = cdr(after);
    }
    for_each_template_id(I, m, sub, nesting + k, escaped, visit);
    l = after;
  }
  if (!l.is_null()) for_each_template_id(I, m, l, nesting, escaped, visit);
}

// The pattern variables an ellipsis after `sub` iterates over: those whose
// remaining depth exceeds the ellipses around them inside sub. `depth_of`
// gives a variable's remaining depth, or -1 for other identifiers.
template <class DepthOf>
std::vector<uint64_t> ellipsis_drivers(Interp& I, const Markers& m, Value sub, bool escaped, DepthOf depth_of) {
  std::vector<uint64_t> out;
  auto visit = [&](Value id, int nesting) {
    int d = depth_of(id);
    if (d > nesting) {
      for (uint64_t o : out)
        if (o == id.bits()) return;
      out.push_back(id.bits());
    }
  };
  for_each_template_id(I, m, sub, 0, escaped, visit);
  return out;
}

std::string show(Interp& I, Value v) { return print_to_string(I, strip_aliases(I, v), PrintStyle::Write); }

[[noreturn]] void rule_error_named(Interp& I, const char* name, Value where_form, const std::string& what, Value at,
                                   Value in) {
  std::string msg = std::string(name) + ": " + what;
  if (!at.is_empty_slot()) msg += "\n  at: " + show(I, at);
  msg += "\n  in: " + show(I, in);
  std::string where = I.format_srcloc(Compiler::location_of(where_form));
  throw_exn(I, ExnKind::Syntax, where.empty() ? msg : where + ": " + msg);
}

[[noreturn]] void rule_error(Interp& I, Value where_form, const std::string& what, Value at, Value in) {
  rule_error_named(I, "syntax-rules", where_form, what, at, in);
}

// --- checking a rule when the macro is defined -----------------------------------

class RuleChecker {
 public:
  RuleChecker(Interp& I, const Markers& m, Value form) : I(I), m(m), form(form) {}

  void check(Value pattern, Value tmpl) {
    check_pattern(pattern);
    std::vector<PatternVar> vars;
    if (is_pair(pattern)) pattern_vars(I, m, cdr(pattern), 0, vars);
    for (size_t i = 0; i < vars.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (vars[i].id == vars[j].id) rule_error(I, form, "variable used twice in pattern", vars[i].id, pattern);
    std::vector<std::pair<uint64_t, int>> env;
    for (auto& v : vars) env.emplace_back(v.id.bits(), v.depth);
    check_template(tmpl, env, false, tmpl);
  }

 private:
  void check_pattern(Value pat) {
    if (is_vector(pat)) pat = vector_as_list(I, pat);
    if (!is_pair(pat)) return;
    bool seen = false, first = true;
    Value l = pat;
    for (; is_pair(l); l = cdr(l), first = false) {
      Value x = car(l);
      if (!m.is_ellipsis(x)) {
        check_pattern(x);
        continue;
      }
      if (first) rule_error(I, form, "misplaced ellipsis in pattern", x, pat);
      if (seen) rule_error(I, form, "misplaced ellipsis in pattern (follows other ellipsis)", x, pat);
      seen = true;
    }
    if (m.is_ellipsis(l)) rule_error(I, form, "misplaced ellipsis in pattern", l, pat);
  }

  void check_template(Value t, std::vector<std::pair<uint64_t, int>>& env, bool escaped, Value whole) {
    auto depth_of = [&](Value id) {
      for (auto it = env.rbegin(); it != env.rend(); ++it)
        if (it->first == id.bits()) return it->second;
      return -1;
    };
    if (is_identifier(t)) {
      if (depth_of(t) > 0) rule_error(I, form, "missing ellipsis with pattern variable in template", t, whole);
      if (depth_of(t) < 0 && !escaped && m.is_ellipsis(t)) rule_error(I, form, "misplaced ellipsis in template", t, whole);
      return;
    }
    if (is_vector(t)) t = vector_as_list(I, t);
    if (!is_pair(t)) return;
    if (!escaped && m.is_ellipsis(car(t))) {
      if (!is_pair(cdr(t)) || !cdr(cdr(t)).is_null()) rule_error(I, form, "misplaced ellipsis in template", car(t), whole);
      check_template(car(cdr(t)), env, true, whole);
      return;
    }
    Value l = t;
    while (is_pair(l)) {
      Value sub = car(l), after = cdr(l);
      auto saved = env;
      while (!escaped && is_pair(after) && m.is_ellipsis(car(after))) {
        std::vector<uint64_t> ds = ellipsis_drivers(I, m, sub, escaped, depth_of);
        if (ds.empty()) rule_error(I, form, "too many ellipses in template", car(after), whole);
        for (auto& e : env)
          for (uint64_t d : ds)
            if (e.first == d) --e.second;
        after = cdr(after);
      }
      check_template(sub, env, escaped, whole);
      env = saved;
      l = after;
    }
    if (!l.is_null()) check_template(l, env, escaped, whole);
  }

  Interp& I;
  const Markers& m;
  Value form;
};

// --- expansion -----------------------------------------------------------------------

// What a pattern variable matched: a datum at depth 0, one node per
// repetition for each ellipsis above it.
struct MatchNode {
  Value value;
  std::vector<MatchNode> items;
};
using Bindings = std::map<uint64_t, MatchNode>;  // pattern identifier (eq) -> match

// A template variable in scope during instantiation.
struct EnvEntry {
  uint64_t id;
  const MatchNode* node;
  int remaining;  // ellipses still to iterate over
};
using Env = std::vector<EnvEntry>;

class Expander {
 public:
  Expander(Interp& I, Value spec) : I(I), spec(spec), m(markers_of(I, spec)), fresh(I.heap) {
    env_token = vector_data(spec)[kEnv];
  }

  Value expand(Value form) {
    for (Value r = vector_data(spec)[kRules]; is_pair(r); r = cdr(r)) {
      Value rule = car(r);
      Value pat = car(rule), tmpl = car(cdr(rule));
      Bindings b;
      bool ok;
      if (is_pair(pat)) ok = is_pair(form) && match(cdr(pat), cdr(form), b);
      else ok = !is_pair(form);  // an identifier pattern matches a bare use
      if (!ok) continue;
      std::vector<PatternVar> vars;
      if (is_pair(pat)) pattern_vars(I, m, cdr(pat), 0, vars);
      Env env;
      for (auto& v : vars) {
        auto it = b.find(v.id.bits());
        if (it != b.end()) env.push_back({v.id.bits(), &it->second, v.depth});
      }
      return instantiate(tmpl, env, false, form);
    }
    fail(form, "bad syntax");
  }

 private:
  // --- matching ---
  bool match(Value pat, Value in, Bindings& b) {
    for (;;) {
      if (is_identifier(pat)) {
        if (identifier_symbol(pat) == m.underscore) return true;
        if (m.is_literal(pat)) return is_identifier(in) && identifier_symbol(in) == identifier_symbol(pat);
        b[pat.bits()] = MatchNode{in, {}};
        return true;
      }
      if (is_pair(pat)) {
        if (is_pair(cdr(pat)) && m.is_ellipsis(car(cdr(pat)))) return match_ellipsis(pat, in, b);
        if (!is_pair(in)) return false;
        if (!match(car(pat), car(in), b)) return false;
        pat = cdr(pat);
        in = cdr(in);
        continue;
      }
      if (pat.is_null()) return in.is_null();
      if (is_vector(pat)) {
        if (!is_vector(in)) return false;
        Value pl = vector_as_list(I, pat), il = vector_as_list(I, in);
        fresh.push_back(pl);
        fresh.push_back(il);
        pat = pl;
        in = il;
        continue;
      }
      return equal(I, pat, in);
    }
  }

  // (p <ellipsis> q ... . r): p matches as many elements as leave enough for q ...
  bool match_ellipsis(Value pat, Value in, Bindings& b) {
    Value sub = car(pat), after = cdr(cdr(pat));
    size_t min_after = 0;
    for (Value t = after; is_pair(t); t = cdr(t)) ++min_after;
    size_t available = 0;
    for (Value l = in; is_pair(l); l = cdr(l)) ++available;
    if (available < min_after) return false;
    size_t reps = available - min_after;
    std::vector<PatternVar> vars;
    pattern_vars(I, m, sub, 0, vars);
    std::vector<MatchNode*> seqs;
    for (auto& v : vars) {
      MatchNode& node = b[v.id.bits()];
      node = MatchNode{};
      seqs.push_back(&node);
    }
    Value cur = in;
    for (size_t i = 0; i < reps; ++i, cur = cdr(cur)) {
      tick();
      Bindings inner;
      if (!match(sub, car(cur), inner)) return false;
      for (size_t k = 0; k < vars.size(); ++k) {
        auto it = inner.find(vars[k].id.bits());
        seqs[k]->items.push_back(it != inner.end() ? std::move(it->second) : MatchNode{});
      }
    }
    return match(after, cur, b);
  }

  // --- instantiation ---
  const EnvEntry* lookup(const Env& env, Value id) const {
    if (!is_identifier(id)) return nullptr;
    for (auto it = env.rbegin(); it != env.rend(); ++it)
      if (it->id == id.bits()) return &*it;
    return nullptr;
  }

  Value rename(Value id) {
    auto it = renames.find(id.bits());
    if (it != renames.end()) return it->second;
    Generic* g = I.heap.make_generic(Type::Alias, 2, 0);
    g->vals[0] = id;
    g->vals[1] = env_token;
    Value a = Value::object(g);
    fresh.push_back(a);
    renames.emplace(id.bits(), a);
    return a;
  }

  Value instantiate(Value t, const Env& env, bool escaped, Value form) {
    if (is_identifier(t)) {
      if (const EnvEntry* e = lookup(env, t)) return e->node->value;
      return rename(t);
    }
    if (is_vector(t)) {
      Value lst = vector_as_list(I, t);
      Value r = instantiate(lst, env, escaped, form);
      size_t n = 0;
      for (Value x = r; is_pair(x); x = cdr(x)) ++n;
      Value v = I.make_vector(n, kFalse);
      size_t i = 0;
      for (Value x = r; is_pair(x); x = cdr(x)) vector_data(v)[i++] = car(x);
      return v;
    }
    if (!is_pair(t)) return t;
    if (!escaped && m.is_ellipsis(car(t)) && is_pair(cdr(t))) return instantiate(car(cdr(t)), env, true, form);
    RootedValues out(I.heap);
    Value l = t;
    while (is_pair(l)) {
      tick();
      Value sub = car(l), after = cdr(l);
      int k = 0;
      while (!escaped && is_pair(after) && m.is_ellipsis(car(after))) {
        ++k;
        after = cdr(after);
      }
      if (k == 0) out.push_back(instantiate(sub, env, escaped, form));
      else repeat(sub, k, env, escaped, out, form);
      l = after;
    }
    Value tail = l.is_null() ? kNull : instantiate(l, env, escaped, form);
    return I.list_from(out.vec().data(), out.size(), tail);
  }

  // sub followed by k ellipses: one instance per repetition of its drivers.
  void repeat(Value sub, int k, const Env& env, bool escaped, RootedValues& out, Value form) {
    auto depth_of = [&](Value id) {
      const EnvEntry* e = lookup(env, id);
      return e ? e->remaining : -1;
    };
    std::vector<uint64_t> ds = ellipsis_drivers(I, m, sub, escaped, depth_of);
    if (ds.empty()) fail(form, "too many ellipses in template");
    size_t n = 0;
    bool first = true;
    for (uint64_t d : ds) {
      for (auto it = env.rbegin(); it != env.rend(); ++it)
        if (it->id == d) {
          size_t len = it->node->items.size();
          if (!first && len != n) {
            Value shown = I.list({sub, m.ellipsis});
            rule_error_named(I, "syntax", form, "incompatible ellipsis match counts for template", m.ellipsis, shown);
          }
          n = len;
          first = false;
          break;
        }
    }
    for (size_t i = 0; i < n; ++i) {
      tick();
      Env inner = env;
      for (auto& e : inner)
        for (uint64_t d : ds)
          if (e.id == d) {
            e.node = &e.node->items[i];
            --e.remaining;
          }
      if (k > 1) repeat(sub, k - 1, inner, escaped, out, form);
      else out.push_back(instantiate(sub, inner, escaped, form));
    }
  }

  // One expansion may do work exponential in the expansion depth (a macro
  // that doubles its argument list at every step): a safe point every 4096
  // elements lets Ctrl-C and the step budget stop it.
  void tick() {
    if ((++work_ & 4095) == 0) I.safe_point();
  }

  [[noreturn]] void fail(Value form, const std::string& msg) {
    Value head = is_pair(form) ? car(form) : form;
    std::string name = is_identifier(head) ? std::string(symbol_name(identifier_symbol(head))) : "syntax-rules";
    std::string where = I.format_srcloc(Compiler::location_of(form));
    throw_exn(I, ExnKind::Syntax,
              (where.empty() ? "" : where + ": ") + name + ": " + msg + "\n  in: " + show(I, form));
  }

  Interp& I;
  Value spec;
  Markers m;
  Value env_token;
  RootedValues fresh;  // lists made from vectors, aliases
  std::map<uint64_t, Value> renames;
  uint32_t work_ = 0;  // elements matched and instantiated (see tick)
};

}  // namespace

Value make_syntax_rules(Interp& I, Value form, Value env) {
  // (syntax-rules (literal ...) rule ...) or (syntax-rules ellipsis (literal ...) rule ...)
  Value rest = cdr(form);
  Value ellipsis = I.sym.ellipsis;
  auto bad = [&] { rule_error(I, form, "bad syntax", Value(), form); };
  if (is_pair(rest) && is_identifier(car(rest))) {
    ellipsis = car(rest);
    rest = cdr(rest);
  }
  if (!is_pair(rest)) bad();
  Value literals = car(rest);
  Value l = literals;
  for (; is_pair(l); l = cdr(l))
    if (!is_identifier(car(l))) bad();
  if (!l.is_null()) bad();
  Value rules = cdr(rest);
  Value spec = I.make_vector(kSpecSize, kFalse);
  vector_data(spec)[kLiterals] = literals;
  vector_data(spec)[kRules] = rules;
  vector_data(spec)[kEllipsis] = ellipsis;
  vector_data(spec)[kEnv] = env;
  Markers m = markers_of(I, spec);
  RuleChecker checker(I, m, form);
  Value r = rules;
  for (; is_pair(r); r = cdr(r)) {
    Value rule = car(r);
    if (!is_pair(rule) || !is_pair(cdr(rule)) || !cdr(cdr(rule)).is_null()) bad();
    Value pat = car(rule);
    if (!is_pair(pat)) bad();
    checker.check(pat, car(cdr(rule)));
  }
  if (!r.is_null()) bad();
  return spec;
}

Value expand_syntax_rules(Interp& I, Value spec, Value form) {
  Expander e(I, spec);
  return e.expand(form);
}

}  // namespace ergo
