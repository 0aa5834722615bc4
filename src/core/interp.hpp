// interp.hpp — Interp: the one object that owns all interpreter state.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/gil.hpp"
#include "core/heap.hpp"
#include "core/limits.hpp"
#include "core/symbols.hpp"

namespace ergo {

class Vm;
class Compiler;
class NativeTierApi;
// Racket's three printing styles (the printer is print/printer.hpp).
enum class PrintStyle {
  Display,  // (display v): strings and characters raw
  Write,    // (write v): readable data
  Print,    // (print v): the REPL style, quoting data that needs it: '(a "b")
};
using PrintHook = std::function<void(Interp&, std::string&, Value, PrintStyle)>;

// State of the pseudo-random generator behind `random` (runtime/random.cpp:
// MRG32k3a, two components of three 32-bit values each).
struct RandomState {
  int64_t x1[3] = {0, 0, 0};
  int64_t x2[3] = {0, 0, 0};
  bool seeded = false;  // false until the first use or random-seed
};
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

// What the core asks of the evaluator that runs a thread's Scheme code. The
// VM (vm/vm.hpp) is the one implementation; the core names no layer above it.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Call proc with args from C++; its value (a Values object for several).
  virtual Value apply(Value proc, const Value* args, int argc) = 0;
};

// How the layers above attach to the core. The core calls these; the
// installers of the layers set them (see core/install.hpp):
//   store_hook     set! of a global cell flagged kCellStoreHook goes here
//                  instead of the plain store (ERGO: fluent changes go on
//                  the trail of the search, to be undone on backtracking)
//   exn_annotators run, in order, on every exn the VM raises from C++
//                  before handlers see it (the VM: where it was raised;
//                  ERGO: the action being evaluated)
//   show_value     how error messages show a value (the printer's print
//                  style; Racket's error value->string handler)
//   flush_standard_output  flush the standard output and error ports (the
//                  data layer's), before the process exits on a signal
//   undefined_global  may raise a more telling error than "undefined" for
//                  a read of a global without a value (ERGO: a fluent read
//                  outside a knowledge form after define-states)
struct CoreHooks {
  void (*store_hook)(Interp& I, Value cell, Value v) = nullptr;
  std::vector<void (*)(Interp& I, Value exn)> exn_annotators;
  std::string (*show_value)(Interp& I, Value v, PrintStyle style) = nullptr;
  void (*flush_standard_output)(Interp& I) = nullptr;
  void (*undefined_global)(Interp& I, Value symbol) = nullptr;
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

  // --- the layers above: hooks, the compiler, extensions ---
  CoreHooks hooks;
  // The front end's compiler (front/compiler.hpp), set by its installer.
  Compiler& compiler() { return *compiler_; }
  void set_compiler(Compiler* c) { compiler_ = c; }
  // State a layer above keeps in the Interp: an Extension in a slot that
  // the layer numbers in its own header, after the slots of the layers
  // below it (kFirstExtensionSlot here). The Interp owns it and destroys
  // the extensions in the reverse order of their installation, before the
  // heap.
  struct Extension {
    virtual ~Extension() = default;
  };
  static constexpr int kFirstExtensionSlot = 0;
  static constexpr int kExtensionSlots = 16;
  Extension* extension(int slot) const { return extension_slots_[slot]; }
  // Install e in a free slot (an error if taken) and own it.
  void install_extension(int slot, std::unique_ptr<Extension> e);
  // Own e without a slot (state reached otherwise, such as the compiler).
  void own_extension(std::unique_ptr<Extension> e) { extensions_.push_back(std::move(e)); }

  // --- globals ---
  Value intern(std::string_view name) { return symbols.intern(name); }
  Value global_cell(std::string_view name) { return symbols.global_cell(intern(name)); }
  void define_global(std::string_view name, Value v);
  Value global_value(std::string_view name);  // kUndefined when unbound
  // Define a builtin: a primitive bound to the global `name` and recorded
  // as the builtin of that name. A name is defined once: a second definition
  // is an error in debug builds (two layers or families claiming one name).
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
  // set!: the plain store, or hooks.store_hook for a kCellStoreHook cell.
  void set_global(Value cell, Value v);
  [[noreturn]] void throw_undefined_global(Value symbol);
  void define_primitives(const PrimDef* defs, size_t n);
  template <size_t N>
  void define_primitives(const PrimDef (&defs)[N]) { define_primitives(defs, N); }

  // --- evaluation ---
  // Apply a procedure from C++ (nests a run of the current thread's evaluator).
  Value apply(Value proc, const Value* args, int argc) { return current_->evaluator->apply(proc, args, argc); }
  Value call0(Value proc) { return apply(proc, nullptr, 0); }
  Value call1(Value proc, Value a) { return apply(proc, &a, 1); }
  Value call2(Value proc, Value a, Value b) { Value v[2] = {a, b}; return apply(proc, v, 2); }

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

  // --- printing hooks for extension types (ERGO programs...) ---
  PrintHook& print_hook(Type t) { return print_hooks_[size_t(t)]; }

  // --- struct types used by the runtime ---
  Value exn_type(ExnKind k) const { return exn_types_[int(k)]; }
  void set_exn_type(ExnKind k, Value t) { exn_types_[int(k)] = t; }
  Value make_exn(ExnKind k, std::string_view message);
  // Run hooks.exn_annotators on a raised value.
  void annotate_exn(Value exn);
  // "2", "at least 1", or "" when Racket shows no expectation (ranges).
  std::string arity_description(Value proc);

  // --- misc state ---
  std::vector<std::string> command_line_args;
  uint64_t gensym_counter = 0;
  // Set once set-cdr! changes a pair that list? had marked as the start of a
  // proper list: from then on list? ignores its marks (runtime/list_prims.cpp).
  bool list_memo_off = false;
  RandomState random_state;       // see runtime/random.cpp
  // The native tier (vm/native_abi.hpp; installed by src/jit), or null when off.
  NativeTierApi* native_tier = nullptr;
  // Values held by the Interp itself (ports, parameters, struct types...).
  RootedValues roots;

  // The root that keeps an in-flight SchemeError payload alive.
  RootedValue inflight;

  // Marks the Value members above (ports, parameters, exn types).
  void scan_roots(Heap& heap) override;

 private:
  bool fuel_limited_ = false;
  uint64_t fuel_left_ = 0;
  ThreadContext main_thread_;
  ThreadContext* current_ = &main_thread_;
  StringMap<Value> builtins_;  // values also rooted via roots
  PrintHook print_hooks_[size_t(Type::kCount)];
  Compiler* compiler_ = nullptr;  // owned as an extension
  Extension* extension_slots_[kExtensionSlots]{};
  std::vector<std::unique_ptr<Extension>> extensions_;  // in installation order
  std::vector<std::string> files_;
  std::unordered_map<std::string, uint32_t> file_ids_;
  Value exn_types_[int(ExnKind::Break) + 1]{};
};

// v as error messages show it (hooks.show_value; "#<value>" without a printer).
std::string show_value(Interp& I, Value v, PrintStyle style = PrintStyle::Print);

// The i-th data Value of the primitive being called (args as given to PrimFn).
inline Value primitive_data(const Value* args, int i) { return as_generic(args[-1])->vals[1 + i]; }

}  // namespace ergo
