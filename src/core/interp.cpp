// interp.cpp — Interp construction, globals, evaluation entry points, allocation helpers.
#include "core/interp.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "compile/analyzer.hpp"
#include "core/code.hpp"
#include "compile/compiler.hpp"
#include "ergo/bat.hpp"
#include "ergo/ergo.hpp"
#include "expand/macros.hpp"
#include "jit/native_tier.hpp"
#include "online/online_run.hpp"
#include "online/tcp.hpp"
#include "online/threads.hpp"
#include "core/embedded.hpp"
#include "core/interrupts.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"
#include "data/hash.hpp"
#include "data/port.hpp"
#include "data/structs.hpp"
#include "compile/opcodes.hpp"
#include <cstdlib>
#include "vm/vm.hpp"

namespace ergo {

namespace {

size_t default_stack_bytes() {
  // 512 MB of address space (committed only as it is used): room for some
  // ten million nested non-tail calls, while a runaway recursion stops with
  // an error in seconds rather than exhausting the machine. ERGO_STACK_MB
  // overrides it.
  size_t mb = 512;
  if (const char* env = std::getenv("ERGO_STACK_MB")) {
    long v = std::strtol(env, nullptr, 10);
    if (v >= 16) mb = size_t(v);
  }
  return mb << 20;
}

std::string dirname_of(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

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

  vm_ = std::make_unique<Vm>(*this, default_stack_bytes());
  main_thread_.vm = vm_.get();
  compiler_ = std::make_unique<Compiler>(*this);

  // Standard ports.
  stdout_port = make_port_object(*this, new FdPort("stdout", 1, Port::kOutput, false));
  stderr_port = make_port_object(*this, new FdPort("stderr", 2, Port::kOutput, false, true));
  stdin_port = make_port_object(*this, new FdPort("stdin", 0, Port::kInput, false));
  for (Value p : {stdout_port, stderr_port, stdin_port}) port_of(p)->set_blocking(this);
  // As in Racket: standard output is line-buffered on a terminal, and
  // writing to standard error first flushes standard output.
  auto* out = static_cast<FdPort*>(port_of(stdout_port));
  out->set_line_buffered(out->is_terminal());
  static_cast<FdPort*>(port_of(stderr_port))->set_flush_first(out);
  auto make_param = [&](Value v) {
    Generic* g = heap.make_generic(Type::Parameter, 2, 0);
    g->vals[0] = v;
    g->vals[1] = kFalse;
    return Value::object(g);
  };
  param_current_output = make_param(stdout_port);
  param_current_error = make_param(stderr_port);
  param_current_input = make_param(stdin_port);

  register_core_primitives(*this);
  register_ergo(*this);
  register_thread_primitives(*this);
  register_tcp_primitives(*this);
  register_online_run(*this);
  register_native_tier(*this);
  for (auto& ip : kInlinePrims) {
    Value p = builtin(ip.name);
    inline_originals_[ip.op] = p;
    inline_by_symbol_[intern(ip.name).bits()] = {uint8_t(ip.op), ip.nargs};
  }
  for (auto& lib : embedded_libraries()) eval_string(lib.text, lib.name);
}

Interp::~Interp() {
  if (stdout_port.is_object()) port_of(stdout_port)->flush();
  if (stderr_port.is_object()) port_of(stderr_port)->flush();
  extensions.clear();
  compiler_.reset();
  vm_.reset();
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
  // set! of a fluent during a search is undone on backtracking, like any
  // change of the state.
  if (cell.as_object()->has(kCellFluent) && ergo) {
    ergo->set_fluent(cell, v);
    return;
  }
  heap.store(cell.as_object(), &cell_value(cell), v);
}

void Interp::throw_undefined_global(Value symbol) {
  if (ergo && ergo->hidden_fluent(symbol))
    throw_exn(*this, ExnKind::Fail,
              std::string(symbol_name(symbol)) +
                  ": a fluent read outside a knowledge form; after define-states it has a value in each "
                  "possible state: ask with known?, possible-values or belief");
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
  builtins_[std::string(name)] = p;
  define_global(name, p);
  return p;
}

void Interp::define_primitives(const PrimDef* defs, size_t n) {
  for (size_t i = 0; i < n; ++i)
    define_primitive(defs[i].name, defs[i].fn, defs[i].min_args, defs[i].max_args, defs[i].flags);
}

Value Interp::builtin(std::string_view name) const {
  auto it = builtins_.find(std::string(name));
  if (it == builtins_.end()) return kFalse;
  return it->second;
}

uint8_t Interp::inline_op_for(Value cell, int argc) const {
  auto it = inline_by_symbol_.find(cell_symbol(cell).bits());
  if (it == inline_by_symbol_.end() || it->second.second != argc) return OP_NOP;
  if (cell_value(cell) != inline_originals_[it->second.first]) return OP_NOP;
  return it->second.first;
}

// ---------------------------------------------------------------------------
// Evaluation
// ---------------------------------------------------------------------------

Value Interp::apply(Value proc, const Value* args, int argc) { return current_->vm->apply(proc, args, argc); }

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

Value Interp::eval(Value datum) {
  RootedValue keep(heap, datum);
  compiler_->reject_cyclic_code(datum);
  for (size_t steps = 0;; ++steps) {
    bool expanded = false;
    if (steps >= limits.macro_expansion_depth) compiler_->expansion_too_deep(datum);
    Value form = compiler_->expand_once(datum, &expanded);
    if (expanded) {
      datum = form;
      keep.set(datum);
      continue;
    }
    break;
  }
  if (is_pair(datum) && car(datum) == intern("begin") && compiler_->special_form(intern("begin"))) {
    Value result = kVoid;
    RootedValue rest(heap, cdr(datum));
    for (Value l = cdr(datum); is_pair(l); l = cdr(l)) {
      rest.set(l);
      result = eval(car(l));
    }
    return result;
  }
  Value thunk = compiler_->compile_toplevel(datum);
  return apply(thunk, nullptr, 0);
}

Value Interp::eval_string(std::string_view text, std::string_view source_name) {
  uint32_t fid = file_id(std::string(source_name));
  StringInputPort port{std::string(text), std::string(source_name)};
  Reader r(*this, port, fid);
  Value result = kVoid;
  for (;;) {
    Value d = r.read();
    if (d.is_eof()) break;
    result = eval(d);
  }
  return result;
}

Value Interp::load_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    throw_exn(*this, ExnKind::Filesystem,
              "open-input-file: cannot open input file\n  path: " + path + "\n  system error: No such file or directory; errno=2");
  }
  std::stringstream ss;
  ss << f.rdbuf();
  load_dirs.push_back(dirname_of(path));
  struct Pop {
    std::vector<std::string>& v;
    ~Pop() { v.pop_back(); }
  } pop{load_dirs};
  uint32_t fid = file_id(path);
  StringInputPort port{ss.str(), path};
  Reader r(*this, port, fid);
  Value result = kVoid;
  for (;;) {
    Value d = r.read();
    if (d.is_eof()) break;
    result = eval(d);
  }
  return result;
}

