// interp.cpp — Interp construction, globals and primitives, extensions, files, allocation helpers, exns.
#include "core/interp.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/code.hpp"
#include "core/interrupts.hpp"
#include "core/utf8.hpp"

namespace ergo {

Interp::Interp() : symbols(heap), roots(heap), inflight(heap, kFalse) {
  heap.add_root_scanner(this);
  // The conservative scan covers the whole stack of the thread that creates
  // the Interp (the frame address is the fallback when it cannot be known).
  main_thread_.stack.base = __builtin_frame_address(0);
  init_thread_stack_bounds(main_thread_.stack);
  main_thread_.is_main = true;
  heap.add_thread_stack(&main_thread_.stack);
  gil.acquire(*this, main_thread_);

  sym.quote = intern("quote");
  sym.quasiquote = intern("quasiquote");
  sym.unquote = intern("unquote");
  sym.unquote_splicing = intern("unquote-splicing");
  sym.lambda = intern("lambda");
  sym.define = intern("define");
  sym.else_ = intern("else");
  sym.arrow = intern("=>");
  sym.dot = intern(".");
  sym.ellipsis = intern("...");
  sym.underscore = intern("_");
  sym.syntax_quote = intern("syntax");
}

Interp::~Interp() {
  while (!extensions_.empty()) extensions_.pop_back();  // the last installed first
  heap.remove_thread_stack(&main_thread_.stack);
  heap.remove_root_scanner(this);
}

void Interp::scan_roots(Heap& h) {
  h.mark_value(stdout_port);
  h.mark_value(stderr_port);
  h.mark_value(stdin_port);
  h.mark_value(param_current_output);
  h.mark_value(param_current_error);
  h.mark_value(param_current_input);
  for (Value t : exn_types_) h.mark_value(t);
  for (auto& [name, v] : builtins_) h.mark_value(v);
}

// ---------------------------------------------------------------------------
// Globals and primitives
// ---------------------------------------------------------------------------

void Interp::define_global(std::string_view name, Value v) { define_global_cell(global_cell(name), v); }

Value Interp::global_value(std::string_view name) { return cell_value(global_cell(name)); }

void Interp::define_global_cell(Value cell, Value v) { heap.store(cell.as_object(), &cell_value(cell), v); }

void Interp::set_global(Value cell, Value v) {
  if (cell.as_object()->has(kCellStoreHook) && hooks.store_hook) {
    hooks.store_hook(*this, cell, v);
    return;
  }
  heap.store(cell.as_object(), &cell_value(cell), v);
}

void Interp::install_extension(int slot, std::unique_ptr<Extension> e) {
  if (slot < 0 || slot >= kExtensionSlots || extension_slots_[slot]) {
    std::fprintf(stderr, "ergo: extension slot %d is not free\n", slot);
    std::abort();
  }
  extension_slots_[slot] = e.get();
  extensions_.push_back(std::move(e));
}

void Interp::throw_undefined_global(Value symbol) {
  if (hooks.undefined_global) hooks.undefined_global(*this, symbol);
  throw_exn(*this, ExnKind::Variable,
            std::string(symbol_name(symbol)) +
                ": undefined;\n cannot reference an identifier before its definition\n  in module: top-level");
}

Value Interp::make_primitive_object(std::string_view name, PrimFn fn, int min_args, int max_args, uint16_t flags,
                                    uint16_t vm_op) {
  Generic* g = heap.make_generic(Type::Primitive, 1, sizeof(PrimitiveInfo));
  g->vals[0] = intern(name);
  auto* info = reinterpret_cast<PrimitiveInfo*>(g->raw());
  info->fn = fn;
  info->min_args = int16_t(min_args);
  info->max_args = int16_t(max_args);
  info->vm_op = vm_op;
  info->flags = flags;
  return Value::object(g);
}

Value Interp::make_primitive_with_data(std::string_view name, PrimFn fn, int min_args, int max_args,
                                       std::initializer_list<Value> data) {
  Generic* g = heap.make_generic(Type::Primitive, uint32_t(1 + data.size()), sizeof(PrimitiveInfo));
  g->vals[0] = intern(name);
  size_t i = 1;
  for (Value d : data) g->vals[i++] = d;
  auto* info = reinterpret_cast<PrimitiveInfo*>(g->raw());
  info->fn = fn;
  info->min_args = int16_t(min_args);
  info->max_args = int16_t(max_args);
  info->vm_op = 0;
  info->flags = 0;
  return Value::object(g);
}

Value Interp::define_primitive(std::string_view name, PrimFn fn, int min_args, int max_args, uint16_t flags,
                               uint16_t vm_op) {
  Value p = make_primitive_object(name, fn, min_args, max_args, flags, vm_op);
  auto [it, fresh] = builtins_.try_emplace(std::string(name), p);
#ifndef NDEBUG
  if (!fresh) {
    std::fprintf(stderr, "ergo: the primitive %.*s is defined twice\n", int(name.size()), name.data());
    std::abort();
  }
#endif
  it->second = p;
  define_global(name, p);
  return p;
}

void Interp::define_primitives(const PrimDef* defs, size_t n) {
  for (size_t i = 0; i < n; ++i)
    define_primitive(defs[i].name, defs[i].fn, defs[i].min_args, defs[i].max_args, defs[i].flags);
}

Value Interp::builtin(std::string_view name) const {
  auto it = builtins_.find(name);
  if (it == builtins_.end()) return kFalse;
  return it->second;
}

// ---------------------------------------------------------------------------
// Threads
// ---------------------------------------------------------------------------

void Interp::set_fuel(uint64_t steps) {
  if (!fuel_limited_) attention.fetch_add(1);
  fuel_limited_ = true;
  fuel_left_ = steps;
}

void Interp::clear_fuel() {
  if (fuel_limited_) attention.fetch_sub(1);
  fuel_limited_ = false;
}

void Interp::safe_point() {
  if (fuel_limited_) {
    if (fuel_left_ == 0) throw OutOfFuel{};
    --fuel_left_;
  }
  if (current_ == &main_thread_) {
    int b = break_requested.exchange(0);
    if (b >= kBreakSignalBase) exit_on_signal(*this, b - kBreakSignalBase);
    if (b) throw_exn(*this, ExnKind::Break, "user break");
  }
  if (current_->kill_requested) throw ThreadKilled{};
  if (gil.waiting() > 0) gil.maybe_yield(*this, *current_);
}

// ---------------------------------------------------------------------------
// Files and locations
// ---------------------------------------------------------------------------

uint32_t Interp::file_id(const std::string& path) {
  auto it = file_ids_.find(path);
  if (it != file_ids_.end()) return it->second;
  files_.push_back(path);
  uint32_t id = uint32_t(files_.size());  // ids start at 1
  file_ids_.emplace(path, id);
  return id;
}

const std::string& Interp::file_name(uint32_t id) const {
  static const std::string unknown;
  if (id == 0 || id > files_.size()) return unknown;
  return files_[id - 1];
}

std::string Interp::format_srcloc(SrcLoc loc) const {
  if (!loc.known()) return {};
  const std::string& f = file_name(loc.file);
  if (f.empty()) return {};
  return f + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

// ---------------------------------------------------------------------------
// Ports
// ---------------------------------------------------------------------------

Value Interp::current_output() { return as_generic(param_current_output)->vals[0]; }
Value Interp::current_error() { return as_generic(param_current_error)->vals[0]; }
Value Interp::current_input() { return as_generic(param_current_input)->vals[0]; }

void exit_on_signal(Interp& I, int signo) {
  if (I.hooks.flush_standard_output) I.hooks.flush_standard_output(I);
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(128 + signo);
}

// ---------------------------------------------------------------------------
// Allocation helpers
// ---------------------------------------------------------------------------

Value Interp::make_string(std::u32string_view s) {
  Generic* g = heap.make_generic(Type::String, 0, uint32_t(s.size() * 4));
  // an empty view's data() may be null, which memcpy must not be given
  if (!s.empty()) std::memcpy(g->raw(), s.data(), s.size() * 4);
  return Value::object(g);
}

Value Interp::make_string(std::string_view utf8) { return make_string(std::u32string_view(utf8_decode(utf8))); }

Value Interp::make_string_filled(size_t n, char32_t c) {
  Generic* g = heap.make_generic(Type::String, 0, uint32_t(n * 4));
  auto* d = reinterpret_cast<char32_t*>(g->raw());
  for (size_t i = 0; i < n; ++i) d[i] = c;
  return Value::object(g);
}

Value Interp::make_vector(size_t n, Value fill) {
  Generic* g = heap.make_generic(Type::Vector, uint32_t(n), 0);
  for (size_t i = 0; i < n; ++i) g->vals[i] = fill;
  return Value::object(g);
}

Value Interp::make_bytes(size_t n) { return Value::object(heap.make_generic(Type::Bytes, 0, uint32_t(n))); }

Value Interp::make_box(Value v) {
  Generic* g = heap.make_generic(Type::Box, 1, 0);
  g->vals[0] = v;
  return Value::object(g);
}

Value Interp::make_values(const Value* v, size_t n) {
  if (n == 1) return v[0];
  Generic* g = heap.make_generic(Type::Values, uint32_t(n), 0);
  for (size_t i = 0; i < n; ++i) g->vals[i] = v[i];
  return Value::object(g);
}

Value Interp::list(std::initializer_list<Value> xs) { return list_from(xs.begin(), xs.size()); }

Value Interp::list_from(const Value* xs, size_t n, Value tail) {
  Value l = tail;
  for (size_t i = n; i-- > 0;) l = heap.cons(xs[i], l);
  return l;
}

Value Interp::make_native(void* ptr, void (*finalize)(void*), const char* kind, uint32_t nvals, Type type) {
  Generic* g = heap.make_generic(type, nvals, sizeof(NativeSlot));
  auto* slot = reinterpret_cast<NativeSlot*>(g->raw());
  slot->ptr = ptr;
  slot->finalize = finalize;
  slot->kind = kind;
  if (finalize) heap.register_finalizer(g);
  return Value::object(g);
}

// ---------------------------------------------------------------------------
// Exceptions
// ---------------------------------------------------------------------------

// An exn is an instance of its struct type (layout: data/structs.hpp):
// vals [type, message, continuation marks].
Value Interp::make_exn(ExnKind k, std::string_view message) {
  Value msg = make_string(message);
  Generic* g = heap.make_generic(Type::Struct, 3, 0);
  g->vals[0] = exn_type(k);
  g->vals[1] = msg;
  g->vals[2] = kFalse;
  return Value::object(g);
}

void Interp::annotate_exn(Value exn) {
  for (auto annotate : hooks.exn_annotators) annotate(*this, exn);
}

namespace {

// " plus an argument with keyword #:k", " plus optional arguments with
// keywords #:a, #:b, and #:c": Racket's wording for one group of keywords
// (names sorted), or "" when the group is empty.
std::string keyword_group(std::vector<std::string_view> names, bool optional) {
  if (names.empty()) return "";
  std::sort(names.begin(), names.end());
  std::string s = " plus ";
  s += names.size() == 1 ? (optional ? "an optional argument with keyword " : "an argument with keyword ")
                         : (optional ? "optional arguments with keywords " : "arguments with keywords ");
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += names.size() == 2 ? " and " : (i + 1 == names.size() ? ", and " : ", ");
    s += "#:";
    s += names[i];
  }
  return s;
}

}  // namespace

std::string Interp::arity_description(Value proc) {
  if (is_closure(proc)) {
    Value code = closure_code(proc);
    const CodeInfo* ci = code_info(code);
    std::string positional = ci->rest ? "at least " + std::to_string(ci->nreq)
                             : ci->nopt ? std::string(ci->nkeys ? "a different number" : "")
                                        : std::to_string(ci->nreq);
    if (ci->nkeys == 0) return positional;
    // A procedure with keywords: Racket names the keywords it takes.
    Value names = as_generic(code)->vals[kCodeKeywords];
    Value required = as_generic(code)->vals[kCodeKeyRequired];
    std::vector<std::string_view> req, opt;
    for (int k = 0; k < ci->nkeys; ++k)
      (vector_data(required)[k].is_true() ? req : opt).push_back(keyword_name(vector_data(names)[k]));
    return positional + keyword_group(req, false) + keyword_group(opt, true);
  }
  if (is_primitive(proc)) {
    auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(proc)->raw());
    if (info->max_args < 0) return "at least " + std::to_string(info->min_args);
    if (info->max_args != info->min_args) return "";
    return std::to_string(info->min_args);
  }
  if (is_type(proc, Type::Parameter)) return "";
  return "";
}

}  // namespace ergo
