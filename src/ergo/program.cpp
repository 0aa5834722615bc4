// program.cpp — building ERGO program nodes: the constructors behind :act, :begin, :choose...
#include "ergo/program.hpp"

#include "core/code.hpp"

#include "ergo/bat.hpp"
#include "print/printer.hpp"
#include "data/port.hpp"
#include "vm/vm.hpp"

namespace ergo {

Value make_program(Interp& I, ProgKind kind, Value name, std::initializer_list<Value> ops) {
  Generic* g = I.heap.make_generic(kTypeProgramNode, uint32_t(1 + ops.size()), 0);
  g->set_payload(uint64_t(kind));
  g->vals[0] = name;
  uint32_t i = 1;
  for (Value v : ops) g->vals[i++] = v;
  return Value::object(g);
}

Value make_program1(Interp& I, ProgKind kind, Value name, Value proc) {
  // The closure the form made is named by the node's own name (the same
  // uninterned symbol, see program_forms.cpp); marked once, it stays this
  // kind of node.
  if (is_symbol(name) && is_closure(proc) && code_name(closure_code(proc)) == name) {
    Object* o = proc.as_object();
    if (!o->has(kClosureIsProgram)) {
      o->set_payload(uint64_t(kind));
      o->set(kClosureIsProgram);
    }
    if (prog_kind(proc) == kind) return proc;
  }
  return make_program(I, kind, name, {proc});
}

Value prog_name(Value p) {
  if (as_generic(p)->type() == Type::Closure) return code_name(closure_code(p));
  return as_generic(p)->vals[0];
}

Value make_seq(Interp& I, Value p1, Value p2, bool atomic) {
  return make_program(I, ProgKind::Seq, prog_name(p1), {p1, p2, Value::boolean(atomic)});
}

void check_program(Interp& I, const char* who, Value v) {
  if (!is_program(v)) throw_wrong_type(I, who, "ERGO program", v);
}

Value program_nil(Interp& I) { return I.global_value("%ergo-nil"); }
Value program_fail(Interp& I) { return I.global_value("%ergo-fail"); }

namespace {

// The name argument of the constructors is the last one.
Value name_arg(Value* a, int n) { return a[n - 1]; }

void check_procedure(Interp& I, const char* who, Value v) {
  if (!(is_closure(v) || is_primitive(v) || is_type(v, Type::CaseLambda)))
    throw_wrong_type(I, who, "procedure?", v);
}

#define ONE_THUNK(fname, kind, who)                     \
  Value fname(Interp& I, Value* a, int n) {             \
    check_procedure(I, who, a[0]);                      \
    return make_program1(I, kind, name_arg(a, n), a[0]); \
  }
ONE_THUNK(p_test, ProgKind::Test, ":test")
ONE_THUNK(p_act, ProgKind::Act, ":act")
ONE_THUNK(p_pre, ProgKind::Pre, ":>>")
ONE_THUNK(p_post, ProgKind::Post, ":<<")
ONE_THUNK(p_delay, ProgKind::Delay, ":let")
ONE_THUNK(p_star, ProgKind::Star, ":star")
ONE_THUNK(p_search, ProgKind::Search, ":search")
#undef ONE_THUNK

Value p_if(Interp& I, Value* a, int n) { return make_program1(I, ProgKind::If, name_arg(a, n), a[0]); }
Value p_when(Interp& I, Value* a, int n) { return make_program1(I, ProgKind::When, name_arg(a, n), a[0]); }
Value p_unless(Interp& I, Value* a, int n) { return make_program1(I, ProgKind::Unless, name_arg(a, n), a[0]); }
Value p_for_all(Interp& I, Value* a, int n) {
  return make_program(I, ProgKind::ForAll, name_arg(a, n), {a[0], a[1]});
}
Value p_for_some(Interp& I, Value* a, int n) {
  return make_program(I, ProgKind::ForSome, name_arg(a, n), {a[0], a[1], kFalse});
}
// (%p-for-some-act list-thunk body name): a :for-some whose body is just (:act v)
Value p_for_some_act(Interp& I, Value* a, int n) {
  return make_program(I, ProgKind::ForSome, name_arg(a, n), {a[0], a[1], kTrue});
}
Value p_while(Interp& I, Value* a, int n) { return make_program(I, ProgKind::While, name_arg(a, n), {a[0], a[1]}); }
Value p_wait(Interp& I, Value* a, int n) { return make_program(I, ProgKind::Wait, name_arg(a, n), {a[0]}); }

// (%p-begin name p ...): right-nested sequence, atomic or divisible by the
// engine's current setting; (:begin) is :nil and (:begin p) is p.
Value build_sequence(Interp& I, const char* who, Value name, Value* ps, int n, bool atomic, bool trailing_nil) {
  for (int i = 0; i < n; ++i) check_program(I, who, ps[i]);
  Value acc = trailing_nil ? program_nil(I) : (n > 0 ? ps[n - 1] : program_nil(I));
  int last = trailing_nil ? n : n - 1;
  for (int i = last - 1; i >= 0; --i) acc = make_program(I, ProgKind::Seq, name, {ps[i], acc, Value::boolean(atomic)});
  return acc;
}
Value p_begin(Interp& I, Value* a, int n) {
  return build_sequence(I, ":begin", a[0], a + 1, n - 1, ergo_state(I).begin_atomic, false);
}
// (%p-then name p1 p2 ...): the body of a chooser (see ErgoState::then_slot):
// p1 with the rest left in the machine's slot, or the :begin of the parts.
Value p_then(Interp& I, Value* a, int n) {
  ErgoState& E = ergo_state(I);
  ErgoState::ThenSlot* slot = E.then_slot;
  if (!slot || n < 3) return p_begin(I, a, n);
  for (int i = 1; i < n; ++i) check_program(I, ":begin", a[i]);
  E.then_slot = nullptr;
  slot->atomic = E.begin_atomic;
  // the parts were checked: one is the rest itself
  slot->rest = n == 3 ? a[2] : build_sequence(I, ":begin", a[0], a + 2, n - 2, E.begin_atomic, false);
  slot->first = a[1];
  return a[1];
}
Value p_atomic(Interp& I, Value* a, int n) { return build_sequence(I, ":atomic", a[0], a + 1, n - 1, true, true); }

// The parts of :choose, :conc and :monitor: a vector of thunks, except that
// a thunk returning a constant program (a part built from constant parts)
// is that program (see Machine::part_program); the thunks the forms
// make are never programs themselves.
Value thunk_vector(Interp& I, Value* a, int n) {
  Value v = I.make_vector(size_t(n), kFalse);
  for (int i = 0; i < n; ++i) {
    Value c;
    bool constant = Vm::trivial_thunk_value(a[i], &c) && Vm::thunk_global_cell(a[i]).is_empty_slot() && is_program(c);
    vector_data(v)[i] = constant ? c : a[i];
  }
  return v;
}
Value p_choose(Interp& I, Value* a, int n) {
  return make_program(I, ProgKind::Choose, a[0], {thunk_vector(I, a + 1, n - 1)});
}
Value p_conc(Interp& I, Value* a, int n) {
  return make_program(I, ProgKind::Conc, a[0], {thunk_vector(I, a + 1, n - 1)});
}
Value p_monitor(Interp& I, Value* a, int n) {
  return make_program(I, ProgKind::Monitor, a[0], {thunk_vector(I, a + 1, n - 1)});
}

Value p_program_p(Interp&, Value* a, int) { return Value::boolean(is_program(a[0])); }

// (%p-check-program p): p, which must be a program (a one-part :begin)
Value p_check_program(Interp& I, Value* a, int) {
  check_program(I, ":begin", a[0]);
  return a[0];
}

// (ergo-begin-atomic! flag)
Value p_begin_atomic(Interp& I, Value* a, int) {
  ergo_state(I).begin_atomic = a[0].is_true();
  return kVoid;
}

// The node constructors are foldable (see kPrimFoldable): a program built
// from constant parts is built once, at compile time. :begin and :atomic are
// not: a :begin depends on whether a :conc is running when it is built.
constexpr uint16_t F = kPrimFoldable;
const PrimDef kProgramPrims[] = {
    {"%p-test", p_test, 2, 2, F},         {"%p-act", p_act, 2, 2, F},           {"%p-pre", p_pre, 2, 2, F},
    {"%p-post", p_post, 2, 2, F},         {"%p-delay", p_delay, 2, 2, F},       {"%p-star", p_star, 2, 2, F},
    {"%p-search", p_search, 2, 2, F},     {"%p-if", p_if, 2, 2, F},             {"%p-when", p_when, 2, 2, F},
    {"%p-unless", p_unless, 2, 2, F},     {"%p-for-all", p_for_all, 3, 3, F},   {"%p-for-some", p_for_some, 3, 3, F},
    {"%p-for-some-act", p_for_some_act, 3, 3, F},
    {"%p-while", p_while, 3, 3, F},       {"%p-wait", p_wait, 2, 2, F},         {"%p-begin", p_begin, 1, -1},
    {"%p-atomic", p_atomic, 1, -1},       {"%p-then", p_then, 1, -1},       {"%p-choose", p_choose, 1, -1, F},    {"%p-conc", p_conc, 1, -1, F},
    {"%p-monitor", p_monitor, 1, -1, F},  {"ergo-program?", p_program_p, 1, 1},
    {"%p-check-program", p_check_program, 1, 1, F},
    {"ergo-begin-atomic!", p_begin_atomic, 1, 1},
};

void print_program(Interp&, std::string& out, Value v, PrintStyle) {
  Value name = prog_name(v);
  if (is_string(name)) {
    out += "#<procedure:";
    const char32_t* d = string_data(name);
    for (size_t i = 0, n = string_length(name); i < n; ++i) utf8_append(out, d[i]);
    out += '>';
  } else if (is_symbol(name)) {
    out += "#<procedure:";
    out += symbol_name(name);
    out += '>';
  } else {
    out += "#<procedure>";
  }
}

}  // namespace

void register_program_primitives(Interp& I) {
  I.define_primitives(kProgramPrims);
  // Named as the book's implementation names them (#<procedure::nil>).
  Value nil = make_program(I, ProgKind::Nil, I.make_string(":nil"), {});
  Value fail = make_program(I, ProgKind::Fail, I.make_string(":fail"), {});
  I.roots.push_back(nil);
  I.roots.push_back(fail);
  I.define_global("%ergo-nil", nil);
  I.define_global("%ergo-fail", fail);
  I.define_global(":nil", nil);
  I.define_global(":fail", fail);
  I.print_hook(kTypeProgramNode) = print_program;
}

}  // namespace ergo