Value Interp::include_forms(Value form) {
  SrcLoc loc = Compiler::location_of(form);
  std::string base = loc.known() ? dirname_of(file_name(loc.file)) : (load_dirs.empty() ? "." : load_dirs.back());
  RootedValues all(heap);
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) {
    Value f = car(l);
    if (!is_string(f)) compiler_->syntax_error(form, "bad syntax (not a path string)");
    std::string rel = utf8_encode(std::u32string_view(string_data(f), string_length(f)));
    // A file named without a directory includes its neighbours by their
    // bare names (as Racket's complete paths have no "./" there).
    bool bare = loc.known() && file_name(loc.file).find('/') == std::string::npos;
    std::string path = !rel.empty() && rel[0] == '/' ? rel : bare ? rel : base + "/" + rel;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::string where = format_srcloc(loc);
      throw_exn(*this, ExnKind::Filesystem,
                (where.empty() ? "" : where + ": ") + "include: cannot open file\n  path: " + path);
    }
    std::stringstream ss;
    ss << in.rdbuf();
    StringInputPort port{ss.str(), path};
    Reader r(*this, port, file_id(path));
    for (;;) {
      Value d = r.read();
      if (d.is_eof()) break;
      all.push_back(d);
    }
  }
  return list_from(all.vec().data(), all.size());
}

// ---------------------------------------------------------------------------
// Macros
// ---------------------------------------------------------------------------

Value Interp::expand_macro(Value macro, Value form, bool) { return expand_macro_use(*this, macro, form); }

