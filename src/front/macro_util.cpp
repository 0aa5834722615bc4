// macro_util.cpp — FormBuilder and the syntax errors of native macros.
#include "front/macro_util.hpp"

#include "front/compiler.hpp"
#include "print/printer.hpp"

namespace ergo {

std::vector<Value> list_elements(Interp& I, Value lst, Value form) {
  // The elements stay reachable through lst, which the caller holds.
  std::vector<Value> out;
  Value l = lst;
  for (; is_pair(l); l = cdr(l)) out.push_back(car(l));
  if (!l.is_null()) I.compiler().syntax_error(form, "bad syntax (not a proper list)");
  return out;
}

Value FormBuilder::keyword(const char* name) {
  Generic* g = I.heap.make_generic(Type::Alias, 2, 0);
  g->vals[0] = I.intern(name);
  g->vals[1] = kTrue;  // resolved at top level, past every local scope
  return keep(Value::object(g));
}

Value FormBuilder::fresh(const char* base) {
  return keep(I.symbols.uninterned(std::string(base) + std::to_string(++I.gensym_counter)));
}

Value FormBuilder::builtin(const char* name) {
  Value p = I.builtin(name);
  if (p.is_false()) return keyword(name);  // defined in Scheme: refer to its global
  return p;
}

void macro_syntax_error(Interp& I, Value form, const std::string& what, Value at) {
  Value head = is_pair(form) ? car(form) : form;
  std::string name = is_identifier(head) ? std::string(symbol_name(identifier_symbol(head))) : "?";
  named_syntax_error(I, name, form, what, at);
}

void named_syntax_error(Interp& I, std::string_view name, Value form, const std::string& what, Value at) {
  std::string msg = std::string(name) + ": " + what;
  if (!at.is_empty_slot()) msg += "\n  at: " + print_to_string(I, strip_aliases(I, at), PrintStyle::Write);
  msg += "\n  in: " + print_to_string(I, strip_aliases(I, form), PrintStyle::Write);
  std::string where = I.format_srcloc(Compiler::location_of(form));
  throw_exn(I, ExnKind::Syntax, where.empty() ? msg : where + ": " + msg);
}

long proper_length(Value l) {
  long n = 0;
  for (; is_pair(l); l = cdr(l)) ++n;
  return l.is_null() ? n : -1;
}

}  // namespace ergo
