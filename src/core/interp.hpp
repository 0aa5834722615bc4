// interp.hpp — Interp: the one object that owns all interpreter state.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/heap.hpp"
#include "core/limits.hpp"
#include "core/symbols.hpp"
#include "core/gil.hpp"

namespace ergo {

class Vm;
class Compiler;
class Analyzer;
class Port;
struct Scope;
enum class PrintStyle;
using PrintHook = std::function<void(Interp&, std::string&, Value, PrintStyle)>;
struct ErgoState;
class NativeTierApi;

// State of the pseudo-random generator behind `random` (runtime/random.cpp:
// MRG32k3a, two components of three 32-bit values each).
struct RandomState {
  int64_t x1[3] = {0, 0, 0};
  int64_t x2[3] = {0, 0, 0};
  bool seeded = false;  // false until the first use or random-seed
};
struct OnlineState;

// Signature of a primitive written in C++. The VM checks the arity against
// PrimitiveInfo before calling, so fn may assume min <= argc <= max.
// args points into the VM stack; it stays valid until the primitive returns.
// args[-1] is the Primitive object itself, whose vals[1..] may carry data
// (see Interp::make_primitive_with_data): struct accessors use this.
using PrimFn = Value (*)(Interp& I, Value* args, int argc);

struct PrimitiveInfo {
  PrimFn fn;
  int16_t min_args;
  int16_t max_args;  // -1: any number
  uint16_t vm_op;    // nonzero: handled inside the VM loop (apply, values, call/cc...)
  uint16_t flags;
};

// Primitive flag: accepts #:keyword arguments (sort, ergo-do...), so the VM
// passes keywords through as ordinary arguments.
constexpr uint16_t kPrimKeywords = 1;
// Primitive flag: a pure constructor of an immutable value. Called with
// arguments that are all constants (or closures over no variables), the
// compiler calls it once at compile time and uses the result as a constant.
constexpr uint16_t kPrimFoldable = 2;

struct PrimDef {
  const char* name;
  PrimFn fn;
  int16_t min_args;
  int16_t max_args;
  uint16_t flags = 0;
};

// Well-known symbols, interned once.
struct WellKnown {
  Value quote, quasiquote, unquote, unquote_splicing, lambda, define, else_, arrow, dot, ellipsis, underscore;
  Value syntax_quote;
};

class Interp : public RootScanner {
 public:
  Interp();
  ~Interp() override;
  Interp(const Interp&) = delete;
  Interp& operator=(const Interp&) = delete;

  Heap heap;
  SymbolTable symbols;
  WellKnown sym{};

  // --- the running thread's VM ---
  Vm& vm() { return *current_->vm; }

  // --- threads (see online/gil.hpp) ---
  Gil gil;
  ThreadContext& current_thread() { return *current_; }
  ThreadContext& main_thread() { return main_thread_; }
  void set_current_thread(ThreadContext* t) { current_ = t; }
  // Set (from any thread) to make the main thread stop at its next safe
  // point or blocking wait: a user break (Ctrl-C). See request_break in
  // online/interrupts.hpp, which also wakes the main thread.
  std::atomic<int> break_requested{0};
  // Pending events for safe points (kill-thread requests not yet handled).
  std::atomic<int> attention{0};
  // Called by the VM at a safe point when another thread waits for the GIL,
  // a break is pending or a step budget is set (attention is then kept up).
  void safe_point();

  // --- the step budget (fuel) ---
  // With a budget of n steps, the n+1-th safe point reached (a procedure
  // entered or a loop iteration through the slow path of the VM's call, a
  // macro expanded) throws OutOfFuel, which Scheme handlers cannot catch:
  // the evaluation ends at the Engine, and every later one too until the
  // budget is set again. The check costs nothing without a budget: the
  // budget keeps `attention` raised, so only the safe points' slow path
  // (taken anyway for breaks and thread switches) counts.
  void set_fuel(uint64_t steps);
  void clear_fuel();
  bool fuel_limited() const { return fuel_limited_; }
  uint64_t fuel_left() const { return fuel_left_; }

