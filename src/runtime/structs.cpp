// structs.cpp — struct types, instances, and the exn hierarchy.
#include "runtime/structs.hpp"

namespace ergo {

Value make_struct_type(Interp& I, Value name, Value super, uint32_t own_fields, bool transparent,
                       bool mutable_fields, Value field_names) {
  Generic* g = I.heap.make_generic(Type::StructType, kStValCount, sizeof(StructTypeInfo));
  g->vals[kStName] = name;
  g->vals[kStSuper] = super;
  g->vals[kStProcedure] = kFalse;
  g->vals[kStFieldNames] = field_names;
  g->vals[kStGuard] = kFalse;
  auto* info = reinterpret_cast<StructTypeInfo*>(g->raw());
  uint32_t inherited = is_type(super, Type::StructType) ? struct_type_info(super)->nfields : 0;
  info->nfields = inherited + own_fields;
  info->own_fields = own_fields;
  info->transparent = transparent;
  info->mutable_fields = mutable_fields;
  info->prefab = false;
  return Value::object(g);
}

Value make_struct(Interp& I, Value type, const Value* fields, size_t n) {
  Generic* g = I.heap.make_generic(Type::Struct, uint32_t(n + 1), 0);
  g->vals[0] = type;
  for (size_t i = 0; i < n; ++i) g->vals[1 + i] = fields[i];
  return Value::object(g);
}

bool struct_is_a(Value v, Value st) {
  if (!is_type(v, Type::Struct)) return false;
  for (Value t = struct_type_of(v); is_type(t, Type::StructType); t = as_generic(t)->vals[kStSuper])
    if (t == st) return true;
  return false;
}

}  // namespace ergo

namespace ergo {

namespace {
// (pred v): data 0 is the struct type
Value p_struct_pred(Interp&, Value* a, int) { return Value::boolean(struct_is_a(a[0], primitive_data(a, 0))); }
// (accessor s): data 0 type, data 1 field index
Value p_struct_ref(Interp& I, Value* a, int) {
  Value st = primitive_data(a, 0);
  if (!struct_is_a(a[0], st)) {
    std::string who(symbol_name(as_generic(a[-1])->vals[0]));
    throw_wrong_type(I, who, std::string(symbol_name(struct_type_name(st))) + "?", a[0]);
  }
  return struct_fields(a[0])[primitive_data(a, 1).as_fixnum()];
}
}  // namespace

void register_struct_primitives(Interp& I) {
  // Predicates and accessors of the exn hierarchy.
  const std::pair<const char*, ExnKind> kinds[] = {
      {"exn:fail", ExnKind::Fail},           {"exn:fail:contract", ExnKind::Contract},
      {"exn:fail:contract:arity", ExnKind::Arity}, {"exn:fail:contract:divide-by-zero", ExnKind::DivideByZero},
      {"exn:fail:contract:variable", ExnKind::Variable}, {"exn:fail:syntax", ExnKind::Syntax},
      {"exn:fail:read", ExnKind::Read},      {"exn:fail:read:eof", ExnKind::ReadEof},
      {"exn:fail:filesystem", ExnKind::Filesystem}, {"exn:fail:network", ExnKind::Network},
      {"exn:fail:out-of-memory", ExnKind::OutOfMemory}, {"exn:fail:user", ExnKind::User},
      {"exn:break", ExnKind::Break}};
  Value exn = as_generic(I.exn_type(ExnKind::Fail))->vals[kStSuper];
  I.define_global("exn?", I.make_primitive_with_data("exn?", p_struct_pred, 1, 1, {exn}));
  I.define_global("exn-message", I.make_primitive_with_data("exn-message", p_struct_ref, 1, 1, {exn, Value::fixnum(0)}));
  I.define_global("exn-continuation-marks",
                  I.make_primitive_with_data("exn-continuation-marks", p_struct_ref, 1, 1, {exn, Value::fixnum(1)}));
  for (auto& [name, kind] : kinds) {
    std::string pred = std::string(name) + "?";
    I.define_global(pred, I.make_primitive_with_data(pred, p_struct_pred, 1, 1, {I.exn_type(kind)}));
  }
}

}  // namespace ergo
