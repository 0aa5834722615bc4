// struct_prims.cpp — the struct procedures: constructors, predicates, accessors per type, and the exn hierarchy's.
#include <vector>

#include "data/procs.hpp"
#include "data/structs.hpp"
#include "print/printer.hpp"

namespace ergo {

namespace {

std::string printed(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Print); }
std::string name_of(Value sym) { return std::string(symbol_name(sym)); }

uint32_t inherited_fields(Value st) {
  Value super = struct_type_super(st);
  return is_type(super, Type::StructType) ? struct_type_info(super)->nfields : 0;
}

// Number of constructor arguments: every field but the automatic ones.
uint32_t constructor_arity(Value st) {
  uint32_t n = 0;
  for (Value t = st; is_type(t, Type::StructType); t = struct_type_super(t))
    n += struct_type_info(t)->own_fields - struct_type_info(t)->own_auto;
  return n;
}

// ---------------------------------------------------------------------------
// Primitives made per struct type (data: see make_primitive_with_data)
// ---------------------------------------------------------------------------

// A constructor. data 0: the type; data 1: #f, or a vector giving for each
// argument the field it fills (define-record-type; other fields get #f).
Value p_construct(Interp& I, Value* a, int n) {
  Value st = primitive_data(a, 0);
  Value positions = primitive_data(a, 1);
  StructTypeInfo* info = struct_type_info(st);
  RootedValues fields(I.heap);
  fields.vec().assign(info->nfields, kFalse);
  if (is_vector(positions)) {
    for (int i = 0; i < n; ++i) fields[size_t(vector_data(positions)[i].as_fixnum())] = a[i];
  } else {
    // Lay the arguments out level by level, from the root type down.
    std::vector<Value> chain;
    for (Value t = st; is_type(t, Type::StructType); t = struct_type_super(t)) chain.push_back(t);
    size_t field = 0, arg = 0;
    for (size_t k = chain.size(); k-- > 0;) {
      StructTypeInfo* ti = struct_type_info(chain[k]);
      uint32_t given = ti->own_fields - ti->own_auto;
      for (uint32_t i = 0; i < given; ++i) fields[field++] = a[arg++];
      for (uint32_t i = 0; i < ti->own_auto; ++i) fields[field++] = as_generic(chain[k])->vals[kStAutoValue];
    }
  }
  Value guard = as_generic(st)->vals[kStGuard];
  if (!guard.is_false()) {
    // (guard field ... name) returns the values to store
    RootedValues args(I.heap);
    for (Value f : fields) args.push_back(f);
    args.push_back(struct_type_name(st));
    Value r = I.apply(guard, args.vec().data(), int(args.size()));
    if (info->nfields == 1) {
      fields[0] = r;
    } else {
      if (!is_type(r, Type::Values) || as_generic(r)->nvals != info->nfields) {
        throw_exn(I, ExnKind::Arity, "result arity mismatch;\n expected number of values not received\n  expected: " +
                                         std::to_string(info->nfields));
      }
      for (uint32_t i = 0; i < info->nfields; ++i) fields[i] = as_generic(r)->vals[i];
    }
  }
  return make_struct(I, st, fields.vec().data(), fields.size());
}

// (pred v): data 0 is the struct type
Value p_struct_pred(Interp&, Value* a, int) { return Value::boolean(struct_is_a(a[0], primitive_data(a, 0))); }

[[noreturn]] void not_an_instance(Interp& I, Value* a, Value st, Value given) {
  std::string who(symbol_name(as_generic(a[-1])->vals[0]));
  throw_wrong_type(I, who, name_of(struct_type_name(st)) + "?", given);
}

// (accessor s): data 0 the type, data 1 the field index
Value p_struct_ref(Interp& I, Value* a, int) {
  Value st = primitive_data(a, 0);
  if (!struct_is_a(a[0], st)) not_an_instance(I, a, st, a[0]);
  return struct_fields(a[0])[primitive_data(a, 1).as_fixnum()];
}

// (mutator s v): data 0 the type, data 1 the field index
Value p_struct_set(Interp& I, Value* a, int) {
  Value st = primitive_data(a, 0);
  if (!struct_is_a(a[0], st)) not_an_instance(I, a, st, a[0]);
  Value* slot = &struct_fields(a[0])[primitive_data(a, 1).as_fixnum()];
  I.heap.store(a[0].as_object(), slot, a[1]);
  return kVoid;
}

// ---------------------------------------------------------------------------
// Primitives used by the expansions of the forms
// ---------------------------------------------------------------------------

Value check_type(Interp& I, const char* who, Value v) {
  if (!is_type(v, Type::StructType)) throw_wrong_type(I, who, "struct-type?", v);
  return v;
}

// (%make-struct-type name super own-count auto-count auto-value
//                    transparent? props guard field-names)
// props: list of (property . value); prop:procedure is the one recognised.
Value p_make_struct_type(Interp& I, Value* a, int) {
  Value name = a[0], super = a[1];
  if (!super.is_false()) check_type(I, "struct", super);
  uint32_t own = uint32_t(a[2].as_fixnum()), autos = uint32_t(a[3].as_fixnum());
  Value st = make_struct_type(I, name, super, own, a[5].is_true(), false, a[8]);
  Generic* g = as_generic(st);
  struct_type_info(st)->own_auto = autos;
  g->vals[kStAutoValue] = a[4];
  g->vals[kStGuard] = a[7];
  Value prop_procedure = I.global_value("prop:procedure");
  for (Value l = a[6]; is_pair(l); l = cdr(l)) {
    Value prop = car(car(l)), v = cdr(car(l));
    if (prop == prop_procedure) g->vals[kStProcedure] = v;
  }
  return st;
}

// (%struct-constructor type name [positions])
Value p_struct_constructor(Interp& I, Value* a, int n) {
  Value st = check_type(I, "%struct-constructor", a[0]);
  Value positions = n > 2 ? a[2] : kFalse;
  int arity = is_vector(positions) ? int(vector_length(positions)) : int(constructor_arity(st));
  return I.make_primitive_with_data(symbol_name(a[1]), p_construct, arity, arity, {st, positions});
}

Value p_struct_predicate(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-predicate", a[0]);
  return I.make_primitive_with_data(symbol_name(a[1]), p_struct_pred, 1, 1, {st});
}

// (%struct-accessor type own-index name) and (%struct-mutator ...)
Value p_struct_accessor(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-accessor", a[0]);
  Value index = Value::fixnum(int64_t(inherited_fields(st)) + a[1].as_fixnum());
  return I.make_primitive_with_data(symbol_name(a[2]), p_struct_ref, 1, 1, {st, index});
}
Value p_struct_mutator(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-mutator", a[0]);
  Value index = Value::fixnum(int64_t(inherited_fields(st)) + a[1].as_fixnum());
  return I.make_primitive_with_data(symbol_name(a[2]), p_struct_set, 2, 2, {st, index});
}

// (%struct-ref s i): field i of any instance (for prop:procedure field indexes)
Value p_struct_ref_any(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Struct)) throw_wrong_type(I, "%struct-ref", "struct?", a[0]);
  return struct_fields(a[0])[a[1].as_fixnum()];
}

