// syntax_rules.cpp — pattern matching with ellipses and template instantiation.
#include "expand/syntax_rules.hpp"

#include <map>
#include <memory>
#include <vector>

#include "compile/compiler.hpp"
#include "read/printer.hpp"
#include "runtime/equal.hpp"

namespace ergo {

namespace {

// Spec vector layout.
enum SpecSlot : uint32_t { kLiterals = 0, kRules, kEllipsis, kGlobal, kSpecSize };

struct Match {
  Value value;                                // depth 0
  std::vector<std::unique_ptr<Match>> items;  // depth > 0
  bool seq = false;
};
using Bindings = std::map<uint64_t, std::unique_ptr<Match>>;

class Expander {
 public:
  Expander(Interp& I, Value spec) : I(I), spec(spec), fresh(I.heap) {
    literals = vector_data(spec)[kLiterals];
    ellipsis = vector_data(spec)[kEllipsis];
    global = vector_data(spec)[kGlobal].is_true();
    underscore = I.sym.underscore;
  }

  bool is_ellipsis(Value v) const { return is_identifier(v) && identifier_symbol(v) == identifier_symbol(ellipsis); }
  bool is_literal(Value v) const {
    for (Value l = literals; is_pair(l); l = cdr(l))
      if (car(l) == v || (is_identifier(car(l)) && is_identifier(v) && identifier_symbol(car(l)) == identifier_symbol(v)))
        return true;
    return false;
  }

  bool match(Value pat, Value in, Bindings& b) {
    if (is_identifier(pat)) {
      if (identifier_symbol(pat) == underscore) return true;
      if (is_literal(pat)) return is_identifier(in) && identifier_symbol(in) == identifier_symbol(pat);
      auto m = std::make_unique<Match>();
      m->value = in;
      b[pat.bits()] = std::move(m);
      return true;
    }
    if (is_pair(pat)) {
      // (p ... rest...) : find an ellipsis in this list level
      if (is_pair(cdr(pat)) && is_ellipsis(car(cdr(pat)))) {
        Value sub = car(pat);
        Value after = cdr(cdr(pat));
        size_t min_after = 0;
        Value t = after;
        for (; is_pair(t); t = cdr(t)) ++min_after;
        // count available items in input
        std::vector<Value> items;
        Value l = in;
        for (; is_pair(l); l = cdr(l)) items.push_back(car(l));
        if (items.size() < min_after) return false;
        size_t nrep = items.size() - min_after;
        // bind pattern vars of sub to sequences
        std::vector<Value> vars;
        pattern_vars(sub, vars);
        std::vector<Match*> seqs;
        for (Value v : vars) {
          auto m = std::make_unique<Match>();
          m->seq = true;
          seqs.push_back(m.get());
          b[v.bits()] = std::move(m);
        }
        Value cur = in;
        for (size_t i = 0; i < nrep; ++i) {
          Bindings inner;
          if (!match(sub, car(cur), inner)) return false;
          for (size_t k = 0; k < vars.size(); ++k) {
            auto it = inner.find(vars[k].bits());
            if (it != inner.end()) seqs[k]->items.push_back(std::move(it->second));
          }
          cur = cdr(cur);
        }
        return match(after, cur, b);
      }
      if (!is_pair(in)) return false;
      if (!match(car(pat), car(in), b)) return false;
      return match(cdr(pat), cdr(in), b);
    }
    if (pat.is_null()) return in.is_null();
    if (is_vector(pat)) {
      if (!is_vector(in)) return false;
      Value pl = I.list_from(vector_data(pat), vector_length(pat));
      Value il = I.list_from(vector_data(in), vector_length(in));
      fresh.push_back(pl);
      fresh.push_back(il);
      return match(pl, il, b);
    }
    return equal(I, pat, in);
  }