std::pair<Value, Value> Interp::local_macro_definition(Value form, Analyzer& A, Scope* s) {
  return macro_definition(*this, A, form, s);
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
Port& Interp::output_port() { return *port_of(current_output()); }

void exit_on_signal(Interp& I, int signo) {
  port_of(I.stdout_port)->flush();
  port_of(I.stderr_port)->flush();
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(128 + signo);
}
Port& Interp::error_port() { return *port_of(current_error()); }

// ---------------------------------------------------------------------------
// Allocation helpers
// ---------------------------------------------------------------------------

Value Interp::make_string(std::u32string_view s) {
  Generic* g = heap.make_generic(Type::String, 0, uint32_t(s.size() * 4));
  std::memcpy(g->raw(), s.data(), s.size() * 4);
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

Value Interp::make_hash_literal(const std::string& kind, Value pairs) {
  HashKind k = kind == "hasheq" ? HashKind::Eq : kind == "hasheqv" ? HashKind::Eqv : HashKind::Equal;
  Value h = make_hash_table(*this, k, false);
  for (Value l = pairs; is_pair(l); l = cdr(l)) {
    Value p = car(l);
    if (is_pair(p)) hash_put(*this, h, car(p), cdr(p));
  }
  return h;
}

// ---------------------------------------------------------------------------
// Exceptions
// ---------------------------------------------------------------------------

Value Interp::make_exn(ExnKind k, std::string_view message) {
  Value fields[2] = {make_string(message), kFalse};
  return make_struct(*this, exn_type(k), fields, 2);
}

// An exn's continuation-marks field holds an opaque object that prints as
// #<continuation-mark-set>, like Racket's; its one Value is the list of the
// source locations (strings, innermost first) where the exn was raised.
static constexpr const char* kMarkSetKind = "continuation-mark-set";

static Value make_mark_set(Interp& I, Value locations) {
  Value m = I.make_native(nullptr, nullptr, kMarkSetKind, 1);
  I.heap.store(m.as_object(), &as_generic(m)->vals[0], locations);
  return m;
}

static bool is_mark_set(Value v) {
  if (!is_type(v, Type::Native) || as_generic(v)->nvals != 1) return false;
  const char* kind = reinterpret_cast<const NativeSlot*>(as_generic(v)->raw())->kind;
  return kind && std::strcmp(kind, kMarkSetKind) == 0;
}

void Interp::annotate_exn(Value exn) {
  if (ergo) ergo->add_context(exn);
  if (!is_type(exn, Type::Struct) || !struct_is_a(exn, exn_type(ExnKind::Fail))) {
    if (!is_type(exn, Type::Struct) || struct_nfields(exn) < 2) return;
  }
  if (struct_nfields(exn) < 2 || !struct_fields(exn)[1].is_false()) return;
  // Innermost first; frames in the embedded libraries (lib/ergo) are left
  // out so that the location names the user's code.
  auto frames = vm().backtrace(16);
  SrcLoc here = vm().current_location();
  frames.insert(frames.begin(), here);
  RootedValues locs(heap);
  for (auto& f : frames) {
    std::string s = format_srcloc(f);
    if (s.empty() || s.rfind("ergo/", 0) == 0) continue;
    locs.push_back(make_string(s));
  }
  Value marks = make_mark_set(*this, list_from(locs.vec().data(), locs.size()));
  heap.store(exn.as_object(), &struct_fields(exn)[1], marks);
}

Value Interp::struct_procedure(Value s) {
  Value st = struct_type_of(s);
  for (; is_type(st, Type::StructType); st = as_generic(st)->vals[kStSuper]) {
    Value p = as_generic(st)->vals[kStProcedure];
    if (!p.is_false() && !p.is_empty_slot()) return p;
  }
  return kFalse;
}

std::string Interp::arity_description(Value proc) {
  if (is_closure(proc)) {
    const CodeInfo* ci = code_info(closure_code(proc));
    if (ci->rest) return "at least " + std::to_string(ci->nreq);
    if (ci->nopt) return "";
    return std::to_string(ci->nreq);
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

std::string Interp::describe_uncaught(Value payload) {
  std::string msg;
  std::string where;
  if (is_type(payload, Type::Struct) && struct_nfields(payload) >= 2 && is_string(struct_fields(payload)[0]) &&
      struct_is_a(payload, exn_type(ExnKind::Fail))) {
    Value m = struct_fields(payload)[0];
    msg = utf8_encode(std::u32string_view(string_data(m), string_length(m)));
    Value marks = struct_fields(payload)[1];
    if (is_mark_set(marks)) marks = as_generic(marks)->vals[0];
    if (is_pair(marks) && is_string(car(marks))) {
      Value w = car(marks);
      where = utf8_encode(std::u32string_view(string_data(w), string_length(w)));
    }
  } else if (is_type(payload, Type::Struct) && struct_nfields(payload) >= 1 && is_string(struct_fields(payload)[0])) {
    Value m = struct_fields(payload)[0];
    msg = utf8_encode(std::u32string_view(string_data(m), string_length(m)));
  } else {
    msg = "uncaught exception: " + print_to_string(*this, payload, PrintStyle::Print);
  }
  // Syntax and read errors carry their location in the message already.
  bool located = is_type(payload, Type::Struct) && (struct_is_a(payload, exn_type(ExnKind::Syntax)) ||
                                                    struct_is_a(payload, exn_type(ExnKind::Read)));
  if (!where.empty() && !located) return where + ": " + msg;
  return msg;
}

}  // namespace ergo