// (%struct-type-field-count type): fields including inherited ones
Value p_struct_type_field_count(Interp& I, Value* a, int) {
  return Value::fixnum(struct_type_info(check_type(I, "%struct-type-field-count", a[0]))->nfields);
}

// (%struct-type-is-set! type): type is racket/set's set type (see
// StructTypeInfo::racket_set); it must have one field, the table.
Value p_struct_type_is_set(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-type-is-set!", a[0]);
  if (struct_type_info(st)->nfields != 1) throw_wrong_type(I, "%struct-type-is-set!", "one-field struct type", st);
  struct_type_info(st)->racket_set = true;
  return kVoid;
}

// (%struct-copy type s '((field . value) ...))
Value p_struct_copy(Interp& I, Value* a, int) {
  Value st = check_type(I, "struct-copy", a[0]);
  if (!struct_is_a(a[1], st)) throw_wrong_type(I, "struct-copy", name_of(struct_type_name(st)) + "?", a[1]);
  size_t n = struct_nfields(a[1]);
  RootedValues fields(I.heap);
  fields.vec().assign(struct_fields(a[1]), struct_fields(a[1]) + n);
  for (Value l = a[2]; is_pair(l); l = cdr(l)) {
    Value field = car(car(l));
    bool done = false;
    for (Value t = st; is_type(t, Type::StructType) && !done; t = struct_type_super(t)) {
      uint32_t base = inherited_fields(t), i = 0;
      for (Value names = as_generic(t)->vals[kStFieldNames]; is_pair(names); names = cdr(names), ++i) {
        if (car(names) == field) {
          fields[base + i] = cdr(car(l));
          done = true;
          break;
        }
      }
    }
    if (!done) throw_contract(I, "struct-copy", "accessor name not associated with the given structure type\n  field: " + printed(I, field));
  }
  return make_struct(I, struct_type_of(a[1]), fields.vec().data(), fields.size());
}