  // --- bounds on runaway input (core/limits.hpp) ---
  Limits limits;
  // True when the running thread's C++ stack is nearly used up (past its
  // ThreadStack::recursion_limit): C++ code that recurses over nested input
  // (the analyzer, code generation, nested VM runs) checks it and raises an
  // error instead of overflowing the stack.
  bool native_stack_low() const {
    const char* sp = static_cast<const char*>(__builtin_frame_address(0));
    const char* lim = static_cast<const char*>(current_->stack.recursion_limit);
    // Only on the stack the bounds describe (an Engine may be used from
    // another thread than the one that made it).
    return lim && sp < lim && sp + kNativeStackReserve >= lim;
  }
  Compiler& compiler() { return *compiler_; }

  // --- globals ---
  Value intern(std::string_view name) { return symbols.intern(name); }
  Value global_cell(std::string_view name) { return symbols.global_cell(intern(name)); }
  void define_global(std::string_view name, Value v);
  Value global_value(std::string_view name);  // kUndefined when unbound
  Value define_primitive(std::string_view name, PrimFn fn, int min_args, int max_args, uint16_t flags = 0,
                         uint16_t vm_op = 0);
  // A primitive object not bound to any global.
  Value make_primitive_object(std::string_view name, PrimFn fn, int min_args, int max_args, uint16_t flags,
                              uint16_t vm_op);
  // A primitive carrying data Values (read back with primitive_data).
  Value make_primitive_with_data(std::string_view name, PrimFn fn, int min_args, int max_args,
                                 std::initializer_list<Value> data);
  // The builtin registered under name (immune to user redefinition).
  Value builtin(std::string_view name) const;
  // Store into a global cell (define: may replace a macro; set!: plain store).
  void define_global_cell(Value cell, Value v);
  void set_global(Value cell, Value v);
  [[noreturn]] void throw_undefined_global(Value symbol);
  void define_primitives(const PrimDef* defs, size_t n);
  template <size_t N>
  void define_primitives(const PrimDef (&defs)[N]) { define_primitives(defs, N); }

  // --- evaluation ---
  // Compile and run one datum at top level (a top-level begin is spliced, so
  // macros it defines apply to its later forms).
  Value eval(Value datum);
  // Apply a procedure from C++ (nests a VM run).
  Value apply(Value proc, const Value* args, int argc);
  Value call0(Value proc) { return apply(proc, nullptr, 0); }
  Value call1(Value proc, Value a) { return apply(proc, &a, 1); }
  Value call2(Value proc, Value a, Value b) { Value v[2] = {a, b}; return apply(proc, v, 2); }
  // Read and evaluate every datum of a file; the value of the last one.
  Value load_file(const std::string& path);
  // Read and evaluate every datum of a string.
  Value eval_string(std::string_view text, std::string_view source_name = "string");

  // --- source files (for SrcLoc) ---
  uint32_t file_id(const std::string& path);
  const std::string& file_name(uint32_t id) const;
  std::string format_srcloc(SrcLoc loc) const;
  // The directory of the file being loaded, for include and load.
  std::vector<std::string> load_dirs;

  // --- ports ---
  Value current_output();
  Value current_error();
  Value current_input();
  Port& output_port();  // the C++ Port behind current_output()
  Port& error_port();
  Value stdout_port, stderr_port, stdin_port;  // rooted via interp roots
  Value param_current_output, param_current_error, param_current_input;  // Parameter objects

  // --- allocation helpers ---
  Value make_string(std::string_view utf8);
  Value make_string(std::u32string_view s);
  Value make_string_filled(size_t n, char32_t c);
  Value make_vector(size_t n, Value fill);
  Value make_bytes(size_t n);
  Value make_box(Value v);
  Value make_values(const Value* v, size_t n);  // one value: returns it
  Value list(std::initializer_list<Value> xs);
  Value list_from(const Value* xs, size_t n, Value tail = kNull);
  Value make_native(void* ptr, void (*finalize)(void*), const char* kind, uint32_t nvals = 0, Type type = Type::Native);

