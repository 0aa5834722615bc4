// compiler.hpp — from data to Code: macro expansion, analysis, code generation.
#pragma once

#include <functional>
#include <string>
#include <unordered_map>

#include "front/ast.hpp"
#include "core/interp.hpp"

namespace ergo {

struct Scope;
class Analyzer;

// Macro objects (Type::Macro), vals [transformer, kind, name]:
enum class MacroKind : int {
  Procedure = 0,    // define-macro: (transformer arg ...) on the cdr of the form
  SyntaxRules = 1,  // transformer is the syntax-rules spec (see syntax_rules.hpp)
  Native = 2,       // transformer is a Primitive called on the whole form
  FormProcedure = 3 // a Scheme procedure called on the whole form
};

// A special form handled by the analyzer itself: builds the tree for `form`.
using SpecialFormFn = Node* (*)(Analyzer& A, Value form, Scope* scope);

// The front end of one Interp: it owns the table of special forms and the
// inline-primitive table; install_compiler makes it, and the Interp owns it.
class Compiler : public Interp::Extension, public RootScanner {
 public:
  explicit Compiler(Interp& I);
  ~Compiler() override;

  // Compile one top-level form (already known not to be a top-level begin)
  // into a closure of no arguments.
  Value compile_toplevel(Value form);

  // Expand macros at the head of form until it is not a macro use. Returns
  // the form unchanged when the head is not a macro.
  Value expand_once(Value form, bool* expanded);

  // Macros.
  Value make_macro(Value transformer, MacroKind kind, Value name);
  void define_native_macro(std::string_view name, PrimFn fn);

  // Special forms (looked up by the symbol their head resolves to).
  void define_special_form(std::string_view name, SpecialFormFn fn);
  SpecialFormFn special_form(Value symbol) const;

  // The closure of the Scheme procedure that raises syntax errors uniformly.
  [[noreturn]] void syntax_error(Value form, const std::string& message);
  // Analyzer::expansion_too_deep, for the top level's own expansion loop.
  [[noreturn]] void expansion_too_deep(Value form);
  // A syntax error when form, outside its quoted parts, contains itself
  // (read from #0=(a . #0#)): such code would be expanded for ever.
  void reject_cyclic_code(Value form);

  Interp& interp() { return I; }

  // Source location of a form (the pair's header), or unknown.
  static SrcLoc location_of(Value form);

  // Scheme-visible gensym counter for macro renaming.
  uint64_t alias_counter = 0;

  // --- inline primitives (kInlinePrims in opcodes.hpp) ---
  // Record the builtins the inline instructions stand for (once every
  // primitive is defined).
  void bind_inline_primitives();
  // The inline opcode for a call of this global cell with argc arguments,
  // or OP_NOP: the cell must still hold the builtin.
  uint8_t inline_op_for(Value cell, int argc) const;
  // The builtin each inline opcode stands for, by opcode (the VM's guard).
  const Value* inline_originals() const { return inline_originals_; }

  void scan_roots(Heap& heap) override;

 private:
  Interp& I;
  std::unordered_map<uint64_t, SpecialFormFn> special_forms_;
  std::unordered_map<uint64_t, std::pair<uint8_t, int>> inline_by_symbol_;
  Value inline_originals_[256]{};
};

// The front end's families (the installer table, core/install.hpp): the
// compiler with the core special forms, and the native macro families.
void install_compiler(Interp& I);
void register_require_forms(Compiler& C);
void register_struct_forms(Interp& I);

// Identifiers: a symbol, or an Alias introduced by a hygienic macro.
bool is_identifier(Value v);
// The symbol an identifier ultimately stands for.
Value identifier_symbol(Value id);
// syntax->datum: replace every Alias in a datum by its symbol.
Value strip_aliases(Interp& I, Value datum);

}  // namespace ergo