// (struct? v): an instance whose type is transparent
Value p_struct_p(Interp&, Value* a, int) {
  return Value::boolean(is_type(a[0], Type::Struct) && struct_type_info(struct_type_of(a[0]))->transparent);
}
Value p_struct_type_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::StructType)); }

// (struct->vector s): '#(struct:name field ...); opaque values give
// '#(struct:name ...)
Value p_struct_to_vector(Interp& I, Value* a, int) {
  Value s = a[0];
  bool is_struct = is_type(s, Type::Struct);
  bool open = is_struct && struct_type_info(struct_type_of(s))->transparent;
  std::string kind = is_struct ? name_of(struct_type_name(struct_type_of(s)))
                               : (is_procedure_value(I, s) ? "procedure" : "simple");
  RootedValues items(I.heap);
  items.push_back(I.intern("struct:" + kind));
  if (open) items.vec().insert(items.end(), struct_fields(s), struct_fields(s) + struct_nfields(s));
  else items.push_back(I.intern("..."));
  Value v = I.make_vector(items.size(), kFalse);
  std::copy(items.begin(), items.end(), vector_data(v));
  return v;
}

const PrimDef kStructPrims[] = {
    {"%make-struct-type", p_make_struct_type, 9, 9},
    {"%struct-constructor", p_struct_constructor, 2, 3},
    {"%struct-predicate", p_struct_predicate, 2, 2},
    {"%struct-accessor", p_struct_accessor, 3, 3},
    {"%struct-mutator", p_struct_mutator, 3, 3},
    {"%struct-ref", p_struct_ref_any, 2, 2},
    {"%struct-type-field-count", p_struct_type_field_count, 1, 1},
    {"%struct-type-is-set!", p_struct_type_is_set, 1, 1},
    {"%struct-copy", p_struct_copy, 3, 3},
    {"struct?", p_struct_p, 1, 1},
    {"struct-type?", p_struct_type_p, 1, 1},
    {"struct->vector", p_struct_to_vector, 1, 1},
};

}  // namespace

void register_struct_primitives(Interp& I) {
  I.define_primitives(kStructPrims);
  I.define_global("prop:procedure", I.symbols.uninterned("prop:procedure"));

  // Predicates and accessors of the exn hierarchy (kExnTypes).
  Value exn = struct_type_super(I.exn_type(ExnKind::Fail));
  I.define_global("exn?", I.make_primitive_with_data("exn?", p_struct_pred, 1, 1, {exn}));
  I.define_global("exn-message", I.make_primitive_with_data("exn-message", p_struct_ref, 1, 1, {exn, Value::fixnum(0)}));
  I.define_global("exn-continuation-marks",
                  I.make_primitive_with_data("exn-continuation-marks", p_struct_ref, 1, 1, {exn, Value::fixnum(1)}));
  for (const ExnTypeDef& d : kExnTypes) {
    std::string pred = std::string(d.name) + "?";
    I.define_global(pred, I.make_primitive_with_data(pred, p_struct_pred, 1, 1, {I.exn_type(d.kind)}));
  }
  // Constructors of the exn types: (exn:fail message marks) ...
  I.define_global("exn", I.make_primitive_with_data("exn", p_construct, 2, 2, {exn, kFalse}));
  I.define_global("make-exn", I.make_primitive_with_data("make-exn", p_construct, 2, 2, {exn, kFalse}));
  for (const ExnTypeDef& d : kExnTypes) {
    I.define_global(d.name, I.make_primitive_with_data(d.name, p_construct, 2, 2, {I.exn_type(d.kind), kFalse}));
    std::string maker = std::string("make-") + d.name;
    I.define_global(maker, I.make_primitive_with_data(maker, p_construct, 2, 2, {I.exn_type(d.kind), kFalse}));
  }
}

}  // namespace ergo