  void pattern_vars(Value pat, std::vector<Value>& out) {
    if (is_identifier(pat)) {
      if (identifier_symbol(pat) != underscore && !is_ellipsis(pat) && !is_literal(pat)) out.push_back(pat);
      return;
    }
    if (is_pair(pat)) {
      pattern_vars(car(pat), out);
      pattern_vars(cdr(pat), out);
      return;
    }
    if (is_vector(pat))
      for (size_t i = 0; i < vector_length(pat); ++i) pattern_vars(vector_data(pat)[i], out);
  }

  Value rename(Value id) {
    auto it = renames.find(id.bits());
    if (it != renames.end()) return it->second;
    Generic* g = I.heap.make_generic(Type::Alias, 2, 0);
    g->vals[0] = id;
    g->vals[1] = Value::boolean(global);
    Value a = Value::object(g);
    fresh.push_back(a);
    renames.emplace(id.bits(), a);
    return a;
  }

  // Template variables with a sequence binding at the current level.
  void template_seq_vars(Value tmpl, const Bindings& b, std::vector<uint64_t>& out) {
    if (is_identifier(tmpl)) {
      auto it = b.find(tmpl.bits());
      if (it != b.end() && it->second->seq) out.push_back(tmpl.bits());
      return;
    }
    if (is_pair(tmpl)) {
      template_seq_vars(car(tmpl), b, out);
      template_seq_vars(cdr(tmpl), b, out);
      return;
    }
    if (is_vector(tmpl))
      for (size_t i = 0; i < vector_length(tmpl); ++i) template_seq_vars(vector_data(tmpl)[i], b, out);
  }

  Value instantiate(Value tmpl, const Bindings& b, Value form) {
    if (is_identifier(tmpl)) {
      auto it = b.find(tmpl.bits());
      if (it != b.end()) {
        if (it->second->seq) fail(form, "pattern variable used without ellipsis");
        return it->second->value;
      }
      return rename(tmpl);
    }
    if (is_pair(tmpl)) {
      // (... ...) escapes the ellipsis
      if (is_ellipsis(car(tmpl)) && is_pair(cdr(tmpl))) return instantiate_escaped(car(cdr(tmpl)));
      RootedValues out(I.heap);
      Value t = tmpl;
      while (is_pair(t)) {
        Value sub = car(t);
        int depth = 0;
        Value after = cdr(t);
        while (is_pair(after) && is_ellipsis(car(after))) {
          ++depth;
          after = cdr(after);
        }
        if (depth == 0) {
          out.push_back(instantiate(sub, b, form));
        } else {
          expand_ellipsis(sub, depth, b, out, form);
        }
        t = after;
      }
      Value tail = t.is_null() ? kNull : instantiate(t, b, form);
      return I.list_from(out.vec().data(), out.size(), tail);
    }
    if (is_vector(tmpl)) {
      Value l = I.list_from(vector_data(tmpl), vector_length(tmpl));
      fresh.push_back(l);
      Value r = instantiate(l, b, form);
      size_t n = 0;
      for (Value x = r; is_pair(x); x = cdr(x)) ++n;
      Value v = I.make_vector(n, kFalse);
      size_t i = 0;
      for (Value x = r; is_pair(x); x = cdr(x)) vector_data(v)[i++] = car(x);
      return v;
    }
    return tmpl;
  }

  Value instantiate_escaped(Value tmpl) {
    if (is_identifier(tmpl)) return rename(tmpl);
    if (is_pair(tmpl)) {
      Value a = instantiate_escaped(car(tmpl));
      Value d = instantiate_escaped(cdr(tmpl));
      return I.heap.cons(a, d);
    }
    return tmpl;
  }