  // --- macros and the compiler's needs ---
  Value expand_macro(Value macro, Value form, bool global);
  // (define-syntax name rhs) / (define-syntax-rule ...) / (define-macro ...):
  // the name and the Macro object.
  std::pair<Value, Value> local_macro_definition(Value form, Analyzer& A, Scope* s);
  // The forms of the files named by (include "file" ...).
  Value include_forms(Value form);
  // The inline opcode for a call of this global cell with argc arguments,
  // or OP_NOP (see vm/opcodes.hpp).
  uint8_t inline_op_for(Value cell, int argc) const;
  const Value* inline_originals() const { return inline_originals_; }
  Value make_regexp(Value source, bool pregexp);
  Value make_hash_literal(const std::string& kind, Value pairs);

  // --- printing hooks for extension types (ERGO programs...) ---
  PrintHook& print_hook(Type t) { return print_hooks_[size_t(t)]; }

  // --- struct types used by the runtime ---
  Value exn_type(ExnKind k) const { return exn_types_[int(k)]; }
  void set_exn_type(ExnKind k, Value t) { exn_types_[int(k)] = t; }
  Value make_exn(ExnKind k, std::string_view message);
  // Record where an exn was raised (its continuation-marks field) if unset.
  void annotate_exn(Value exn);
  // The procedure to call when a struct instance is applied, or #f.
  Value struct_procedure(Value s);
  // Message and location of an uncaught raised value, as the top level prints it.
  std::string describe_uncaught(Value payload);
  // "2", "at least 1", or "" when Racket shows no expectation (ranges).
  std::string arity_description(Value proc);

  // --- subsystems owned by the Interp (the ERGO engine, online state) ---
  struct Extension {
    virtual ~Extension() = default;
  };
  std::vector<std::unique_ptr<Extension>> extensions;  // destroyed before the heap

  // --- misc state ---
  std::vector<std::string> command_line_args;
  uint64_t gensym_counter = 0;
  // Set once set-cdr! changes a pair that list? had marked as the start of a
  // proper list: from then on list? ignores its marks (runtime/list_prims.cpp).
  bool list_memo_off = false;
  RandomState random_state;       // see runtime/random.cpp
  ErgoState* ergo = nullptr;      // owned, see ergo/
  OnlineState* online = nullptr;  // owned, see online/
  NativeTierApi* native_tier = nullptr;  // owned (an extension), see jit/; null when off
  // Values held by the Interp itself (ports, parameters, struct types...).
  RootedValues roots;

  // The root that keeps an in-flight SchemeError payload alive.
  RootedValue inflight;

  // Marks the Value members above (ports, parameters, exn types).
  void scan_roots(Heap& heap) override;

 private:
  bool fuel_limited_ = false;
  uint64_t fuel_left_ = 0;
  std::unique_ptr<Vm> vm_;  // the main thread's
  ThreadContext main_thread_;
  ThreadContext* current_ = &main_thread_;
  std::unordered_map<std::string, Value> builtins_;  // values also rooted via roots
  std::unordered_map<uint64_t, std::pair<uint8_t, int>> inline_by_symbol_;
  Value inline_originals_[256]{};
  PrintHook print_hooks_[size_t(Type::kCount)];
  std::unique_ptr<Compiler> compiler_;
  std::vector<std::string> files_;
  std::unordered_map<std::string, uint32_t> file_ids_;
  Value exn_types_[int(ExnKind::Break) + 1]{};
};

// The i-th data Value of the primitive being called (args as given to PrimFn).
inline Value primitive_data(const Value* args, int i) { return as_generic(args[-1])->vals[1 + i]; }

// Registration functions, one per runtime family (runtime/*.cpp).
void register_core_primitives(Interp& I);

}  // namespace ergo
