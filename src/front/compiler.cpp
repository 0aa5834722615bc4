// compiler.cpp — the Compiler front door: top-level forms, macro objects, special-form table.
#include "front/compiler.hpp"

#include "front/analyzer.hpp"
#include "core/code.hpp"
#include "front/codegen.hpp"
#include "front/opcodes.hpp"
#include "print/printer.hpp"

#include <unordered_set>
#include <vector>

namespace ergo {

Compiler::Compiler(Interp& interp) : I(interp) {
  I.heap.add_root_scanner(this);
  register_core_forms(*this);
}

Compiler::~Compiler() { I.heap.remove_root_scanner(this); }

void Compiler::scan_roots(Heap& heap) {
  for (Value v : inline_originals_) heap.mark_value(v);
}

void install_compiler(Interp& I) {
  auto c = std::make_unique<Compiler>(I);
  I.set_compiler(c.get());
  I.own_extension(std::move(c));
}

void Compiler::bind_inline_primitives() {
  for (auto& ip : kInlinePrims) {
    inline_originals_[ip.op] = I.builtin(ip.name);
    inline_by_symbol_[I.intern(ip.name).bits()] = {uint8_t(ip.op), ip.nargs};
  }
}

uint8_t Compiler::inline_op_for(Value cell, int argc) const {
  auto it = inline_by_symbol_.find(cell_symbol(cell).bits());
  if (it == inline_by_symbol_.end() || it->second.second != argc) return OP_NOP;
  if (cell_value(cell) != inline_originals_[it->second.first]) return OP_NOP;
  return it->second.first;
}

SrcLoc Compiler::location_of(Value form) {
  if (is_pair(form) && form.as_object()->has(kPairHasLoc)) return SrcLoc::unpack(form.as_object()->payload());
  return {};
}

void Compiler::define_special_form(std::string_view name, SpecialFormFn fn) {
  special_forms_[I.intern(name).bits()] = fn;
}

SpecialFormFn Compiler::special_form(Value symbol) const {
  auto it = special_forms_.find(symbol.bits());
  return it == special_forms_.end() ? nullptr : it->second;
}

Value Compiler::make_macro(Value transformer, MacroKind kind, Value name) {
  Generic* g = I.heap.make_generic(Type::Macro, 3, 0);
  g->vals[0] = transformer;
  g->vals[1] = Value::fixnum(int(kind));
  g->vals[2] = name;
  return Value::object(g);
}

void Compiler::define_native_macro(std::string_view name, PrimFn fn) {
  Value prim = I.make_primitive_object(name, fn, 1, 1, 0, 0);
  Value m = make_macro(prim, MacroKind::Native, I.intern(name));
  I.define_global_cell(I.global_cell(name), m);
}

Value Compiler::compile_toplevel(Value form) {
  Analyzer A(I, *this);
  LambdaNode* top = A.analyze_toplevel(form);
  Value code = generate_code(I, top);
  Generic* c = I.heap.make_generic(Type::Closure, 1, 0);
  c->vals[0] = code;
  return Value::object(c);
}

Value Compiler::expand_once(Value form, bool* expanded) {
  Analyzer A(I, *this);
  return A.expand_head(form, nullptr, expanded);
}

void Compiler::expansion_too_deep(Value form) {
  Analyzer A(I, *this);
  A.expansion_too_deep(form);
}

// Following cars and cdrs from form, without entering (quote ...), comes
// back to a pair still on the way: a datum label (#0=(a . #0#)) made the code
// contain itself, and expanding or analysing it would never end. An explicit
// stack, so a long or deep form needs no C++ recursion.
static bool cyclic_outside_quote(Interp& I, Value form) {
  const Value quote = I.intern("quote");
  std::unordered_set<Object*> on_path, done;
  struct Step { Value pair; int next; };  // next: 0 the car, 1 the cdr, 2 both visited
  std::vector<Step> path;
  auto enter = [&](Value v) {
    if (!is_pair(v)) return false;
    Object* o = v.as_object();
    if (on_path.count(o)) return true;
    if (done.count(o)) return false;
    if (car(v) == quote) { done.insert(o); return false; }
    on_path.insert(o);
    path.push_back({v, 0});
    return false;
  };
  if (enter(form)) return true;
  while (!path.empty()) {
    Step& s = path.back();
    if (s.next == 2) {
      on_path.erase(s.pair.as_object());
      done.insert(s.pair.as_object());
      path.pop_back();
      continue;
    }
    Value child = s.next == 0 ? car(s.pair) : cdr(s.pair);
    ++s.next;  // before enter, which may grow path and move s
    if (enter(child)) return true;
  }
  return false;
}

void Compiler::reject_cyclic_code(Value form) {
  if (is_pair(form) && cyclic_outside_quote(I, form))
    syntax_error(form, "cyclic code: a datum label (#n=) makes the expression contain itself");
}

void Compiler::syntax_error(Value form, const std::string& message) {
  Analyzer A(I, *this);
  A.bad_syntax(form, message);
}

}  // namespace ergo