  void expand_ellipsis(Value sub, int depth, const Bindings& b, RootedValues& out, Value form) {
    std::vector<uint64_t> vars;
    template_seq_vars(sub, b, vars);
    if (vars.empty()) fail(form, "no pattern variables before ellipsis in template");
    size_t n = SIZE_MAX;
    for (uint64_t v : vars) n = std::min(n, b.at(v)->items.size());
    for (size_t i = 0; i < n; ++i) {
      Bindings inner;
      // copy non-sequence bindings by reference: rebuild a view
      for (auto& [k, m] : b) {
        auto c = std::make_unique<Match>();
        bool is_var = std::find(vars.begin(), vars.end(), k) != vars.end();
        if (is_var) {
          const Match* item = m->items[i].get();
          c->value = item->value;
          c->seq = item->seq;
          for (auto& x : item->items) c->items.push_back(clone(*x));
        } else {
          c->value = m->value;
          c->seq = m->seq;
          for (auto& x : m->items) c->items.push_back(clone(*x));
        }
        inner[k] = std::move(c);
      }
      if (depth > 1) expand_ellipsis(sub, depth - 1, inner, out, form);
      else out.push_back(instantiate(sub, inner, form));
    }
  }

  std::unique_ptr<Match> clone(const Match& m) {
    auto c = std::make_unique<Match>();
    c->value = m.value;
    c->seq = m.seq;
    for (auto& x : m.items) c->items.push_back(clone(*x));
    return c;
  }

  [[noreturn]] void fail(Value form, const std::string& msg) {
    Value head = is_pair(form) ? car(form) : form;
    std::string name = is_identifier(head) ? std::string(symbol_name(identifier_symbol(head))) : "syntax-rules";
    std::string where = I.format_srcloc(Compiler::location_of(form));
    throw_exn(I, ExnKind::Syntax,
              (where.empty() ? "" : where + ": ") + name + ": " + msg + "\n  in: " +
                  print_to_string(I, strip_aliases(I, form), PrintStyle::Write));
  }

  Value expand(Value form) {
    for (Value r = vector_data(spec)[kRules]; is_pair(r); r = cdr(r)) {
      Value rule = car(r);
      Value pat = car(rule), tmpl = car(cdr(rule));
      Bindings b;
      // ignore the keyword position of the pattern
      if (!is_pair(pat)) {
        if (is_identifier(pat) && is_identifier(form)) return instantiate(tmpl, b, form);
        continue;
      }
      if (match(cdr(pat), is_pair(form) ? cdr(form) : kNull, b)) return instantiate(tmpl, b, form);
    }
    fail(form, "bad syntax");
  }

  Interp& I;
  Value spec, literals, ellipsis, underscore;
  bool global;
  RootedValues fresh;
  std::map<uint64_t, Value> renames;
};

}  // namespace

Value make_syntax_rules(Interp& I, Value form, bool global) {
  // (syntax-rules (lit ...) rule ...) or (syntax-rules ellipsis (lit ...) rule ...)
  Value rest = cdr(form);
  Value ellipsis = I.sym.ellipsis;
  if (is_pair(rest) && is_identifier(car(rest))) {
    ellipsis = car(rest);
    rest = cdr(rest);
  }
  if (!is_pair(rest)) throw_exn(I, ExnKind::Syntax, "syntax-rules: bad syntax");
  Value literals = car(rest);
  Value rules = cdr(rest);
  for (Value r = rules; is_pair(r); r = cdr(r)) {
    Value rule = car(r);
    if (!is_pair(rule) || !is_pair(cdr(rule)) || !cdr(cdr(rule)).is_null())
      throw_exn(I, ExnKind::Syntax,
                "syntax-rules: bad rule\n  in: " + print_to_string(I, strip_aliases(I, rule), PrintStyle::Write));
  }
  Value spec = I.make_vector(kSpecSize, kFalse);
  vector_data(spec)[kLiterals] = literals;
  vector_data(spec)[kRules] = rules;
  vector_data(spec)[kEllipsis] = ellipsis;
  vector_data(spec)[kGlobal] = Value::boolean(global);
  return spec;
}

Value expand_syntax_rules(Interp& I, Value spec, Value form) {
  Expander e(I, spec);
  return e.expand(form);
}

}  // namespace ergo
